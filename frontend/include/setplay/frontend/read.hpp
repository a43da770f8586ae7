// Reading Setplay sources into the IR.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "setplay/diagnostics/engine.hpp"
#include "setplay/diagnostics/source.hpp"
#include "setplay/ir/ir.hpp"

namespace setplay {

// Forms may nest at most this deep (a valid setplay needs about 15 levels).
// Deeper input is an error, never a stack overflow.
inline constexpr std::size_t kDefaultMaxDepth = 256;
// Larger files are refused: positions are 32-bit byte offsets.
inline constexpr std::size_t kMaxFileSize = std::size_t{1} << 31;

// The three syntaxes a playbook is read from: s-expressions, XML, and the
// binary encoding.
enum class InputFormat : std::uint8_t { sexpr, xml, binary };

// XML when the first byte that is not white space (after a UTF-8 byte order
// mark) is `<`; otherwise s-expressions.
InputFormat detect_format(std::string_view text);

struct ReadOptions {
  std::size_t max_depth = kDefaultMaxDepth;
  std::optional<InputFormat> format;  // forces the syntax instead of detecting it
  // Record the raw-text facts that only `--compat libsetplay` and
  // `--dialect libsetplay` use (ir::Setplay::spelling, SP1309-SP1317). A scan
  // of every setplay's text: 7% of `lint`'s time, so off unless asked for.
  bool libsetplay_spelling = false;
};

// Reads an s-expression playbook. Every error is reported to `diagnostics`;
// whatever could be read is returned, with broken parts marked `has_errors`.
ir::Playbook read_sexpr(const SourceManager& sources, FileId file, DiagnosticEngine& diagnostics,
                        const ReadOptions& options = {});

// Reads an XML playbook (docs/xml-format.md) into the same IR, with the same
// diagnostic kinds for the same mistakes. Positions have columns where the
// reader can tell (tags and attributes), lines elsewhere. A `<!DOCTYPE` is
// refused; nesting is limited to `options.max_depth` elements and at most 98
// (tinyxml2's own limit).
ir::Playbook read_xml(const SourceManager& sources, FileId file, DiagnosticEngine& diagnostics,
                      const ReadOptions& options = {});

// Reads a source in the syntax `options.format` names, else in the one
// detect_format finds. read_file and read_buffer go through here.
ir::Playbook read_source(const SourceManager& sources, FileId file, DiagnosticEngine& diagnostics,
                         const ReadOptions& options = {});

// Receives one setplay at a time; it may keep it by moving from it.
using SetplayHandler = std::function<void(ir::Setplay&&)>;

// Reads like read_source, but hands each setplay to `handle` as soon as it is
// read instead of collecting a playbook, so that checking a large file needs
// the memory of one setplay, not of all. The s-expression reader streams; the
// XML reader keeps tinyxml2's DOM of the whole file but builds and hands over
// one setplay at a time; the binary reader decodes the whole playbook first
// and hands the setplays over one by one, freeing each. Returns the comments
// after the last form.
ir::Comments read_source_each(const SourceManager& sources, FileId file, DiagnosticEngine& diagnostics,
                              const SetplayHandler& handle, const ReadOptions& options = {});

// Loads `path` ("-" is standard input) into `sources`. On failure reports
// SP0901 and returns nothing. This is the loader for every file the tool
// reads, playbooks and option files alike (`--regions`, the configuration):
// at most kMaxFileSize bytes are read, whatever the file's size said when it
// was opened or becomes while it is read (SP0903); a FIFO without a writer
// is refused instead of waited for; a directory is "Is a directory".
std::optional<FileId> load_file(const std::string& path, SourceManager& sources,
                                DiagnosticEngine& diagnostics);

// Loads and reads in one step: the entry point for teams embedding the library.
std::optional<ir::Playbook> read_file(const std::string& path, SourceManager& sources,
                                      DiagnosticEngine& diagnostics, const ReadOptions& options = {});

// Reads a buffer held in memory; `path` is only used in diagnostics.
ir::Playbook read_buffer(std::string_view text, std::string path, SourceManager& sources,
                         DiagnosticEngine& diagnostics, const ReadOptions& options = {});

}  // namespace setplay
