// setplay-gen --seed N --size BYTES [--xml] [--warnings] -o FILE
// Writes a generated playbook (the s-expression variant, or with --xml the
// XML one) so that other tools can read exactly what the benchmarks read.
// It lints clean; --warnings makes the round-trip tests' kind, which `lint`
// warns of (unreachable steps, unused declarations...).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "generator.hpp"

namespace {

int usage() {
  std::fputs("usage: setplay-gen --seed N --size BYTES[K|M] [--xml] [--warnings] -o FILE\n", stderr);
  return 2;
}

// A decimal count with an optional K or M suffix (binary multiples).
bool parse_size(std::string_view text, std::uint64_t& out) {
  std::uint64_t multiplier = 1;
  if (!text.empty() && (text.back() == 'K' || text.back() == 'M')) {
    multiplier = text.back() == 'K' ? 1024 : 1024 * 1024;
    text.remove_suffix(1);
  }
  if (text.empty()) return false;
  std::uint64_t value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
    value = value * 10 + static_cast<std::uint64_t>(c - '0');
  }
  out = value * multiplier;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t seed = 1;
  std::uint64_t size = 0;
  bool xml = false;
  bool warnings = false;
  std::string output;
  for (int i = 1; i < argc; ++i) {
    std::string_view arg = argv[i];
    bool has_value = i + 1 < argc;
    if (arg == "--seed" && has_value) {
      if (!parse_size(argv[++i], seed)) return usage();
    } else if (arg == "--size" && has_value) {
      if (!parse_size(argv[++i], size)) return usage();
    } else if (arg == "--xml") {
      xml = true;
    } else if (arg == "--warnings") {
      warnings = true;
    } else if (arg == "-o" && has_value) {
      output = argv[++i];
    } else {
      return usage();
    }
  }
  if (output.empty() || size == 0) return usage();

  auto playbook = setplay::bench::generate_playbook(seed, static_cast<std::size_t>(size), warnings);
  const std::string& text = xml ? playbook.xml : playbook.sexpr;
  std::FILE* out = output == "-" ? stdout : std::fopen(output.c_str(), "wb");
  if (out == nullptr) {
    std::perror(output.c_str());
    return 1;
  }
  bool ok = std::fwrite(text.data(), 1, text.size(), out) == text.size();
  ok = (out == stdout ? std::fflush(out) : std::fclose(out)) == 0 && ok;
  if (!ok) {
    std::perror(output.c_str());
    return 1;
  }
  std::fprintf(stderr, "setplay-gen: %zu setplays, %zu bytes -> %s\n", playbook.setplays, text.size(),
               output.c_str());
  return 0;
}
