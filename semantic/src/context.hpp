// What every pass gets: where to report, the file, the options.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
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

class StepIndex;

// A pass in the one traversal of a setplay's steps that the passes share
// (check.cpp): its constructor checks what concerns the setplay as a whole,
// step() is called for every step in order, finish() after the last. Each
// step's IR is so read once for all passes while it is in the cache; with a
// traversal per pass, 100,000 steps took 15-24x the time of 10,000 (the IR of a
// long setplay is far larger than the caches, and each pass read all of it
// from memory again). A pass reports to its own Context, and the outputs are
// joined in pass order, so the diagnostics come out as if the passes ran one
// after another.
class Pass {
 public:
  virtual ~Pass() = default;
  virtual void step(std::size_t index, const ir::Step& step) = 0;
  virtual void finish() {}
};

// The passes, in the order their diagnostics come out.
std::unique_ptr<Pass> declarations_pass(const Context& cx, const ir::Setplay& sp);  // roles, parameters, ids
std::unique_ptr<Pass> steps_pass(const Context& cx, const ir::Setplay& sp, const StepIndex& index);  // ids, targets
std::unique_ptr<Pass> values_pass(const Context& cx, const ir::Setplay& sp);        // regions, arcs, ppos
std::unique_ptr<Pass> graph_pass(const Context& cx, const ir::Setplay& sp, const StepIndex& index);  // reachability
std::unique_ptr<Pass> participants_pass(const Context& cx, const ir::Setplay& sp, const StepIndex& index);
std::unique_ptr<Pass> conditions_pass(const Context& cx, const ir::Setplay& sp);    // conditions that never hold
// The optional ones, on the whole setplay after the others.
void check_league(const Context& cx, const ir::Setplay& sp);        // field and message budget
void check_compat(const Context& cx, const ir::Setplay& sp);        // what the original library rejects

// The `; setplaytool: disable=CODE` comments of a setplay (suppress.cpp),
// collected in the same traversal as the passes: the setplay's own, its
// parameters' and `:abortCond`'s at construction, then each step's.
class Suppressions {
 public:
  explicit Suppressions(const ir::Setplay& sp);
  void step(const ir::Step& step);
  // Drops the diagnostics they silence and reports the suppressions that
  // silence nothing or name no diagnostic.
  void apply(FileId file, std::vector<Diagnostic>& diagnostics);

  struct Entry {
    std::string code;  // as written
    SourceRange scope;
    bool used = false;
  };

 private:
  std::vector<Entry> entries_;
};

}  // namespace setplay::sema
