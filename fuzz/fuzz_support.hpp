// Shared by the fuzz targets (docs/fuzzing.md): the pipeline a user runs
// (`setplaytool lint`: read, check, render), and how a target reports a
// broken invariant. Diagnostics are expected output and are swallowed; only a
// crash, a sanitizer report or a failed invariant is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/diagnostics/engine.hpp"
#include "setplay/diagnostics/render.hpp"
#include "setplay/diagnostics/source.hpp"
#include "setplay/frontend/read.hpp"
#include "setplay/geometry/league.hpp"
#include "setplay/ir/ir.hpp"
#include "setplay/semantic/check.hpp"

namespace setplay::fuzz {

// The CLI's default `--max-errors`.
inline constexpr std::size_t kMaxErrors = 20;

// Prints what broke (and the input's text form, when it has one) and traps,
// so that libFuzzer saves the input and the replay tests fail.
[[noreturn]] inline void invariant_failed(std::string_view what, std::string_view detail = {}) {
  std::fprintf(stderr, "fuzz invariant violated: %.*s\n", static_cast<int>(what.size()), what.data());
  if (!detail.empty()) std::fprintf(stderr, "%.*s\n", static_cast<int>(detail.size()), detail.data());
  std::fflush(stderr);
  __builtin_trap();
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return size == 0 ? std::string_view() : std::string_view(reinterpret_cast<const char*>(data), size);
}

// Renders every diagnostic (the renderer windows lines, prints bad bytes as
// `?`, computes columns: all of it runs on hostile text).
inline void render_all(const DiagnosticEngine& diagnostics, const SourceManager& sources) {
  std::size_t total = 0;
  for (const Diagnostic& d : diagnostics.diagnostics()) total += render(d, sources).size();
  if (total == static_cast<std::size_t>(-1)) invariant_failed("impossible");  // keep the result used
}

// What `setplaytool lint` does with one file: read in the given syntax, check
// (with the opt-in compatibility checks and a league, so that every pass
// runs), the playbook-wide checks, then render.
inline ir::Playbook read_and_check(std::string_view bytes, InputFormat format, const char* path) {
  SourceManager sources;
  DiagnosticEngine diagnostics(kMaxErrors);
  FileId file = sources.add(path, std::string(bytes));
  ReadOptions options;
  options.format = format;
  ir::Playbook playbook = read_source(sources, file, diagnostics, options);
  if (!diagnostics.limit_reached()) {
    CheckOptions check_options;
    check_options.league = geometry::League::sim2d;
    check_options.compat_libsetplay = true;
    check(playbook, diagnostics, check_options);
    std::vector<SetplaySummary> summaries = summarize(playbook);
    check_playbook_set(summaries, diagnostics);
  }
  render_all(diagnostics, sources);
  return playbook;
}

}  // namespace setplay::fuzz
