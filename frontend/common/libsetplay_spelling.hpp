// What the original library's reader (tools/libsetplay-oracle) misreads in
// the text of an s-expression setplay, where the IR alone cannot tell: the
// library joins the lines of a file with no separator, reads `:version` up to
// the next blank, leaves a `)` unread after a blank in `rec`/`triang`, and
// takes only digits where it wants an unsigned integer. Each finding becomes a
// SpellingNote for `--compat libsetplay` (semantic/src/pass_compat.cpp).
#pragma once

#include <string_view>

#include "setplay/ir/ir.hpp"

namespace setplay::lexical {

// Appends the notes for `sp`, whose ranges index `text`.
void note_libsetplay_spelling(std::string_view text, ir::Setplay& sp);

}  // namespace setplay::lexical
