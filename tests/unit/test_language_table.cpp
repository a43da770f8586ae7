// The language table (setplay/syntax/forms.def) against what documents it:
// a row the XSD or docs/language.md does not cover fails here, so the table
// cannot grow without them.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include "setplay/syntax/forms.hpp"

namespace {

using setplay::syntax::As;
using setplay::syntax::Form;
using setplay::syntax::kForms;

// The repository, from the examples folder the build names.
std::string slurp(const std::string& relative) {
  std::ifstream in(std::string(SETPLAY_EXAMPLES_DIR) + "/../" + relative, std::ios::binary);
  REQUIRE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool word_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// `prefix` + `word` standing as a whole word.
bool mentions(std::string_view text, std::string_view prefix, std::string_view word) {
  std::string needle = std::string(prefix) + std::string(word);
  for (std::size_t at = text.find(needle); at != std::string_view::npos; at = text.find(needle, at + 1)) {
    std::size_t end = at + needle.size();
    if (end == text.size() || !word_char(text[end])) return true;
  }
  return false;
}

bool xsd_declares(std::string_view xsd, std::string_view what, std::string_view name) {
  return xsd.find(std::string(what) + " name=\"" + std::string(name) + "\"") != std::string_view::npos;
}

}  // namespace

TEST_CASE("every form of the table is in docs/language.md", "[syntax]") {
  const std::string doc = slurp("docs/language.md");
  for (const Form& f : kForms) {
    if (f.head.empty()) continue;  // XML only
    INFO("form (" << f.head);
    CHECK(mentions(doc, "(", f.head));
    for (const auto& key : setplay::syntax::keys(f.id)) {
      INFO("key :" << key.name);
      CHECK(mentions(doc, ":", key.name));
    }
  }
}

TEST_CASE("every form of the table is in schemas/setplay.xsd", "[syntax]") {
  const std::string xsd = slurp("schemas/setplay.xsd");
  for (const Form& f : kForms) {
    if (f.xml.empty()) continue;  // s-expression only
    INFO("element <" << f.xml << ">");
    CHECK(xsd_declares(xsd, "element", f.xml));
    for (const auto& key : setplay::syntax::xml_keys(f.id)) {
      INFO("key " << key.name);
      bool as_element = xsd_declares(xsd, "element", key.name);
      bool as_attribute = xsd_declares(xsd, "attribute", key.name);
      switch (key.as) {
        case As::element: CHECK(as_element); break;
        case As::attribute: CHECK(as_attribute); break;
        case As::either: CHECK((as_element || as_attribute)); break;
      }
    }
  }
}

TEST_CASE("each catalogue names a head once", "[syntax]") {
  using setplay::syntax::Kind;
  using setplay::syntax::Syntax;
  for (Syntax s : {Syntax::sexpr, Syntax::xml}) {
    for (int k = static_cast<int>(Kind::setplay); k <= static_cast<int>(Kind::object); ++k) {
      auto heads = setplay::syntax::heads(static_cast<Kind>(k), s);
      for (std::size_t i = 0; i < heads.size(); ++i) {
        for (std::size_t j = i + 1; j < heads.size(); ++j) CHECK(heads[i] != heads[j]);
      }
    }
  }
}
