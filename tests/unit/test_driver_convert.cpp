// driver::format, convert and encode without the CLI.
#include <string>
#include <string_view>
#include <vector>

#include <catch2/catch.hpp>

#include "setplay/backends/binary_writer.hpp"
#include "setplay/backends/xml_writer.hpp"
#include "setplay/driver/convert.hpp"
#include "setplay/driver/inputs.hpp"
#include "temp_files.hpp"

using namespace setplay;

namespace {
const std::string kExample = std::string(SETPLAY_EXAMPLES_DIR) + "/fig10-simpleCorner.setplay";
}  // namespace

TEST_CASE("format gives each input its canonical text", "[driver]") {
  TempFiles temp;
  const std::string canonical = read_whole(kExample);  // examples/ is canonical (examples/canonical)
  std::string squashed = canonical;
  for (char& c : squashed) {
    if (c == '\n') c = ' ';
  }
  const std::string messy = temp.write("messy.setplay", squashed);
  SourceManager sources;
  driver::CollectingConsumer collected;
  driver::FormatResult result = driver::format({kExample, messy}, {}, sources, collected);
  REQUIRE(result.outcome == driver::Outcome::ok);
  REQUIRE(result.files.size() == 2);
  CHECK(result.files[0].text == canonical);
  CHECK(result.files[1].text == canonical);
  CHECK(result.files[1].path == messy);
  CHECK(collected.finished == 1);
  CHECK(collected.diagnostics.empty());
}

TEST_CASE("format stops at an input with errors or a binary input", "[driver]") {
  TempFiles temp;
  SourceManager sources;
  driver::CollectingConsumer collected;
  SECTION("errors") {
    const std::string broken = temp.write("broken.setplay", "(setplay :name broken :bogus 1)\n");
    driver::FormatResult result = driver::format({kExample, broken}, {}, sources, collected);
    CHECK(result.outcome == driver::Outcome::input_errors);
    REQUIRE_FALSE(collected.diagnostics.empty());
    CHECK(collected.diagnostics.front().kind == DiagnosticKind::unknown_keyword);
    CHECK(collected.summary.errors >= 1);
  }
  SECTION("binary") {
    SourceManager encode_sources;
    driver::ConvertResult bytes = driver::encode({kExample}, {}, encode_sources, collected);
    REQUIRE(bytes.outcome == driver::Outcome::ok);
    const std::string spb = temp.write("fig10.spb", bytes.output);
    driver::FormatResult result = driver::format({spb}, {}, sources, collected);
    CHECK(result.outcome == driver::Outcome::binary_input);
    CHECK(result.binary_input == spb);
  }
}

TEST_CASE("convert writes one playbook in the syntax asked for, and back", "[driver]") {
  TempFiles temp;
  driver::CollectingConsumer collected;
  driver::ConvertOptions to_xml;
  to_xml.to = driver::Target::xml;
  SourceManager sources;
  driver::ConvertResult xml = driver::convert({kExample}, to_xml, sources, collected);
  REQUIRE(xml.outcome == driver::Outcome::ok);
  CHECK(xml.output.find("<playbook") != std::string::npos);

  const std::string xml_path = temp.write("fig10.xml", xml.output);
  driver::ConvertOptions to_sexpr;  // Target::sexpr
  SourceManager back_sources;
  driver::ConvertResult sexpr = driver::convert({xml_path}, to_sexpr, back_sources, collected);
  REQUIRE(sexpr.outcome == driver::Outcome::ok);
  CHECK(sexpr.output == read_whole(kExample));

  driver::ConvertOptions to_dot;
  to_dot.to = driver::Target::dot;
  SourceManager dot_sources;
  CHECK(driver::convert({kExample}, to_dot, dot_sources, collected).output.find("digraph") != std::string::npos);
  CHECK(collected.diagnostics.empty());
  CHECK(collected.finished == 3);
}

TEST_CASE("encode gives the binary form, or nothing and the reason", "[driver]") {
  TempFiles temp;
  driver::CollectingConsumer collected;
  SourceManager sources;
  driver::ConvertResult bytes = driver::encode({kExample}, {}, sources, collected);
  REQUIRE(bytes.outcome == driver::Outcome::ok);
  CHECK(bytes.output.substr(0, 4) == "\x89SPB");

  const std::string missing = temp.write("x.setplay", "") + ".missing";
  SourceManager missing_sources;
  driver::ConvertResult none = driver::encode({missing}, {}, missing_sources, collected);
  CHECK(none.outcome == driver::Outcome::io_failed);
  CHECK(none.output.empty());
  REQUIRE_FALSE(collected.diagnostics.empty());
  CHECK(collected.diagnostics.back().kind == DiagnosticKind::cannot_read);
}

TEST_CASE("read_inputs reads every input with the ReadOptions given", "[driver]") {
  TempFiles temp;
  std::string text = read_whole(kExample);
  const std::string wait = ":waitTime 15";
  REQUIRE(text.find(wait) != std::string::npos);
  text.replace(text.find(wait), wait.size(), ":waitTime 1.5");  // the library wants digits only
  const std::string path = temp.write("spelt.setplay", text);
  auto unsigned_spellings = [](const driver::Inputs& inputs) {
    std::size_t n = 0;
    for (const driver::Input& in : inputs.files) {
      for (const ir::Setplay& sp : in.playbook.setplays) {
        for (const ir::SpellingNote& note : sp.spelling) n += note.kind == ir::SpellingNote::Kind::unsigned_spelling;
      }
    }
    return n;
  };
  SourceManager sources;
  DiagnosticEngine diagnostics;
  ReadOptions options;
  SECTION("the spelling scan runs only when asked for") {
    CHECK(unsigned_spellings(driver::read_inputs({path}, sources, diagnostics, options)) == 0);
    options.libsetplay_spelling = true;
    driver::Inputs spelt = driver::read_inputs({path}, sources, diagnostics, options);
    REQUIRE(spelt.files.size() == 1);
    CHECK(spelt.files[0].format == InputFormat::sexpr);
    CHECK(unsigned_spellings(spelt) == 1);
    CHECK_FALSE(diagnostics.has_errors());
  }
  SECTION("a forced format is used instead of the detected one") {
    options.format = InputFormat::xml;
    driver::Inputs forced = driver::read_inputs({path}, sources, diagnostics, options);
    REQUIRE(forced.files.size() == 1);
    CHECK(forced.files[0].format == InputFormat::xml);
    CHECK(diagnostics.has_errors());  // s-expressions are not XML
  }
}

TEST_CASE("convert refuses to write over an input, found where the paths are expanded", "[driver]") {
  TempFiles temp;
  const std::string input = temp.write("in.setplay", read_whole(kExample));
  const std::string dir = input.substr(0, input.rfind('/'));
  driver::CollectingConsumer collected;
  for (const std::string& given : {input, dir}) {
    SourceManager sources;
    driver::ConvertOptions options;
    options.to = driver::Target::xml;
    options.output_file = input;
    driver::ConvertResult result = driver::convert({given}, options, sources, collected);
    CHECK(result.outcome == driver::Outcome::output_is_input);
    CHECK(result.output_is_input == input);
    CHECK(result.output.empty());
  }
  CHECK(collected.finished == 0);  // nothing read, nothing reported
  SourceManager sources;
  driver::EncodeOptions elsewhere;
  elsewhere.output_file = temp.write("out.spb", "");
  CHECK(driver::encode({input}, elsewhere, sources, collected).outcome == driver::Outcome::ok);
}

namespace {

// What convert wrote before it streamed: every input read whole, merged,
// and the playbook written at once.
std::string written_whole(const std::vector<std::string>& paths, driver::Target to, bool strip = false) {
  SourceManager sources;
  DiagnosticEngine diagnostics;
  driver::Inputs inputs = driver::read_inputs(paths, sources, diagnostics);
  REQUIRE_FALSE(diagnostics.has_errors());
  ir::Playbook book = driver::merge(inputs.files);
  switch (to) {
    case driver::Target::sexpr: return write_sexpr(book);
    case driver::Target::xml: return write_xml(book);
    case driver::Target::dot: return write_dot(book, driver::dot_options_for(book));
    case driver::Target::binary: return write_binary(book, diagnostics, BinaryWriteOptions{strip}).value_or("");
  }
  return {};
}

std::vector<std::string> several_examples() {
  const std::string dir = SETPLAY_EXAMPLES_DIR;
  return {dir + "/restarts-playbook.setplay", dir + "/fig10-simpleCorner.setplay", dir + "/corner-short.setplay"};
}

}  // namespace

TEST_CASE("convert with a sink writes a setplay at a time: the text of the merged playbook", "[driver]") {
  const std::vector<std::string> inputs = several_examples();
  for (driver::Target to : {driver::Target::sexpr, driver::Target::xml, driver::Target::dot}) {
    std::vector<std::string> pieces;
    driver::ConvertOptions options;
    options.to = to;
    options.sink = [&](std::string_view piece) { pieces.emplace_back(piece); };
    SourceManager sources;
    driver::CollectingConsumer collected;
    driver::ConvertResult result = driver::convert(inputs, options, sources, collected);
    REQUIRE(result.outcome == driver::Outcome::ok);
    CHECK(result.output.empty());
    std::string joined;
    for (const std::string& piece : pieces) joined += piece;
    CHECK(joined == written_whole(inputs, to));
    CHECK(pieces.size() >= 3);  // four setplays: handed over while reading, not at the end
  }
}

TEST_CASE("convert to binary in two passes gives the bytes of the merged playbook", "[driver]") {
  TempFiles temp;
  const std::vector<std::string> examples = several_examples();
  // Stripped binaries have invented names, numbered again in the merge.
  SourceManager encode_sources;
  driver::CollectingConsumer encoded;
  driver::EncodeOptions strip;
  strip.strip = true;
  const std::string a = temp.write("a.spb", driver::encode({examples[0]}, strip, encode_sources, encoded).output);
  const std::string b = temp.write("b.spb", driver::encode({examples[1]}, strip, encode_sources, encoded).output);
  for (const std::vector<std::string>& inputs :
       {examples, std::vector<std::string>{a, examples[2], b}, std::vector<std::string>{examples[2], a, b}}) {
    for (bool stripped : {false, true}) {
      SourceManager sources;
      driver::CollectingConsumer collected;
      driver::ConvertOptions options;
      options.to = driver::Target::binary;
      options.strip = stripped;
      driver::ConvertResult result = driver::convert(inputs, options, sources, collected);
      REQUIRE(result.outcome == driver::Outcome::ok);
      CHECK(result.output == written_whole(inputs, driver::Target::binary, stripped));
    }
  }
  // And the text of the same merge, whose held setplays come after the streamed ones.
  const std::vector<std::string> mixed{examples[2], a, examples[0], b};
  SourceManager sources;
  driver::CollectingConsumer collected;
  driver::ConvertOptions options;
  options.to = driver::Target::sexpr;
  CHECK(driver::convert(mixed, options, sources, collected).output == written_whole(mixed, driver::Target::sexpr));
}
