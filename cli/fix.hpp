// `lint --fix`: which fix-its are safe to apply without asking, and the text
// of a file with them applied.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/diagnostics/diagnostic.hpp"
#include "setplay/diagnostics/source.hpp"

namespace setplay::cli {

// One fix-it of a diagnostic. A diagnostic may offer several (a misspelt XML
// element is renamed in its start and end tags); they are applied together.
struct FixEdit {
  SourceRange range;
  const Diagnostic* diagnostic;  // whose fix-it this is
  std::size_t fixit = 0;         // which of its fix-its
  const std::string& replacement() const { return diagnostic->fixits[fixit].replacement; }
};

struct FileFix {
  FileId file = kNoFile;
  std::vector<FixEdit> edits;                   // in file order, none overlapping another
  std::vector<const Diagnostic*> ambiguous;  // fix-its that edit the same bytes as another
};

// A diagnostic's fix-its are candidates when each edits the diagnostic's own
// file, a text file that is not standard input, and no other fix-it touches
// the same bytes (two that overlap, or two insertions at one place, are both
// left out as ambiguous: no order between them is right). A diagnostic with
// one such clash is left out whole: its fix-its are applied all or none.
std::vector<FileFix> plan_fixes(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources);

std::string apply_edits(std::string_view text, const std::vector<FixEdit>& edits);

// Whether the fixed text (diagnostics `after`) reads back cleanly compared
// with the original (`before`): no reader diagnostic (SP00xx-SP09xx) is
// reported more often than before, and fewer are reported in all. A text that
// read cleanly before must not gain any semantic finding either, and must
// lose one; a text that did not may gain semantic findings, since its checks
// could not run before.
bool fix_improves(const std::vector<Diagnostic>& before, const std::vector<Diagnostic>& after);

// The diagnostics of a text, as `lint` finds them in the file at `path` alone.
using Relint = std::function<std::vector<Diagnostic>(const std::string& path, std::string_view text)>;

// The edits of `fix` that read back cleanly: all of them when they do
// together; otherwise each diagnostic's edits are tried in turn on top of
// those kept so far (at most kMaxSingleTries, each a re-read of the file), so
// that one bad fix-it does not hold back the others.
inline constexpr std::size_t kMaxSingleTries = 64;
std::vector<FixEdit> safe_edits(const FileFix& fix, const SourceManager& sources, const Relint& relint);

// `lint --fix`: applies the safe edits of every file (atomically, as `fmt -i`),
// or with `diff_only` prints them as a unified diff on stdout, and says on
// stderr of each fix-it whether it was applied. Returns how many files were
// (or would be) changed; a file that cannot be written sets `write_failed`.
std::size_t apply_fixes(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources,
                        const Relint& relint, bool diff_only, bool& write_failed);

// "replace `reciever` with `receiver`", "insert `)`", "remove `)`".
std::string describe_fix(const FixIt& fix, const SourceManager& sources);

}  // namespace setplay::cli
