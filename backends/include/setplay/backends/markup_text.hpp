// Text set inside HTML, SVG or a Graphviz HTML-like label: one escaper for
// every drawing and page the tools write (the XML syntax's writer has its own,
// stricter rules in xml_escape.hpp).
#pragma once

#include <string>
#include <string_view>

namespace setplay {

// & < > " and ' become entities and control characters spaces; with a
// `line_break` (e.g. `<br/>`), a newline becomes it and a carriage return
// is dropped.
std::string markup_text(std::string_view text, std::string_view line_break = {});

}  // namespace setplay
