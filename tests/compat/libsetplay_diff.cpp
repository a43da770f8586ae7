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

#include "child_runs.hpp"
#include "ir_generator.hpp"
#include "library_load.hpp"
#include "setplay/backends/libsetplay_writer.hpp"
#include "setplay/backends/sexpr_writer.hpp"
#include "setplay/frontend/read.hpp"
#include "setplay/semantic/check.hpp"

namespace {

using setplay::compat::library_load;
using setplay::compat::LibraryResult;
using setplay::compat::same_writes;

// ---------------------------------------------------------------- setplaytool

struct ToolResult {
  std::string first_error;   // empty when none
  std::string first_reading_error;  // the first error that is not of meaning (SP10xx): kind 1
  std::set<std::string> compat;     // the SP13xx codes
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
    if (r.book.setplays.empty() && !r.book.trailing_comments.empty()) {
      setplay::check_compat_no_setplay(file, text, found);
    }
    for (const auto& sp : r.book.setplays) setplay::check_setplay(sp, file, found, compat);
    std::vector<setplay::SetplaySummary> summaries = setplay::summarize(r.book);
    setplay::DiagnosticEngine set;
    setplay::check_playbook_set(summaries, set);
    for (auto& d : set.take()) found.push_back(std::move(d));
  }
  for (const auto& d : found) {
    if (d.severity == setplay::Severity::error && r.first_error.empty()) r.first_error = std::string(d.code());
    if (d.severity == setplay::Severity::error && r.first_reading_error.empty() && d.code().substr(0, 4) != "SP10") {
      r.first_reading_error = std::string(d.code());
    }
    if (d.code().substr(0, 4) == "SP13") {
      if (r.first_compat.empty()) r.first_compat = std::string(d.code());
      r.compat.insert(std::string(d.code()));
    }
  }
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

std::string classify(const ToolResult& t, const LibraryResult& o) {
  return fmt::format("tool={} compat={} lib={}", t.first_reading_error.empty() ? t.first_error : t.first_reading_error,
                     t.first_compat, o.loads ? "OK" : o.failure);
}

// The text as the library reads it: its lines joined with no separator, a
// TAB a blank (the oracle's README).
std::string as_library_joins(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c != '\n' && c != '\r') out += c == '\t' ? ' ' : c;
  }
  return out;
}

struct Campaign {
  std::vector<std::string> seeds;
  std::uint64_t base_seed = 1;
  std::string out_dir;
  std::map<std::string, std::uint64_t> classes;  // with --one: kind + class -> count
  const setplay::compat::Reporter* reporter = nullptr;  // in a child: where each disagreement goes at once

  std::string input(std::uint64_t i) const {
    Rng rng{base_seed * 0x9E3779B97F4A7C15ull + i * 0xBF58476D1CE4E5B9ull + 1};
    for (int k = 0; k < 4; ++k) rng.next();
    std::string t = seeds[rng.below(seeds.size())];
    std::size_t n = 1 + rng.below(3);
    for (std::size_t k = 0; k < n; ++k) mutate_once(t, rng);
    return t;
  }

  void record(int kind, const std::string& cls, std::uint64_t i, const std::string&) {
    std::string key = fmt::format("kind {}: {}", kind, cls);
    if (reporter != nullptr) {
      reporter->line(fmt::format("{}\t{}", i, key));
      return;
    }
    ++classes[key];
  }

  void one(std::uint64_t i) { check(i, input(i)); }

  // Which side a crash was in (Reporter::stage): docs/compat.md's classes.
  enum Stage : std::uint32_t { kLibrary = 1, kTool = 2, kDialect = 3, kLibraryOnOutput = 4 };
  void stage(Stage s) const {
    if (reporter != nullptr) reporter->stage(s);
  }

  void check(std::uint64_t i, const std::string& text) {
    stage(kLibrary);
    LibraryResult o = library_load(text);
    stage(kTool);
    ToolResult t = tool_check(text);
    if (o.loads && !t.first_reading_error.empty()) {
      // A line break inside a token (`:numbe⏎r`) the library reads joined and
      // setplaytool as white space (a language decision, docs/compat.md): said
      // so where setplaytool reads the joined text without a reading error.
      const bool join = text.find('\n') != std::string::npos && tool_check(as_library_joins(text)).first_reading_error.empty();
      record(1, (join ? "line break inside a token, " : "") + classify(t, o), i, text);
    }
    if (t.first_error.empty() && t.first_compat.empty() && !o.loads) record(2, classify(t, o), i, text);
    if (!t.read_clean) return;
    stage(kDialect);
    setplay::DiagnosticEngine d;
    const bool ok = setplay::check_libsetplay(t.book, d);
    // Where the library misreads the input, the dialect refuses (SP1308, SP1317)
    // or writes setplaytool's reading (SP1310): as libsetplay_check holds it.
    const bool prefix = t.compat.count("SP1308") != 0, wraps = t.compat.count("SP1317") != 0;
    const bool joins = t.compat.count("SP1310") != 0;
    if (prefix || wraps) {
      if (ok) record(3, "dialect writes a file the library misreads", i, text);
      return;
    }
    if (!ok) {
      if (!o.loads) return;
      std::string code;
      for (const auto& x : d.diagnostics()) {
        if (x.severity == setplay::Severity::error) {
          code = std::string(x.code());
          break;
        }
      }
      record(3, "dialect refuses " + code, i, text);
      return;
    }
    setplay::SexprWriteOptions w;
    w.libsetplay = true;
    const std::string out = setplay::write_sexpr(t.book, w);
    stage(kLibraryOnOutput);
    LibraryResult back = library_load(out);
    // With a join the library's reading is not setplaytool's: the output must
    // load where setplaytool's reading has no error.
    if (!back.loads && ((o.loads && !joins) || t.first_error.empty())) {
      record(3, "dialect output does not load: " + back.failure, i, text);
    } else if (back.loads && joins) {
      stage(kTool);
      if (tool_check(out).compat.count("SP1310") != 0) record(3, "dialect output still joins lines", i, text);
    } else if (o.loads && !joins && !same_writes(back.writes, o.writes)) {
      record(3, "dialect output read differently", i, text);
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

  // A million inputs: children of 20,000 each (a fork and a batch of the
  // library's leaks each), every disagreement a line through the pipe.
  constexpr std::uint64_t kBatch = 20000;
  std::map<std::string, std::uint64_t> totals;
  std::uint64_t crashes = 0;
  auto keep = [&](const std::string& name, std::uint64_t i) {
    if (!c.out_dir.empty()) std::ofstream(fmt::format("{}/{}", c.out_dir, name), std::ios::binary) << c.input(i);
  };
  auto on_line = [&](const std::string& line) {  // "INDEX<TAB>kind K: class"
    const std::size_t tab = line.find('\t');
    if (tab == std::string::npos) return;
    const std::uint64_t i = std::strtoull(line.c_str(), nullptr, 10);
    const std::string key = line.substr(tab + 1);
    if (totals[key]++ < 3) keep(fmt::format("kind{}-{}.setplay", key.substr(5, 1), i), i);
  };
  auto on_crash = [&](const setplay::compat::Crash& crash) {
    // The library crashed, or a sanitizer stopped the child: the input is kept.
    static const char* kStages[] = {"before the check", "in the library", "in setplaytool", "in the dialect",
                                    "in the library, reading the dialect's output"};
    ++crashes;
    const std::string key =
        crash.alone ? fmt::format("crash {} (wait status {})", kStages[std::min<std::uint32_t>(crash.stage, 4)], crash.status)
                    : "crash only after other inputs in the same process (alone, it runs to the end)";
    if (totals[key]++ < 3) keep(fmt::format("crash-{}.setplay", crash.input), crash.input);
    return false;  // a crash is its own class: the input is not run again
  };
  auto each = [&](std::uint64_t i, const setplay::compat::Reporter& r) {
    if (i % 100000 == 0 && i > 0) {  // progress: std::cerr is silenced in a child
      const std::string line = fmt::format("libsetplay_diff: {} inputs\n", i);
      if (write(2, line.data(), line.size()) < 0) _exit(5);
    }
    c.reporter = &r;
    c.one(i);
  };
  if (!setplay::compat::run_in_children(inputs, kBatch, each, on_line, on_crash)) {
    std::cerr << "libsetplay_diff: cannot start a child process\n";
    return 3;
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
