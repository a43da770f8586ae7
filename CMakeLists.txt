cmake_minimum_required(VERSION 3.25)
project(setplay VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Compiler toolchain and library for RoboCup Setplays")

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "in-source builds are refused: use a preset, e.g. `cmake --preset dev`")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SETPLAY_WERROR "Treat warnings as errors" OFF)
option(SETPLAY_BUILD_TESTS "Build the test suite" ON)
option(SETPLAY_BUILD_BENCH "Build the benchmarks" ON)

include(GNUInstallDirs)
include(cmake/warnings.cmake)

find_package(fmt 9 REQUIRED)
# Start-up time (docs/performance.md, "Start-up"): each shared library the tool
# loads adds its symbol lookups to every start. Program Options is linked
# statically and toml++ used header-only (setplay_toml), so that the tool
# loads only libstdc++, fmt and tinyxml2 beside the C library.
set(Boost_USE_STATIC_LIBS ON)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(tomlplusplus REQUIRED)
add_library(setplay_toml INTERFACE)
target_include_directories(setplay_toml SYSTEM INTERFACE
                           $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(setplay_toml INTERFACE TOML_HEADER_ONLY=1)

# Layers point one way: diagnostics <- ir <- frontend/semantic/backends <- driver <- cli.
add_subdirectory(diagnostics)
# The robots' reader (setplay::embedded) and the generated setplay/version.hpp.
add_subdirectory(include)
include(cmake/version.cmake)
add_subdirectory(ir)
add_subdirectory(geometry)
add_subdirectory(frontend)
add_subdirectory(semantic)
add_subdirectory(backends)
add_subdirectory(runtime)  # the execution engine (docs/runtime.md)
add_subdirectory(simulate)  # the world of `setplaytool simulate`
add_subdirectory(driver)  # lint, fmt, convert, encode as library calls
add_subdirectory(cli)

if(SETPLAY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SETPLAY_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# Fuzz targets: libFuzzer executables with SETPLAY_BUILD_FUZZERS (declared in
# fuzz/CMakeLists.txt, the `fuzz` preset sets it), replay tests with the tests.
if(SETPLAY_BUILD_TESTS OR SETPLAY_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

include(cmake/install.cmake)
