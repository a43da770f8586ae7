// The canonical s-expression form of a playbook (`setplaytool fmt`). The
// layout is documented in docs/formatting.md; reading the output back gives
// the same IR, so formatting twice changes nothing.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "setplay/ir/ir.hpp"

namespace setplay {

struct SexprWriteOptions {
  std::size_t line_width = 100;  // a form that fits stays on one line
  // `--dialect libsetplay`: text the original library loads (docs/compat.md):
  // no `;` comments, every list as `(list ...)`, the library's key order.
  // Check what it cannot express first (libsetplay_writer.hpp).
  bool libsetplay = false;
};

// Never fails and never reads source ranges (XML input has line-only ranges).
std::string write_sexpr(const ir::Playbook& playbook, const SexprWriteOptions& options = {});

// write_sexpr one setplay at a time, for a reader that hands them over one by
// one (read_source_each): the same text, without holding the playbook.
class SexprStreamWriter {
 public:
  explicit SexprStreamWriter(const SexprWriteOptions& options = {});
  ~SexprStreamWriter();
  SexprStreamWriter(const SexprStreamWriter&) = delete;
  SexprStreamWriter& operator=(const SexprStreamWriter&) = delete;

  void setplay(const ir::Setplay& setplay);
  // The text made since the last call, handed over (a caller that writes as
  // it goes); finish() then returns only the rest.
  std::string take_text();
  // Adds the comments after the last setplay and returns the text.
  std::string finish(const ir::Comments& trailing_comments);

 private:
  struct Impl;  // the layout, in sexpr_writer.cpp
  std::unique_ptr<Impl> impl_;
};

}  // namespace setplay
