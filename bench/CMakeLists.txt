# Benchmarks: the generator and setplay-gen need nothing external; the
# comparison against tinyxml2 and pugixml and the Google Benchmark suite are
# skipped (not failed) where those libraries are missing, so a plain configure
# always works. run_bench.sh (docs/performance.md) runs all of it.
# The generated inputs come from tests/support's IR generator and the
# library's writers (generator.hpp).
if(NOT TARGET setplay_irgen)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/support ${CMAKE_CURRENT_BINARY_DIR}/support)
endif()
add_library(setplay_bench_generator STATIC generator.cpp)
target_include_directories(setplay_bench_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(setplay_bench_generator PRIVATE setplay_irgen setplay::backends)
setplay_warnings(setplay_bench_generator)

add_executable(setplay-gen gen_playbook.cpp)
target_link_libraries(setplay-gen PRIVATE setplay_bench_generator)
setplay_warnings(setplay-gen)

# run_bench.py times every command through this launcher (wall time, peak RSS).
add_executable(setplay-measure measure.cpp)
setplay_warnings(setplay-measure)

# The state-diagram shapes that made `dot` slow (issue 19), for bench_dot.py;
# the playbook shape comes from the IR generator of tests/support.
add_executable(setplay-graph-shapes graph_shapes.cpp)
target_link_libraries(setplay-graph-shapes PRIVATE setplay_irgen setplay::backends fmt::fmt)
setplay_warnings(setplay-graph-shapes)

find_package(tinyxml2 QUIET)
find_package(benchmark QUIET)

# pugixml is a peer only: nothing outside bench/ may depend on it. Its CMake
# package first, pkg-config second; missing, the pugixml rows read "n/a".
find_package(pugixml CONFIG QUIET)
if(TARGET pugixml::pugixml)
  set(setplay_bench_pugixml pugixml::pugixml)
else()
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(setplay_pugixml QUIET IMPORTED_TARGET pugixml)
    if(setplay_pugixml_FOUND)
      set(setplay_bench_pugixml PkgConfig::setplay_pugixml)
    endif()
  endif()
endif()
if(NOT setplay_bench_pugixml)
  message(STATUS "pugixml not found: the benchmarks skip the pugixml peer (install libpugixml-dev)")
endif()

if(NOT tinyxml2_FOUND)
  message(STATUS "tinyxml2 not found: skipping setplay-rss and setplay-bench")
  return()
endif()

# Peak RSS needs a fresh process per measurement, hence its own executable.
add_executable(setplay-rss rss_read.cpp)
target_link_libraries(setplay-rss PRIVATE setplay::frontend setplay::diagnostics tinyxml2::tinyxml2)
setplay_warnings(setplay-rss)

# read_buffer alone, timed in memory: the reader's before/after comparisons.
add_executable(setplay-read-time read_time.cpp)
target_link_libraries(setplay-read-time PRIVATE setplay::frontend setplay::diagnostics)
setplay_warnings(setplay-read-time)

# The peers as processes, timed by run_bench.py like setplaytool itself.
add_executable(setplay-peer peer_read.cpp)
target_link_libraries(setplay-peer PRIVATE tinyxml2::tinyxml2)
if(setplay_bench_pugixml)
  target_link_libraries(setplay-peer PRIVATE ${setplay_bench_pugixml})
  target_compile_definitions(setplay-peer PRIVATE SETPLAY_HAVE_PUGIXML)
endif()
setplay_warnings(setplay-peer)

# A smoke test of the whole suite: --quick runs every row once on 1 MiB and
# must print the report. It checks that the script works, never a timing.
if(SETPLAY_BUILD_TESTS)
  find_package(Python3 QUIET COMPONENTS Interpreter)
endif()
if(SETPLAY_BUILD_TESTS AND Python3_Interpreter_FOUND)
  add_test(NAME bench/quick
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.py ${CMAKE_BINARY_DIR})
  set_tests_properties(bench/quick PROPERTIES LABELS bench TIMEOUT 300 RUN_SERIAL TRUE)
endif()

if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: skipping setplay-bench")
  return()
endif()

add_executable(setplay-bench bench_read.cpp)
target_link_libraries(setplay-bench PRIVATE setplay_bench_generator setplay::frontend setplay::semantic
                      setplay::diagnostics setplay::ir tinyxml2::tinyxml2 benchmark::benchmark fmt::fmt)
target_compile_definitions(setplay-bench PRIVATE SETPLAY_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
if(setplay_bench_pugixml)
  target_link_libraries(setplay-bench PRIVATE ${setplay_bench_pugixml})
  target_compile_definitions(setplay-bench PRIVATE SETPLAY_HAVE_PUGIXML)
endif()
setplay_warnings(setplay-bench)

# Linearity of the semantic checks in steps plus transitions.
add_executable(setplay-bench-graph bench_graph.cpp)
target_link_libraries(setplay-bench-graph PRIVATE setplay::frontend setplay::semantic fmt::fmt benchmark::benchmark)
setplay_warnings(setplay-bench-graph)

# The execution engine and `simulate` (docs/performance.md, "Runtime").
add_executable(setplay-bench-runtime bench_runtime.cpp)
target_link_libraries(setplay-bench-runtime PRIVATE setplay::frontend setplay_simulate benchmark::benchmark)
target_compile_definitions(setplay-bench-runtime PRIVATE SETPLAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
setplay_warnings(setplay-bench-runtime)
