#include "atomic_write.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

namespace setplay::cli {

namespace fs = std::filesystem;

namespace {

std::string failure(const std::string& path, int error) {
  return fmt::format("cannot write `{}`: {}", path, std::strerror(error));
}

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

// The mode a new file would get: 0666 less the umask (which can only be read
// by setting it).
mode_t default_mode() {
  mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

// Makes the rename itself durable.
void sync_directory(const std::string& dir) {
  int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

std::optional<std::string> write_file_atomically(const std::string& path, std::string_view content) {
  std::error_code ec;
  fs::path target = path;
  if (fs::is_symlink(fs::symlink_status(target, ec))) {
    target = fs::canonical(target, ec);
    if (ec) return failure(path, ec.value());
  }
  const std::string dir = target.has_parent_path() ? target.parent_path().string() : std::string(".");

  struct stat old {};
  bool exists = ::stat(target.c_str(), &old) == 0;
  // Only a regular file can be replaced by a rename; a directory, a device
  // (`-o /dev/full`) or a FIFO is refused before anything is written.
  if (exists && S_ISDIR(old.st_mode)) return failure(path, EISDIR);
  if (exists && !S_ISREG(old.st_mode)) {
    return fmt::format("cannot write `{}`: not a regular file (`-o -` writes to standard output)", path);
  }
  mode_t mode = exists ? (old.st_mode & 07777) : default_mode();

  std::string pattern = (fs::path(dir) / ("." + target.filename().string() + ".setplaytool-XXXXXX")).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  int fd = ::mkstemp(name.data());
  if (fd < 0) return failure(path, errno);
  const std::string temp(name.data());

  auto fail = [&](int error) {
    ::close(fd);
    ::unlink(temp.c_str());
    return failure(path, error);
  };
  if (!write_all(fd, content)) return fail(errno);
  if (::fchmod(fd, mode) != 0) return fail(errno);
  if (exists) {
    // Keeps the owner where we may (as root); otherwise the file becomes ours.
    [[maybe_unused]] int ignored = ::fchown(fd, old.st_uid, old.st_gid);
  }
  if (::fsync(fd) != 0) return fail(errno);
  if (::close(fd) != 0) {
    int error = errno;
    ::unlink(temp.c_str());
    return failure(path, error);
  }
  if (::rename(temp.c_str(), target.c_str()) != 0) {
    int error = errno;
    ::unlink(temp.c_str());
    return failure(path, error);
  }
  sync_directory(dir);
  return std::nullopt;
}

}  // namespace setplay::cli
