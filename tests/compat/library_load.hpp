// The original library's parser (compiled from ../shared/tools/libsetplay-oracle,
// never copied) called in this process, as its SetplayManager reads a file.
// Shared by the mutation campaign and the in-process differential check.
#pragma once

#include <string>
#include <vector>

namespace setplay::compat {

struct LibraryResult {
  bool loads = false;               // as the standalone oracle's exit 0: a file of no setplay loads
  std::vector<std::string> writes;  // the library's write() of each setplay, in order
  std::string failure;              // the class of the first failure; empty when it loads
};

// Lines joined with no separator, tabs as spaces, setplays parsed until none
// is left, ids unique, no remainder, no invertible setplay with id 0 (the
// library's assert): what the oracle's main.cpp reports as loading.
LibraryResult library_load(const std::string& text);

// Whether two lists of write() outputs say the same, where the library prints
// a negative zero as `-0` and setplaytool reads `-0` as the number 0 (both
// are zero to every comparison the library makes).
bool same_writes(const std::vector<std::string>& a, const std::vector<std::string>& b);

}  // namespace setplay::compat
