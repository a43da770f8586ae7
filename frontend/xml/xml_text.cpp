#include "xml_text.hpp"

#include <charconv>

namespace setplay::xml {

bool is_xml_char(std::uint32_t code) {
  if (code < 0x20) return code == 0x9 || code == 0xA || code == 0xD;
  if (code >= 0xD800 && code <= 0xDFFF) return false;
  return code != 0xFFFE && code != 0xFFFF && code <= 0x10FFFF;
}

std::string_view trim_xml_space(std::string_view s) {
  while (!s.empty() && is_xml_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_xml_space(s.back())) s.remove_suffix(1);
  return s;
}

std::string shorten(std::string_view text) {
  text = trim_xml_space(text);
  if (text.size() <= 40) return std::string(text);
  return std::string(text.substr(0, 40)) + "...";
}

namespace {
bool digit(char c) { return c >= '0' && c <= '9'; }

// `two` is two hex digits: their byte.
bool hex_byte(std::string_view two, unsigned char& out) {
  auto [end, ec] = std::from_chars(two.data(), two.data() + two.size(), out, 16);
  return ec == std::errc{} && end == two.data() + two.size();
}
}  // namespace

bool looks_numeric(std::string_view s) {
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.remove_prefix(1);
  return !s.empty() && digit(s[0]);
}

std::vector<std::string> decode_comment(std::string_view text) {
  if (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  std::string body;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char next = i + 1 < text.size() ? text[i + 1] : '\0';
    unsigned char byte = 0;
    if (text[i] == '\\' && (next == '\\' || next == '-')) {
      body += text[++i];
    } else if (text[i] == '\\' && next == 'x' && i + 3 < text.size() && hex_byte(text.substr(i + 2, 2), byte)) {
      body += static_cast<char>(byte);
      i += 3;
    } else {
      body += text[i];  // any other backslash is itself
    }
  }
  std::vector<std::string> lines;
  std::size_t begin = 0;
  for (;;) {
    std::size_t nl = body.find('\n', begin);
    std::string line = body.substr(begin, nl == std::string::npos ? std::string::npos : nl - begin);
    while (!line.empty() && line.back() == '\r') line.pop_back();  // as the s-expression lexer does
    lines.push_back(std::move(line));
    if (nl == std::string::npos) break;
    begin = nl + 1;
  }
  return lines;
}

}  // namespace setplay::xml
