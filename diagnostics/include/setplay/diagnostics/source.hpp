// Source files and positions. Positions are byte offsets; line and column are
// computed only when a diagnostic is rendered.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

namespace setplay {

// A half-open byte range [begin, end) in one source file.
struct SourceRange {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;

  friend bool operator==(const SourceRange&, const SourceRange&) = default;
};

using FileId = std::uint32_t;
inline constexpr FileId kNoFile = 0xFFFFFFFFu;

// How precisely a reader can place a position: the s-expression reader knows
// columns, XML readers often know lines only, a binary reader knows byte offsets.
enum class Precision : std::uint8_t { column, line, byte_offset };

struct Location {
  FileId file = kNoFile;
  SourceRange range;
  Precision precision = Precision::column;
};

struct LineColumn {
  std::uint32_t line = 1;    // 1-based
  std::uint32_t column = 1;  // 1-based, in bytes
};

class SourceFile {
 public:
  SourceFile(std::string path, std::string text);

  const std::string& path() const { return path_; }
  std::string_view text() const { return text_; }

  LineColumn line_column(std::uint32_t offset) const;
  // The text of the 1-based line, without its line terminator.
  std::string_view line_text(std::uint32_t line) const;
  std::uint32_t line_start(std::uint32_t line) const;
  std::uint32_t line_count() const;

 private:
  void index_lines() const;

  std::string path_;
  std::string text_;
  mutable std::vector<std::uint32_t> line_starts_;  // built on first use
};

// Owns every file of a run, so that diagnostics can refer to them by id.
// A file never moves once added (a deque, not a vector): views into a short
// text stay valid while other files are added.
class SourceManager {
 public:
  FileId add(std::string path, std::string text);
  const SourceFile& file(FileId id) const { return files_.at(id); }
  std::size_t size() const { return files_.size(); }

 private:
  std::deque<SourceFile> files_;
};

}  // namespace setplay
