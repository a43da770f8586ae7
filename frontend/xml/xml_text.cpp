#include "xml_text.hpp"

namespace setplay::xml {

bool is_xml_char(std::uint32_t code) {
  if (code < 0x20) return code == 0x9 || code == 0xA || code == 0xD;
  if (code >= 0xD800 && code <= 0xDFFF) return false;
  return code != 0xFFFE && code != 0xFFFF && code <= 0x10FFFF;
}

bool is_xml_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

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
}  // namespace

bool looks_numeric(std::string_view s) {
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.remove_prefix(1);
  return !s.empty() && digit(s[0]);
}

std::vector<std::string> decode_comment(std::string_view text) {
  if (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  std::string body;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c == '\\' && i + 1 < text.size()) {
      char next = text[i + 1];
      auto hex = [](char h) -> int {
        if (h >= '0' && h <= '9') return h - '0';
        if (h >= 'a' && h <= 'f') return h - 'a' + 10;
        if (h >= 'A' && h <= 'F') return h - 'A' + 10;
        return -1;
      };
      if (next == '\\' || next == '-') {
        body += next;
        ++i;
        continue;
      }
      if (next == 'x' && i + 3 < text.size() && hex(text[i + 2]) >= 0 && hex(text[i + 3]) >= 0) {
        body += static_cast<char>(hex(text[i + 2]) * 16 + hex(text[i + 3]));
        i += 3;
        continue;
      }
    }
    body += c;  // any other backslash is itself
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
