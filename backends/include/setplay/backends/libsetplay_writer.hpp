// `--dialect libsetplay`: s-expressions the original FC Portugal library
// loads, with the meaning setplaytool reads (docs/compat.md). The text is
// written by the s-expression writer with SexprWriteOptions::libsetplay; this
// is the check that comes first: what the library cannot express.
#pragma once

#include "setplay/diagnostics/engine.hpp"
#include "setplay/ir/ir.hpp"

namespace setplay {

// Reports, as errors with a fix-it or a note saying how, what the library
// cannot express in `sp` (no `:id`, `(clear)`, `(true)`, a role that prefixes
// another, `(ptVar)` in `:parameters`, `)` in `:comment`, a time that is not
// a whole number, a step id above 65535), and as a note the `;` comments the
// dialect drops. Returns false when there is an error.
bool check_libsetplay(const ir::Setplay& sp, FileId file, DiagnosticEngine& diagnostics);
bool check_libsetplay(const ir::Playbook& playbook, DiagnosticEngine& diagnostics);

}  // namespace setplay
