// The XML reader parses one child of the root at a time (document.cpp): the
// IR, its positions, the comments and every diagnostic must be those of the
// one DOM of the whole document, byte for byte.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "document.hpp"
#include "setplay/backends/ir_dump.hpp"
#include "setplay/backends/sexpr_writer.hpp"
#include "setplay/backends/xml_writer.hpp"
#include "setplay/diagnostics/render.hpp"

using namespace setplay;

namespace {

using ReadEach = ir::Comments (*)(const SourceManager&, FileId, DiagnosticEngine&, const SetplayHandler&,
                                  const ReadOptions&);

// Everything a reader gives a caller, as text: the IR with positions, then
// each diagnostic as the terminal shows it.
std::string outcome(ReadEach read_each, const std::string& text, std::size_t max_errors) {
  SourceManager sources;
  FileId file = sources.add("t.xml", text);
  DiagnosticEngine diagnostics(max_errors);
  ir::Playbook book;
  book.file = file;
  book.trailing_comments = read_each(
      sources, file, diagnostics, [&](ir::Setplay&& sp) { book.setplays.push_back(std::move(sp)); }, ReadOptions{});
  std::string out = dump_ir(book, sources);
  for (const Diagnostic& d : diagnostics.diagnostics()) out += render(d, sources, {});
  return out;
}

void same_as_whole(const std::string& text, std::size_t max_errors = 0) {
  INFO(text);
  const std::string pieces = outcome(&xml::read_xml_each, text, max_errors);
  CHECK(pieces == outcome(&xml::read_xml_each_whole, text, max_errors));
}

std::string crlf(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '\n') out += '\r';
    out += c;
  }
  return out;
}

constexpr std::string_view kRoot = "<playbook xmlns=\"urn:setplaytool:setplay\" formatVersion=\"1\">";

// A setplay with `steps` steps, each with a mistake or two the reader or
// the checks report with columns (an unknown attribute, an unreachable step),
// and text where none belongs, which tinyxml2 gives lines only for.
std::string xml_setplay(std::string_view name, int steps) {
  std::string out = fmt::format("<setplay name=\"{}\">\n  <players><playerRole roleName=\"a\"/></players>\n  <steps>\n",
                                name);
  for (int i = 0; i < steps; ++i) {
    out += fmt::format(
        "    <step id=\"{}\" colour=\"red\">\n"
        "      <!-- step {} -->\n"
        "      <participants><playerRole roleName=\"a\"/></participants>\n"
        "      <leadPlayer><playerRole roleName=\"a\"/></leadPlayer>\n"
        "      <transitions><finish/></transitions>\n"
        "    </step>\n",
        i, i);
  }
  return out + "  stray\n  </steps>\n</setplay>";
}

std::string playbook(std::string_view prolog, std::string_view content, std::string_view epilog = "\n") {
  return fmt::format("{}{}{}</playbook>{}", prolog, kRoot, content, epilog);
}

}  // namespace

TEST_CASE("XML pieces: a long setplay, then more, with comments between them", "[xml][pieces]") {
  std::string content = "\n  <!-- before the first -->\n" + xml_setplay("long", 300) + "\n<!-- between -->\n\n" +
                        xml_setplay("after", 2) + "<!-- a --><!-- b -->" + xml_setplay("third", 1) +
                        "\n  <!-- after the last, in the root -->\n";
  std::string text = playbook("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- before the root -->\n", content,
                              "\n<!-- after the root -->\n");
  same_as_whole(text);
  same_as_whole(crlf(text));
  // The error cap stops the reader inside the long setplay, and after it.
  same_as_whole(text, 5);
  same_as_whole(text, 301);
}

TEST_CASE("XML pieces: the root's own checks, other children, empty roots", "[xml][pieces]") {
  same_as_whole(playbook("", "\n" + xml_setplay("a", 1) + "\n<note/>\n<setplay/>\n<other x=\"1\"><y/></other>\n"));
  same_as_whole("<playbook xmlns=\"urn:setplaytool:setplay\"\n    formatVersion=\"2\" colour=\"red\">\n" +
                xml_setplay("a", 1) + "</playbook>\n");
  same_as_whole("<playbook xmlns=\"urn:other\" formatVersion=\"1\">" + xml_setplay("a", 1) + "</playbook>");
  same_as_whole("<setplays xmlns=\"urn:setplaytool:setplay\" formatVersion=\"1\">" + xml_setplay("a", 1) + "</setplays>");
  same_as_whole("\xEF\xBB\xBF<playbook xmlns=\"urn:setplaytool:setplay\" formatVersion=\"1\"/>\n<!-- c -->");
  same_as_whole(playbook("<!-- only -->", "<!-- comments --> \n"));
  same_as_whole(playbook("", ""));
}

TEST_CASE("XML pieces: documents read whole or not at all", "[xml][pieces]") {
  // Text in the root: the one DOM of the whole document reads it.
  same_as_whole(playbook("", xml_setplay("a", 1) + "\nstray text\n" + xml_setplay("b", 1)));
  same_as_whole(playbook("", xml_setplay("a", 1) + "&#32;" + xml_setplay("b", 1)));
  same_as_whole(playbook("", xml_setplay("a", 1) + "<![CDATA[ ]]>" + xml_setplay("b", 1)));
  // Malformed: the prescan reports it and nothing is read, before and after.
  same_as_whole(playbook("", xml_setplay("a", 2) + "<?pi between?>" + xml_setplay("b", 1)));
  same_as_whole(playbook("", xml_setplay("a", 2) + "\n" + xml_setplay("b", 1) + "</extra>"));
  same_as_whole(std::string(kRoot) + xml_setplay("a", 2) + "\n<setplay name=\"b\">");
  same_as_whole(playbook("", xml_setplay("a", 2) + "<!-- a -- b -->"));
}

TEST_CASE("XML pieces: the examples as one XML playbook", "[xml][pieces]") {
  std::vector<std::filesystem::path> paths;
  for (const auto& entry : std::filesystem::directory_iterator(SETPLAY_EXAMPLES_DIR)) {
    if (entry.path().extension() == ".setplay") paths.push_back(entry.path());
  }
  std::sort(paths.begin(), paths.end());
  REQUIRE(!paths.empty());
  std::string all;
  for (const auto& path : paths) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    all += text.str() + "\n";
  }
  SourceManager sources;
  DiagnosticEngine diagnostics;
  ir::Playbook book = read_buffer(all, "examples", sources, diagnostics);
  REQUIRE(!diagnostics.has_errors());
  const std::string xml = write_xml(book);
  same_as_whole(xml);
  same_as_whole(crlf(xml));
}
