# The readers. Spirit X3 stays inside sexpr/ and tinyxml2 inside xml/: no
# public header includes either.
find_package(tinyxml2 9 REQUIRED GLOBAL)
add_library(setplay_frontend
  src/read.cpp
  common/lexical.cpp
  common/number_value.cpp
  common/libsetplay_spelling.cpp
  xml/prescan.cpp
  xml/xml_text.cpp
  xml/reader.cpp
  xml/forms.cpp
  xml/keyword_args.cpp
  xml/values.cpp
  xml/document.cpp
  xml/read_forms.cpp
  xml/read_geometry.cpp
  sexpr/lexer.cpp
  sexpr/parser.cpp
  sexpr/read_forms.cpp
  sexpr/read_geometry.cpp)
add_library(setplay::frontend ALIAS setplay_frontend)
set_target_properties(setplay_frontend PROPERTIES EXPORT_NAME frontend OUTPUT_NAME setplay_frontend)
target_include_directories(setplay_frontend PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(setplay_frontend PUBLIC setplay::ir PRIVATE Boost::headers fmt::fmt)
# The installed package names the shared library plainly (-ltinyxml2), so that
# consumers need no find_dependency for it.
target_link_libraries(setplay_frontend PRIVATE $<BUILD_INTERFACE:tinyxml2::tinyxml2> $<INSTALL_INTERFACE:tinyxml2>)
setplay_warnings(setplay_frontend)
# The binary decoder; the format's constants live in the embedded headers.
target_sources(setplay_frontend PRIVATE binary/binary_reader.cpp binary/trace.cpp)
target_link_libraries(setplay_frontend PRIVATE setplay::embedded)
target_link_libraries(setplay_frontend PRIVATE setplay::diagnostics)
