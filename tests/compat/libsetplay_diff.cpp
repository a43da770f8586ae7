// libsetplay_diff: the mutation campaign of issue 17 (docs/compat.md). Mutated
// playbooks go through the original library's parser (compiled from
// ../shared/tools/libsetplay-oracle/src, never copied) and through
// setplaytool's reader and checks, in one process; every input where the two
// disagree is classified and the first few of each class are written out.
//
//   libsetplay_diff --inputs N [--seed S] [--generated G] [--out DIR] [FILE...]
//
// The seeds are FILEs and G generated playbooks (tests/support), each in the
// canonical form and, where it can be written, `--dialect libsetplay`. Input i
// is a function of (S, i) alone, so a crash is found again by its number. The
// inputs run in child processes of a few thousand each (the library leaks,
// and may crash); a crashed child's input is kept and the run goes on after it.
//
// Disagreements (the same three kinds as tests/compat/oracle_diff.py):
//   1  the library loads it, setplaytool reports an error
//   2  setplaytool reports no error and no SP13xx with --compat, the library fails
//   3  the library loads it, and `--dialect libsetplay` cannot write it, or
//      writes text the library does not load or reads with another write()
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "ir_generator.hpp"
#include "lib.h"  // the oracle's library header, from ../shared
#include "setplay/backends/libsetplay_writer.hpp"
#include "setplay/backends/sexpr_writer.hpp"
#include "setplay/frontend/read.hpp"
#include "setplay/semantic/check.hpp"

namespace {

// ---------------------------------------------------------------- the library

struct LibraryResult {
  bool loads = false;
  std::vector<std::string> writes;
  std::string failure;  // the class of the first failure
};

// As the library's manager reads a file: lines joined with no separator,
// tabs as spaces, setplays parsed until none is left, ids unique.
LibraryResult library_load(const std::string& text) {
  namespace lib = fcportugal::setplay;
  LibraryResult r;
  std::string joined;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t nl = text.find('\n', start);
    if (nl == std::string::npos) nl = text.size();
    joined.append(text, start, nl - start);
    start = nl + 1;
  }
  for (char& c : joined) {
    if (c == '\t') c = ' ';
  }
  std::set<int> ids;
  try {
    std::string rest;
    lib::Setplay* sp = lib::Setplay::parse(joined, rest, true, true, 5);
    while (sp != nullptr) {
      if (!ids.insert(sp->id()).second) {
        r.failure = "DUP";
        return r;
      }
      std::ostringstream w;
      sp->write(w);
      r.writes.push_back(w.str());
      sp = lib::Setplay::parse(rest, rest, true, true, 5);
    }
    if (!rest.empty()) {
      r.failure = "REMAINDER";
      return r;
    }
  } catch (lib::SetplayException& e) {
    r.failure = std::string("ERR ") + std::string(e.what()).substr(0, 40);
    return r;
  } catch (lib::OracleFallOff&) {
    r.failure = "ERR fall-off";
    return r;
  } catch (std::exception& e) {
    r.failure = std::string("ERR std ") + e.what();
    return r;
  }
  r.loads = !r.writes.empty();
  if (!r.loads) r.failure = "EMPTY";
  return r;
}

// ---------------------------------------------------------------- setplaytool

struct ToolResult {
  std::string first_error;   // empty when none
  std::string first_compat;  // the first SP13xx code, empty when none
  bool read_clean = false;   // the reader reported no error
  setplay::ir::Playbook book;
};

ToolResult tool_check(const std::string& text) {
  ToolResult r;
  setplay::SourceManager sources;
  setplay::FileId file = sources.add("input.setplay", text);
  setplay::DiagnosticEngine diagnostics;
  setplay::ReadOptions read;
  read.libsetplay_spelling = true;  // what --compat libsetplay checks
  r.book = setplay::read_source(sources, file, diagnostics, read);
  r.read_clean = !diagnostics.has_errors();
  std::vector<setplay::Diagnostic> found = diagnostics.take();
  setplay::CheckOptions compat;
  compat.compat_libsetplay = true;
  if (r.read_clean) {
    for (const auto& sp : r.book.setplays) setplay::check_setplay(sp, file, found, compat);
    std::vector<setplay::SetplaySummary> summaries = setplay::summarize(r.book);
    setplay::DiagnosticEngine set;
    setplay::check_playbook_set(summaries, set);
    for (auto& d : set.take()) found.push_back(std::move(d));
  }
  for (const auto& d : found) {
    if (d.severity == setplay::Severity::error && r.first_error.empty()) r.first_error = std::string(d.code());
    if (d.code().substr(0, 4) == "SP13" && r.first_compat.empty()) r.first_compat = std::string(d.code());
  }
  if (r.book.setplays.empty() && r.first_error.empty()) r.first_error = "no setplay";
  return r;
}

// ---------------------------------------------------------------- mutations

struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return s;
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
};

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == '.' || c == '+'; }

// [begin, end) of the token around a random position, or an empty range.
std::pair<std::size_t, std::size_t> random_token(const std::string& t, Rng& rng) {
  if (t.empty()) return {0, 0};
  std::size_t i = rng.below(t.size());
  while (i < t.size() && !word_char(t[i])) ++i;
  if (i == t.size()) return {0, 0};
  std::size_t b = i, e = i;
  while (b > 0 && word_char(t[b - 1])) --b;
  while (e < t.size() && word_char(t[e])) ++e;
  return {b, e};
}

std::size_t random_of(const std::string& t, char c, Rng& rng) {
  std::size_t from = rng.below(t.size() + 1);
  std::size_t i = t.find(c, from);
  if (i == std::string::npos) i = t.find(c);
  return i;
}

void mutate_once(std::string& t, Rng& rng) {
  static const char* kNumbers[] = {"+18", "2.5", "1e1", ".5", "5.", "70000", "65536", "-1", "0", "007", "4294967296", "-0", "12"};
  static const char* kWords[] = {"list", "true", "clear", "ptVar", "rec", "triang", ":version", "2.1-beta", "kicker", ")"};
  switch (rng.below(13)) {
    case 0: t.insert(rng.below(t.size() + 1), " "); break;
    case 1: t.insert(rng.below(t.size() + 1), "\n"); break;
    case 2: if (!t.empty()) t.erase(rng.below(t.size()), 1); break;
    case 3: { auto [b, e] = random_token(t, rng); t.erase(b, e - b); break; }
    case 4: { auto [b, e] = random_token(t, rng); t.insert(e, " " + t.substr(b, e - b)); break; }
    case 5: {
      auto [b, e] = random_token(t, rng);
      if (b < e && (std::isdigit(static_cast<unsigned char>(t[b])) != 0 || t[b] == '-' || t[b] == '+')) {
        t.replace(b, e - b, kNumbers[rng.below(std::size(kNumbers))]);
      }
      break;
    }
    case 6: if (auto i = random_of(t, '(', rng); i != std::string::npos) t.insert(i + 1, " "); break;
    case 7: if (auto i = random_of(t, ')', rng); i != std::string::npos) t.insert(i, rng.below(2) ? " " : "\n"); break;
    case 8: {
      auto [b, e] = random_token(t, rng);
      auto [b2, e2] = random_token(t, rng);
      if (b < e && b2 < e2) t.replace(b, e - b, t.substr(b2, e2 - b2));
      break;
    }
    case 9: { auto [b, e] = random_token(t, rng); if (b < e) t.replace(b, e - b, kWords[rng.below(std::size(kWords))]); break; }
    case 10: if (auto i = random_of(t, '\n', rng); i != std::string::npos) t.insert(i + 1, ";c\n"); break;
    case 11: {  // a line's indentation removed: where joined lines bite
      if (auto i = random_of(t, '\n', rng); i != std::string::npos) {
        std::size_t e = i + 1;
        while (e < t.size() && t[e] == ' ') ++e;
        t.erase(i + 1, e - i - 1);
      }
      break;
    }
    default: {  // a `(list X)` unwrapped
      std::size_t i = t.find("(list ", rng.below(t.size() + 1));
      if (i != std::string::npos) {
        int depth = 0;
        for (std::size_t j = i; j < t.size(); ++j) {
          if (t[j] == '(') ++depth;
          if (t[j] == ')' && --depth == 0) {
            t.erase(j, 1);
            t.erase(i, 6);
            break;
          }
        }
      }
      break;
    }
  }
}

// ---------------------------------------------------------------- the campaign

struct Shared {  // in shared memory: what a child is at, and the counts
  std::uint64_t current;
  std::uint64_t done;
};

std::string classify(const ToolResult& t, const LibraryResult& o) {
  return fmt::format("tool={} compat={} lib={}", t.first_error, t.first_compat, o.loads ? "OK" : o.failure);
}

struct Campaign {
  std::vector<std::string> seeds;
  std::uint64_t base_seed = 1;
  std::string out_dir;
  std::map<std::string, std::uint64_t> classes;  // with --one: kind + class -> count

  std::string input(std::uint64_t i) const {
    Rng rng{base_seed * 0x9E3779B97F4A7C15ull + i * 0xBF58476D1CE4E5B9ull + 1};
    for (int k = 0; k < 4; ++k) rng.next();
    std::string t = seeds[rng.below(seeds.size())];
    std::size_t n = 1 + rng.below(3);
    for (std::size_t k = 0; k < n; ++k) mutate_once(t, rng);
    return t;
  }

  int report_fd = -1;  // in a child: where each disagreement goes at once

  void record(int kind, const std::string& cls, std::uint64_t i, const std::string& text) {
    std::string key = fmt::format("kind {}: {}", kind, cls);
    if (report_fd >= 0) {
      std::string line = fmt::format("{}\t{}\n", i, key);
      if (write(report_fd, line.data(), line.size()) < 0) _exit(5);
      return;
    }
    if (classes[key]++ < 3 && !out_dir.empty()) {
      std::ofstream(fmt::format("{}/kind{}-{}.setplay", out_dir, kind, i), std::ios::binary) << text;
    }
  }

  void one(std::uint64_t i) { check(i, input(i)); }

  void check(std::uint64_t i, const std::string& text) {
    LibraryResult o = library_load(text);
    ToolResult t = tool_check(text);
    if (o.loads && !t.first_error.empty()) record(1, classify(t, o), i, text);
    if (t.first_error.empty() && t.first_compat.empty() && !o.loads) record(2, classify(t, o), i, text);
    if (o.loads && t.read_clean) {
      setplay::DiagnosticEngine d;
      bool ok = setplay::check_libsetplay(t.book, d);
      if (!ok) {
        std::string code;
        for (const auto& x : d.diagnostics()) {
          if (x.severity == setplay::Severity::error) {
            code = std::string(x.code());
            break;
          }
        }
        record(3, "dialect refuses " + code, i, text);
      } else {
        setplay::SexprWriteOptions w;
        w.libsetplay = true;
        LibraryResult back = library_load(setplay::write_sexpr(t.book, w));
        if (!back.loads) {
          record(3, "dialect output does not load: " + back.failure, i, text);
        } else if (back.writes != o.writes) {
          record(3, "dialect output read differently", i, text);
        }
      }
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  Campaign c;
  std::uint64_t inputs = 1000;
  std::uint64_t generated = 200;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--inputs") {
      inputs = std::strtoull(value().c_str(), nullptr, 10);
    } else if (a == "--seed") {
      c.base_seed = std::strtoull(value().c_str(), nullptr, 10);
    } else if (a == "--generated") {
      generated = std::strtoull(value().c_str(), nullptr, 10);
    } else if (a == "--out") {
      c.out_dir = value();
    } else if (a == "--one") {  // one file, in this process, with stderr: to study a finding
      std::ifstream f(value(), std::ios::binary);
      std::ostringstream s;
      s << f.rdbuf();
      c.check(0, s.str());
      for (const auto& [k, n] : c.classes) std::cout << n << '\t' << k << '\n';
      return 0;
    } else {
      std::ifstream f(a, std::ios::binary);
      if (!f) {
        std::cerr << "libsetplay_diff: cannot read " << a << '\n';
        return 2;
      }
      std::ostringstream s;
      s << f.rdbuf();
      c.seeds.push_back(s.str());
    }
  }
  setplay::testing::GeneratorOptions small;
  small.awkward_text = false;
  for (std::uint64_t g = 0; g < generated; ++g) {
    setplay::ir::Playbook book = setplay::testing::generate_playbook(g, small);
    c.seeds.push_back(setplay::write_sexpr(book));
    setplay::DiagnosticEngine d;
    if (setplay::check_libsetplay(book, d)) {
      setplay::SexprWriteOptions w;
      w.libsetplay = true;
      c.seeds.push_back(setplay::write_sexpr(book, w));
    }
  }
  if (c.seeds.empty()) {
    std::cerr << "libsetplay_diff: no seeds\n";
    return 2;
  }

  auto* shared = static_cast<Shared*>(
      mmap(nullptr, sizeof(Shared), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0));
  int pipe_fd[2];
  constexpr std::uint64_t kBatch = 5000;
  std::map<std::string, std::uint64_t> totals;
  std::uint64_t crashes = 0;
  std::uint64_t next = 0, reported = 0;
  while (next < inputs) {
    const std::uint64_t end = std::min(inputs, next + kBatch);
    shared->current = next;
    if (pipe(pipe_fd) != 0) return 3;
    pid_t child = fork();
    if (child == 0) {
      close(pipe_fd[0]);
      // The library reports its parse failures on stderr: a million of them.
      if (std::freopen("/dev/null", "w", stderr) == nullptr) _exit(4);
      c.report_fd = pipe_fd[1];
      for (std::uint64_t i = next; i < end; ++i) {
        shared->current = i;
        c.one(i);
      }
      _exit(0);
    }
    close(pipe_fd[1]);
    // One line a disagreement, as it happens: what a crashed child found is kept.
    std::string report;
    char buf[4096];
    for (ssize_t n; (n = read(pipe_fd[0], buf, sizeof buf)) > 0;) report.append(buf, static_cast<std::size_t>(n));
    close(pipe_fd[0]);
    int status = 0;
    waitpid(child, &status, 0);
    std::istringstream lines(report);
    for (std::string line; std::getline(lines, line);) {
      auto tab = line.find('\t');
      if (tab == std::string::npos) continue;
      const std::uint64_t i = std::strtoull(line.c_str(), nullptr, 10);
      const std::string key = line.substr(tab + 1);
      if (totals[key]++ < 3 && !c.out_dir.empty()) {
        std::string kind = key.substr(5, 1);
        std::ofstream(fmt::format("{}/kind{}-{}.setplay", c.out_dir, kind, i), std::ios::binary) << c.input(i);
      }
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      next = end;
    } else {
      // The child died at input `current` (the library crashed, or a sanitizer
      // stopped it): that input is kept, and the run goes on after it.
      const std::uint64_t at = shared->current;
      ++crashes;
      ++totals[fmt::format("crash (exit status {})", status)];
      if (!c.out_dir.empty()) std::ofstream(fmt::format("{}/crash-{}.setplay", c.out_dir, at), std::ios::binary) << c.input(at);
      next = at + 1;
    }
    shared->done = next;
    if (next / 100000 != reported / 100000) std::cerr << "libsetplay_diff: " << next << " inputs\n";
    reported = next;
  }
  std::uint64_t disagreements = 0;
  for (const auto& [k, n] : totals) {
    std::cout << n << '\t' << k << '\n';
    disagreements += n;
  }
  std::cout << fmt::format("inputs {}, seeds {}, disagreements {} in {} classes, crashes {}\n", inputs, c.seeds.size(),
                           disagreements, totals.size(), crashes);
  return 0;
}
