#include "report.hpp"

#include "setplay/driver/json.hpp"
#include "positions.hpp"
#include "setplay/diagnostics/render.hpp"

namespace setplay::driver {

namespace {

// The location fields of docs/json-format.md; columns count bytes.
void add_location(Json& object, const Location& original, const SourceManager& sources, SpanFinder& spans) {
  if (original.file == kNoFile) return;
  const Location at = as_rendered(original, sources);
  object["file"] = sources.file(at.file).path();
  if (at.precision == Precision::byte_offset) {
    object["offset"] = at.range.begin;
    return;
  }
  TextSpan s = spans(at);
  object["line"] = s.line;
  if (at.precision == Precision::column) {
    object["column"] = s.column;
    object["end_line"] = s.end_line;
    object["end_column"] = s.end_column;
  }
}

}  // namespace

std::string to_json(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources,
                    const ReportSummary& summary) {
  SpanFinder spans(sources, ColumnUnit::bytes);
  Json list = Json::array();
  for (const Diagnostic& d : diagnostics) {
    Json item = {{"code", d.code()}, {"name", info(d.kind).name}, {"severity", name(d.severity)}, {"message", d.message}};
    add_location(item, d.location, sources, spans);
    Json& notes = item["notes"] = Json::array();
    for (const Note& n : d.notes) {
      Json note = {{"message", n.message}};
      add_location(note, n.location, sources, spans);
      notes.push_back(std::move(note));
    }
    Json& fixits = item["fixits"] = Json::array();
    for (const FixIt& f : d.fixits) {
      Json fix = {{"replacement", f.replacement}};
      add_location(fix, f.location, sources, spans);
      fixits.push_back(std::move(fix));
    }
    list.push_back(std::move(item));
  }
  Json document = {{"format", "setplaytool-diagnostics"}, {"version", 1}, {"diagnostics", std::move(list)},
                   {"summary", {{"files", summary.files}, {"errors", summary.errors}, {"warnings", summary.warnings}}}};
  return to_text(document);
}

}  // namespace setplay::driver
