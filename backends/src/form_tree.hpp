// The canonical form of a setplay as a tree of forms, built once from the IR
// and rendered by both text writers: the s-expression layout prints it as
// written, the XML writer maps it by fixed rules (docs/xml-format.md). One IR
// walk for both keeps the two syntaxes in step.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/ir/ir.hpp"
#include "setplay/syntax/forms.hpp"

namespace setplay::writer {

enum class AtomKind : std::uint8_t {
  scalar,     // a name, number or enum value: an XML attribute
  role,       // a bare role name: `<playerRole roleName="R"/>` in XML
  param,      // a bare point or region parameter name: `<param name="N"/>` in XML
  free_text,  // `:comment` text, without its parentheses: XML element text
  marker,     // a positional word that XML writes as an empty element (`(pt ball)`)
};

struct Arg;

struct Node {
  bool is_form = false;
  AtomKind atom = AtomKind::scalar;
  std::string text;  // an atom's text, or a form's head
  // The form's row in the language table; null for atoms and lists.
  const syntax::Form* row = nullptr;
  // XML spells a few heads differently (`+` is `sum`); empty when the same.
  std::string_view xml_head;
  // `(list ...)` and the `(seq STEP...)` of `:steps`: XML puts the items
  // straight into the keyword's element.
  bool is_list = false;
  // s-expression layout only (docs/formatting.md, "Lists"): a one-element list
  // written as its element (player lists and `:actions`, which the original
  // library reads bare too), and a list whose short elements fill lines like
  // words (players, participants, parameters, points) rather than one a line.
  bool bare_if_single = false;
  bool fills = false;
  std::vector<Arg> args;
  // `;` comments written before this node (owned by the IR).
  const ir::Comments* comments = nullptr;
  // The IR range of the node, for writer diagnostics.
  SourceRange range;
  // Filled in by the s-expression layout: the length of the node written on
  // one line, or `kBreaks` when it cannot be (a comment or newline inside).
  std::size_t flat_width = 0;
  static constexpr std::size_t kBreaks = static_cast<std::size_t>(-1);

  bool has_comments() const { return comments != nullptr && !comments->empty(); }
  std::string_view element_name() const { return xml_head.empty() ? std::string_view(text) : xml_head; }
};

struct Arg {
  // The keyword (without `:`); for a positional argument, the XML attribute or
  // element name, or empty when the value is a form or a reference.
  std::string_view key;
  bool positional = false;
  Node value;
  // From the row's key: an attribute or an element in XML (`either`: the
  // value's shape decides), and the place among the keys in the canonical
  // order (syntax::write_rank).
  syntax::As as = syntax::As::either;
  std::size_t rank = 0;
};

// One setplay's tree. Writers build, render and drop one setplay at a time,
// so that the tree of a large playbook never exists whole.
Node build_setplay(const ir::Setplay& setplay);

// Turns the canonical tree into what the original library reads
// (libsetplay_writer.cpp): comments dropped, every list written as a list,
// keys in the library's order (libsetplay_order.def).
void to_libsetplay(Node& node);

}  // namespace setplay::writer
