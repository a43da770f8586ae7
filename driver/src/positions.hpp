// Where a diagnostic points, in the unit a consumer counts columns in: the
// JSON schema counts bytes, SARIF (columnKind utf16CodeUnits) and GitHub's
// annotations count UTF-16 code units, as editors written in JavaScript do.
#pragma once

#include <cstdint>
#include <string_view>

#include "setplay/diagnostics/source.hpp"

namespace setplay::driver {

enum class ColumnUnit { bytes, utf16 };

// 1-based; the end column is exclusive.
struct TextSpan {
  std::uint32_t line = 1, column = 1, end_line = 1, end_column = 1;
};

// Counting UTF-16 units from the start of the line for every diagnostic would
// be quadratic on a 100 MB one-line file with many findings; diagnostics come
// in reading order, so the count goes on from the previous position.
class SpanFinder {
 public:
  SpanFinder(const SourceManager& sources, ColumnUnit unit) : sources_(sources), unit_(unit) {}
  TextSpan operator()(const Location& at);

 private:
  LineColumn position(FileId file, std::uint32_t offset);

  const SourceManager& sources_;
  ColumnUnit unit_;
  FileId last_file_ = kNoFile;
  std::uint32_t last_offset_ = 0, last_line_ = 0, last_units_ = 0;  // units before last_offset_ in its line
};

// UTF-16 code units of UTF-8 text; an invalid byte counts as one unit, as
// the U+FFFD a decoder puts in its place.
std::uint32_t utf16_length(std::string_view text);

}  // namespace setplay::driver
