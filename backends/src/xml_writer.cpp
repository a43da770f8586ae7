// The XML writer: the canonical form tree (form_tree.hpp) mapped by the rules
// of docs/xml-format.md. A form is an element named after its head; a
// keyword is an attribute or a child element named after it, holding its
// value, as the language table says (forms.def); `(list ...)` disappears
// into that element. `;` comments become XML comments just before the
// element they belong to.
#include "setplay/backends/xml_writer.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "form_tree.hpp"
#include "xml_escape.hpp"

namespace setplay {

namespace {

using writer::Arg;
using writer::AtomKind;
using writer::Node;

constexpr std::size_t kIndent = 2;

// The table's KEY(..., attribute|element|either) column decides; for `either`
// (a number, or a parameter written inline) a word or number is an attribute.
bool is_attribute(const Arg& a) {
  switch (a.as) {
    case syntax::As::attribute: return true;
    case syntax::As::element: return false;
    case syntax::As::either: break;
  }
  return !a.value.is_form && a.value.atom == AtomKind::scalar;
}

// How deep the elements of `n` nest, `n` included.
std::size_t depth(const Node& n) {
  if (!n.is_form) return 1;  // `<playerRole/>`, `<param/>`, a marker
  std::size_t deepest = 0;
  for (const Arg& a : n.args) {
    if (is_attribute(a) || (!a.value.is_form && a.value.atom == AtomKind::free_text)) {
      deepest = std::max<std::size_t>(deepest, a.value.atom == AtomKind::free_text ? 1 : 0);
      continue;
    }
    std::size_t wrapper = a.positional ? 0 : 1;
    if (a.value.is_list && !a.positional) {
      std::size_t items = 0;
      for (const Arg& item : a.value.args) items = std::max(items, depth(item.value));
      deepest = std::max(deepest, wrapper + items);
    } else {
      deepest = std::max(deepest, wrapper + depth(a.value));
    }
  }
  return 1 + deepest;
}

class XmlWriter {
 public:
  void setplay(const ir::Setplay& sp) {
    open_root();
    positional(writer::build_setplay(sp), kIndent);
  }

  std::string take() {
    std::string text;
    text.swap(out_);
    return text;
  }

  std::string finish(const ir::Comments& trailing) {
    if (!root_open_ && trailing.empty()) {
      out_ = std::string(kDeclaration) + fmt::format("<{}/>\n", root());
      return std::move(out_);
    }
    open_root();
    comments(trailing, kIndent);
    out_ += "</playbook>\n";
    return std::move(out_);
  }

 private:
  static constexpr std::string_view kDeclaration = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  static std::string root() {
    return fmt::format("playbook xmlns=\"{}\" formatVersion=\"{}\"", kXmlWriterNamespace, kXmlWriterFormatVersion);
  }
  void open_root() {
    if (root_open_) return;
    root_open_ = true;
    out_ += kDeclaration;
    out_ += fmt::format("<{}>\n", root());
  }

 private:
  void line(std::size_t indent, std::string_view text) {
    out_.append(indent, ' ');
    out_ += text;
    out_ += '\n';
  }

  void comments(const ir::Comments& cs, std::size_t indent) {
    for (const auto& c : cs) line(indent, fmt::format("<!--{}-->", writer::xml_comment(c)));
  }

  // A node standing by itself: its comments, then its element.
  void positional(const Node& n, std::size_t indent) {
    if (n.has_comments()) comments(*n.comments, indent);
    if (n.is_form) {
      element(n, indent);
    } else if (n.atom == AtomKind::role) {
      line(indent, fmt::format("<playerRole roleName=\"{}\"/>", writer::xml_attribute(n.text)));
    } else if (n.atom == AtomKind::param) {
      line(indent, fmt::format("<param name=\"{}\"/>", writer::xml_attribute(n.text)));
    } else {
      line(indent, fmt::format("<{}/>", n.text));  // a marker: `(pt ball)` is `<pt><ball/></pt>`
    }
  }

  void element(const Node& n, std::size_t indent) {
    std::string open = fmt::format("<{}", n.element_name());
    bool children = false;
    for (const Arg& a : n.args) {
      if (is_attribute(a)) {
        open += fmt::format(" {}=\"{}\"", a.key, writer::xml_attribute(a.value.text));
      } else {
        children = true;
      }
    }
    if (!children) {
      line(indent, open + "/>");
      return;
    }
    line(indent, open + ">");
    const std::size_t inner = indent + kIndent;
    for (const Arg& a : n.args) {
      if (is_attribute(a)) continue;
      if (a.positional) {
        positional(a.value, inner);
      } else if (!a.value.is_form && a.value.atom == AtomKind::free_text) {
        line(inner, fmt::format("<{0}>{1}</{0}>", a.key, writer::xml_text(a.value.text)));
      } else if (a.value.is_list) {
        if (a.value.args.empty()) {
          line(inner, fmt::format("<{}/>", a.key));
          continue;
        }
        line(inner, fmt::format("<{}>", a.key));
        for (const Arg& item : a.value.args) positional(item.value, inner + kIndent);
        line(inner, fmt::format("</{}>", a.key));
      } else {
        line(inner, fmt::format("<{}>", a.key));
        positional(a.value, inner + kIndent);
        line(inner, fmt::format("</{}>", a.key));
      }
    }
    line(indent, fmt::format("</{}>", n.element_name()));
  }

  std::string out_;
  bool root_open_ = false;
};

}  // namespace

bool check_xml(const ir::Setplay& sp, FileId file, DiagnosticEngine& diagnostics) {
  bool ok = true;
  if (sp.comment) {
    if (auto bad = writer::first_unrepresentable(sp.comment->text)) {
      diagnostics.report(diag::xml_unrepresentable({file, sp.comment->range, Precision::column}, *bad));
      ok = false;
    }
  }
  std::size_t levels = 1 + depth(writer::build_setplay(sp));  // under `<playbook>`
  if (levels > kXmlWriterMaxDepth) {
    diagnostics.report(diag::xml_too_deep({file, sp.range, Precision::column}, levels, kXmlWriterMaxDepth));
    ok = false;
  }
  return ok;
}

bool check_xml(const ir::Playbook& playbook, DiagnosticEngine& diagnostics) {
  bool ok = true;
  for (const ir::Setplay& sp : playbook.setplays) ok = check_xml(sp, playbook.file, diagnostics) && ok;
  return ok;
}

std::string write_xml(const ir::Playbook& playbook) {
  XmlStreamWriter out;
  for (const ir::Setplay& sp : playbook.setplays) out.setplay(sp);
  return out.finish(playbook.trailing_comments);
}

struct XmlStreamWriter::Impl : XmlWriter {};

XmlStreamWriter::XmlStreamWriter() : impl_(std::make_unique<Impl>()) {}
XmlStreamWriter::~XmlStreamWriter() = default;
void XmlStreamWriter::setplay(const ir::Setplay& sp) { impl_->setplay(sp); }
std::string XmlStreamWriter::take_text() { return impl_->take(); }
std::string XmlStreamWriter::finish(const ir::Comments& trailing_comments) { return impl_->finish(trailing_comments); }

}  // namespace setplay
