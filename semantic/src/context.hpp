// What every pass gets: where to report, the file, the options.
#pragma once

#include <vector>

#include "setplay/semantic/check.hpp"

namespace setplay::sema {

struct Context {
  FileId file;
  const CheckOptions& options;
  std::vector<Diagnostic>& out;

  Location at(SourceRange range) const { return {file, range, Precision::column}; }
  void report(Diagnostic d) const { out.push_back(std::move(d)); }
};

// The passes, in the order they run.
void check_declarations(const Context& cx, const ir::Setplay& sp);  // roles, parameters, ids
void check_steps(const Context& cx, const ir::Setplay& sp);         // step ids and targets
void check_values(const Context& cx, const ir::Setplay& sp);        // regions, arcs, ppos
void check_graph(const Context& cx, const ir::Setplay& sp);         // reachability, cycles, timing
void check_participants(const Context& cx, const ir::Setplay& sp);  // who takes part and does what
void check_conditions(const Context& cx, const ir::Setplay& sp);    // conditions that never hold
void check_league(const Context& cx, const ir::Setplay& sp);        // field and message budget
void check_compat(const Context& cx, const ir::Setplay& sp);        // what the original library rejects

// Drops diagnostics of `sp` suppressed by `; setplaytool: disable=CODE`
// comments in it and reports unused suppressions.
void apply_suppressions(FileId file, const ir::Setplay& sp, std::vector<Diagnostic>& diagnostics);

}  // namespace setplay::sema
