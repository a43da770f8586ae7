# Installs the build into a scratch prefix and moves it (so that nothing may
# depend on the install path), then builds and runs the consumers against the
# moved copy: with CMake, the project beside this file (`consumer`, a tool on
# the driver library, linting without the CLI: find_package(setplay)) and robot/ (firmware on the header-only
# reader: find_package(setplay COMPONENTS embedded)) and runtime/ (an agent on
# the engine: COMPONENTS frontend runtime); with pkg-config, the same
# programs compiled by hand with the flags of setplay.pc and
# setplay-embedded.pc. The robot reads a playbook that the installed
# setplaytool encoded.
#
# Variables: BUILD_DIR SOURCE_DIR WORK_DIR EXAMPLE VERSION CXX CXX_FLAGS LINKER_FLAGS
file(REMOVE_RECURSE ${WORK_DIR})
set(staging ${WORK_DIR}/staging)
set(prefix ${WORK_DIR}/moved-prefix)
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGV}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
function(expect what actual expected)
  if(NOT actual STREQUAL expected)
    message(FATAL_ERROR "${what}: expected\n${expected}\ngot\n${actual}")
  endif()
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${staging})
file(RENAME ${staging} ${prefix})

set(consumer_expected "setplay ${VERSION}\nlint: 1 file, 0 warnings\nbroken: SP0105\nsimpleCorner: 3 steps\n")
set(robot_expected "setplay: 3 steps\nstep 0 lead cornerP -> 1\nstep 1 lead receiver -> 2\nstep 2 lead shooter -> finish\n")

run(${prefix}/bin/setplaytool --version)
expect("setplaytool --version" "${last_output}" "setplaytool ${VERSION}\n")
set(spb ${WORK_DIR}/play.spb)
run(${prefix}/bin/setplaytool encode -o ${spb} ${EXAMPLE})

# --- CMake: find_package(setplay) ---------------------------------------------
# Built with the same flags (a sanitizer build's libraries need the sanitizer runtime).
foreach(project consumer robot)
  set(source ${SOURCE_DIR})
  if(project STREQUAL "robot")
    set(source ${SOURCE_DIR}/robot)
  endif()
  run(${CMAKE_COMMAND} -S ${source} -B ${WORK_DIR}/cmake-${project} -DCMAKE_PREFIX_PATH=${prefix}
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX}
      "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
  run(${CMAKE_COMMAND} --build ${WORK_DIR}/cmake-${project})
endforeach()
run(${WORK_DIR}/cmake-consumer/consumer ${EXAMPLE})
expect("CMake consumer" "${last_output}" "${consumer_expected}")
run(${WORK_DIR}/cmake-robot/robot ${spb})
expect("CMake robot" "${last_output}" "${robot_expected}")
# An agent on the execution engine: find_package(setplay COMPONENTS frontend runtime).
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/runtime -B ${WORK_DIR}/cmake-agent -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX}
    "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
run(${CMAKE_COMMAND} --build ${WORK_DIR}/cmake-agent)
run(${WORK_DIR}/cmake-agent/agent ${EXAMPLE})
expect("CMake runtime agent" "${last_output}" "running: S0 10 7 11\n")

# --- pkg-config: setplay.pc and setplay-embedded.pc ----------------------------
find_program(PKG_CONFIG pkg-config REQUIRED)
file(GLOB_RECURSE pc_files ${prefix}/setplay.pc)
list(LENGTH pc_files pc_count)
if(NOT pc_count EQUAL 1)
  message(FATAL_ERROR "expected one installed setplay.pc, found: ${pc_files}")
endif()
get_filename_component(pc_dir ${pc_files} DIRECTORY)
set(ENV{PKG_CONFIG_PATH} ${pc_dir})
file(READ ${pc_files} pc_text)
if(pc_text MATCHES "${staging}|${prefix}")
  message(FATAL_ERROR "setplay.pc names an install path:\n${pc_text}")
endif()
separate_arguments(cxx_flags UNIX_COMMAND "${CXX_FLAGS}")
separate_arguments(linker_flags UNIX_COMMAND "${LINKER_FLAGS}")

run(${PKG_CONFIG} --cflags --libs setplay)
separate_arguments(setplay_flags UNIX_COMMAND "${last_output}")
run(${CXX} ${cxx_flags} ${SOURCE_DIR}/main.cpp ${setplay_flags} ${linker_flags} -o ${WORK_DIR}/pc-consumer)
run(${WORK_DIR}/pc-consumer ${EXAMPLE})
expect("pkg-config consumer" "${last_output}" "${consumer_expected}")

run(${PKG_CONFIG} --cflags setplay-embedded)
separate_arguments(embedded_flags UNIX_COMMAND "${last_output}")
run(${CXX} -std=c++17 -fno-exceptions -fno-rtti ${cxx_flags} ${SOURCE_DIR}/robot/robot.cpp ${embedded_flags} ${linker_flags}
    -o ${WORK_DIR}/pc-robot)
run(${WORK_DIR}/pc-robot ${spb})
expect("pkg-config robot" "${last_output}" "${robot_expected}")

# The agent with setplay.pc's flags too.
run(${CXX} ${cxx_flags} ${SOURCE_DIR}/runtime/agent.cpp ${setplay_flags} ${linker_flags} -o ${WORK_DIR}/pc-agent)
run(${WORK_DIR}/pc-agent ${EXAMPLE})
expect("pkg-config runtime agent" "${last_output}" "running: S0 10 7 11\n")

message(STATUS "CMake, pkg-config, runtime and embedded consumers built and ran against ${prefix}")
