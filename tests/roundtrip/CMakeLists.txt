# Round trips: canonical text -> IR -> text (fmt twice), text -> XML -> text,
# XML -> text -> XML, over the examples, the shared corpus and generated
# playbooks; and every XML output against the schema.
add_subdirectory(${PROJECT_SOURCE_DIR}/tests/support ${CMAKE_CURRENT_BINARY_DIR}/support)

# How many generated playbooks each run round-trips (at least 10,000 in the
# normal build; a sanitizer build may lower it).
set(SETPLAY_ROUNDTRIP_COUNT 10000 CACHE STRING "generated playbooks per round-trip test run")

file(GLOB roundtrip_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(setplay_roundtrip_tests ${roundtrip_sources})
target_link_libraries(setplay_roundtrip_tests PRIVATE Catch2::Catch2WithMain setplay_irgen setplay::frontend
                      setplay::semantic setplay::backends fmt::fmt)
target_compile_definitions(setplay_roundtrip_tests PRIVATE
  SETPLAY_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  SETPLAY_CORPUS_DIR="${SETPLAY_CORPUS_DIR}")
setplay_warnings(setplay_roundtrip_tests)
catch_discover_tests(setplay_roundtrip_tests TEST_PREFIX "roundtrip/"
                     PROPERTIES ENVIRONMENT "SETPLAY_ROUNDTRIP_COUNT=${SETPLAY_ROUNDTRIP_COUNT}")

# test_binary.cpp compares the embedded reader with the full decoder.
target_link_libraries(setplay_roundtrip_tests PRIVATE setplay::embedded)

# The embedded reader built as firmware would build it: -Os, no exceptions,
# no RTTI; the example walks a playbook, the test reports the code size.
add_executable(setplay_walk_playbook ${PROJECT_SOURCE_DIR}/examples/embedded/walk_playbook.cpp)
target_link_libraries(setplay_walk_playbook PRIVATE setplay::embedded)
target_compile_options(setplay_walk_playbook PRIVATE -Os -fno-exceptions -fno-rtti)
setplay_warnings(setplay_walk_playbook)
# Code, data and worst-case stack of the reader for x86-64 and a Cortex-M4.
add_test(NAME roundtrip/embedded_code_size
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/roundtrip/embedded_code_size.py
                 ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/embedded_firmware.cpp)
add_test(NAME roundtrip/embedded_walk
         COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:setplaytool> -DWALK=$<TARGET_FILE:setplay_walk_playbook>
                 -DEXAMPLE=${PROJECT_SOURCE_DIR}/examples/fig10-simpleCorner.setplay -DOUT=${CMAKE_CURRENT_BINARY_DIR}/walk.spb
                 -P ${PROJECT_SOURCE_DIR}/tests/roundtrip/embedded_walk.cmake)

# The unit tests of the line diff and of the writers use these too.
target_link_libraries(setplay_unit_tests PRIVATE setplay_cli_support setplay_irgen)

# Every XML output against the schema (xmllint; skipped without it).
set(SETPLAY_XSD_COUNT 10000 CACHE STRING "generated playbooks validated against the XML schema per run")
add_test(NAME roundtrip/xsd
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/xsd_test.py $<TARGET_FILE:setplaytool>
                 $<TARGET_FILE:setplay_irgen_dump> ${PROJECT_SOURCE_DIR}/schemas/setplay.xsd
                 ${PROJECT_SOURCE_DIR}/examples ${SETPLAY_CORPUS_DIR} ${SETPLAY_XSD_COUNT})
set_tests_properties(roundtrip/xsd PROPERTIES SKIP_RETURN_CODE 77)

# fmt -i / convert -o on real files: modes, links, atomicity, all-or-nothing.
add_test(NAME roundtrip/fmt_cli
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/fmt_cli_test.py $<TARGET_FILE:setplaytool>)
