// The one diagnostic value every phase reports.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/core.h>

#include "setplay/diagnostics/source.hpp"

namespace setplay {

enum class Severity : std::uint8_t { note, warning, error };

std::string_view name(Severity severity);  // "note", "warning", "error"

enum class DiagnosticKind : std::uint16_t {
#define SETPLAY_DIAGNOSTIC(name, code, severity, format) name,
#include "setplay/diagnostics/kinds.def"
#undef SETPLAY_DIAGNOSTIC
};

// Which phase reports a kind: the SETPLAY_DIAGNOSTIC_GROUP lines of the
// registry. Code asks for the group, never for a code prefix.
enum class DiagnosticGroup : std::uint8_t {
  reader,    // SP00xx-SP02xx: bytes, tokens, forms, values
  xml,       // SP03xx: XML syntax
  binary,    // SP04xx: the binary format
  driver,    // SP09xx: files, limits, the configuration
  semantic,  // SP10xx-SP11xx: the checks of a setplay that reads
  league,    // SP12xx: `--league`
  compat,    // SP13xx: `--compat libsetplay`
};

std::string_view name(DiagnosticGroup group);  // "reader", ..., "compat"

// The semantic passes' groups (docs/rules.md): they run only on a setplay
// that reads cleanly, and `--disable`/`--enable` select among them.
constexpr bool is_check(DiagnosticGroup group) {
  return group == DiagnosticGroup::semantic || group == DiagnosticGroup::league || group == DiagnosticGroup::compat;
}

struct DiagnosticInfo {
  std::string_view name;
  std::string_view code;  // "SP0101"
  Severity default_severity;
  std::string_view format;
  DiagnosticGroup group;
};

const DiagnosticInfo& info(DiagnosticKind kind);
// All kinds, in registry order (for docs and tests).
const std::vector<DiagnosticKind>& all_diagnostic_kinds();

// A related place, e.g. "`step` opened here".
struct Note {
  Location location;
  std::string message;
};

// A suggested edit: replace `location.range` with `replacement` (empty range = insert).
struct FixIt {
  Location location;
  std::string replacement;
};

struct Diagnostic {
  DiagnosticKind kind{};
  Severity severity = Severity::error;
  Location location;
  std::string message;
  std::vector<Note> notes;
  std::vector<FixIt> fixits;

  std::string_view code() const { return info(kind).code; }

  Diagnostic& note(Location at, std::string text) {
    notes.push_back({at, std::move(text)});
    return *this;
  }
  Diagnostic& fix(Location at, std::string replacement) {
    fixits.push_back({at, std::move(replacement)});
    return *this;
  }
};

// One factory per registry entry, e.g. `diag::unknown_keyword(at, key, form)`.
// The format string comes from the registry and is checked at compile time.
namespace diag {
#define SETPLAY_DIAGNOSTIC(Name, Code, Sev, Format)                             \
  template <typename... Args>                                                    \
  Diagnostic Name(Location at, Args&&... args) {                                 \
    return Diagnostic{DiagnosticKind::Name, Severity::Sev, at,                   \
                      fmt::format(Format, std::forward<Args>(args)...), {}, {}}; \
  }
#include "setplay/diagnostics/kinds.def"
#undef SETPLAY_DIAGNOSTIC
}  // namespace diag

}  // namespace setplay
