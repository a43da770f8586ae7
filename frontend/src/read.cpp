#include "setplay/frontend/read.hpp"

#include "setplay/frontend/read_binary.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <iterator>
#include <memory>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "../common/libsetplay_spelling.hpp"
#include "../sexpr/parser.hpp"
#include "../xml/reader.hpp"

namespace setplay {

ir::Playbook read_sexpr(const SourceManager& sources, FileId file, DiagnosticEngine& diagnostics,
                        const ReadOptions& options) {
  sexpr::Parser parser(sources.file(file).text(), file, diagnostics, options);
  ir::Playbook book = parser.playbook();
  if (options.libsetplay_spelling) {
    for (ir::Setplay& sp : book.setplays) lexical::note_libsetplay_spelling(sources.file(file).text(), sp);
  }
  return book;
}

InputFormat detect_format(std::string_view text) {
  if (is_binary_playbook(text)) return InputFormat::binary;  // by its magic
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  std::size_t first = text.find_first_not_of(" \t\r\n");
  return first != std::string_view::npos && text[first] == '<' ? InputFormat::xml : InputFormat::sexpr;
}

namespace {
// UTF-16 and UTF-32, by their byte order mark or, without one, by the NUL
// bytes an ASCII start has in them. Refused with the encoding's name instead
// of "invalid UTF-8 byte 0xFF" or "NUL byte".
bool refuse_other_encoding(const SourceManager& sources, FileId file, DiagnosticEngine& diagnostics) {
  std::string_view t = sources.file(file).text();
  auto at = [&](std::size_t i) { return i < t.size() ? static_cast<unsigned char>(t[i]) : 0x100u; };
  const char* name = nullptr;
  std::uint32_t length = 2;
  if (t.starts_with(std::string_view("\xFF\xFE\0\0", 4))) {
    name = "UTF-32LE", length = 4;
  } else if (t.starts_with(std::string_view("\0\0\xFE\xFF", 4))) {
    name = "UTF-32BE", length = 4;
  } else if (t.starts_with("\xFF\xFE")) {
    name = "UTF-16LE";
  } else if (t.starts_with("\xFE\xFF")) {
    name = "UTF-16BE";
  } else if (t.size() >= 4 && at(0) != 0 && at(0) < 0x80 && at(1) == 0 && at(2) == 0 && at(3) == 0) {
    name = "UTF-32LE", length = 4;
  } else if (t.size() >= 4 && at(0) == 0 && at(1) == 0 && at(2) == 0 && at(3) != 0 && at(3) < 0x80) {
    name = "UTF-32BE", length = 4;
  } else if (t.size() >= 4 && at(0) != 0 && at(0) < 0x80 && at(1) == 0 && at(2) != 0 && at(2) < 0x80 && at(3) == 0) {
    name = "UTF-16LE";
  } else if (t.size() >= 4 && at(0) == 0 && at(1) != 0 && at(1) < 0x80 && at(2) == 0 && at(3) != 0 && at(3) < 0x80) {
    name = "UTF-16BE";
  }
  if (name == nullptr) return false;
  diagnostics.report(diag::unsupported_encoding(Location{file, {0, length}, Precision::column}, name, name));
  return true;
}
}  // namespace

ir::Playbook read_source(const SourceManager& sources, FileId file, DiagnosticEngine& diagnostics,
                         const ReadOptions& options) {
  if (!is_binary_playbook(sources.file(file).text()) && refuse_other_encoding(sources, file, diagnostics)) {
    return ir::Playbook{};
  }
  InputFormat format = options.format.value_or(detect_format(sources.file(file).text()));
  if (format == InputFormat::xml) return read_xml(sources, file, diagnostics, options);
  if (format == InputFormat::binary) return read_binary(sources, file, diagnostics);
  return read_sexpr(sources, file, diagnostics, options);
}

ir::Comments read_source_each(const SourceManager& sources, FileId file, DiagnosticEngine& diagnostics,
                              const SetplayHandler& handle, const ReadOptions& options) {
  if (!is_binary_playbook(sources.file(file).text()) && refuse_other_encoding(sources, file, diagnostics)) return {};
  InputFormat format = options.format.value_or(detect_format(sources.file(file).text()));
  if (format == InputFormat::sexpr) {
    sexpr::Parser parser(sources.file(file).text(), file, diagnostics, options);
    return parser.each_setplay([&](ir::Setplay&& sp) {
      if (options.libsetplay_spelling) lexical::note_libsetplay_spelling(sources.file(file).text(), sp);
      handle(std::move(sp));
    });
  }
  if (format == InputFormat::xml) return xml::read_xml_each(sources, file, diagnostics, handle, options);
  ir::Playbook book = read_binary(sources, file, diagnostics);
  for (ir::Setplay& sp : book.setplays) {
    handle(std::move(sp));
    sp = ir::Setplay{};  // frees what the handler left behind
  }
  return std::move(book.trailing_comments);
}

namespace {
enum class Slurped { all, too_large, read_error };

// Reads the rest of a stream, up to kMaxFileSize bytes; read_error leaves
// errno set. Past the limit one byte is read to know that more follows, but
// not kept: appending it would double the string from 2 to 4 GiB (an
// endless stream such as /dev/zero would need that much to be refused).
// The string grows by doubling, but never past the limit: appending to a
// string lets libstdc++ double its capacity, so a file that grows while it
// is read (its first 1.7 GB given by st_size) took 3.4 GB for its last byte.
// A fresh string's reserve is exact; the old one is freed after the copy.
void grow(std::string& out, std::size_t more) {
  if (out.size() + more <= out.capacity()) return;
  std::size_t capacity = std::min(kMaxFileSize, std::max({out.size() + more, 2 * out.capacity(), std::size_t{1} << 16}));
  std::string bigger;
  bigger.reserve(capacity);
  bigger.append(out);
  out.swap(bigger);
}

Slurped slurp(std::FILE* in, std::string& out) {
  char buffer[1 << 16];
  while (out.size() < kMaxFileSize) {
    const std::size_t n = std::fread(buffer, 1, std::min(sizeof buffer, kMaxFileSize - out.size()), in);
    if (n == 0) return std::ferror(in) == 0 ? Slurped::all : Slurped::read_error;
    grow(out, n);
    out.append(buffer, n);
  }
  char more = 0;
  if (std::fread(&more, 1, 1, in) == 1) return Slurped::too_large;
  return std::ferror(in) == 0 ? Slurped::all : Slurped::read_error;
}
}  // namespace

std::optional<FileId> load_file(const std::string& path, SourceManager& sources, DiagnosticEngine& diagnostics) {
  const std::string shown = path == "-" ? "<stdin>" : path;
  auto cannot_read = [&](const char* why) {
    diagnostics.report(diag::cannot_read(Location{}, shown, why));
    return std::nullopt;
  };
  std::string text;
  Slurped slurped = Slurped::all;
  if (path == "-") {
    slurped = slurp(stdin, text);
    if (slurped == Slurped::read_error) return cannot_read(std::strerror(errno));
  } else {
    // O_NONBLOCK: a plain open of a FIFO waits for a writer, forever if none
    // comes. Reads block again once the file is open (see below).
    int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return cannot_read(std::strerror(errno));
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(::fdopen(fd, "rb"), &std::fclose);
    if (!in) {
      int error = errno;
      ::close(fd);
      return cannot_read(std::strerror(error));
    }
    // Refuse an oversized regular file before reading a byte of it.
    struct stat info {};
    if (fstat(fd, &info) == 0 && S_ISREG(info.st_mode) &&
        static_cast<std::uintmax_t>(info.st_size) > kMaxFileSize) {
      diagnostics.report(diag::file_too_large(Location{}, path, kMaxFileSize));
      return std::nullopt;
    }
    if (S_ISFIFO(info.st_mode)) {
      // With no writer connected, a FIFO reads as end-of-file at once; with one
      // that has not written yet, as EAGAIN. The first is refused: an empty
      // playbook would pass for a clean one.
      char first = 0;
      ssize_t n = ::read(fd, &first, 1);
      if (n == 0) return cannot_read("it is a FIFO that no process is writing to");
      if (n == 1) text.push_back(first);
    }
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    // Reading a regular file into a string of its size saves the copies of
    // growing it 64 KiB at a time; slurp still reads whatever follows.
    if (S_ISREG(info.st_mode) && info.st_size > 0) {
      text.resize(static_cast<std::size_t>(info.st_size));
      text.resize(std::fread(text.data(), 1, text.size(), in.get()));
    }
    slurped = slurp(in.get(), text);
    // EISDIR arrives here: fopen succeeds on a directory, fread fails.
    if (slurped == Slurped::read_error) return cannot_read(std::strerror(errno));
  }
  if (slurped == Slurped::too_large) {
    diagnostics.report(diag::file_too_large(Location{}, shown, kMaxFileSize));
    return std::nullopt;
  }
  return sources.add(shown, std::move(text));
}

std::optional<ir::Playbook> read_file(const std::string& path, SourceManager& sources,
                                      DiagnosticEngine& diagnostics, const ReadOptions& options) {
  auto file = load_file(path, sources, diagnostics);
  if (!file) return std::nullopt;
  return read_source(sources, *file, diagnostics, options);
}

ir::Playbook read_buffer(std::string_view text, std::string path, SourceManager& sources,
                         DiagnosticEngine& diagnostics, const ReadOptions& options) {
  FileId file = sources.add(std::move(path), std::string(text));
  return read_source(sources, file, diagnostics, options);
}

}  // namespace setplay
