#include "atomic_write.hpp"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <grp.h>
#include <pwd.h>
#include <sys/stat.h>
#include <sys/xattr.h>
#include <unistd.h>

#include <fmt/format.h>

#include "interrupt_cleanup.hpp"

namespace setplay::cli {

namespace fs = std::filesystem;

namespace {

std::string failure(const std::string& path, std::string_view operation, int error) {
  return fmt::format("cannot write `{}`: {} failed: {}", path, operation, std::strerror(error));
}

void warn(const std::string& message) { std::cerr << "setplaytool: warning: " << message << '\n'; }

bool write_all(int fd, std::string_view content) {
  while (!content.empty()) {
    ssize_t n = ::write(fd, content.data(), content.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    content.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

// `.NAME.setplaytool-XXXXXX`, with NAME cut (at a UTF-8 character boundary)
// so that the whole stays within the directory's NAME_MAX: a target whose
// name is 236-255 bytes long can still be replaced.
std::string temp_name(const std::string& dir, const std::string& name, unsigned attempt) {
  long name_max = ::pathconf(dir.c_str(), _PC_NAME_MAX);
  std::size_t limit = name_max > 0 ? static_cast<std::size_t>(name_max) : 255;
  static constexpr std::string_view kSuffix = ".setplaytool-";
  constexpr std::size_t kRandom = 6;
  std::size_t room = limit > kSuffix.size() + kRandom + 1 ? limit - kSuffix.size() - kRandom - 1 : 0;
  std::string stem = name.substr(0, std::min(room, name.size()));
  while (stem.size() < name.size() && !stem.empty() && (static_cast<unsigned char>(name[stem.size()]) & 0xC0) == 0x80) {
    stem.pop_back();
  }
  static constexpr char kAlphabet[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  timespec now{};
  ::clock_gettime(CLOCK_REALTIME, &now);
  auto seed = static_cast<unsigned long long>(now.tv_nsec) ^ (static_cast<unsigned long long>(::getpid()) << 20) ^
              (static_cast<unsigned long long>(attempt) * 0x9E3779B97F4A7C15ull);
  std::string random;
  for (std::size_t i = 0; i < kRandom; ++i) {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    random += kAlphabet[(seed >> 33) % (sizeof kAlphabet - 1)];
  }
  return (fs::path(dir) / ("." + stem + std::string(kSuffix) + random)).string();
}

std::string user_name(uid_t uid) {
  if (const passwd* pw = ::getpwuid(uid)) return fmt::format("{} ({})", uid, pw->pw_name);
  return fmt::format("{}", uid);
}

// Owner first, mode second: chown clears the setuid and setgid bits, so a
// mode given before it would lose them. Where the owner cannot be kept (only
// root can give a file away) the group is still tried, and the loss is said.
void copy_owner_and_mode(int fd, const std::string& path, const struct stat& old) {
  if (::fchown(fd, old.st_uid, old.st_gid) != 0) {
    [[maybe_unused]] int ignored = ::fchown(fd, static_cast<uid_t>(-1), old.st_gid);
  }
  if (::fchmod(fd, old.st_mode & 07777) != 0) {
    // said below, where the modes are compared
  }
  struct stat now {};
  if (::fstat(fd, &now) != 0) return;
  if (now.st_uid != old.st_uid) {
    warn(fmt::format("`{}` was owned by user {} and is now owned by user {}: only root can keep another user's "
                     "file theirs",
                     path, user_name(old.st_uid), user_name(now.st_uid)));
  } else if (now.st_gid != old.st_gid) {
    warn(fmt::format("`{}` had group {} and now has group {}: you are not a member of the old group", path,
                     old.st_gid, now.st_gid));
  }
  if ((now.st_mode & 07777) != (old.st_mode & 07777)) {
    warn(fmt::format("`{}` had mode {:04o} and now has {:04o}", path, old.st_mode & 07777, now.st_mode & 07777));
  }
}

// Extended attributes, POSIX ACLs (`system.posix_acl_access`) among them.
void copy_xattrs(int fd, const std::string& from, const std::string& path) {
  ssize_t size = ::listxattr(from.c_str(), nullptr, 0);
  if (size <= 0) return;
  std::vector<char> names(static_cast<std::size_t>(size));
  size = ::listxattr(from.c_str(), names.data(), names.size());
  if (size <= 0) return;
  for (const char* name = names.data(); name < names.data() + size; name += std::strlen(name) + 1) {
    ssize_t length = ::getxattr(from.c_str(), name, nullptr, 0);
    if (length < 0) continue;
    std::vector<char> value(static_cast<std::size_t>(length));
    length = ::getxattr(from.c_str(), name, value.data(), value.size());
    if (length < 0) continue;
    if (::fsetxattr(fd, name, value.data(), static_cast<std::size_t>(length), 0) != 0) {
      warn(fmt::format("`{}`: the extended attribute `{}` could not be kept: {}", path, name, std::strerror(errno)));
    }
  }
}

// Makes the rename itself durable. The new file is in place by then, so a
// failure here is a warning, not an error: only a crash could still lose it.
void sync_directory(const std::string& dir, const std::string& path) {
  int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    warn(fmt::format("`{}` was written, but its directory could not be opened to sync the rename (open failed: {}); "
                     "a crash now could undo it",
                     path, std::strerror(errno)));
    return;
  }
  if (::fsync(fd) != 0) {
    warn(fmt::format("`{}` was written, but fsync of its directory failed: {}; a crash now could undo it", path,
                     std::strerror(errno)));
  }
  ::close(fd);
}

}  // namespace

struct AtomicFileWriter::State {
  std::string path;  // as given, for messages
  WriteOptions options;
  fs::path target;
  std::string dir;
  struct stat old {};
  bool exists = false;
  int fd = -1;
  std::string temp;
  std::optional<TempFileGuard> guard;
  bool opened = false;
  std::optional<std::string> error;
  std::string buffer;
  bool done = false;  // committed or abandoned
  bool committed_or_abandoned() const { return done; }

  // The checks on the target and the temporary file beside it; done at the
  // first write, so that what is said (and when) is as for a whole write.
  void open() {
    opened = true;
    std::error_code ec;
    target = path;
    if (fs::is_symlink(fs::symlink_status(target, ec))) {
      fs::path resolved = fs::canonical(target, ec);
      if (ec) {
        std::error_code link_ec;
        fs::path to = fs::read_symlink(target, link_ec);
        if (ec.value() == ENOENT) {
          error = fmt::format("cannot write `{}`: it is a symbolic link to `{}`, which does not exist (a dangling link "
                              "is not written through)",
                              path, to.string());
          return;
        }
        error = fmt::format("cannot write `{}`: it is a symbolic link to `{}`, which cannot be resolved: {}", path,
                            to.string(), ec.message());
        return;
      }
      target = resolved;
    }
    dir = target.has_parent_path() ? target.parent_path().string() : std::string(".");

    exists = ::stat(target.c_str(), &old) == 0;
    // Only a regular file can be replaced by a rename; a directory, a device
    // (`-o /dev/full`) or a FIFO is refused before anything is written.
    if (exists && S_ISDIR(old.st_mode)) {
      error = fmt::format("cannot write `{}`: {}", path, std::strerror(EISDIR));
      return;
    }
    if (exists && !S_ISREG(old.st_mode)) {
      error = fmt::format("cannot write `{}`: not a regular file (`-o -` writes to standard output)", path);
      return;
    }
    if (exists && old.st_nlink > 1 && !options.break_links) {
      error = fmt::format("cannot write `{}`: it has {} hard links, and replacing it would leave the other names with "
                          "the old content; `--break-links` (fmt, convert, encode) replaces it anyway",
                          path, old.st_nlink);
      return;
    }

    // O_EXCL under a fresh name, rather than mkstemp: the name's length is ours
    // to bound, and every file operation is one plain call (the fault-injection
    // test fails each of them in turn, see tests/faults/).
    // SIGINT, SIGTERM and SIGHUP wait while the file is created and
    // registered for removal, so that none falls between the two.
    sigset_t stop, before;
    sigemptyset(&stop);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&stop, sig);
    pthread_sigmask(SIG_BLOCK, &stop, &before);
    int failed = 0;
    for (unsigned attempt = 0; fd < 0 && attempt < 100; ++attempt) {
      temp = temp_name(dir, target.filename().string(), attempt);
      // A new file gets 0666 less the umask (and the directory's default
      // ACL); a replacement starts private and gets the old file's mode below.
      fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, exists ? 0600 : 0666);
      failed = fd < 0 ? errno : 0;
      if (fd < 0 && failed != EEXIST) break;
    }
    if (fd >= 0) guard.emplace(temp);
    pthread_sigmask(SIG_SETMASK, &before, nullptr);
    if (fd < 0) error = failure(path, "open of a temporary file", failed);
  }

  // Closes and removes the temporary file; the target is untouched.
  void fail(std::string_view operation, int code) {
    abandon();
    error = failure(path, operation, code);
  }

  void abandon() {
    if (fd >= 0) ::close(fd);
    fd = -1;
    if (!temp.empty()) ::unlink(temp.c_str());
    temp.clear();
    guard.reset();
    buffer.clear();
    buffer.shrink_to_fit();
  }

  void put(std::string_view piece) {
    if (!opened) open();
    if (error) return;
    if (!write_all(fd, piece)) fail("write", errno);
  }

  void flush() {
    if (buffer.empty()) return;
    put(buffer);
    buffer.clear();
  }
};

AtomicFileWriter::AtomicFileWriter(std::string path, WriteOptions options) : state_(std::make_unique<State>()) {
  state_->path = std::move(path);
  state_->options = options;
}

AtomicFileWriter::~AtomicFileWriter() { abandon(); }

void AtomicFileWriter::write(std::string_view piece) {
  State& s = *state_;
  if (s.error || s.committed_or_abandoned()) return;
  // Pieces are gathered into writes of about kChunk bytes: a setplay at a
  // time would be a system call for every few kilobytes.
  if (s.buffer.empty() && piece.size() >= kChunk) {
    s.put(piece);
    return;
  }
  s.buffer += piece;
  if (s.buffer.size() >= kChunk) s.flush();
}

std::optional<std::string> AtomicFileWriter::commit() {
  State& s = *state_;
  if (s.committed_or_abandoned()) return s.error;
  s.done = true;
  if (!s.opened) s.open();
  s.flush();
  if (s.error) return s.error;
  if (s.exists) {
    copy_owner_and_mode(s.fd, s.path, s.old);
    copy_xattrs(s.fd, s.target.string(), s.path);
  }
  if (::fsync(s.fd) != 0) {
    s.fail("fsync", errno);
    return s.error;
  }
  int closed = ::close(s.fd);
  s.fd = -1;
  if (closed != 0) {
    s.fail("close", errno);
    return s.error;
  }
  if (::rename(s.temp.c_str(), s.target.c_str()) != 0) {
    s.fail("rename over it", errno);
    return s.error;
  }
  s.temp.clear();  // it is the target now
  s.guard.reset();
  sync_directory(s.dir, s.path);
  return std::nullopt;
}

void AtomicFileWriter::abandon() {
  State& s = *state_;
  if (s.committed_or_abandoned()) return;
  s.done = true;
  s.abandon();
}

std::optional<std::string> write_file_atomically(const std::string& path, std::string_view content,
                                                 const WriteOptions& options) {
  AtomicFileWriter out(path, options);
  out.write(content);
  return out.commit();
}

}  // namespace setplay::cli
