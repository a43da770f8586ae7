// GitHub Actions workflow commands: `::error file=F,line=L,col=C,endLine=..,
// endColumn=..,title=SP1004::message`, which a workflow run shows as
// annotations. Escaping as GitHub's toolkit documents it: in the message `%`,
// CR and LF; in a property also `:` and `,`.
#include <fmt/format.h>

#include "positions.hpp"
#include "report.hpp"
#include "setplay/diagnostics/render.hpp"
#include "setplay/diagnostics/utf8.hpp"

namespace setplay::driver {

namespace {

std::string escape_data(std::string_view text) {
  std::string out;
  for (char c : valid_utf8(text)) {
    switch (c) {
      case '%': out += "%25"; break;
      case '\r': out += "%0D"; break;
      case '\n': out += "%0A"; break;
      default: out += c;
    }
  }
  return out;
}

std::string escape_property(std::string_view text) {
  std::string out;
  for (char c : escape_data(text)) {
    switch (c) {
      case ':': out += "%3A"; break;
      case ',': out += "%2C"; break;
      default: out += c;
    }
  }
  return out;
}

std::string_view command(Severity s) {
  switch (s) {
    case Severity::error: return "error";
    case Severity::warning: return "warning";
    case Severity::note: return "notice";
  }
  return "error";
}

}  // namespace

std::string to_github(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources) {
  SpanFinder spans(sources, ColumnUnit::utf16);
  std::string out;
  for (const Diagnostic& d : diagnostics) {
    std::string properties;
    const Location at = d.location.file == kNoFile ? d.location : as_rendered(d.location, sources);
    if (at.file != kNoFile) {
      properties = "file=" + escape_property(sources.file(at.file).path()) + ",";
      if (at.precision != Precision::byte_offset) {
        TextSpan s = spans(at);
        properties += fmt::format("line={},", s.line);
        if (at.precision == Precision::column) {
          properties += fmt::format("col={},endLine={},endColumn={},", s.column, s.end_line, s.end_column);
        }
      }
    }
    properties += "title=" + escape_property(d.code());
    // Notes and fix-its have no annotation of their own: they follow the
    // message on lines of their own, as in the text output.
    std::string message = d.message;
    for (const Note& n : d.notes) {
      std::string where = n.location.file == kNoFile ? "" : format_location(n.location, sources) + ": ";
      message += fmt::format("\n{}note: {}", where, n.message);
    }
    for (const FixIt& f : d.fixits) {
      if (f.location.file == kNoFile) continue;
      auto [b, e] = f.location.range;
      std::string what = b == e                 ? fmt::format("insert `{}`", f.replacement)
                         : f.replacement.empty() ? fmt::format("remove `{}`", sources.file(f.location.file).text().substr(b, e - b))
                                                 : fmt::format("replace with `{}`", f.replacement);
      message += fmt::format("\n{}: fix-it: {}", format_location(f.location, sources), what);
    }
    out += fmt::format("::{} {}::{}\n", command(d.severity), properties, escape_data(message));
  }
  return out;
}

}  // namespace setplay::driver
