// Which forms may stand where: the XML reader's catalogue (the language
// table's, setplay/syntax/forms.def, in XML spelling), and the reports for an
// element that does not belong where it stands.
#include "reader.hpp"
#include "setplay/diagnostics/suggest.hpp"

namespace setplay::xml {

namespace {

constexpr syntax::Syntax kXml = syntax::Syntax::xml;
using syntax::noun;

std::string with_article(std::string_view noun_text) {
  bool vowel = std::string_view("aeiou").find(noun_text.front()) != std::string_view::npos;
  return fmt::format("{} {}", vowel ? "an" : "a", noun_text);
}

}  // namespace

std::optional<Kind> kind_of(std::string_view name) {
  Kind kind = syntax::kind_of_head(name, kXml);
  if (kind == Kind::none) return std::nullopt;
  return kind;
}

// ------------------------------------------------------------ forms

bool Reader::fits(Kind kind, std::string_view name) const { return syntax::head_fits(kind, kXml, name); }

std::string Reader::found(const XMLElement* e) const { return "the " + what(e); }

std::string Reader::what(const XMLElement* e) const {
  std::string_view name = e->Name();
  if (auto k = kind_of(name)) return fmt::format("{} `<{}>`", noun(*k), name);
  return fmt::format("element `<{}>`", name);
}

void Reader::reject(const XMLElement* e, Kind kind) {
  std::string_view name = e->Name();
  auto other = kind_of(name);
  if (other && *other != kind) {
    report(diag::wrong_value_kind(loc(e), with_article(noun(kind)), found(e)));
    return;
  }
  auto d = diag::unknown_form(loc_tag_name(e), noun(kind), fmt::format("<{}>", name));
  if (auto near = nearest(name, syntax::heads(kind, kXml))) {
    d.message += fmt::format("; did you mean `<{}>`?", *near);
    fix_tag_name(d, e, *near);
  }
  report(std::move(d));
}

void Reader::no_attributes(const XMLElement* e) {
  for (const XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
    std::string_view name = a->Name();
    if (name.starts_with("xmlns:")) continue;
    if (name == "xmlns" && std::string_view(a->Value()) == kNamespace) continue;
    report(diag::unknown_keyword(loc_name(e, a), name, fmt::format("<{}>", e->Name())));
  }
}

bool Reader::no_arguments(const XMLElement* e) {
  std::size_t before = error_count();
  XmlArgs args(*this, e, {});
  while (args.next()) {
  }
  args.finish();
  return error_count() == before;
}

}  // namespace setplay::xml
