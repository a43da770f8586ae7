// A quick pass over the raw XML before tinyxml2 sees it. It refuses what must
// not reach tinyxml2 (a `<!DOCTYPE`, nesting deeper than the limit: tinyxml2
// recurses while parsing), reports what XML forbids but tinyxml2 lets through
// (bad bytes and characters, `--` in comments, unknown entities, repeated
// attributes, a second root element), and pinpoints tag mistakes with exact
// columns where tinyxml2 knows only lines. It also records where every tag
// and attribute is, so that the reader can give columns.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "setplay/diagnostics/engine.hpp"

namespace setplay::xml {

// tinyxml2 (9.0, as Debian ships it) refuses documents nested deeper: its
// TINYXML2_MAX_ELEMENT_DEPTH is compiled into the library.
inline constexpr std::size_t kTinyxml2MaxDepth = 98;
// tinyxml2 checks each new attribute against all earlier ones of its element:
// 50,000 attributes took 24 s. No setplay element has more than a dozen.
inline constexpr std::size_t kMaxAttributes = 64;
// From `<` to `>`; the longest legitimate one is a long name or number.
inline constexpr std::size_t kMaxTagLength = std::size_t{1} << 20;

struct AttributeSpan {
  std::string_view name;
  std::uint32_t name_begin = 0;
  std::uint32_t value_begin = 0;  // inside the quotes
  std::uint32_t value_end = 0;
};

// A start tag `<name ...>` or an empty-element tag `<name .../>`.
struct TagSpan {
  std::string_view name;
  std::uint32_t begin = 0;     // the `<`
  std::uint32_t name_end = 0;  // just after the name
  std::uint32_t close_begin = 0;  // the `</` of its end tag; 0 for `<name .../>`
  std::vector<AttributeSpan> attributes;
};

struct PrescanResult {
  bool ok = false;              // nothing reported: tinyxml2 may parse
  std::vector<TagSpan> tags;    // in document order, as tinyxml2 builds elements
};

// Reports every problem found (the structural ones stop the scan).
PrescanResult prescan(std::string_view text, FileId file, std::size_t max_depth, DiagnosticEngine& diagnostics);

}  // namespace setplay::xml
