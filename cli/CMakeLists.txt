# The command-line tool: glue between options, the pipeline and the terminal.
# File helpers the tests reach too (the line diff, atomic replacement, running
# spin and pan).
add_library(setplay_cli_support STATIC diff.cpp atomic_write.cpp interrupt_cleanup.cpp child_wait.cpp verify_spin.cpp)
target_include_directories(setplay_cli_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(setplay_cli_support PRIVATE fmt::fmt)
setplay_warnings(setplay_cli_support)

find_package(Threads REQUIRED)
# `explain` prints pages of docs/rules.md, embedded at build time.
set(rules_md ${PROJECT_SOURCE_DIR}/docs/rules.md)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/rules_text.cpp
  COMMAND ${CMAKE_COMMAND} -DIN=${rules_md} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/rules_text.cpp -DSYMBOL=rules_text
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${rules_md} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding docs/rules.md")
# The embedded page is one long literal: clang's -Wpedantic flags any over 64 KiB.
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/rules_text.cpp PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
add_executable(setplaytool main.cpp common.cpp inputs.cpp lint.cpp ir_verb.cpp fmt_verb.cpp convert_verb.cpp
               explain_verb.cpp ${CMAKE_CURRENT_BINARY_DIR}/rules_text.cpp)
target_link_libraries(setplaytool PRIVATE setplay_cli_support setplay::driver setplay::frontend setplay::semantic setplay::backends
                      Boost::program_options fmt::fmt Threads::Threads)
target_compile_definitions(setplaytool PRIVATE SETPLAY_VERSION="${PROJECT_VERSION}")
setplay_warnings(setplaytool)
# The binary verbs (docs/binary-format.md).
target_sources(setplaytool PRIVATE encode_verb.cpp decode_verb.cpp dump_verb.cpp binary_inputs.cpp)
# The drawing verbs (graph, render) and what they share.
target_sources(setplaytool PRIVATE graph_verb.cpp render_verb.cpp drawing.cpp graphviz.cpp)
# `lint --fix`; the reports (JSON, SARIF, GitHub annotations) are the driver's.
find_package(nlohmann_json 3.10 REQUIRED)
target_sources(setplaytool PRIVATE fix.cpp)
target_link_libraries(setplaytool PRIVATE nlohmann_json::nlohmann_json)
set(SETPLAY_DOCS_URL "https://setplaytool.invalid/docs/" CACHE STRING
    "where docs/ is published (ends in /): SARIF rules link to their page there")
target_compile_definitions(setplaytool PRIVATE SETPLAY_DOCS_URL="${SETPLAY_DOCS_URL}")
# The project configuration, setplaytool.toml (toml++).
target_sources(setplaytool PRIVATE config.cpp)
target_link_libraries(setplaytool PRIVATE setplay_toml)
# `simulate`: the execution engine in a kinematic world (docs/runtime.md).
find_package(nlohmann_json REQUIRED)
target_sources(setplaytool PRIVATE simulate_verb.cpp simulate_report.cpp simulate_page.cpp simulate_replay.cpp)
target_link_libraries(setplaytool PRIVATE setplay_simulate nlohmann_json::nlohmann_json)
# The Promela model and the SPIN verifier (docs/verification.md).
target_sources(setplaytool PRIVATE verify_model.cpp verify_verb.cpp verify_trace.cpp verify_trail.cpp)
