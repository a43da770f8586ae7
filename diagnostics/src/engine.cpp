#include "setplay/diagnostics/engine.hpp"

#include <algorithm>
#include <array>
#include <string>

namespace setplay {

namespace {

// Messages quote the input (`unknown keyword `{}``), and the input may be
// hostile: a 100 MB keyword, a 10,000-digit number. A message longer than
// kLongMessage has every `quoted` span longer than kMaxQuoted cut to its first
// kKeptQuoted bytes and `...`, so no diagnostic echoes megabytes. Ordinary
// messages are never that long and stay exactly as formatted.
constexpr std::size_t kLongMessage = 256;
constexpr std::size_t kMaxQuoted = 64;
constexpr std::size_t kKeptQuoted = 40;

void elide_long_quotes(std::string& message) {
  if (message.size() <= kLongMessage) return;
  std::string out;
  std::size_t pos = 0;
  while (pos < message.size()) {
    std::size_t open = message.find('`', pos);
    std::size_t close = open == std::string::npos ? open : message.find('`', open + 1);
    if (close == std::string::npos) break;
    std::size_t length = close - open - 1;
    if (length <= kMaxQuoted) {
      out.append(message, pos, close + 1 - pos);
    } else {
      std::size_t keep = kKeptQuoted;
      // Never cut a UTF-8 sequence: back up to the byte that starts one.
      while (keep > 0 && (static_cast<unsigned char>(message[open + 1 + keep]) & 0xC0) == 0x80) --keep;
      out.append(message, pos, open + 1 + keep - pos);
      out += "...`";
    }
    pos = close + 1;
  }
  out.append(message, std::min(pos, message.size()));
  message = std::move(out);
}

// Each row takes the group of the SETPLAY_DIAGNOSTIC_GROUP line above it.
constexpr auto kInfos = [] {
  std::array<DiagnosticInfo, 0
#define SETPLAY_DIAGNOSTIC(name, code, severity, format) +1
#include "setplay/diagnostics/kinds.def"
#undef SETPLAY_DIAGNOSTIC
             >
      infos{};
  DiagnosticGroup current = DiagnosticGroup::reader;
  std::size_t i = 0;
#define SETPLAY_DIAGNOSTIC_GROUP(group) current = DiagnosticGroup::group;
#define SETPLAY_DIAGNOSTIC(name, code, severity, format) \
  infos[i++] = DiagnosticInfo{#name, code, Severity::severity, format, current};
#include "setplay/diagnostics/kinds.def"
#undef SETPLAY_DIAGNOSTIC
#undef SETPLAY_DIAGNOSTIC_GROUP
  return infos;
}();
}  // namespace

std::string_view name(Severity severity) {
  switch (severity) {
    case Severity::note: return "note";
    case Severity::warning: return "warning";
    case Severity::error: return "error";
  }
  return "error";
}

std::string_view name(DiagnosticGroup group) {
  switch (group) {
    case DiagnosticGroup::reader: return "reader";
    case DiagnosticGroup::xml: return "xml";
    case DiagnosticGroup::binary: return "binary";
    case DiagnosticGroup::driver: return "driver";
    case DiagnosticGroup::semantic: return "semantic";
    case DiagnosticGroup::league: return "league";
    case DiagnosticGroup::compat: return "compat";
  }
  return "reader";
}

const DiagnosticInfo& info(DiagnosticKind kind) { return kInfos.at(static_cast<std::size_t>(kind)); }

const std::vector<DiagnosticKind>& all_diagnostic_kinds() {
  static const std::vector<DiagnosticKind> kinds = [] {
    std::vector<DiagnosticKind> all;
    for (std::size_t i = 0; i < kInfos.size(); ++i) all.push_back(static_cast<DiagnosticKind>(i));
    return all;
  }();
  return kinds;
}

std::optional<DiagnosticKind> find_diagnostic(std::string_view code_or_name) {
  for (std::size_t i = 0; i < kInfos.size(); ++i) {
    if (kInfos[i].code == code_or_name || kInfos[i].name == code_or_name) return static_cast<DiagnosticKind>(i);
  }
  return std::nullopt;
}

bool DiagnosticPolicy::is_enabled(DiagnosticKind kind) const {
  auto listed = [&](const std::vector<std::string>& list) {
    const DiagnosticInfo& i = info(kind);
    return std::find_if(list.begin(), list.end(), [&](const std::string& c) { return c == i.code || c == i.name; }) !=
           list.end();
  };
  return listed(enabled) || !listed(disabled);
}

namespace {
void elide_quotes(Diagnostic& diagnostic) {
  elide_long_quotes(diagnostic.message);
  for (Note& note : diagnostic.notes) elide_long_quotes(note.message);
}
}  // namespace

void DiagnosticEngine::report(Diagnostic diagnostic) {
  if (limit_reached_) return;
  elide_quotes(diagnostic);
  admit(std::move(diagnostic));
}

void DiagnosticEngine::report_all(std::vector<Diagnostic> batch) { admit_all(batch, false); }

void DiagnosticEngine::merge(std::vector<Diagnostic> collected) { admit_all(collected, true); }

// from_file: a per-file engine's output (merge): quotes are elided already
// and its too_many_errors note is dropped.
void DiagnosticEngine::admit_all(std::vector<Diagnostic>& batch, bool from_file) {
  if (limit_reached_) return;
  if (!diagnostics_.empty()) {
    // Room for the batch at once, still doubling, not once per push.
    std::size_t needed = diagnostics_.size() + batch.size();
    if (diagnostics_.capacity() < needed) diagnostics_.reserve(std::max(needed, 2 * diagnostics_.capacity()));
    for (Diagnostic& d : batch) {
      if (from_file && d.kind == DiagnosticKind::too_many_errors) continue;
      if (!from_file) elide_quotes(d);
      admit(std::move(d));
    }
    return;
  }
  diagnostics_.swap(batch);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < diagnostics_.size(); ++i) {
    Diagnostic& d = diagnostics_[i];
    if (from_file && d.kind == DiagnosticKind::too_many_errors) continue;
    if (!from_file) elide_quotes(d);
    if (!accept(d)) continue;
    if (kept != i) diagnostics_[kept] = std::move(d);
    ++kept;
    if (reach_cap()) break;
  }
  diagnostics_.resize(kept);
  if (limit_reached_) diagnostics_.push_back(diag::too_many_errors(Location{}, errors_));
}

bool DiagnosticEngine::accept(Diagnostic& diagnostic) {
  // Errors of the input cannot be switched off; warnings can.
  if (diagnostic.severity == Severity::warning && !policy_.is_enabled(diagnostic.kind)) return false;
  if (diagnostic.severity == Severity::warning && policy_.warnings_as_errors) diagnostic.severity = Severity::error;
  if (diagnostic.severity == Severity::error) {
    ++errors_;
  } else if (diagnostic.severity == Severity::warning) {
    ++warnings_;
  }
  return true;
}

bool DiagnosticEngine::reach_cap() {
  if (max_errors_ != 0 && errors_ >= max_errors_) limit_reached_ = true;
  return limit_reached_;
}

void DiagnosticEngine::admit(Diagnostic diagnostic) {
  if (limit_reached_ || !accept(diagnostic)) return;
  diagnostics_.push_back(std::move(diagnostic));
  if (reach_cap()) diagnostics_.push_back(diag::too_many_errors(Location{}, errors_));
}

std::vector<Diagnostic> DiagnosticEngine::take() {
  std::vector<Diagnostic> out;
  out.swap(diagnostics_);
  return out;
}

}  // namespace setplay
