// The binary format (docs/binary-format.md): text -> binary -> text is
// byte-identical over the examples and generated playbooks; the embedded
// reader agrees with the full decoder; every truncation and random bit flips
// are reported with a byte offset by both readers, never a crash.
#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ir_generator.hpp"
#include "roundtrip_support.hpp"
#include "setplay/backends/binary_writer.hpp"
#include "setplay/backends/sexpr_writer.hpp"
#include "setplay/embedded/reader.hpp"
#include "setplay/frontend/read_binary.hpp"

using namespace setplay;
using namespace setplay::testing;

namespace {

std::string encode(const ir::Playbook& pb, bool strip = false) {
  DiagnosticEngine engine;
  auto bytes = write_binary(pb, engine, BinaryWriteOptions{strip});
  REQUIRE(bytes.has_value());
  return *bytes;
}

struct Decoded {
  ir::Playbook playbook;
  std::vector<Diagnostic> diagnostics;
};
Decoded decode(const std::string& bytes) {
  SourceManager sources;
  DiagnosticEngine engine;
  FileId file = sources.add("test.spb", bytes);
  Decoded d{read_binary(sources, file, engine), {}};
  d.diagnostics = engine.diagnostics();
  return d;
}

const std::uint8_t* as_u8(const std::string& s) { return reinterpret_cast<const std::uint8_t*>(s.data()); }

// Counts and ids by the embedded reader, in the same shape as by the decoder.
std::string embedded_summary(const std::string& bytes) {
  embedded::Playbook pb;
  if (!pb.open(as_u8(bytes), bytes.size())) return "error";
  std::ostringstream out;
  embedded::Setplay sp;
  for (auto sps = pb.setplays(); sps.next(sp);) {
    out << "setplay " << (sp.has_id ? std::to_string(sp.id) : "-") << " steps " << sp.step_count << '\n';
    embedded::Step st;
    for (auto steps = sp.steps(); steps.next(st);) {
      out << " step " << st.id << " parts " << st.participant_count << " cond " << st.has_condition << '\n';
      embedded::Transition t;
      for (auto ts = st.transitions(); ts.next(t);) {
        out << "  trans " << int(t.kind) << ' ' << t.next_step << " dirs " << t.directive_count << '\n';
        embedded::Directive d;
        for (auto ds = t.directives(); ds.next(d);) out << "   dir " << d.negated << ' ' << d.action_count << '\n';
      }
    }
  }
  return out.str();
}

std::string decoder_summary(const ir::Playbook& pb) {
  std::ostringstream out;
  for (const auto& sp : pb.setplays) {
    out << "setplay " << (sp.id ? std::to_string(sp.id->value) : "-") << " steps " << sp.steps.size() << '\n';
    for (const auto& st : sp.steps) {
      out << " step " << st.id.value << " parts " << st.participants.size() << " cond " << st.condition.has_value()
          << '\n';
      for (const auto& t : st.transitions) {
        const std::optional<ir::DirectiveList>* ds = nullptr;
        std::int64_t next = 0;
        int kind = static_cast<int>(t.value.index()) + 1;
        if (const auto* n = std::get_if<ir::NextStep>(&t.value)) {
          next = n->step.value;
          ds = &n->directives;
        } else if (const auto* f = std::get_if<ir::Finish>(&t.value)) {
          ds = &f->directives;
        } else {
          ds = &std::get<ir::Abort>(t.value).directives;
        }
        out << "  trans " << kind << ' ' << next << " dirs " << (*ds ? (*ds)->items.size() : 0) << '\n';
        if (*ds) {
          for (const auto& d : (*ds)->items) out << "   dir " << d.negated << ' ' << d.actions.items.size() << '\n';
        }
      }
    }
  }
  return out.str();
}

std::vector<std::filesystem::path> examples() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(SETPLAY_EXAMPLES_DIR)) {
    if (e.path().extension() == ".setplay") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Both readers must reject `bytes` with an offset inside the file.
void check_rejected(const std::string& bytes, const std::string& what) {
  Decoded d = decode(bytes);
  INFO(what);
  REQUIRE(!d.diagnostics.empty());
  CHECK(d.diagnostics.front().location.precision == Precision::byte_offset);
  CHECK(d.diagnostics.front().location.range.begin <= bytes.size());
  CHECK(d.playbook.setplays.empty());
  embedded::Playbook pb;
  CHECK(!pb.open(as_u8(bytes), bytes.size()));
  CHECK(pb.error().offset <= bytes.size());
}

}  // namespace

TEST_CASE("examples: canonical text -> binary -> canonical text", "[roundtrip][binary]") {
  for (const auto& path : examples()) {
    ReadResult read = read_text(slurp(path), path.string());
    REQUIRE(read.diagnostics.empty());
    const std::string canonical = write_sexpr(read.playbook);
    const std::string bytes = encode(read.playbook);
    Decoded back = decode(bytes);
    INFO(path.string());
    REQUIRE(back.diagnostics.empty());
    CHECK(write_sexpr(back.playbook) == canonical);
    CHECK(embedded_summary(bytes) == decoder_summary(back.playbook));
    // Stripped: the same plays, without comments, free text and names.
    Decoded stripped = decode(encode(read.playbook, true));
    REQUIRE(stripped.diagnostics.empty());
    CHECK(decoder_summary(stripped.playbook) == decoder_summary(read.playbook));
  }
}

TEST_CASE("generated playbooks: binary round trip, embedded reader agrees", "[roundtrip][binary]") {
  const std::uint64_t count = generated_count();
  std::uint64_t done = 0;
  for (std::uint64_t seed = 1; seed <= count; ++seed) {
    ir::Playbook generated = generate_playbook(seed);
    const std::string canonical = write_sexpr(generated);
    for (bool strip : {false, true}) {
      const std::string bytes = encode(generated, strip);
      Decoded back = decode(bytes);
      if (!back.diagnostics.empty()) FAIL("seed " << seed << " strip " << strip << ": " << back.diagnostics.front().message);
      if (!strip && write_sexpr(back.playbook) != canonical) {
        FAIL("seed " << seed << ": decode(encode(ir)) prints differently\n" << canonical << "---\n"
                     << write_sexpr(back.playbook));
      }
      if (embedded_summary(bytes) != decoder_summary(back.playbook)) {
        FAIL("seed " << seed << " strip " << strip << ": the embedded reader disagrees\n"
                     << embedded_summary(bytes) << "---\n" << decoder_summary(back.playbook));
      }
    }
    ++done;
  }
  CHECK(done == count);
}

TEST_CASE("a newer major version is refused with a clear message", "[binary]") {
  std::string bytes = encode(generate_playbook(1));
  bytes[4] = 2;
  Decoded d = decode(bytes);
  REQUIRE(d.diagnostics.size() == 1);
  CHECK(d.diagnostics[0].code() == "SP0402");
  CHECK(d.diagnostics[0].message == "unsupported binary format version 2.0: this setplaytool reads version 1.x");
  CHECK(d.diagnostics[0].location.range.begin == 4);
  embedded::Playbook pb;
  CHECK(!pb.open(as_u8(bytes), bytes.size()));
  CHECK(pb.error().error == embedded::Error::version);
}

TEST_CASE("every truncation of every example is detected", "[binary][robustness]") {
  for (const auto& path : examples()) {
    ReadResult read = read_text(slurp(path), path.string());
    for (bool strip : {false, true}) {
      const std::string bytes = encode(read.playbook, strip);
      for (std::size_t n = 0; n < bytes.size(); ++n) {
        check_rejected(bytes.substr(0, n), path.filename().string() + " cut at " + std::to_string(n));
      }
    }
  }
}

TEST_CASE("random bit flips are detected", "[binary][robustness]") {
  std::vector<std::string> files;
  for (const auto& path : examples()) files.push_back(encode(read_text(slurp(path), path.string()).playbook));
  std::uint64_t state = 0x9E3779B97F4A7C15u;
  auto next = [&] {  // xorshift: the same flips on every run
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  };
  const std::uint64_t flips = std::max<std::uint64_t>(10000, generated_count());
  for (std::uint64_t i = 0; i < flips; ++i) {
    std::string bytes = files[next() % files.size()];
    const std::size_t bit = next() % (bytes.size() * 8);
    bytes[bit / 8] = static_cast<char>(bytes[bit / 8] ^ (1 << (bit % 8)));
    check_rejected(bytes, "flip " + std::to_string(i) + " at bit " + std::to_string(bit));
  }
}

TEST_CASE("find a setplay by id", "[binary][embedded]") {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    ir::Playbook generated = generate_playbook(seed);
    const std::string bytes = encode(generated);
    embedded::Playbook pb;
    REQUIRE(pb.open(as_u8(bytes), bytes.size()));
    for (const auto& sp : generated.setplays) {
      if (!sp.id) continue;
      embedded::Setplay found;
      REQUIRE(pb.find(static_cast<std::uint32_t>(sp.id->value), found));
      CHECK(found.id == sp.id->value);
    }
  }
}
