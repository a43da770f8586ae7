// Replacing a file so that readers see the old or the new content, never a
// half-written one: write a temporary file in the same directory, fsync it,
// give it the old file's owner, mode and extended attributes (ACLs among
// them), rename it over the original. docs/hardening.md lists what is kept.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace setplay::cli {

struct WriteOptions {
  // A file with several hard links is refused unless this is set: the
  // rename gives the path a new inode, and the other names keep the old text.
  bool break_links = false;
};

// The --break-links option's help, shared by the verbs that write files.
inline constexpr const char* kBreakLinksHelp =
    "replace a file that has other hard links (they keep the old content) instead of refusing";

// Returns an error message ("cannot write `p`: <operation> failed: reason")
// on failure, in which case the original file is unchanged and no temporary
// file is left behind, even when SIGINT, SIGTERM or SIGHUP interrupts the
// write. What could not be kept (the owner, when not permitted; an extended
// attribute) is said as a warning on stderr, and so is a directory that
// could not be synced after the rename (the new file is in place then).
// A symbolic link is followed: its target is replaced, the link stays; a
// link to nothing is refused.
std::optional<std::string> write_file_atomically(const std::string& path, std::string_view content,
                                                 const WriteOptions& options = {});

// The same, for content made piece by piece (a verb that writes each setplay
// as it is read): the target's checks and the temporary file come with the
// first write(), the old file is replaced only by commit(). An error is kept,
// not thrown: later writes are dropped and commit() returns it, with the
// message and the clean-up write_file_atomically gives. Abandoning (or
// destroying without commit) removes the temporary file and leaves the target
// as it was.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::string path, WriteOptions options = {});
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void write(std::string_view piece);
  std::optional<std::string> commit();
  void abandon();

  static constexpr std::size_t kChunk = std::size_t{1} << 20;  // bytes gathered per write(2)

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace setplay::cli
