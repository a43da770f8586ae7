// Reading the compact binary form of a playbook (docs/binary-format.md).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/diagnostics/engine.hpp"
#include "setplay/diagnostics/source.hpp"
#include "setplay/ir/ir.hpp"

namespace setplay {

// True when `bytes` starts with the binary magic `89 53 50 42`: the test
// read_file's format detection uses (no text file can start so, 0x89 is
// not valid UTF-8 at the start of a character).
bool is_binary_playbook(std::string_view bytes);

// Decodes the file `file` of `sources`. Every problem is an error with a
// byte-offset location (`file:0x1f`); a file with an error gives an empty
// playbook (nothing of a damaged binary is trusted). The IR has no source
// ranges and spells lists and references as the canonical writer does.
ir::Playbook read_binary(const SourceManager& sources, FileId file, DiagnosticEngine& diagnostics);

// Decodes like read_binary, handing each setplay to `handle` as soon as it
// is decoded, and returns the comments after the last. The setplays before
// a problem have been handed over by the time it is reported: a caller that
// must use nothing of a damaged file reads it once to check it, then again.
ir::Comments read_binary_each(const SourceManager& sources, FileId file, DiagnosticEngine& diagnostics,
                              const std::function<void(ir::Setplay&&)>& handle);

// One field of a binary file as the decoder read it, for `setplaytool dump`:
// bytes [begin, end), what the field is, its value. A heading (a setplay, a
// step, a section) has begin == end. `depth` is the nesting of headings.
struct BinaryField {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  unsigned depth = 0;
  std::string label;
  std::string value;
};

// Decodes like read_binary and lists every field up to the first error.
std::vector<BinaryField> annotate_binary(const SourceManager& sources, FileId file, DiagnosticEngine& diagnostics);

}  // namespace setplay
