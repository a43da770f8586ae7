// What a message calls the value being read: a phrase ("a step id") or a
// keyword, spelled out only when a message is made. Formatting "`:x`" for
// every value read, as both cursors did, cost 8% of a clean read (issue 16).
// Both readers use it: the s-expression one for keys, the XML one for
// attribute and element names.
#pragma once

#include <string>
#include <string_view>

#include <fmt/format.h>

namespace setplay::lexical {

class What {
 public:
  enum class Style : unsigned char {
    phrase,     // as written
    key,        // "`:x`"
    plain_key,  // ":x"
    value_of,   // "the `x` value"
    code,       // "`x`" (an XML attribute or element name)
    element_value_of,  // "the `<x>` value"
  };
  // Implicit: a phrase stands where a What is taken.
  What(std::string_view phrase) : text_(phrase) {}  // NOLINT(google-explicit-constructor)
  What(const char* phrase) : text_(phrase) {}       // NOLINT(google-explicit-constructor)
  What(std::string_view text, Style style) : text_(text), style_(style) {}
  // A What only views its text, so it is passed down a call and never kept;
  // a temporary string would leave it dangling.
  What(std::string&&) = delete;

  std::string str() const {
    switch (style_) {
      case Style::phrase: break;
      case Style::key: return fmt::format("`:{}`", text_);
      case Style::plain_key: return std::string(":").append(text_);  // a spelling note's, per list read
      case Style::value_of: return fmt::format("the `{}` value", text_);
      case Style::code: return fmt::format("`{}`", text_);
      case Style::element_value_of: return fmt::format("the `<{}>` value", text_);
    }
    return std::string(text_);
  }

 private:
  std::string_view text_;
  Style style_ = Style::phrase;
};

}  // namespace setplay::lexical
