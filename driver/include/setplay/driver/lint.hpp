// `lint` as a library call: read every input, check each setplay, check the
// playbook across files, apply the policy once, report.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/diagnostics/engine.hpp"
#include "setplay/diagnostics/source.hpp"
#include "setplay/driver/consumer.hpp"
#include "setplay/semantic/check.hpp"

namespace setplay::driver {

struct LintOptions {
  CheckOptions checks;      // --league, --regions, --compat
  DiagnosticPolicy policy;  // --disable, --enable, --werror
  std::size_t max_errors = 20;  // 0: no cap
  std::size_t jobs = 0;         // files read and checked at a time; 0: one per core
};

struct LintResult {
  std::vector<Diagnostic> diagnostics;  // after the policy, in input order
  ReportSummary summary;
  bool io_failed = false;  // a path could not be read
  bool has_errors() const { return summary.errors > 0; }
};

// Files are loaded one after another into `sources`, then read and checked in
// parallel, each into a buffer of its own (with the cap, so that a reader
// stops early); the buffers are merged in input order, so that the result
// does not depend on `jobs`. The policy and the cap are applied to the merged
// findings, and the cross-file checks (SP1011, SP1012) run last.
LintResult lint(const std::vector<std::string>& paths, const LintOptions& options, SourceManager& sources);

// Hands `result` to `consumer`: each diagnostic, then the summary.
void report(const LintResult& result, const SourceManager& sources, DiagnosticConsumer& consumer);

// Both at once, for a caller that keeps nothing but what the consumer keeps:
// the files are released on return, so the result's locations then name
// files that are gone.
LintResult lint(const std::vector<std::string>& paths, const LintOptions& options, DiagnosticConsumer& consumer);

// The findings of one text alone, as if it were the only input at `path`,
// without policy or cap (`lint --fix` re-reads fixed texts with it).
std::vector<Diagnostic> lint_text(const std::string& path, std::string_view text, const CheckOptions& checks);

}  // namespace setplay::driver
