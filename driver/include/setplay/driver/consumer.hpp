// Where a driver call's diagnostics go. The driver hands each diagnostic over
// once, after the policy (--disable, --enable, --werror, the error cap), in
// input order; then it calls finish() once with the counts. The four
// consumers the CLI offers are here; a library user may write others (an
// editor's problem list, a test that collects them).
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "setplay/diagnostics/diagnostic.hpp"
#include "setplay/diagnostics/engine.hpp"
#include "setplay/diagnostics/render.hpp"
#include "setplay/diagnostics/source.hpp"

namespace setplay::driver {

// What a run read and found, after the policy.
struct ReportSummary {
  std::size_t files = 0;
  std::size_t errors = 0;
  std::size_t warnings = 0;
};

class DiagnosticConsumer {
 public:
  virtual ~DiagnosticConsumer() = default;
  // `sources` holds the file the diagnostic points into, until finish().
  virtual void handle(const Diagnostic& diagnostic, const SourceManager& sources) = 0;
  virtual void finish(const ReportSummary& summary, const SourceManager& sources) = 0;
};

// "2 errors and 1 warning generated\n", or "" when there is neither; with
// `quiet` warnings are not counted.
std::string summary_text(const ReportSummary& summary, bool quiet);

// The compiler-style text (file:line:col, the source line, a caret) and the
// summary line; with `quiet` only errors, with their notes.
class TextConsumer : public DiagnosticConsumer {
 public:
  TextConsumer(std::ostream& out, RenderOptions options, bool quiet) : out_(out), render_(options), quiet_(quiet) {}
  void handle(const Diagnostic& diagnostic, const SourceManager& sources) override;
  void finish(const ReportSummary& summary, const SourceManager& sources) override;

 private:
  std::ostream& out_;
  RenderOptions render_;
  bool quiet_;
};

// The machine-readable reports (docs/json-format.md) are one document each:
// they keep what they are handed and write it at finish().
class DocumentConsumer : public DiagnosticConsumer {
 public:
  explicit DocumentConsumer(std::ostream& out) : out_(out) {}
  void handle(const Diagnostic& diagnostic, const SourceManager&) override { diagnostics_.push_back(diagnostic); }

 protected:
  std::ostream& out_;
  std::vector<Diagnostic> diagnostics_;
};

// The tool's own JSON schema.
class JsonConsumer : public DocumentConsumer {
 public:
  using DocumentConsumer::DocumentConsumer;
  void finish(const ReportSummary& summary, const SourceManager& sources) override;
};

struct SarifOptions {
  std::string tool_version;
  std::string docs_url;  // absolute, ends in `/`: where docs/rules.md is published
  std::string working_directory;  // absolute: what relative paths are relative to (empty: the current one)
};

// SARIF 2.1.0, as GitHub code scanning reads it.
class SarifConsumer : public DocumentConsumer {
 public:
  SarifConsumer(std::ostream& out, SarifOptions options) : DocumentConsumer(out), options_(std::move(options)) {}
  void finish(const ReportSummary& summary, const SourceManager& sources) override;

 private:
  SarifOptions options_;
};

// GitHub Actions workflow commands (`::error file=...::message`), one a line.
class GithubConsumer : public DocumentConsumer {
 public:
  using DocumentConsumer::DocumentConsumer;
  void finish(const ReportSummary& summary, const SourceManager& sources) override;
};

// Keeps what it is handed, for a caller that inspects the findings itself.
class CollectingConsumer : public DiagnosticConsumer {
 public:
  void handle(const Diagnostic& diagnostic, const SourceManager&) override { diagnostics.push_back(diagnostic); }
  void finish(const ReportSummary& s, const SourceManager&) override {
    summary = s;
    ++finished;
  }

  std::vector<Diagnostic> diagnostics;
  ReportSummary summary;
  std::size_t finished = 0;  // how many times finish() was called
};

// Hands over what `engine` collected so far (take()), in order.
void deliver(DiagnosticEngine& engine, const SourceManager& sources, DiagnosticConsumer& consumer);

}  // namespace setplay::driver
