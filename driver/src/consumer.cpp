#include "setplay/driver/consumer.hpp"

#include <ostream>

#include <fmt/format.h>

#include "report.hpp"

namespace setplay::driver {

std::string summary_text(const ReportSummary& summary, bool quiet) {
  std::size_t errors = summary.errors;
  std::size_t warnings = quiet ? 0 : summary.warnings;
  if (errors == 0 && warnings == 0) return "";
  std::string text;
  if (errors > 0) text = fmt::format("{} error{}", errors, errors == 1 ? "" : "s");
  if (warnings > 0) {
    text += fmt::format("{}{} warning{}", text.empty() ? "" : " and ", warnings, warnings == 1 ? "" : "s");
  }
  return text + " generated\n";
}

void TextConsumer::handle(const Diagnostic& diagnostic, const SourceManager& sources) {
  if (!quiet_ || diagnostic.severity == Severity::error) out_ << render(diagnostic, sources, render_);
}

void TextConsumer::finish(const ReportSummary& summary, const SourceManager&) {
  out_ << summary_text(summary, quiet_);
  out_.flush();
}

void JsonConsumer::finish(const ReportSummary& summary, const SourceManager& sources) {
  out_ << to_json(diagnostics_, sources, summary);
  diagnostics_.clear();
}

void SarifConsumer::finish(const ReportSummary&, const SourceManager& sources) {
  out_ << to_sarif(diagnostics_, sources, options_);
  diagnostics_.clear();
}

void GithubConsumer::finish(const ReportSummary&, const SourceManager& sources) {
  out_ << to_github(diagnostics_, sources);
  diagnostics_.clear();
}

void deliver(DiagnosticEngine& engine, const SourceManager& sources, DiagnosticConsumer& consumer) {
  for (const Diagnostic& d : engine.take()) consumer.handle(d, sources);
}

}  // namespace setplay::driver
