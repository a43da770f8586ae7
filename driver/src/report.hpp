// The documents the machine-readable consumers write (docs/json-format.md):
// the tool's own JSON schema, SARIF 2.1.0 for code-scanning services, and
// GitHub Actions workflow commands, which a workflow turns into annotations
// on the changed lines.
#pragma once

#include <string>
#include <vector>

#include "setplay/diagnostics/diagnostic.hpp"
#include "setplay/diagnostics/source.hpp"
#include "setplay/driver/consumer.hpp"

namespace setplay::driver {

std::string to_json(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources,
                    const ReportSummary& summary);

std::string to_sarif(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources,
                     const SarifOptions& options);

// One `::error file=...,line=...::message` line per diagnostic.
std::string to_github(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources);

// A path as a URI reference (RFC 3986): every byte but unreserved ones and
// `/` percent-encoded; an absolute path becomes a `file://` URI.
std::string path_to_uri(std::string_view path);

}  // namespace setplay::driver
