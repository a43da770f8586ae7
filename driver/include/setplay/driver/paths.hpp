// PATH... as the verbs take it: files, directories and `-`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "setplay/diagnostics/engine.hpp"

namespace setplay::driver {

// PATH... -> files: a directory stands for every setplay file below it
// (`*.setplay`, `*.spb`, and `*.xml` whose root is in the setplay namespace;
// sorted; symlinked directories are not followed, so loops cannot happen), `-`
// for stdin. A file given or found twice (`lint a a`, `lint d/a d`, a symlink
// to a listed file) is listed once, by identity; an argument that repeats
// files an earlier one listed gets one note (SP0911), a symlink within one
// directory walk none. A directory with no setplay file gets a note (SP0910). Missing paths are
// reported (SP0901) and left out.
std::vector<std::string> expand_paths(const std::vector<std::string>& paths, DiagnosticEngine& diagnostics);

// The first of `files` (as expand_paths lists them) that is the existing file
// `output`, compared by identity (st_dev, st_ino), so that a link or another
// spelling of an input is one too; nothing when `output` is empty, `-` or
// does not exist.
std::optional<std::string> input_that_is(const std::string& output, const std::vector<std::string>& files);

}  // namespace setplay::driver
