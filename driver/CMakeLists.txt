# setplay::driver: the pipelines of lint, fmt, convert and encode as library
# calls, and the consumers that report their diagnostics (text, JSON, SARIF,
# GitHub). The CLI parses options and calls one of these per verb.
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
add_library(setplay_driver STATIC
  src/paths.cpp
  src/inputs.cpp
  src/lint.cpp
  src/convert.cpp
  src/consumer.cpp
  src/positions.cpp
  src/json.cpp
  src/json_report.cpp
  src/sarif.cpp
  src/github.cpp)
add_library(setplay::driver ALIAS setplay_driver)
set_target_properties(setplay_driver PROPERTIES EXPORT_NAME driver OUTPUT_NAME setplay_driver)
target_include_directories(setplay_driver PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(setplay_driver
  PUBLIC setplay::frontend setplay::semantic setplay::backends setplay::diagnostics nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt Threads::Threads)
setplay_warnings(setplay_driver)
