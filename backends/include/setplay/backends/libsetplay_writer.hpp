// `--dialect libsetplay`: s-expressions the original FC Portugal library
// loads, with the meaning setplaytool reads (docs/compat.md). The text is
// written by the s-expression writer with SexprWriteOptions::libsetplay; this
// is the check that comes first: what the library cannot express.
#pragma once

#include <cstddef>
#include <cstdint>
#include <set>
#include <vector>

#include "setplay/diagnostics/engine.hpp"
#include "setplay/ir/ir.hpp"

namespace setplay {

// What the library cannot express, as errors with a fix-it or a note saying
// how (no `:id`, `(clear)`, a role that prefixes another, `(ptVar)` in
// `:parameters`, a time that is not a whole number, a step id above 65535),
// and as notes what the dialect writes otherwise with the same meaning: the
// `;` comments it drops, the `(true)` / `(false)` it folds away, the `(` `)`
// of `:comment` it writes as `[` `]`. One check spans everything that is written out together (a file of
// fmt, the merged inputs of convert, the files of decode): SP1301's fix-it
// suggests an id that no setplay of it uses, so the findings wait for
// finish(), when every id is known. fmt feeds it a setplay at a time.
class LibsetplayCheck {
 public:
  // False when `sp` has something the library cannot express.
  bool setplay(const ir::Setplay& sp, FileId file);
  bool playbook(const ir::Playbook& playbook);
  // Reports the findings held, in the order they were found.
  void finish(DiagnosticEngine& diagnostics);

 private:
  std::vector<Diagnostic> held_;
  std::vector<std::size_t> missing_ids_;  // held_ entries whose fix-it needs an id
  std::set<std::int64_t> used_ids_;
};

// One playbook alone, reported at once. Returns false when there is an error.
bool check_libsetplay(const ir::Playbook& playbook, DiagnosticEngine& diagnostics);

}  // namespace setplay
