#include "setplay/diagnostics/render.hpp"

#include <algorithm>
#include <iterator>

#include <fmt/format.h>

#include "setplay/diagnostics/utf8.hpp"

namespace setplay {

namespace {

// Long lines (a 100 MB one-line file) are shown as a window around the caret.
constexpr std::uint32_t kMaxShown = 160;
constexpr std::uint32_t kContextBefore = 60;

struct Style {
  bool on;
  std::string_view operator()(std::string_view code) const { return on ? code : ""; }
};
constexpr std::string_view kBold = "\x1b[1m";
constexpr std::string_view kRed = "\x1b[1;31m";
constexpr std::string_view kMagenta = "\x1b[1;35m";
constexpr std::string_view kCyan = "\x1b[1;36m";
constexpr std::string_view kGreen = "\x1b[1;32m";
constexpr std::string_view kReset = "\x1b[0m";

std::string_view severity_color(Severity s) {
  switch (s) {
    case Severity::error: return kRed;
    case Severity::warning: return kMagenta;
    case Severity::note: return kCyan;
  }
  return kRed;
}

// One printable cell per source character: control bytes and broken UTF-8 become
// `?` so that the caret line stays aligned and the terminal stays sane.
struct Cells {
  std::string text;          // what is printed
  std::vector<std::uint32_t> byte_of_cell;  // source byte offset (within line) of each cell
};

Cells to_cells(std::string_view line, std::uint32_t from, std::uint32_t to) {
  Cells cells;
  // At most kMaxShown cells: one allocation each instead of one per doubling
  // (every diagnostic renders a snippet, and under ASan each allocation counts).
  const std::size_t shown = std::min<std::size_t>(to, line.size()) - std::min<std::size_t>(from, line.size());
  cells.text.reserve(shown);
  cells.byte_of_cell.reserve(shown);
  for (std::size_t i = from; i < to && i < line.size();) {
    auto c = static_cast<unsigned char>(line[i]);
    cells.byte_of_cell.push_back(static_cast<std::uint32_t>(i));
    if (c == '\t') {
      cells.text += '\t';
      ++i;
    } else if (c < 0x20 || c == 0x7F) {
      cells.text += '?';
      ++i;
    } else if (c < 0x80) {
      cells.text += static_cast<char>(c);
      ++i;
    } else if (std::size_t n = decode_utf8(line, i).length; n != 0) {
      cells.text.append(line.substr(i, n));
      i += n;
    } else {
      cells.text += '?';
      ++i;
    }
  }
  return cells;
}

void append_snippet(std::string& out, const SourceFile& file, SourceRange range,
                    const std::string* replacement, Style style) {
  LineColumn begin = file.line_column(range.begin);
  std::string_view line = file.line_text(begin.line);
  auto col0 = begin.column - 1;  // byte index of the range start within the line
  std::uint32_t line_end_offset = file.line_start(begin.line) + static_cast<std::uint32_t>(line.size());
  std::uint32_t end_in_line = std::min(range.end, line_end_offset) - std::min(range.end, file.line_start(begin.line));
  end_in_line = std::max(end_in_line, col0 + 1);

  std::uint32_t from = 0;
  std::string prefix;
  if (col0 > kMaxShown - kContextBefore / 2 && line.size() > kMaxShown) {
    from = col0 - kContextBefore;
    prefix = "...";
  }
  std::uint32_t to = std::min<std::uint32_t>(static_cast<std::uint32_t>(line.size()), from + kMaxShown);
  std::string suffix = to < line.size() ? "..." : "";
  Cells cells = to_cells(line, from, to);

  std::string gutter = fmt::format("{:>5} | ", begin.line);
  std::string blank(gutter.size() - 2, ' ');
  blank += "| ";
  fmt::format_to(std::back_inserter(out), "{}{}{}{}\n", gutter, prefix, cells.text, suffix);

  std::string marks(prefix.size(), ' ');
  marks.reserve(prefix.size() + cells.byte_of_cell.size() + 1);
  bool caret_done = false;
  for (std::size_t k = 0; k < cells.byte_of_cell.size(); ++k) {
    std::uint32_t b = cells.byte_of_cell[k];
    if (b < col0) {
      marks += line[b] == '\t' ? '\t' : ' ';
    } else if (b < end_in_line) {
      marks += caret_done ? '~' : '^';
      caret_done = true;
    }
  }
  if (!caret_done) {
    // The range starts at the end of the line (e.g. an insertion point).
    marks += '^';
  }
  fmt::format_to(std::back_inserter(out), "{}{}{}{}\n", blank, style(kGreen), marks, style(kReset));
  if (replacement != nullptr) {
    std::string pad;
    for (char m : marks) {
      if (m == '^' || m == '~') break;
      pad += m == '\t' ? '\t' : ' ';
    }
    fmt::format_to(std::back_inserter(out), "{}{}{}{}{}\n", blank, pad, style(kGreen), *replacement, style(kReset));
  }
}

// A control byte in a file name (or in a message quoting one) would split
// the `file:line:col: error: ...` line: `\n`, `\t`, `\r`, else `\xHH`.
std::string escape_controls(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7F) {
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else {
      fmt::format_to(std::back_inserter(out), "\\x{:02x}", u);
    }
  }
  return out;
}

void append_header(std::string& out, const Location& at, const SourceManager& sources,
                   Severity severity, std::string_view message, std::string_view code, Style style) {
  std::string where = at.file == kNoFile ? std::string("setplaytool") : format_location(at, sources);
  fmt::format_to(std::back_inserter(out), "{}{}:{} {}{}:{} {}", style(kBold), where, style(kReset),
                 style(severity_color(severity)), name(severity), style(kReset), escape_controls(message));
  if (!code.empty()) fmt::format_to(std::back_inserter(out), " [{}]", code);
  out += '\n';
}

bool has_snippet(const Location& at) {
  return at.file != kNoFile && at.precision != Precision::byte_offset;
}

}  // namespace

// The binary playbook's magic (include/setplay/embedded/format.hpp): such a
// file has no lines, whatever precision the pass that blamed it assumed (the
// semantic passes know only ranges), so its positions are byte offsets.
Location as_rendered(const Location& at, const SourceManager& sources) {
  if (at.file == kNoFile || at.precision == Precision::byte_offset) return at;
  std::string_view text = sources.file(at.file).text();
  if (!text.starts_with("\x89SPB")) return at;
  Location out = at;
  out.precision = Precision::byte_offset;
  return out;
}

std::string format_location(const Location& original, const SourceManager& sources) {
  const Location at = as_rendered(original, sources);
  const SourceFile& file = sources.file(at.file);
  const std::string path = escape_controls(file.path());
  switch (at.precision) {
    case Precision::byte_offset:
      return fmt::format("{}:0x{:x}", path, at.range.begin);
    case Precision::line:
      return fmt::format("{}:{}", path, file.line_column(at.range.begin).line);
    case Precision::column: {
      LineColumn lc = file.line_column(at.range.begin);
      return fmt::format("{}:{}:{}", path, lc.line, lc.column);
    }
  }
  return path;
}

std::string render(const Diagnostic& original, const SourceManager& sources, const RenderOptions& options) {
  Diagnostic d = original;
  d.location = as_rendered(d.location, sources);
  for (Note& n : d.notes) n.location = as_rendered(n.location, sources);
  for (FixIt& f : d.fixits) f.location = as_rendered(f.location, sources);
  Style style{options.color};
  std::string out;
  // A header, a source line and a caret line of at most kMaxShown cells each.
  out.reserve(d.message.size() + 3 * kMaxShown + 64);
  append_header(out, d.location, sources, d.severity, d.message, d.code(), style);

  // A fix-it on the diagnostic's own line is shown under its caret.
  const FixIt* inline_fix = nullptr;
  if (has_snippet(d.location)) {
    const SourceFile& file = sources.file(d.location.file);
    for (const FixIt& f : d.fixits) {
      bool same_place = f.location.file == d.location.file && f.location.range == d.location.range;
      if (same_place && !f.replacement.empty()) inline_fix = &f;
    }
    if (d.location.precision == Precision::column) {
      append_snippet(out, file, d.location.range, inline_fix ? &inline_fix->replacement : nullptr, style);
    } else {
      const std::uint32_t line = file.line_column(d.location.range.begin).line;
      fmt::format_to(std::back_inserter(out), "{:>5} | {}\n", line, to_cells(file.line_text(line), 0, kMaxShown).text);
    }
  }
  for (const Note& n : d.notes) {
    append_header(out, n.location, sources, Severity::note, n.message, "", style);
    if (has_snippet(n.location) && n.location.precision == Precision::column) {
      append_snippet(out, sources.file(n.location.file), n.location.range, nullptr, style);
    }
  }
  for (const FixIt& f : d.fixits) {
    if (&f == inline_fix) continue;
    bool insertion = f.location.range.begin == f.location.range.end;
    std::string text;
    if (insertion) {
      text = fmt::format("insert `{}`", f.replacement);
    } else if (f.replacement.empty() && f.location.file != kNoFile) {
      auto range = f.location.range;
      text = fmt::format("remove `{}`", sources.file(f.location.file).text().substr(range.begin, range.end - range.begin));
    } else {
      text = fmt::format("replace with `{}`", f.replacement);
    }
    append_header(out, f.location, sources, Severity::note, "fix-it: " + text, "", style);
    bool shown_above = f.location.file == d.location.file && f.location.range == d.location.range;
    if (!shown_above && has_snippet(f.location) && f.location.precision == Precision::column) {
      append_snippet(out, sources.file(f.location.file), f.location.range, &f.replacement, style);
    }
  }
  // A file name or a name from a binary playbook need not be UTF-8; the
  // terminal (or a log) gets U+FFFD for each invalid byte, as JSON does.
  return valid_utf8(out);
}

}  // namespace setplay
