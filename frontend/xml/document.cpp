// The document: prescan, tinyxml2, the root element, the setplays in it.
// tinyxml2 parses one child of the root at a time where the outline allows
// (docs/architecture.md, "Streaming"), the whole document otherwise.
#include "document.hpp"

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

void Reader::root_child(const XMLElement* child, const SetplayHandler& handle) {
  if (std::string_view(child->Name()) == "setplay") {
    if (auto sp = setplay(child)) handle(std::move(*sp));
  } else {
    flush_comments();
    report(diag::expected_setplay(loc(child), found(child)));
  }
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
      root_child(child, handle);
    }
  }
  flush_comments();
  return std::move(trailing_);
}

// What the pieces of a document are, each parsed apart: the text before the
// root, its start tag as `<playbook .../>`, the root's content after its last
// child, and the text after the root, all parsed before anything is read (so
// that a piece tinyxml2 refuses sends the caller to the whole document), and
// one child of the root after another, each with the comments before it.
struct Pieces {
  std::string_view text;
  PrescanResult& scan;
  tinyxml2::XMLDocument prolog{true, tinyxml2::PRESERVE_WHITESPACE};
  tinyxml2::XMLDocument root{true, tinyxml2::PRESERVE_WHITESPACE};
  tinyxml2::XMLDocument tail{true, tinyxml2::PRESERVE_WHITESPACE};
  tinyxml2::XMLDocument epilog{true, tinyxml2::PRESERVE_WHITESPACE};
  tinyxml2::XMLDocument child{true, tinyxml2::PRESERVE_WHITESPACE};  // reused: one child's DOM at a time
  std::size_t tail_begin = 0;  // after the root's last child
};

namespace {
bool parse(tinyxml2::XMLDocument& doc, std::string_view piece) {
  return doc.Parse(piece.data(), piece.size()) == tinyxml2::XML_SUCCESS;
}
// Between elements the reader looks at comments only.
bool has_comment(std::string_view piece) { return piece.find("<!--") != std::string_view::npos; }

// Parses every piece but the children; false when tinyxml2 refuses one.
bool parse_ahead(Pieces& p) {
  const Outline& o = p.scan.outline;
  p.tail_begin = o.cuts.empty() ? o.root_end : o.cuts.back();
  std::string_view prolog = p.text.substr(0, o.root.begin);
  std::string_view tail = p.text.substr(p.tail_begin, o.content_end - p.tail_begin);
  std::string_view epilog = p.text.substr(o.after_root);
  if (has_comment(prolog) && !parse(p.prolog, prolog)) return false;
  if (has_comment(tail) && !parse(p.tail, tail)) return false;
  if (has_comment(epilog) && !parse(p.epilog, epilog)) return false;
  std::string shell(p.text.substr(o.root.begin, o.root_end - o.root.begin));
  if (!shell.ends_with("/>")) shell.insert(shell.size() - 1, "/");
  if (!parse(p.root, shell)) return false;
  XMLElement* root = p.root.RootElement();
  if (root == nullptr || root->NextSiblingElement() != nullptr || o.root.name != root->Name()) return false;
  root->SetUserData(&p.scan.outline.root);
  return true;
}
}  // namespace

ir::Comments Reader::each_setplay(Pieces& p, const SetplayHandler& handle) {
  // Comments before and after the root, and between its children, in the
  // order each_setplay(doc) meets them; nothing else there counts.
  auto comments = [&](const tinyxml2::XMLDocument& doc, std::size_t at) {
    set_piece_start(static_cast<std::uint32_t>(at));
    for (const XMLNode* n = doc.FirstChild(); n != nullptr; n = n->NextSibling()) {
      if (const auto* c = n->ToComment()) collect(c);
    }
  };
  const Outline& o = p.scan.outline;
  comments(p.prolog, 0);
  set_piece_start(o.root.begin);
  if (root(p.root.RootElement())) {
    bool stop = false;
    std::size_t from = o.root_end;
    for (std::size_t k = 0; k < o.cuts.size() && !stop; from = o.cuts[k++]) {
      PrescanResult tags = prescan_tags(p.text, from, o.cuts[k]);
      if (!tags.ok) tags.tags.clear();  // lines only; cannot be, as the outline's scan found nothing
      set_piece_start(static_cast<std::uint32_t>(from));
      if (!parse(p.child, p.text.substr(from, o.cuts[k] - from))) {
        report(diag::xml_malformed(loc_line(p.child.ErrorLineNum()), describe(p.child)));
        return {};  // neither can this: the whole document would not parse either
      }
      index(p.child, tags);
      for (const XMLNode* n = p.child.FirstChild(); n != nullptr && !stop; n = n->NextSibling()) {
        if (const auto* c = n->ToComment()) {
          collect(c);
        } else if (const XMLElement* e = n->ToElement()) {
          stop = stopped();
          if (!stop) root_child(e, handle);
        }
      }
    }
    if (!stop) comments(p.tail, p.tail_begin);
  }
  comments(p.epilog, o.after_root);
  flush_comments();
  return std::move(trailing_);
}

}  // namespace setplay::xml

namespace setplay {

namespace {
ir::Comments read_whole(const SourceFile& source, FileId file, DiagnosticEngine& diagnostics, xml::PrescanResult& scan,
                        const SetplayHandler& handle) {
  tinyxml2::XMLDocument doc(true, tinyxml2::PRESERVE_WHITESPACE);
  xml::Reader reader(source, file, diagnostics);
  if (doc.Parse(source.text().data(), source.text().size()) != tinyxml2::XML_SUCCESS) {
    diagnostics.report(diag::xml_malformed(reader.loc_line(doc.ErrorLineNum()), xml::describe(doc)));
    return {};
  }
  reader.index(doc, scan);
  return reader.each_setplay(doc, handle);
}
}  // namespace

ir::Comments xml::read_xml_each(const SourceManager& sources, FileId file, DiagnosticEngine& diagnostics,
                                const SetplayHandler& handle, const ReadOptions& options) {
  const SourceFile& source = sources.file(file);
  std::size_t limit = std::min(options.max_depth, xml::kTinyxml2MaxDepth);
  xml::PrescanResult scan = xml::prescan(source.text(), file, limit, diagnostics, xml::Record::outline);
  if (!scan.ok) return {};
  if (scan.outline.sliceable) {
    xml::Pieces pieces{source.text(), scan};
    if (xml::parse_ahead(pieces)) return xml::Reader(source, file, diagnostics).each_setplay(pieces, handle);
  }
  // The same scan again, recording every tag: it reported nothing the first time.
  DiagnosticEngine again;
  xml::PrescanResult tags = xml::prescan(source.text(), file, limit, again, xml::Record::tags);
  return read_whole(source, file, diagnostics, tags, handle);
}

ir::Comments xml::read_xml_each_whole(const SourceManager& sources, FileId file, DiagnosticEngine& diagnostics,
                                      const SetplayHandler& handle, const ReadOptions& options) {
  const SourceFile& source = sources.file(file);
  std::size_t limit = std::min(options.max_depth, xml::kTinyxml2MaxDepth);
  xml::PrescanResult scan = xml::prescan(source.text(), file, limit, diagnostics, xml::Record::tags);
  if (!scan.ok) return {};
  return read_whole(source, file, diagnostics, scan, handle);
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
