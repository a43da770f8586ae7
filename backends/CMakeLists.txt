# Writers: each consumes the IR, none reads text.
add_library(setplay_backends
  src/ir_dump.cpp
 
  src/form_tree.cpp
  src/sexpr_writer.cpp
  src/xml_escape.cpp
  src/xml_writer.cpp)
add_library(setplay::backends ALIAS setplay_backends)
set_target_properties(setplay_backends PROPERTIES EXPORT_NAME backends OUTPUT_NAME setplay_backends)
target_include_directories(setplay_backends PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(setplay_backends PUBLIC setplay::ir setplay::diagnostics PRIVATE fmt::fmt)
setplay_warnings(setplay_backends)
# The binary encoder; the format's constants live in the embedded headers.
target_sources(setplay_backends PRIVATE src/binary_writer.cpp)
target_link_libraries(setplay_backends PRIVATE setplay::embedded)
# Drawings: the state diagram (DOT) and the to-scale field pictures (SVG),
# which need the league geometry.
target_sources(setplay_backends PRIVATE src/markup_text.cpp src/short_text.cpp src/dot_writer.cpp src/field_scene.cpp src/svg_field_writer.cpp)
target_sources(setplay_backends PRIVATE src/label_placer.cpp)
# Points and regions evaluate through the semantic library's evaluator.
target_link_libraries(setplay_backends PUBLIC setplay::geometry PRIVATE setplay::semantic)
# The Promela model of a team running a setplay (`convert --to promela`, `verify`).
target_sources(setplay_backends PRIVATE src/promela_writer.cpp src/promela_structure.cpp)
# `--dialect libsetplay` (docs/compat.md): its check runs the `--compat libsetplay` pass.
target_sources(setplay_backends PRIVATE src/libsetplay_writer.cpp)
target_link_libraries(setplay_backends PRIVATE setplay::semantic)
