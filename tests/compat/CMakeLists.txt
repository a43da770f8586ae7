# The original library's parser as an oracle (issue 17, docs/compat.md). Built
# from ../shared into the build tree, never copied into the project; skipped
# when that folder is absent. The script runs the real CLI (a process per file
# and verb) over the examples, docs/rules.md, the corpus and a few generated
# playbooks; libsetplay_check makes the same three checks in one process over
# 10,000 generated playbooks; scripts/compat_bench.sh runs the mutation campaign.
set(SETPLAY_ORACLE_DIR "${PROJECT_SOURCE_DIR}/../shared/tools/libsetplay-oracle" CACHE PATH
    "the original library's parser, standalone (tests/compat/oracle_diff.py)")
add_test(NAME compat/oracle-differential
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/oracle_diff.py
                 --tool $<TARGET_FILE:setplaytool> --oracle-src ${SETPLAY_ORACLE_DIR}
                 --oracle-out ${CMAKE_CURRENT_BINARY_DIR}/libsetplay-oracle
                 --irgen $<TARGET_FILE:setplay_irgen_dump> --generated 50
                 --rules ${PROJECT_SOURCE_DIR}/docs/rules.md
                 ${PROJECT_SOURCE_DIR}/examples ${SETPLAY_CORPUS_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/cases)
set_tests_properties(compat/oracle-differential PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)

# The library's parser compiled from its own folder, as it is (its warnings
# and sanitizer findings are its own), beside setplaytool's libraries, only
# when the folder exists: libsetplay_check (built with the tests, for the
# in-process differential) and the mutation campaign's libsetplay_diff (on
# request: scripts/compat_bench.sh builds it).
set(oracle_units parameter object playerReference region cond clangaction directive setplay)
if(EXISTS ${SETPLAY_ORACLE_DIR}/src/lib.h)
  find_package(Boost REQUIRED)
  list(TRANSFORM oracle_units PREPEND ${SETPLAY_ORACLE_DIR}/src/)
  list(TRANSFORM oracle_units APPEND .cpp)
  add_library(libsetplay_oracle_parser STATIC ${oracle_units})
  target_include_directories(libsetplay_oracle_parser SYSTEM PUBLIC ${SETPLAY_ORACLE_DIR}/src)
  target_link_libraries(libsetplay_oracle_parser PRIVATE Boost::headers)
  set_target_properties(libsetplay_oracle_parser PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS ON)
  target_compile_options(libsetplay_oracle_parser PRIVATE -w -O2 -fno-sanitize=all)
  add_library(libsetplay_in_process STATIC library_load.cpp)
  target_link_libraries(libsetplay_in_process PUBLIC libsetplay_oracle_parser)
  add_executable(libsetplay_diff EXCLUDE_FROM_ALL libsetplay_diff.cpp)
  target_link_libraries(libsetplay_diff PRIVATE libsetplay_in_process setplay::frontend setplay::semantic
                        setplay::backends setplay_irgen fmt::fmt)
  setplay_warnings(libsetplay_diff)
  add_executable(libsetplay_check libsetplay_check.cpp)
  target_link_libraries(libsetplay_check PRIVATE libsetplay_in_process setplay::driver setplay_irgen)
  setplay_warnings(libsetplay_check)
  # The campaign's findings that hold now (regressions/left/ holds those left,
  # docs/compat.md): checked with the rest.
  file(GLOB compat_regressions CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/*.setplay)
  # Every example `--dialect libsetplay` must write, and the output load, but
  # two that are the examples' one use of what the library cannot express
  # (docs/compat.md): those it must refuse with that code alone.
  set(compat_refused --refused-with SP1304 ${PROJECT_SOURCE_DIR}/examples/defend-opp-corner.setplay
                     --refused-with SP1313 ${PROJECT_SOURCE_DIR}/examples/freekick-parametric.setplay)
  # 10,000 generated playbooks in two halves, which `ctest -j2` runs side by side.
  add_test(NAME compat/oracle-differential-generated
           COMMAND libsetplay_check --work ${CMAKE_CURRENT_BINARY_DIR}/check-generated --generated 5000
                   ${SETPLAY_CORPUS_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/cases ${compat_regressions} ${compat_refused}
                   --must-write ${PROJECT_SOURCE_DIR}/examples)
  add_test(NAME compat/oracle-differential-generated-2
           COMMAND libsetplay_check --work ${CMAKE_CURRENT_BINARY_DIR}/check-generated-2 --generated 5000
                   --first-seed 5001)
  set_tests_properties(compat/oracle-differential-generated compat/oracle-differential-generated-2
                       PROPERTIES TIMEOUT 900)
endif()
