// SARIF 2.1.0 (OASIS), as GitHub code scanning reads it: one run, every kind
// as a rule with a title and a link into the docs, columns in UTF-16 units,
// artifact locations as URI references relative to %SRCROOT%.
#include <algorithm>
#include <cctype>
#include <filesystem>

#include <fmt/format.h>

#include "setplay/driver/json.hpp"
#include "positions.hpp"
#include "setplay/diagnostics/render.hpp"
#include "report.hpp"
#include "setplay/diagnostics/descriptions.hpp"

namespace setplay::driver {

namespace {

constexpr std::string_view kSchema = "https://docs.oasis-open.org/sarif/sarif/v2.1.0/errata01/os/schemas/sarif-schema-2.1.0.json";
constexpr std::string_view kSourceRoot = "%SRCROOT%";
constexpr std::string_view kStdin = "<stdin>";

std::string percent_encode(std::string_view bytes) {
  std::string out;
  for (char ch : bytes) {
    auto c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) != 0 || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') {
      out += ch;
    } else {
      out += fmt::format("%{:02X}", c);
    }
  }
  return out;
}

// docs/rules.md has a section per rule; GitHub names its anchor after the
// heading (`## SP1004 undeclared_role` -> `#sp1004-undeclared_role`). The
// reader's diagnostics are listed in docs/diagnostics.md.
std::string help_uri(const DiagnosticInfo& i, std::string_view docs_url) {
  std::string anchor = fmt::format("{}-{}", i.code, i.name);
  std::transform(anchor.begin(), anchor.end(), anchor.begin(), [](unsigned char c) { return std::tolower(c); });
  return fmt::format("{}{}#{}", docs_url, is_check(i.group) ? "rules.md" : "diagnostics.md", anchor);
}

Json rule(DiagnosticKind k, std::string_view docs_url) {
  const DiagnosticInfo& i = info(k);
  const KindDescription& about = description(k);
  return {{"id", i.code},
          {"name", i.name},
          {"shortDescription", {{"text", about.summary}}},
          {"fullDescription", {{"text", about.details}}},
          {"helpUri", help_uri(i, docs_url)},
          {"help", {{"text", fmt::format("{} Run `setplaytool explain {}` for more.", about.details, i.code)}}},
          {"defaultConfiguration", {{"level", name(i.default_severity)}}}};
}

Json artifact_location(const SourceFile& file) {
  const std::string& path = file.path();
  if (path == kStdin) return {{"description", {{"text", "standard input"}}}};
  if (!path.empty() && path[0] == '/') return {{"uri", path_to_uri(path)}};
  return {{"uri", path_to_uri(path)}, {"uriBaseId", kSourceRoot}};
}

class Writer {
 public:
  explicit Writer(const SourceManager& sources) : sources_(sources), spans_(sources, ColumnUnit::utf16) {}

  Json region(const Location& original, bool widen_empty) {
    const Location at = as_rendered(original, sources_);
    if (at.precision == Precision::byte_offset) {
      return {{"byteOffset", at.range.begin}, {"byteLength", at.range.end - at.range.begin}};
    }
    TextSpan s = spans_(at);
    if (at.precision == Precision::line) return {{"startLine", s.line}};
    // An empty range marks a place (an insertion point); a result's region
    // is widened to one column, so that a viewer has something to underline.
    if (widen_empty && s.end_line == s.line) s.end_column = std::max(s.end_column, s.column + 1);
    return {{"startLine", s.line}, {"startColumn", s.column}, {"endLine", s.end_line}, {"endColumn", s.end_column}};
  }

  Json physical(const Location& at) {
    return {{"physicalLocation", {{"artifactLocation", artifact_location(sources_.file(at.file))},
                                  {"region", region(at, true)}}}};
  }

  Json fix(const FixIt& f) {
    std::string what = f.replacement.empty() ? "remove" : fmt::format("replace with `{}`", f.replacement);
    if (f.location.range.begin == f.location.range.end) what = fmt::format("insert `{}`", f.replacement);
    Json replacement = {{"deletedRegion", region(f.location, false)}, {"insertedContent", {{"text", f.replacement}}}};
    Json change = {{"artifactLocation", artifact_location(sources_.file(f.location.file))},
                   {"replacements", Json::array({std::move(replacement)})}};
    return {{"description", {{"text", what}}}, {"artifactChanges", Json::array({std::move(change)})}};
  }

  Json result(const Diagnostic& d) {
    Json r = {{"ruleId", d.code()},
              {"ruleIndex", static_cast<std::size_t>(d.kind)},
              {"level", name(d.severity)},
              {"message", {{"text", d.message}}}};
    if (d.location.file != kNoFile) r["locations"] = Json::array({physical(d.location)});
    Json related = Json::array();
    for (const Note& n : d.notes) {
      if (n.location.file == kNoFile) continue;
      Json place = physical(n.location);
      place["id"] = related.size();
      place["message"] = {{"text", n.message}};
      related.push_back(std::move(place));
    }
    r["relatedLocations"] = std::move(related);
    Json fixes = Json::array();
    for (const FixIt& f : d.fixits) {
      // A fix needs a text region: a binary file has none to edit.
      if (f.location.file != kNoFile && f.location.precision == Precision::column) fixes.push_back(fix(f));
    }
    if (!fixes.empty()) r["fixes"] = std::move(fixes);
    return r;
  }

 private:
  const SourceManager& sources_;
  SpanFinder spans_;
};

}  // namespace

std::string path_to_uri(std::string_view path) {
  if (!path.empty() && path[0] == '/') return "file://" + percent_encode(path);
  return percent_encode(path);
}

std::string to_sarif(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources,
                     const SarifOptions& options) {
  Json rules = Json::array();
  for (DiagnosticKind k : all_diagnostic_kinds()) rules.push_back(rule(k, options.docs_url));
  Writer writer(sources);
  Json results = Json::array();
  for (const Diagnostic& d : diagnostics) results.push_back(writer.result(d));
  std::string root = options.working_directory;
  if (root.empty()) {
    std::error_code error;
    root = std::filesystem::current_path(error).string();
  }
  if (root.empty() || root.back() != '/') root += '/';
  Json run = {
      {"tool", {{"driver", {{"name", "setplaytool"},
                            {"version", options.tool_version},
                            {"informationUri", options.docs_url},
                            {"rules", std::move(rules)}}}}},
      {"originalUriBaseIds", {{kSourceRoot, {{"uri", path_to_uri(root)}}}}},
      {"columnKind", "utf16CodeUnits"},
      {"results", std::move(results)}};
  Json log = {{"$schema", kSchema}, {"version", "2.1.0"}, {"runs", Json::array({std::move(run)})}};
  return to_text(log);
}

}  // namespace setplay::driver
