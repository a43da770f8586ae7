// In-file suppressions: a `; setplaytool: disable=CODE[,CODE...]` comment
// before a form silences those diagnostics inside that form. CODE is a code
// (`SP1111`) or a name (`unused_role`). A suppression that silences nothing
// is itself reported.
#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "context.hpp"
#include "walk.hpp"

namespace setplay::sema {

namespace {

constexpr std::string_view kMarker = "setplaytool: disable=";

using Suppression = Suppressions::Entry;

void parse(const ir::Comments& comments, SourceRange scope, std::vector<Suppression>& out) {
  for (const std::string& c : comments) {
    auto at = c.find(kMarker);
    if (at == std::string::npos) continue;
    std::string_view list = std::string_view(c).substr(at + kMarker.size());
    list = list.substr(0, list.find_first_of(" \t"));
    while (!list.empty()) {
      auto comma = list.find(',');
      std::string_view code = list.substr(0, comma);
      if (!code.empty()) out.push_back({std::string(code), scope});
      list = comma == std::string_view::npos ? std::string_view() : list.substr(comma + 1);
    }
  }
}

void collect(const ir::Condition& c, std::vector<Suppression>& out) {
  parse(c.comments, c.range, out);
  ir::visit(Overload{[&](const ir::CondAnd& x) {
                        for (const auto& o : x.operands) collect(o, out);
                      },
                      [&](const ir::CondOr& x) {
                        for (const auto& o : x.operands) collect(o, out);
                      },
                      [&](const ir::CondNot& x) { collect(*x.operand, out); }, [](const auto&) {}},
             c.value);
}

void collect(const ir::Action& a, std::vector<Suppression>& out) {
  parse(a.comments, a.range, out);
  if (const auto* seq = std::get_if<ir::ActSeq>(&a.value)) {
    for (const auto& s : seq->actions) collect(s, out);
  }
}

void collect_setplay(const ir::Setplay& sp, std::vector<Suppression>& out) {
  parse(sp.comments, sp.range, out);
  for (const auto& p : sp.parameters) parse(p.comments, p.range, out);
  if (sp.abort_condition) collect(*sp.abort_condition, out);
}

void collect_step(const ir::Step& step, std::vector<Suppression>& out) {
  parse(step.comments, step.range, out);
  for (const auto& part : step.participants) parse(part.comments, part.range, out);
  if (step.condition) collect(*step.condition, out);
  for (const auto& t : step.transitions) {
    parse(t.comments, t.range, out);
    ir::visit([&](const auto& x) {
      if (x.condition) collect(*x.condition, out);
      if (!x.directives) return;
      for (const auto& d : x.directives->items) {
        parse(d.comments, d.range, out);
        for (const auto& a : d.actions.items) collect(a, out);
      }
    }, t.value);
  }
}

bool names(const Suppression& s, DiagnosticKind kind) {
  return s.code == info(kind).code || s.code == info(kind).name;
}

bool known(std::string_view code) {
  const auto& kinds = all_diagnostic_kinds();
  return std::any_of(kinds.begin(), kinds.end(),
                     [&](DiagnosticKind k) { return info(k).code == code || info(k).name == code; });
}

}  // namespace

Suppressions::Suppressions(const ir::Setplay& sp) { collect_setplay(sp, entries_); }

void Suppressions::step(const ir::Step& step) { collect_step(step, entries_); }

void Suppressions::apply(FileId file, std::vector<Diagnostic>& diagnostics) {
  std::vector<Suppression>& suppressions = entries_;
  if (suppressions.empty()) return;

  std::erase_if(diagnostics, [&](const Diagnostic& d) {
    // Like `--disable`, a suppression cannot hide an error of the input.
    if (d.severity != Severity::warning || d.location.file != file) return false;
    bool silenced = false;
    for (Suppression& s : suppressions) {
      if (names(s, d.kind) && d.location.range.begin >= s.scope.begin && d.location.range.begin < s.scope.end) {
        s.used = true;
        silenced = true;
      }
    }
    return silenced;
  });
  for (const Suppression& s : suppressions) {
    Location at{file, {s.scope.begin, s.scope.begin + 1}, Precision::column};
    if (!known(s.code)) {
      diagnostics.push_back(diag::unknown_suppression_code(at, s.code));
    } else if (!s.used) {
      diagnostics.push_back(diag::unused_suppression(at, s.code));
    }
  }
}

}  // namespace setplay::sema
