// The original library's dialect (docs/compat.md): the check of what it
// cannot express, and the tree transformation the s-expression layout
// applies before writing (SexprWriteOptions::libsetplay).
#include "setplay/backends/libsetplay_writer.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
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

}  // namespace

bool check_libsetplay(const ir::Setplay& sp, FileId file, DiagnosticEngine& diagnostics) {
  CheckOptions compat;
  compat.compat_libsetplay = true;
  std::vector<Diagnostic> found;
  check_setplay(sp, file, found, compat);
  bool ok = true;
  for (Diagnostic& d : found) {
    const std::string_view code = d.code();
    if (code == "SP1306") {
      d.severity = Severity::note;
      d.message += "; `--dialect libsetplay` drops them";
      diagnostics.report(std::move(d));
      continue;
    }
    std::string how;
    if (code == "SP1301") {
      how = "give the setplay a unique `:id`";
      d.fix(Location{file, {sp.name_range.end, sp.name_range.end}, Precision::column}, " :id 1");
    } else if (code == "SP1304") {
      how = "write the clearance as `(bto :region R)` or `(dribble R)`";
    } else if (code == "SP1305") {
      how = "drop the constant condition (no `:condition` always holds) or write a real one";
    } else if (code == "SP1308") {
      how = "rename one of the roles so that neither name begins with the other";
    } else if (code == "SP1312") {
      how = "write the comment without parentheses";
    } else if (code == "SP1313") {
      how = "pass the point as two `decimal` parameters";
    } else if (code == "SP1317") {
      how = "number the steps below 65536";
    } else {
      continue;  // spelling and layout: the dialect writes it so that the library reads it
    }
    d.severity = Severity::error;
    d.note(Location{}, "`--dialect libsetplay` cannot express this: " + how);
    diagnostics.report(std::move(d));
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
        diagnostics.report(std::move(d));
        ok = false;
      }
    }
  }
  return ok;
}

bool check_libsetplay(const ir::Playbook& playbook, DiagnosticEngine& diagnostics) {
  bool ok = true;
  for (const ir::Setplay& sp : playbook.setplays) ok = check_libsetplay(sp, playbook.file, diagnostics) && ok;
  return ok;
}

}  // namespace setplay
