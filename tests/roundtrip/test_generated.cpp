// Generated playbooks (tests/support/ir_generator.hpp) through both syntaxes.
// For every seed: the canonical text reads back without a diagnostic to the
// same IR, and formatting it again changes nothing; the XML reads back to the
// same IR; canonical text -> XML -> text and XML -> text -> XML give back the
// same bytes; and the playbook has no semantic error. A failure names its
// seed: `setplay_irgen_dump DIR SEED 1` writes that playbook out.
#include <catch2/catch.hpp>

#include "ir_compare.hpp"
#include "ir_generator.hpp"
#include "roundtrip_support.hpp"
#include "setplay/backends/sexpr_writer.hpp"
#include "setplay/backends/xml_writer.hpp"
#include "setplay/semantic/check.hpp"

using namespace setplay;
using namespace setplay::testing;

namespace {

std::string semantic_errors(const ir::Playbook& book, const std::string& text) {
  DiagnosticEngine semantic;
  check(book, semantic);
  if (!semantic.has_errors()) return {};
  SourceManager sources;
  sources.add("generated.setplay", text);
  std::string shown;
  for (const auto& d : semantic.diagnostics()) shown += render(d, sources);
  return shown;
}

// Returns how many seeds passed; FAILs with the seed at the first failure.
std::uint64_t round_trip(SeedRange seeds) {
  std::uint64_t done = 0;
  for (std::uint64_t seed = seeds.first; seed <= seeds.last; ++seed) {
    const ir::Playbook generated = generate_playbook(seed);

    // s-expressions: read(write(ir)) == ir, fmt(fmt(x)) == fmt(x)
    const std::string text = write_sexpr(generated);
    ReadResult from_text = read_text(text, "generated.setplay", InputFormat::sexpr);
    if (!from_text.diagnostics.empty()) FAIL("seed " << seed << ": the reader reports\n" << from_text.diagnostics << text);
    if (auto d = ir_difference(generated, from_text.playbook, {.list_spelling = false})) FAIL("seed " << seed << ": read(write(ir)) != ir at " << *d << "\n" << text);
    if (write_sexpr(from_text.playbook) != text) FAIL("seed " << seed << ": fmt is not idempotent\n" << text);
    if (auto errors = semantic_errors(from_text.playbook, text); !errors.empty()) {
      FAIL("seed " << seed << ": the generated playbook has semantic errors\n" << errors << text);
    }

    // XML: read_xml(write_xml(ir)) == ir, and both conversions byte for byte
    DiagnosticEngine refusals;
    if (!check_xml(generated, refusals)) FAIL("seed " << seed << ": the XML writer refuses the playbook\n" << text);
    const std::string xml = write_xml(generated);
    ReadResult from_xml = read_text(xml, "generated.xml");
    if (!from_xml.diagnostics.empty()) FAIL("seed " << seed << ": the XML reader reports\n" << from_xml.diagnostics << xml);
    if (auto d = ir_difference(generated, from_xml.playbook)) FAIL("seed " << seed << ": read_xml(write_xml(ir)) != ir at " << *d << "\n" << xml);
    if (write_sexpr(from_xml.playbook) != text) FAIL("seed " << seed << ": text -> XML -> text differs\n" << text);
    if (write_xml(from_text.playbook) != xml) FAIL("seed " << seed << ": XML -> text -> XML differs\n" << xml);
    if (write_xml(from_xml.playbook) != xml) FAIL("seed " << seed << ": fmt of XML is not idempotent\n" << xml);
    ++done;
  }
  return done;
}

}  // namespace

TEST_CASE("generated playbooks cover every construct of the IR", "[roundtrip][generator]") {
  std::set<std::string> seen;
  for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
    auto used = constructs_used(generate_playbook(seed));
    seen.insert(used.begin(), used.end());
  }
  std::string missing;
  for (const auto& c : all_constructs()) {
    if (!seen.contains(c)) missing += c + " ";
  }
  INFO("never generated: " << missing);
  CHECK(missing.empty());
}

TEST_CASE("the generator is deterministic", "[roundtrip][generator]") {
  for (std::uint64_t seed : {1u, 42u, 9999u}) {
    CHECK(write_sexpr(generate_playbook(seed)) == write_sexpr(generate_playbook(seed)));
  }
}

// Four quarters of the corpus: four tests that ctest runs in parallel.
TEST_CASE("generated playbooks round-trip through both syntaxes (1/4)", "[roundtrip][generated]") {
  SeedRange s = quarter(0);
  CHECK(round_trip(s) == s.last + 1 - s.first);
}
TEST_CASE("generated playbooks round-trip through both syntaxes (2/4)", "[roundtrip][generated]") {
  SeedRange s = quarter(1);
  CHECK(round_trip(s) == s.last + 1 - s.first);
}
TEST_CASE("generated playbooks round-trip through both syntaxes (3/4)", "[roundtrip][generated]") {
  SeedRange s = quarter(2);
  CHECK(round_trip(s) == s.last + 1 - s.first);
}
TEST_CASE("generated playbooks round-trip through both syntaxes (4/4)", "[roundtrip][generated]") {
  SeedRange s = quarter(3);
  CHECK(round_trip(s) == s.last + 1 - s.first);
}

// lint_clean (the benchmarks' playbooks): no diagnostic at all, warnings
// included, and the same round trip through the canonical text.
TEST_CASE("lint_clean playbooks read back and lint without a warning", "[roundtrip][generator]") {
  GeneratorOptions small;
  small.lint_clean = true;
  GeneratorOptions bench = small;  // bench/generator.cpp's shape
  bench.max_steps = 6;
  bench.awkward_text = false;
  for (const GeneratorOptions& options : {small, bench}) {
    for (std::uint64_t seed = 1; seed <= 500; ++seed) {
      const ir::Playbook generated = generate_playbook(seed, options);
      const std::string text = write_sexpr(generated);
      ReadResult from_text = read_text(text, "generated.setplay", InputFormat::sexpr);
      if (!from_text.diagnostics.empty()) FAIL("seed " << seed << ": the reader reports\n" << from_text.diagnostics << text);
      if (auto d = ir_difference(generated, from_text.playbook, {.list_spelling = false})) FAIL("seed " << seed << ": read(write(ir)) != ir at " << *d << "\n" << text);
      DiagnosticEngine semantic;
      check(from_text.playbook, semantic);
      if (!semantic.diagnostics().empty()) {
        SourceManager sources;
        sources.add("generated.setplay", text);
        std::string shown;
        for (const auto& d : semantic.diagnostics()) shown += render(d, sources);
        FAIL("seed " << seed << ": lint_clean, yet\n" << shown << text);
      }
    }
  }
  SUCCEED("1,000 playbooks without a diagnostic");
}
