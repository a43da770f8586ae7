// A quick pass over the raw XML before tinyxml2 sees it. It refuses what must
// not reach tinyxml2 (a `<!DOCTYPE`, nesting deeper than the limit: tinyxml2
// recurses while parsing), reports what XML forbids but tinyxml2 lets through
// (bad bytes and characters, `--` in comments, unknown entities, repeated
// attributes, a second root element), and pinpoints tag mistakes with exact
// columns where tinyxml2 knows only lines. It also records where every tag
// and attribute is, so that the reader can give columns, or only the
// document's outline, so that the reader can parse one child of the root at a
// time and ask for the tags of each (prescan_tags) when it gets there.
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

// Where the root element and its children are, as byte offsets.
struct Outline {
  // The root holds nothing but elements, comments and white space, so that
  // cutting it after each child loses nothing the reader looks at.
  bool sliceable = true;
  TagSpan root;                   // its start tag (close_begin not set)
  std::uint32_t root_end = 0;     // after the `>` of its start tag
  std::uint32_t content_end = 0;  // the `</` of its end tag; root_end for `<playbook/>`
  std::uint32_t after_root = 0;   // after the `>` of its end tag
  std::vector<std::uint32_t> cuts;  // after the `>` that ends each child of the root
};

enum class Record { tags, outline };

struct PrescanResult {
  bool ok = false;              // nothing reported: tinyxml2 may parse
  std::vector<TagSpan> tags;    // Record::tags: in document order, as tinyxml2 builds elements
  Outline outline;              // Record::outline
};

// Reports every problem found (the structural ones stop the scan).
PrescanResult prescan(std::string_view text, FileId file, std::size_t max_depth, DiagnosticEngine& diagnostics,
                      Record record = Record::tags);

// The tags of [begin, end) of `text`, a run of the root's content from one of
// an outline's cuts (or root_end) to the next, after prescan(Record::outline)
// found nothing: where they are, without checking anything again.
PrescanResult prescan_tags(std::string_view text, std::size_t begin, std::size_t end);

}  // namespace setplay::xml
