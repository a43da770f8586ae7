// Collects diagnostics from every phase of a run. Phases never print.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/diagnostics/diagnostic.hpp"

namespace setplay {

// Which diagnostics a run wants and how severe: `--disable`, `--enable`,
// `--werror`. Codes may be given as `SP1111` or by name (`unused_role`).
struct DiagnosticPolicy {
  std::vector<std::string> disabled;
  std::vector<std::string> enabled;  // wins over `disabled`
  bool warnings_as_errors = false;

  bool is_enabled(DiagnosticKind kind) const;
};

// The kind a code or name stands for.
std::optional<DiagnosticKind> find_diagnostic(std::string_view code_or_name);

class DiagnosticEngine {
 public:
  // max_errors == 0 means unlimited.
  explicit DiagnosticEngine(std::size_t max_errors = 0, DiagnosticPolicy policy = {})
      : max_errors_(max_errors), policy_(std::move(policy)) {}

  void report(Diagnostic diagnostic);
  // report() of each, in order. While nothing is kept yet the batch's own
  // array is kept (filtered in place), so that a file's many findings are
  // never held in two arrays at once.
  void report_all(std::vector<Diagnostic> batch);
  // What a per-file engine (no policy) collected, in its order: this engine's
  // policy and cap are applied here, once. The file's own too_many_errors note
  // is dropped (this engine adds its own), and quotes, elided when the file's
  // engine took them, are not elided again.
  // Like report_all, it keeps the batch's own array while nothing is kept.
  void merge(std::vector<Diagnostic> collected);

  // True once the error cap is reached: readers stop early, nothing more is kept.
  bool limit_reached() const { return limit_reached_; }
  std::size_t error_count() const { return errors_; }
  std::size_t warning_count() const { return warnings_; }
  bool has_errors() const { return errors_ > 0; }

  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  // Hands the collected diagnostics over (e.g. to a renderer), keeping counts.
  std::vector<Diagnostic> take();

 private:
  void admit(Diagnostic diagnostic);  // the policy and the cap
  // The policy and the counts; false when the policy drops it.
  bool accept(Diagnostic& diagnostic);
  // True, and limit_reached(), once the errors reach the cap.
  bool reach_cap();
  void admit_all(std::vector<Diagnostic>& batch, bool from_file);

  std::size_t max_errors_;
  DiagnosticPolicy policy_;
  std::size_t errors_ = 0;
  std::size_t warnings_ = 0;
  bool limit_reached_ = false;
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace setplay
