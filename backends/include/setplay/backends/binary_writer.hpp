// The compact binary form of a playbook for robots (docs/binary-format.md):
// a string table, one-byte tags, varints, presence bits instead of defaults.
// Decoding it gives an IR whose canonical text is byte-identical to the
// canonical text of the encoded IR.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "setplay/diagnostics/engine.hpp"
#include "setplay/ir/ir.hpp"

namespace setplay {

struct BinaryWriteOptions {
  // Drops `;` comments, `:comment` free text and setplay names (the decoder
  // names setplays `setplay0`, `setplay1`, ...).
  bool strip = false;
};

// The encoded file; nothing (with SP0409 reported) when the playbook exceeds
// a limit of the format: nesting deeper than 64, a negative id, jersey
// number or count. Never reads source ranges.
std::optional<std::string> write_binary(const ir::Playbook& playbook, DiagnosticEngine& diagnostics,
                                        const BinaryWriteOptions& options = {});

// write_binary for setplays handed over one at a time, in two passes, since
// the string table (most used first) comes before them: count() every
// setplay and count_trailing() the comments after the last, then write()
// the same setplays in the same order and finish(). The same bytes and
// diagnostics; only the encoded form is held.
class BinaryStreamWriter {
 public:
  explicit BinaryStreamWriter(DiagnosticEngine& diagnostics, const BinaryWriteOptions& options = {});
  ~BinaryStreamWriter();
  BinaryStreamWriter(const BinaryStreamWriter&) = delete;
  BinaryStreamWriter& operator=(const BinaryStreamWriter&) = delete;

  void count(const ir::Setplay& setplay);
  void count_trailing(const ir::Comments& trailing_comments);
  void write(const ir::Setplay& setplay);
  std::optional<std::string> finish(const ir::Comments& trailing_comments);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace setplay
