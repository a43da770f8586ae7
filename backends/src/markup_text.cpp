#include "setplay/backends/markup_text.hpp"

namespace setplay {

std::string markup_text(std::string_view text, std::string_view line_break) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      case '\n':
        if (line_break.empty()) {
          out += ' ';
        } else {
          out += line_break;
        }
        break;
      case '\r':
        if (line_break.empty()) out += ' ';
        break;
      default:
        // Other control characters have no place in a label.
        out += static_cast<unsigned char>(c) < 0x20 ? ' ' : c;
    }
  }
  return out;
}

}  // namespace setplay
