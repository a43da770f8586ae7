// The original library's dialect (docs/compat.md): the check of what it
// cannot express, and the tree transformation the s-expression layout
// applies before writing (SexprWriteOptions::libsetplay).
#include "setplay/backends/libsetplay_writer.hpp"

#include <algorithm>
#include <cmath>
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

}  // namespace

void to_libsetplay(Node& n) {
  n.comments = nullptr;       // the library reads no `;` comment (check_libsetplay notes them)
  n.bare_if_single = false;   // `(list ...)` everywhere: the library needs it for most lists
  if (n.atom == AtomKind::free_text) {
    // The library joins lines with no separator: keep the words apart.
    std::replace(n.text.begin(), n.text.end(), '\n', ' ');
    std::replace(n.text.begin(), n.text.end(), '\r', ' ');
  }
  if (!n.is_form) return;
  reorder(n);
  for (Arg& a : n.args) to_libsetplay(a.value);
}

}  // namespace writer

namespace {

bool whole(double v) { return v >= 0 && std::floor(v) == v; }

// The fix-it's note for what the dialect cannot express; null for what it
// writes so that the library reads it (spelling, layout, `;` comments).
const char* cannot_express(DiagnosticKind kind) {
  switch (kind) {
    case DiagnosticKind::compat_missing_id: return "give the setplay a unique `:id`";
    case DiagnosticKind::compat_clear: return "write the clearance as `(bto :region R)` or `(dribble R)`";
    case DiagnosticKind::compat_constant_condition:
      return "drop the constant condition (no `:condition` always holds) or write a real one";
    case DiagnosticKind::compat_role_prefix: return "rename one of the roles so that neither name begins with the other";
    case DiagnosticKind::compat_comment_paren: return "write the comment without parentheses";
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
    if (d.kind == DiagnosticKind::compat_line_comment) {
      d.severity = Severity::note;
      d.message += "; `--dialect libsetplay` drops them";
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
