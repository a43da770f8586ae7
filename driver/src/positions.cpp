#include "positions.hpp"

#include <algorithm>

#include "setplay/diagnostics/utf8.hpp"

namespace setplay::driver {

std::uint32_t utf16_length(std::string_view text) {
  std::uint32_t units = 0;
  for (std::size_t i = 0; i < text.size();) {
    Utf8Char c = decode_utf8(text, i);
    units += c.code >= 0x10000 ? 2 : 1;  // a supplementary character is a surrogate pair
    i += std::max<std::size_t>(c.length, 1);
  }
  return units;
}

LineColumn SpanFinder::position(FileId id, std::uint32_t offset) {
  const SourceFile& file = sources_.file(id);
  LineColumn lc = file.line_column(offset);
  if (unit_ == ColumnUnit::bytes) return lc;
  const std::uint32_t at = file.line_start(lc.line) + lc.column - 1;  // the offset, clamped to the text
  std::uint32_t from = file.line_start(lc.line);
  std::uint32_t units = 0;
  if (id == last_file_ && lc.line == last_line_ && at >= last_offset_) {
    from = last_offset_;
    units = last_units_;
  }
  units += utf16_length(file.text().substr(from, at - from));
  last_file_ = id, last_line_ = lc.line, last_offset_ = at, last_units_ = units;
  return {lc.line, units + 1};
}

TextSpan SpanFinder::operator()(const Location& at) {
  LineColumn b = position(at.file, at.range.begin);
  LineColumn e = position(at.file, std::max(at.range.end, at.range.begin));
  return {b.line, b.column, e.line, e.column};
}

}  // namespace setplay::driver
