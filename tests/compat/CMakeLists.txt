# The original library's parser as an oracle (issue 17, docs/compat.md). Built
# from ../shared into the build tree, never copied into the project; skipped
# when that folder is absent. 300 generated playbooks keep the CTest run cheap
# on 2 cores; scripts/compat_bench.sh runs 10,000 and the mutation campaign.
set(SETPLAY_ORACLE_DIR "${PROJECT_SOURCE_DIR}/../shared/tools/libsetplay-oracle" CACHE PATH
    "the original library's parser, standalone (tests/compat/oracle_diff.py)")
add_test(NAME compat/oracle-differential
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/oracle_diff.py
                 --tool $<TARGET_FILE:setplaytool> --oracle-src ${SETPLAY_ORACLE_DIR}
                 --oracle-out ${CMAKE_CURRENT_BINARY_DIR}/libsetplay-oracle
                 --irgen $<TARGET_FILE:setplay_irgen_dump> --generated 300
                 --rules ${PROJECT_SOURCE_DIR}/docs/rules.md
                 ${PROJECT_SOURCE_DIR}/examples ${SETPLAY_CORPUS_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/cases)
set_tests_properties(compat/oracle-differential PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)

# The mutation campaign's program (libsetplay_diff.cpp): the library's parser
# compiled from its own folder, as it is (its warnings and sanitizer findings
# are its own), beside setplaytool's libraries. Only when the folder exists,
# and only on request (scripts/compat_bench.sh builds it): its nine Spirit
# Classic units would cost every build minutes that no test needs.
set(oracle_units parameter object playerReference region cond clangaction directive setplay)
if(EXISTS ${SETPLAY_ORACLE_DIR}/src/lib.h)
  find_package(Boost REQUIRED)
  list(TRANSFORM oracle_units PREPEND ${SETPLAY_ORACLE_DIR}/src/)
  list(TRANSFORM oracle_units APPEND .cpp)
  add_library(libsetplay_oracle_parser STATIC EXCLUDE_FROM_ALL ${oracle_units})
  target_include_directories(libsetplay_oracle_parser SYSTEM PUBLIC ${SETPLAY_ORACLE_DIR}/src)
  target_link_libraries(libsetplay_oracle_parser PRIVATE Boost::headers)
  set_target_properties(libsetplay_oracle_parser PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS ON)
  target_compile_options(libsetplay_oracle_parser PRIVATE -w -O2 -fno-sanitize=all)
  add_executable(libsetplay_diff EXCLUDE_FROM_ALL libsetplay_diff.cpp)
  target_link_libraries(libsetplay_diff PRIVATE libsetplay_oracle_parser setplay::frontend setplay::semantic
                        setplay::backends setplay_irgen fmt::fmt)
  setplay_warnings(libsetplay_diff)
endif()
