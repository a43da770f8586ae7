// The canonical s-expression layout (docs/formatting.md): a form that fits in
// the line width stays on one line. Otherwise its leading atoms (`:id 0
// :waitTime 15`) stay on the head line while they fit, a lone argument hangs
// there (`(bpos :region (arc`), a list of players, participants, parameters
// or points fills lines like words, and every other argument gets its own
// line, two spaces deeper, where a run of keyword atoms may share one.
// Closing parentheses end the last line. `;` comments stand on their own
// lines just before the node they belong to, where the reader attaches them
// again. A one-element player or action list is written as its element.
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

// An argument written on one line: `:key value` or the value alone.
std::size_t arg_width(const Arg& a) { return a.value.flat_width + (a.positional ? 0 : a.key.size() + 2); }

bool breaks(const Node& n) { return n.has_comments() || n.flat_width == Node::kBreaks; }

// A name, number or enum value that may stay on its form's head line.
bool head_line_atom(const Node& n) { return !n.is_form && n.atom != AtomKind::free_text && !breaks(n); }

bool keyword_atom(const Arg& a) { return !a.positional && head_line_atom(a.value); }

// A one-element player or action list is written as its element.
void unwrap_single(Node& value) {
  if (!value.bare_if_single || value.args.size() != 1) return;
  Node only = std::move(value.args.front().value);
  value = std::move(only);
}

// Bottom-up, so that each node is measured once.
void measure(Node& n) {
  if (!n.is_form) {
    n.flat_width = atom_width(n);
    return;
  }
  std::size_t width = 2 + n.text.size();  // `(head)`
  for (Arg& a : n.args) {
    unwrap_single(a.value);
    measure(a.value);
    if (width == Node::kBreaks) continue;
    if (breaks(a.value)) {
      width = Node::kBreaks;
      continue;
    }
    width += 1 + arg_width(a);
  }
  n.flat_width = width;
}

class Layout {
 public:
  explicit Layout(const SexprWriteOptions& options) : width_(options.line_width), libsetplay_(options.libsetplay) {}

  void setplay(const ir::Setplay& sp) {
    Node n = writer::build_setplay(sp);
    if (libsetplay_) writer::to_libsetplay(n);
    measure(n);
    if (setplays_ > 0) newline(0);
    comments(n, 0);
    node(n, 0, 0);
    newline(0);
    ++setplays_;
  }

  void trailing(const ir::Comments& cs) {
    if (cs.empty() || libsetplay_) return;
    if (setplays_ > 0) newline(0);
    for (const auto& c : cs) comment_line(c, 0);
  }

  std::string take() {
    std::string text;
    text.swap(out_);
    return text;
  }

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
      flat(a);
    }
    text(")");
  }

  void flat(const Arg& a) {
    if (!a.positional) {
      text(":");
      text(a.key);
      text(" ");
    }
    flat(a.value);
  }

  // What follows argument `i` of `n` on its line: the closing parentheses
  // when it is the last one.
  static std::size_t after(const Node& n, std::size_t i, std::size_t trailing) {
    return i + 1 == n.args.size() ? trailing + 1 : 0;
  }

  // The leading atoms of a broken form that fit on its head line; returns
  // how many were written.
  std::size_t head_line(const Node& n, std::size_t trailing) {
    std::size_t i = 0;
    for (; i < n.args.size() && head_line_atom(n.args[i].value); ++i) {
      if (column_ + 1 + arg_width(n.args[i]) + after(n, i, trailing) > width_) break;
      text(" ");
      flat(n.args[i]);
    }
    return i;
  }

  // Fills lines with the list elements from `first` on, each where it fits,
  // if every one fits on a line of its own without a comment; else false and
  // nothing written.
  bool fill(const Node& n, std::size_t first, std::size_t inner, std::size_t trailing) {
    for (std::size_t i = first; i < n.args.size(); ++i) {
      const Node& v = n.args[i].value;
      if (breaks(v) || inner + v.flat_width + after(n, i, trailing) > width_) return false;
    }
    for (std::size_t i = first; i < n.args.size(); ++i) {
      if (column_ + 1 + n.args[i].value.flat_width + after(n, i, trailing) <= width_) {
        text(" ");
      } else {
        newline(inner);
      }
      flat(n.args[i].value);
    }
    return true;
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
    std::size_t i = head_line(n, trailing);
    if (i == 0 && n.args.size() == 1 && !n.is_list && !n.args[0].value.has_comments()) {
      // A lone argument hangs on the head line, `(bpos :region (arc`; its own
      // arguments go two spaces deeper than this line. Not a list's: its
      // element stays where a second one would go.
      text(" ");
      if (!n.args[0].positional) {
        text(":");
        text(n.args[0].key);
        text(" ");
      }
      node(n.args[0].value, indent, trailing + 1);
      text(")");
      return;
    }
    if (n.fills && fill(n, i, inner, trailing)) i = n.args.size();
    for (; i < n.args.size(); ++i) {
      const Arg& a = n.args[i];
      const std::size_t last = after(n, i, trailing);
      if (i > 0 && keyword_atom(n.args[i - 1]) && keyword_atom(a) && column_ + 1 + arg_width(a) + last <= width_) {
        // A run of keyword atoms shares a line: `:radius_small 18 :radius_large 32`.
        text(" ");
        flat(a);
        continue;
      }
      newline(inner);
      if (a.positional) {
        comments(a.value, inner);
        node(a.value, inner, last);
        continue;
      }
      text(":");
      text(a.key);
      if (a.value.has_comments()) {
        // Comments between the keyword and its value belong to the value.
        newline(inner + kIndent);
        comments(a.value, inner + kIndent);
        node(a.value, inner + kIndent, last);
      } else {
        text(" ");
        node(a.value, inner, last);
      }
    }
    text(")");
  }

  std::size_t width_;
  bool libsetplay_;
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
    : impl_(std::make_unique<Impl>(options)) {}
SexprStreamWriter::~SexprStreamWriter() = default;
void SexprStreamWriter::setplay(const ir::Setplay& sp) { impl_->setplay(sp); }
std::string SexprStreamWriter::take_text() { return impl_->take(); }
std::string SexprStreamWriter::finish(const ir::Comments& trailing_comments) {
  impl_->trailing(trailing_comments);
  return impl_->take();
}

}  // namespace setplay
