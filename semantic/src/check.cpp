#include <array>
#include <iterator>
#include <memory>
#include <unordered_map>

#include "context.hpp"
#include "setplay/semantic/check.hpp"
#include "walk.hpp"

namespace setplay {

void check_setplay(const ir::Setplay& sp, FileId file, std::vector<Diagnostic>& found,
                   const CheckOptions& options) {
  // A setplay the reader could only partly read is reported there; checking
  // its meaning would mostly repeat that.
  if (sp.has_errors) return;
  std::size_t first = found.size();
  sema::Suppressions suppressions(sp);
  {
    const sema::StepIndex index(sp);
    constexpr std::size_t kPasses = 6;
    std::array<std::vector<Diagnostic>, kPasses> outputs;
    std::array<sema::Context, kPasses> cx{{{file, options, outputs[0]}, {file, options, outputs[1]},
                                          {file, options, outputs[2]}, {file, options, outputs[3]},
                                          {file, options, outputs[4]}, {file, options, outputs[5]}}};
    const std::array<std::unique_ptr<sema::Pass>, kPasses> passes{
        sema::declarations_pass(cx[0], sp), sema::steps_pass(cx[1], sp, index), sema::values_pass(cx[2], sp),
        sema::graph_pass(cx[3], sp, index), sema::participants_pass(cx[4], sp, index), sema::conditions_pass(cx[5], sp)};
    // One traversal of the steps for every pass (see Pass in context.hpp).
    for (std::size_t i = 0; i < sp.steps.size(); ++i) {
      for (const auto& pass : passes) pass->step(i, sp.steps[i]);
      suppressions.step(sp.steps[i]);
    }
    for (const auto& pass : passes) pass->finish();
    for (auto& out : outputs) found.insert(found.end(), std::make_move_iterator(out.begin()), std::make_move_iterator(out.end()));
  }
  sema::Context cx{file, options, found};
  if (options.league) sema::check_league(cx, sp);
  if (options.compat_libsetplay) sema::check_compat(cx, sp);
  // Suppressions only see this setplay's diagnostics.
  std::vector<Diagnostic> own(std::make_move_iterator(found.begin() + static_cast<std::ptrdiff_t>(first)),
                              std::make_move_iterator(found.end()));
  found.resize(first);
  suppressions.apply(file, own);
  found.insert(found.end(), std::make_move_iterator(own.begin()), std::make_move_iterator(own.end()));
}

void check(const ir::Playbook& playbook, DiagnosticEngine& diagnostics, const CheckOptions& options) {
  std::vector<Diagnostic> found;
  for (const ir::Setplay& sp : playbook.setplays) check_setplay(sp, playbook.file, found, options);
  for (Diagnostic& d : found) diagnostics.report(std::move(d));
}

SetplaySummary summarize(const ir::Setplay& sp, FileId file) {
  Location name_at{file, sp.name_range, Precision::column};
  Location id_at = sp.id ? Location{file, sp.id->range, Precision::column} : name_at;
  return {sp.name, sp.name_invented, sp.id ? std::optional(sp.id->value) : std::nullopt, name_at, id_at};
}

std::vector<SetplaySummary> summarize(const ir::Playbook& playbook) {
  std::vector<SetplaySummary> out;
  for (const ir::Setplay& sp : playbook.setplays) out.push_back(summarize(sp, playbook.file));
  return out;
}

void check_playbook_set(std::span<const SetplaySummary> setplays, DiagnosticEngine& diagnostics) {
  std::unordered_map<std::string, const SetplaySummary*> names;
  std::unordered_map<std::int64_t, const SetplaySummary*> ids;
  for (const SetplaySummary& s : setplays) {
    if (s.name.empty()) continue;
    if (s.name_invented) {
      // Two stripped binaries both have a `setplay0`; only ids can clash.
    } else if (auto [it, fresh] = names.emplace(s.name, &s); !fresh) {
      diagnostics.report(diag::duplicate_setplay_name(s.name_at, s.name).note(it->second->name_at, "first used here"));
    }
    if (!s.id) continue;
    if (auto [it, fresh] = ids.emplace(*s.id, &s); !fresh) {
      diagnostics.report(diag::duplicate_setplay_id(s.id_at, *s.id)
                             .note(it->second->id_at, "first used here by `" + it->second->name + "`"));
    }
  }
}

}  // namespace setplay
