// The canonical s-expression layout (docs/formatting.md): a form that fits in
// the line width stays on one line; otherwise the line breaks after the head
// and every argument gets its own line, two spaces deeper. Closing
// parentheses end the last line. `;` comments stand on their own lines just
// before the node they belong to, where the reader attaches them again.
#include "setplay/backends/sexpr_writer.hpp"

#include "form_tree.hpp"

namespace setplay {

namespace {

using writer::Arg;
using writer::AtomKind;
using writer::Node;

constexpr std::size_t kIndent = 2;

std::size_t atom_width(const Node& n) {
  if (n.text.find('\n') != std::string::npos) return Node::kBreaks;
  return n.atom == AtomKind::free_text ? n.text.size() + 2 : n.text.size();
}

// Bottom-up, so that each node is measured once.
void measure(Node& n) {
  if (!n.is_form) {
    n.flat_width = atom_width(n);
    return;
  }
  std::size_t width = 2 + n.text.size();  // `(head)`
  for (Arg& a : n.args) {
    measure(a.value);
    if (width == Node::kBreaks) continue;
    if (a.value.has_comments() || a.value.flat_width == Node::kBreaks) {
      width = Node::kBreaks;
      continue;
    }
    width += 1 + a.value.flat_width + (a.positional ? 0 : a.key.size() + 2);
  }
  n.flat_width = width;
}

class Layout {
 public:
  explicit Layout(std::size_t width) : width_(width) {}

  void setplay(const ir::Setplay& sp) {
    Node n = writer::build_setplay(sp);
    measure(n);
    if (setplays_ > 0) newline(0);
    comments(n, 0);
    node(n, 0, 0);
    newline(0);
    ++setplays_;
  }

  void trailing(const ir::Comments& cs) {
    if (cs.empty()) return;
    if (setplays_ > 0) newline(0);
    for (const auto& c : cs) comment_line(c, 0);
  }

  std::string take() { return std::move(out_); }

 private:
  void text(std::string_view s) {
    out_ += s;
    if (auto nl = s.rfind('\n'); nl != std::string_view::npos) {
      column_ = s.size() - nl - 1;
    } else {
      column_ += s.size();
    }
  }

  void newline(std::size_t indent) {
    out_ += '\n';
    out_.append(indent, ' ');
    column_ = indent;
  }

  void comment_line(const std::string& c, std::size_t indent) {
    text(";");
    text(c);
    newline(indent);
  }

  void comments(const Node& n, std::size_t indent) {
    if (!n.has_comments()) return;
    for (const auto& c : *n.comments) comment_line(c, indent);
  }

  void atom(const Node& n) {
    if (n.atom == AtomKind::free_text) {
      text("(");
      text(n.text);
      text(")");
    } else {
      text(n.text);
    }
  }

  void flat(const Node& n) {
    if (!n.is_form) {
      atom(n);
      return;
    }
    text("(");
    text(n.text);
    for (const Arg& a : n.args) {
      text(" ");
      if (!a.positional) {
        text(":");
        text(a.key);
        text(" ");
      }
      flat(a.value);
    }
    text(")");
  }

  // Writes `n` at the current column. `trailing` closing parentheses follow it
  // on the same line. Children of a broken form go to `indent + 2`.
  void node(const Node& n, std::size_t indent, std::size_t trailing) {
    if (n.flat_width != Node::kBreaks && column_ + n.flat_width + trailing <= width_) {
      flat(n);
      return;
    }
    if (!n.is_form) {
      atom(n);
      return;
    }
    text("(");
    text(n.text);
    const std::size_t inner = indent + kIndent;
    for (std::size_t i = 0; i < n.args.size(); ++i) {
      const Arg& a = n.args[i];
      const std::size_t after = i + 1 == n.args.size() ? trailing + 1 : 0;
      newline(inner);
      if (a.positional) {
        comments(a.value, inner);
        node(a.value, inner, after);
        continue;
      }
      text(":");
      text(a.key);
      if (a.value.has_comments()) {
        // Comments between the keyword and its value belong to the value.
        newline(inner + kIndent);
        comments(a.value, inner + kIndent);
        node(a.value, inner + kIndent, after);
      } else {
        text(" ");
        node(a.value, inner, after);
      }
    }
    text(")");
  }

  std::size_t width_;
  std::size_t setplays_ = 0;
  std::size_t column_ = 0;
  std::string out_;
};

}  // namespace

std::string write_sexpr(const ir::Playbook& playbook, const SexprWriteOptions& options) {
  SexprStreamWriter out(options);
  for (const ir::Setplay& sp : playbook.setplays) out.setplay(sp);
  return out.finish(playbook.trailing_comments);
}

struct SexprStreamWriter::Impl : Layout {
  using Layout::Layout;
};

SexprStreamWriter::SexprStreamWriter(const SexprWriteOptions& options)
    : impl_(std::make_unique<Impl>(options.line_width)) {}
SexprStreamWriter::~SexprStreamWriter() = default;
void SexprStreamWriter::setplay(const ir::Setplay& sp) { impl_->setplay(sp); }
std::string SexprStreamWriter::finish(const ir::Comments& trailing_comments) {
  impl_->trailing(trailing_comments);
  return impl_->take();
}

}  // namespace setplay
