// The document: prescan, tinyxml2, the root element, the setplays in it.
#include <array>

#include "reader.hpp"
#include "setplay/diagnostics/suggest.hpp"

namespace setplay::xml {

namespace {
// tinyxml2 builds elements in document order, as the prescan saw their tags:
// each element gets its tag as user data. On any disagreement, lines only.
void match_tags(tinyxml2::XMLDocument& doc, PrescanResult& scan) {
  std::vector<XMLElement*> order;
  order.reserve(scan.tags.size());
  std::vector<XMLElement*> stack;
  if (XMLElement* root = doc.RootElement()) stack.push_back(root);
  while (!stack.empty()) {
    XMLElement* e = stack.back();
    stack.pop_back();
    order.push_back(e);
    for (XMLElement* k = e->LastChildElement(); k != nullptr; k = k->PreviousSiblingElement()) stack.push_back(k);
  }
  if (order.size() != scan.tags.size()) return;
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (scan.tags[i].name != order[i]->Name()) return;
  }
  for (std::size_t i = 0; i < order.size(); ++i) order[i]->SetUserData(&scan.tags[i]);
}
}  // namespace

void Reader::index(tinyxml2::XMLDocument& doc, PrescanResult& scan) { match_tags(doc, scan); }

// `<playbook xmlns="urn:setplaytool:setplay" formatVersion="1">`: a document
// of another vocabulary or version is not read further.
bool Reader::root(const XMLElement* e) {
  if (std::string_view(e->Name()) != "playbook") {
    report(diag::xml_wrong_root(loc(e), e->Name()));
    return false;
  }
  bool ok = true;
  const XMLAttribute* version = nullptr;
  const XMLAttribute* xmlns = nullptr;
  for (const XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
    std::string_view name = a->Name();
    if (name == "formatVersion") {
      version = a;
    } else if (name == "xmlns") {
      xmlns = a;
    } else if (!name.starts_with("xmlns:")) {
      auto d = diag::unknown_keyword(loc_name(e, a), name, "<playbook>");
      static constexpr std::array<std::string_view, 1> kKnown = {"formatVersion"};
      if (auto near = nearest(name, kKnown)) {
        d.message += fmt::format("; did you mean `{}`?", *near);
        d.fix(loc_name(e, a), std::string(*near));
      }
      report(std::move(d));
    }
  }
  if (xmlns == nullptr || std::string_view(xmlns->Value()) != kNamespace) {
    report(diag::xml_wrong_namespace(xmlns ? loc_value(e, xmlns) : loc(e), "playbook", kNamespace,
                                     xmlns ? fmt::format("`{}`", shorten(xmlns->Value())) : "no `xmlns`"));
    ok = false;
  }
  if (version == nullptr) {
    report(diag::missing_keyword(loc(e), "<playbook>", "formatVersion"));
    ok = false;
  } else if (trim_xml_space(version->Value()) != kFormatVersion) {
    report(diag::xml_format_version(loc_value(e, version), shorten(version->Value()), kFormatVersion));
    ok = false;
  }
  return ok;
}

ir::Playbook Reader::playbook(const tinyxml2::XMLDocument& doc) {
  ir::Playbook book;
  book.file = file_;
  book.trailing_comments = each_setplay(doc, [&](ir::Setplay&& sp) { book.setplays.push_back(std::move(sp)); });
  return book;
}

ir::Comments Reader::each_setplay(const tinyxml2::XMLDocument& doc, const SetplayHandler& handle) {
  for (const XMLNode* n = doc.FirstChild(); n != nullptr; n = n->NextSibling()) {
    if (const auto* c = n->ToComment()) {
      collect(c);  // before the root: the first setplay's; after it: trailing
      continue;
    }
    const XMLElement* e = n->ToElement();
    if (e == nullptr || !root(e)) continue;
    Children children(*this, e);
    for (const XMLElement* child = children.next(); child != nullptr && !stopped(); child = children.next()) {
      if (std::string_view(child->Name()) == "setplay") {
        if (auto sp = setplay(child)) handle(std::move(*sp));
      } else {
        flush_comments();
        report(diag::expected_setplay(loc(child), found(child)));
      }
    }
  }
  flush_comments();
  return std::move(trailing_);
}

namespace {
// tinyxml2's errors in words; the prescan has caught most mistakes already.
std::string describe(const tinyxml2::XMLDocument& doc) {
  switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_PARSING_ELEMENT: return "an element here is not well-formed";
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE: return "an attribute here is not well-formed";
    case tinyxml2::XML_ERROR_PARSING_TEXT: return "text here is not well-formed";
    case tinyxml2::XML_ERROR_PARSING_CDATA: return "a CDATA section here is not well-formed";
    case tinyxml2::XML_ERROR_PARSING_COMMENT: return "a comment here is not well-formed";
    case tinyxml2::XML_ERROR_PARSING_DECLARATION: return "a declaration here is not well-formed";
    case tinyxml2::XML_ERROR_PARSING_UNKNOWN: return "unknown markup here";
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: return "the document is empty";
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT: return "an end tag here does not match its start tag";
    case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED: return "elements nested too deep for tinyxml2";
    default: return fmt::format("tinyxml2 error {}", static_cast<int>(doc.ErrorID()));
  }
}
}  // namespace

}  // namespace setplay::xml

namespace setplay {

ir::Comments xml::read_xml_each(const SourceManager& sources, FileId file, DiagnosticEngine& diagnostics,
                                const SetplayHandler& handle, const ReadOptions& options) {
  const SourceFile& source = sources.file(file);
  std::size_t limit = std::min(options.max_depth, xml::kTinyxml2MaxDepth);
  xml::PrescanResult scan = xml::prescan(source.text(), file, limit, diagnostics);
  if (!scan.ok) return {};

  tinyxml2::XMLDocument doc(true, tinyxml2::PRESERVE_WHITESPACE);
  xml::Reader reader(source, file, diagnostics);
  if (doc.Parse(source.text().data(), source.text().size()) != tinyxml2::XML_SUCCESS) {
    diagnostics.report(diag::xml_malformed(reader.loc_line(doc.ErrorLineNum()), xml::describe(doc)));
    return {};
  }
  reader.index(doc, scan);
  return reader.each_setplay(doc, handle);
}

ir::Playbook read_xml(const SourceManager& sources, FileId file, DiagnosticEngine& diagnostics,
                      const ReadOptions& options) {
  ir::Playbook book;
  book.file = file;
  book.trailing_comments = xml::read_xml_each(
      sources, file, diagnostics, [&](ir::Setplay&& sp) { book.setplays.push_back(std::move(sp)); }, options);
  return book;
}

}  // namespace setplay
