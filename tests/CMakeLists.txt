find_package(Catch2 2.13 REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
include(Catch)

# --- unit tests -------------------------------------------------------------
# Every unit/test_*.cpp is part of the one unit-test binary.
file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
add_executable(setplay_unit_tests ${unit_sources})
target_link_libraries(setplay_unit_tests PRIVATE Catch2::Catch2WithMain setplay::frontend setplay::semantic setplay::geometry
                      setplay::backends fmt::fmt)
# The lexer is private to the frontend; its unit test reaches in on purpose.
target_include_directories(setplay_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/frontend/sexpr)
# test_scan.cpp checks the lexer's scanners against the X3 rules that define them.
target_link_libraries(setplay_unit_tests PRIVATE Boost::headers)
# So is the field scene of the drawings (test_field_drawing.cpp).
target_include_directories(setplay_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/backends/src)
# And the XML reader's whole-document path, which test_xml_pieces.cpp compares with the pieces.
target_include_directories(setplay_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/frontend/xml)
target_compile_definitions(setplay_unit_tests PRIVATE
  SETPLAY_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
setplay_warnings(setplay_unit_tests)
# The execution engine and the simulator (test_runtime_*.cpp, docs/runtime.md).
target_link_libraries(setplay_unit_tests PRIVATE setplay::runtime setplay_simulate setplay::embedded)
# The driver's pipelines without the CLI (test_driver_*.cpp).
target_link_libraries(setplay_unit_tests PRIVATE setplay::driver)
catch_discover_tests(setplay_unit_tests TEST_PREFIX "unit/")

# --- golden tests through the CLI: one CTest test per file -------------------
file(GLOB golden_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/golden/*.setplay)
foreach(test_file IN LISTS golden_tests)
  get_filename_component(name ${test_file} NAME_WE)
  add_test(NAME golden/${name}
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_golden.py
                   --tool $<TARGET_FILE:setplaytool> ${test_file})
endforeach()

# --- the shared corpus and the shipped examples -------------------------------
set(SETPLAY_CORPUS_DIR "${PROJECT_SOURCE_DIR}/../shared/corpus" CACHE PATH "the paper's corpus (valid/ and paper/)")
add_test(NAME corpus COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/corpus_test.py
                             $<TARGET_FILE:setplaytool> ${SETPLAY_CORPUS_DIR})
set_tests_properties(corpus PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME examples COMMAND setplaytool lint ${PROJECT_SOURCE_DIR}/examples)
# The canonical layout (docs/formatting.md): examples/ is canonical, the doc's own
# examples and xml-format.md's are, and the paper's figures stay within 1.25x their printed length.
add_test(NAME examples/canonical COMMAND setplaytool fmt --check ${PROJECT_SOURCE_DIR}/examples)
add_test(NAME fmt/docs_canonical COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/fmt/docs_canonical_test.py
                                         $<TARGET_FILE:setplaytool> ${PROJECT_SOURCE_DIR}/docs/formatting.md
                                         ${PROJECT_SOURCE_DIR}/docs/xml-format.md)
add_test(NAME fmt/figures_length COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/fmt/figures_length_test.py
                                         $<TARGET_FILE:setplaytool> ${SETPLAY_CORPUS_DIR} ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(fmt/figures_length PROPERTIES SKIP_RETURN_CODE 77)

# --- the installed package builds a consumer ---------------------------------
add_test(NAME install/consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work -DEXAMPLE=${PROJECT_SOURCE_DIR}/examples/fig10-simpleCorner.setplay
                 -DVERSION=${PROJECT_VERSION} -DCXX=${CMAKE_CXX_COMPILER}
                 "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(install/consumer PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)

# --- the docs: code blocks that compile, the language reference's catalogue ---
add_subdirectory(docs)

# --- docs/diagnostics.md lists exactly the registry ---------------------------
add_test(NAME docs/diagnostics COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/gen_diagnostics_doc.py --check)

# --- round trips (fmt, XML, binary) --------------------------------------------
add_subdirectory(roundtrip)
# verify: the Promela model and SPIN (docs/verification.md).
add_subdirectory(verify)

# --- lint end to end: JSON, SARIF, -j, 10,000 files, examples per league -----
add_test(NAME lint/end-to-end COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/lint_test.py
                                      $<TARGET_FILE:setplaytool> ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(lint/end-to-end PROPERTIES TIMEOUT 600)

# --- docs/rules.md: every rule's failing example fails, its passing one passes --
add_test(NAME docs/rules COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/rules_test.py
                                 $<TARGET_FILE:setplaytool> ${PROJECT_SOURCE_DIR}/docs/rules.md
                                 ${PROJECT_SOURCE_DIR}/diagnostics/include/setplay/diagnostics/kinds_semantic.def)

# --- pictures: graph through dot, render well-formed, the HTML page in Chromium --
add_test(NAME drawing/end-to-end COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/drawing/drawing_test.py
                                         $<TARGET_FILE:setplaytool> ${PROJECT_SOURCE_DIR}/examples)
add_test(NAME drawing/chromium COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/drawing/chromium_test.py
                                       $<TARGET_FILE:setplaytool> ${PROJECT_SOURCE_DIR}/examples/restarts-playbook.setplay)
set_tests_properties(drawing/end-to-end drawing/chromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME drawing/labels COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/drawing/labels_test.py
                                     $<TARGET_FILE:setplaytool> ${PROJECT_SOURCE_DIR}/examples)

# --- hostile inputs and "nothing lost" (docs/hardening.md): one test per case --
# Under ASan the address-space limit is left out (ASan reserves terabytes of it).
set(hostile_cases sexpr_deep_nesting xml_deep_nesting long_line errors_on_one_long_line huge_number million_setplays many_steps many_roles
    nul_and_invalid_utf8 billion_laughs unreadable symlink_loop
    batch_with_one_bad_file full_device full_disk read_only_directory)
list(APPEND hostile_cases invalid_utf8_in_reports)  # issue 20 item 11: every report format stays UTF-8
# Hardening 2 (issue 20); the fault-injection shim is tests/faults/.
add_subdirectory(faults)
list(APPEND hostile_cases interrupted_write hard_links modes_and_attributes long_file_name owner_kept_or_warned
     dangling_symlink fault_injection option_files growing_file xml_attribute_flood encodings xml_details
     thread_creation_failure dump_covers_every_byte dot_child_and_temp_files messages binary_semantic_diagnostics
     fmt_check_cost)
# The same input twice and output over input (issue 20, items 15 and 16).
list(APPEND hostile_cases same_input_twice output_is_input)
# render stays linear, dot is bounded (issue 19, part 4).
list(APPEND hostile_cases render_many_steps render_many_participants dot_timeout)
# convert -o and graph -o write while they read (issue 18, memory).
list(APPEND hostile_cases late_error_after_streaming)
set(hostile_flags --build-type "${CMAKE_BUILD_TYPE}" --shim $<TARGET_FILE:setplay_fault_shim>)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[a-z,]*address")
  list(APPEND hostile_flags --sanitized)
endif()
foreach(name IN LISTS hostile_cases)
  add_test(NAME hostile/${name}
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/hostile/hostile_test.py
                   --tool $<TARGET_FILE:setplaytool> ${hostile_flags} ${name})
  set_tests_properties(hostile/${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400)
endforeach()
# The big ones need up to a few GB of disk and memory each: one at a time.
set_tests_properties(hostile/long_line hostile/million_setplays hostile/many_steps PROPERTIES RUN_SERIAL TRUE)
# Hardening 2: growing_file reads 2 GiB and holds up to 4 GiB while its string last grows.
set_tests_properties(hostile/growing_file PROPERTIES RUN_SERIAL TRUE)

# --- lint's machine formats: SARIF against the official schema; lint --fix ----
# Format checking of URIs needs jsonschema with python3-rfc3987; when the
# interpreter CMake found lacks it (a pyenv one), Debian's own is used.
execute_process(COMMAND ${Python3_EXECUTABLE} -c
                "import jsonschema; assert {'uri', 'uri-reference'} <= set(jsonschema.FormatChecker.checkers)"
                RESULT_VARIABLE no_uri_checks OUTPUT_QUIET ERROR_QUIET)
set(sarif_python ${Python3_EXECUTABLE})
if(no_uri_checks AND EXISTS /usr/bin/python3)
  set(sarif_python /usr/bin/python3)
endif()
add_test(NAME lint/sarif-schema COMMAND ${sarif_python} ${CMAKE_CURRENT_SOURCE_DIR}/sarif/sarif_schema_test.py
                                        $<TARGET_FILE:setplaytool> ${PROJECT_SOURCE_DIR}/docs/rules.md
                                        ${CMAKE_CURRENT_SOURCE_DIR}/golden)
add_test(NAME lint/fix COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/fix_test.py $<TARGET_FILE:setplaytool>
                               ${PROJECT_SOURCE_DIR}/docs/rules.md ${CMAKE_CURRENT_SOURCE_DIR}/golden)
set_tests_properties(lint/sarif-schema lint/fix PROPERTIES TIMEOUT 300)

# --- setplaytool.toml: discovery, overrides, --config, --no-config ------------
add_test(NAME config/end-to-end COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/config_test.py
                                        $<TARGET_FILE:setplaytool>)

# --- simulate: every scenario's expectations, bad input, --runs (docs/runtime.md) --
add_test(NAME runtime/simulate COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/runtime/simulate_test.py
                                       $<TARGET_FILE:setplaytool> ${PROJECT_SOURCE_DIR}/examples)
# The replay page (simulate -o) in headless Chromium: frames, message log, outcome.
add_test(NAME runtime/replay-chromium COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/runtime/replay_chromium_test.py
                                              $<TARGET_FILE:setplaytool> ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(runtime/replay-chromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# --- the original library's parser as an oracle (issue 17, docs/compat.md) ----
add_subdirectory(compat)
