add_library(setplay_ir src/play_mode.cpp src/names.cpp src/number_format.cpp src/syntax.cpp)
add_library(setplay::ir ALIAS setplay_ir)
set_target_properties(setplay_ir PROPERTIES EXPORT_NAME ir OUTPUT_NAME setplay_ir)
target_include_directories(setplay_ir PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(setplay_ir PUBLIC setplay::diagnostics PRIVATE fmt::fmt)
setplay_warnings(setplay_ir)
