// The original library's dialect (docs/compat.md): the check of what it
// cannot express, and the tree transformation the s-expression layout
// applies before writing (SexprWriteOptions::libsetplay).
#include "setplay/backends/libsetplay_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "form_tree.hpp"
#include "setplay/semantic/check.hpp"

namespace setplay {

namespace writer {

namespace {

struct KeyOrder {
  std::string_view head;
  std::vector<std::string_view> keys;
};

const std::vector<KeyOrder>& library_orders() {
  static const std::vector<KeyOrder> orders = {
#define LIBSETPLAY_ORDER(head, ...) {head, {__VA_ARGS__}},
#include "setplay/syntax/libsetplay_order.def"
#undef LIBSETPLAY_ORDER
  };
  return orders;
}

// Keyword arguments in the library's order; positional ones keep their place.
void reorder(Node& n) {
  const auto& orders = library_orders();
  auto row = std::find_if(orders.begin(), orders.end(), [&](const KeyOrder& o) { return o.head == n.text; });
  if (row == orders.end()) return;
  auto rank = [&](const Arg& a) {
    auto k = std::find(row->keys.begin(), row->keys.end(), a.key);
    return static_cast<std::size_t>(k - row->keys.begin());
  };
  if (std::any_of(n.args.begin(), n.args.end(), [](const Arg& a) { return a.positional; })) return;
  std::stable_sort(n.args.begin(), n.args.end(), [&](const Arg& a, const Arg& b) { return rank(a) < rank(b); });
}

// `(true)` and `(false)`, which the library cannot parse, folded away: a
// condition is pure, so `(and (true) X)` is X, `(or (false) X)` is X, and a
// constant operand of the other kind makes the whole form that constant.
enum class Truth : std::uint8_t { unknown, always, never };

Truth fold(Node& n) {
  if (!n.is_form || n.row == nullptr) return Truth::unknown;
  const syntax::FormId id = n.row->id;
  if (id == syntax::FormId::cond_true) return Truth::always;
  if (id == syntax::FormId::cond_false) return Truth::never;
  if (id == syntax::FormId::cond_not && n.args.size() == 1) {
    const Truth t = fold(n.args[0].value);
    return t == Truth::always ? Truth::never : t == Truth::never ? Truth::always : Truth::unknown;
  }
  if (id != syntax::FormId::cond_and && id != syntax::FormId::cond_or) return Truth::unknown;
  const Truth neutral = id == syntax::FormId::cond_and ? Truth::always : Truth::never;
  bool decided = false, folded = false;
  std::vector<Arg> kept;
  kept.reserve(n.args.size());
  for (Arg& a : n.args) {
    const Truth t = fold(a.value);
    folded = folded || t == neutral;
    decided = decided || (t != Truth::unknown && t != neutral);
    if (t != neutral) kept.push_back(std::move(a));
  }
  n.args = std::move(kept);
  if (decided) return neutral == Truth::always ? Truth::never : Truth::always;
  if (n.args.empty()) return neutral;
  if (folded && n.args.size() == 1) {  // `(and (true) X)`: X
    Node only = std::move(n.args[0].value);
    n = std::move(only);
  }
  return Truth::unknown;
}

Node form_of(syntax::FormId id) {
  Node n;
  n.is_form = true;
  n.row = &syntax::form(id);
  n.text = std::string(n.row->head);
  return n;
}

Node with(Node f, Node operand, std::string_view name = {}) {
  f.args.push_back(Arg{name, true, std::move(operand), syntax::As::either, 0});
  return f;
}

// A constant where no absent key says it: `(or (playm play_on) (not (playm
// play_on)))` always holds and its `and` never does, whatever the world.
Node spelled(Truth t) {
  Node mode;
  mode.text = "play_on";
  Node playm = with(form_of(syntax::FormId::playm), std::move(mode), "mode");
  Node negated = with(form_of(syntax::FormId::cond_not), playm);
  const syntax::FormId head = t == Truth::always ? syntax::FormId::cond_or : syntax::FormId::cond_and;
  return with(with(form_of(head), std::move(playm)), std::move(negated));
}

// A step's or a transition's absent `:condition` always holds (LANGUAGE.md
// §11, the engine's is_true); an absent `:abortCond` never does.
void fold_conditions(Node& n) {
  for (auto a = n.args.begin(); a != n.args.end();) {
    const bool condition = !a->positional && a->key == "condition", abort = !a->positional && a->key == "abortCond";
    const Truth t = condition || abort ? fold(a->value) : Truth::unknown;
    if ((condition && t == Truth::always) || (abort && t == Truth::never)) {
      a = n.args.erase(a);
      continue;
    }
    if (t != Truth::unknown) a->value = spelled(t);
    ++a;
  }
}

// `:comment` text ends at its first `)` in the library: brackets instead.
void bracket_parentheses(std::string& text) {
  std::replace(text.begin(), text.end(), '(', '[');
  std::replace(text.begin(), text.end(), ')', ']');
}

}  // namespace

void to_libsetplay(Node& n) {
  n.comments = nullptr;       // the library reads no `;` comment (check_libsetplay notes them)
  n.bare_if_single = false;   // `(list ...)` everywhere: the library needs it for most lists
  if (n.atom == AtomKind::free_text) {
    // The library joins lines with no separator: keep the words apart.
    std::replace(n.text.begin(), n.text.end(), '\n', ' ');
    std::replace(n.text.begin(), n.text.end(), '\r', ' ');
    bracket_parentheses(n.text);
  }
  if (!n.is_form) return;
  reorder(n);
  fold_conditions(n);
  for (Arg& a : n.args) to_libsetplay(a.value);
}

}  // namespace writer

namespace {

bool whole(double v) { return v >= 0 && std::floor(v) == v; }

// What the dialect writes otherwise, with the same meaning, said as a note:
// null for the rest.
const char* rewritten(DiagnosticKind kind) {
  switch (kind) {
    case DiagnosticKind::compat_line_comment: return "; `--dialect libsetplay` drops them";
    case DiagnosticKind::compat_constant_condition:
      return "; `--dialect libsetplay` writes the same condition without it (docs/compat.md)";
    case DiagnosticKind::compat_comment_paren: return "; `--dialect libsetplay` writes its parentheses as `[` and `]`";
    default: return nullptr;
  }
}

// The fix-it's note for what the dialect cannot express; null for what it
// writes so that the library reads it (spelling, layout, `;` comments).
const char* cannot_express(DiagnosticKind kind) {
  switch (kind) {
    case DiagnosticKind::compat_missing_id: return "give the setplay a unique `:id`";
    case DiagnosticKind::compat_clear: return "write the clearance as `(bto :region R)` or `(dribble R)`";
    case DiagnosticKind::compat_role_prefix: return "rename one of the roles so that neither name begins with the other";
    case DiagnosticKind::compat_point_parameter: return "pass the point as two `decimal` parameters";
    case DiagnosticKind::compat_step_id_wraps: return "number the steps below 65536";
    case DiagnosticKind::compat_unsigned_range: return "write a time of at most 4294967295";
    default: return nullptr;
  }
}

}  // namespace

bool LibsetplayCheck::setplay(const ir::Setplay& sp, FileId file) {
  if (sp.id) used_ids_.insert(sp.id->value);
  CheckOptions compat;
  compat.compat_libsetplay = true;
  std::vector<Diagnostic> found;
  check_setplay(sp, file, found, compat);
  bool ok = true;
  for (Diagnostic& d : found) {
    if (const char* rewrite = rewritten(d.kind)) {
      d.severity = Severity::note;
      d.message += rewrite;
      held_.push_back(std::move(d));
      continue;
    }
    const char* how = cannot_express(d.kind);
    if (how == nullptr) continue;
    if (d.kind == DiagnosticKind::compat_missing_id) {
      d.fix(Location{file, {sp.name_range.end, sp.name_range.end}, Precision::column}, "");  // the id: at finish()
      missing_ids_.push_back(held_.size());
    }
    d.severity = Severity::error;
    d.note(Location{}, std::string("`--dialect libsetplay` cannot express this: ") + how);
    held_.push_back(std::move(d));
    ok = false;
  }
  // Times are unsigned integers in the library; `1e1` it gets as `10`, but 2.5 not at all.
  for (const ir::Step& step : sp.steps) {
    for (const auto* t : {&step.wait_time, &step.abort_time}) {
      if (*t && !whole((*t)->value)) {
        auto d = diag::compat_unsigned_spelling(Location{file, (*t)->range, Precision::column},
                                                t == &step.wait_time ? ":waitTime" : ":abortTime");
        d.severity = Severity::error;
        d.note(Location{}, "`--dialect libsetplay` cannot express this: round the time to whole seconds");
        held_.push_back(std::move(d));
        ok = false;
      }
    }
  }
  return ok;
}

bool LibsetplayCheck::playbook(const ir::Playbook& playbook) {
  bool ok = true;
  for (const ir::Setplay& sp : playbook.setplays) ok = setplay(sp, playbook.file) && ok;
  return ok;
}

void LibsetplayCheck::finish(DiagnosticEngine& diagnostics) {
  // The smallest ids from 1 up that no setplay uses (0 the library cannot
  // invert), one for each setplay without.
  std::int64_t next = 1;
  for (std::size_t i : missing_ids_) {
    while (used_ids_.count(next) != 0) ++next;
    held_[i].fixits.back().replacement = " :id " + std::to_string(next++);
  }
  for (Diagnostic& d : held_) diagnostics.report(std::move(d));
  held_.clear();
  missing_ids_.clear();
}

bool check_libsetplay(const ir::Playbook& playbook, DiagnosticEngine& diagnostics) {
  LibsetplayCheck check;
  bool ok = check.playbook(playbook);
  check.finish(diagnostics);
  return ok;
}

}  // namespace setplay
