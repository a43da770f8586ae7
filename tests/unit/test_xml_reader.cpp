// The XML reader: the same IR and, for the same mistake, the same diagnostic
// codes as the s-expression reader; positions; limits; detection.
#include <chrono>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "ir_compare.hpp"
#include "setplay/backends/sexpr_writer.hpp"
#include "setplay/backends/xml_writer.hpp"
#include "setplay/diagnostics/render.hpp"
#include "setplay/frontend/read.hpp"

using namespace setplay;

namespace {

struct Read {
  SourceManager sources;
  DiagnosticEngine diags;
  ir::Playbook book;
  std::vector<std::string> codes() const {
    std::vector<std::string> out;
    for (const auto& d : diags.diagnostics()) out.emplace_back(d.code());
    return out;
  }
};

std::unique_ptr<Read> read(std::string_view text, ReadOptions options = {}) {
  auto r = std::make_unique<Read>();
  r->book = read_buffer(text, "t", r->sources, r->diags, options);
  return r;
}

// A one-step setplay in XML with `step_body` inside `<step id="0">` (after
// the participants) and `extra` inside `<setplay>`.
std::string xml_play(std::string_view step_body, std::string_view step_attributes = "",
                     std::string_view extra = "") {
  return fmt::format(
      "<playbook xmlns=\"urn:setplaytool:setplay\" formatVersion=\"1\">\n"
      "<setplay name=\"s\">{}\n"
      "<players><playerRole roleName=\"a\"/></players>\n"
      "<steps><step id=\"0\"{}>\n"
      "<participants><playerRole roleName=\"a\"/></participants>\n"
      "{}\n"
      "</step></steps></setplay></playbook>\n",
      extra, step_attributes, step_body);
}

std::string sexpr_play(std::string_view step_body, std::string_view step_keys = "") {
  return fmt::format(
      "(setplay :name s :players (list (playerRole :roleName a))\n"
      " :steps (seq (step :id 0 {} :participants (list a)\n {})))\n",
      step_keys, step_body);
}

constexpr std::string_view kLead = "<leadPlayer><playerRole roleName=\"a\"/></leadPlayer>";
constexpr std::string_view kFinish = "<transitions><finish/></transitions>";

}  // namespace

TEST_CASE("the syntax is detected from the content", "[xml]") {
  CHECK(detect_format("<playbook/>") == InputFormat::xml);
  CHECK(detect_format(" \n\t<?xml version=\"1.0\"?>") == InputFormat::xml);
  CHECK(detect_format("\xEF\xBB\xBF<playbook/>") == InputFormat::xml);
  CHECK(detect_format("(setplay)") == InputFormat::sexpr);
  CHECK(detect_format("; <not xml>\n(setplay)") == InputFormat::sexpr);
  CHECK(detect_format("") == InputFormat::sexpr);
  // ... and can be forced.
  ReadOptions as_xml;
  as_xml.format = InputFormat::xml;
  CHECK(read(sexpr_play(":leadPlayer a :transitions (list)"), as_xml)->codes() == std::vector<std::string>{"SP0301"});
}

TEST_CASE("an XML playbook reads to the same IR as its s-expression text", "[xml]") {
  std::string text = sexpr_play(
      ":condition (and (playm ck_our) (bpos :region (arc :center (pt ball) :radius_large 5)))"
      " :leadPlayer a :transitions (list (finish :directives (do :players a :actions (shoot))))",
      ":waitTime 4.5");
  auto s = read(text);
  REQUIRE(s->codes().empty());
  DiagnosticEngine checks;
  REQUIRE(check_xml(s->book, checks));
  auto x = read(write_xml(s->book));
  REQUIRE(x->codes().empty());
  // Reference spellings (`:players a`, not `(playerRole :roleName a)`) are those of the
  // canonical text; list spellings are not (it writes one player or action bare).
  auto canonical = read(write_sexpr(s->book));
  CHECK(testing::ir_difference(canonical->book, x->book, {.list_spelling = false}).value_or("") == "");
  CHECK(write_sexpr(x->book) == write_sexpr(s->book));
}

TEST_CASE("the same mistake gets the same code in both syntaxes", "[xml]") {
  struct Case {
    std::string sexpr, xml;
  };
  std::vector<Case> cases = {
      // unknown keyword (with the suggestion taken, so nothing else is missing)
      {sexpr_play(":leadPlayr a :transitions (list (finish))"),
       xml_play("<leadPlayr><playerRole roleName=\"a\"/></leadPlayr><transitions><finish/></transitions>")},
      // missing keyword
      {sexpr_play(":transitions (list (finish))"), xml_play(kFinish)},
      // repeated keyword
      {sexpr_play(":leadPlayer a :leadPlayer a :transitions (list (finish))"),
       xml_play(std::string(kLead) + std::string(kLead) + std::string(kFinish))},
      // unknown play mode, unknown form, wrong kind of form
      {sexpr_play(":condition (playm corner_our) :leadPlayer a :transitions (list (finish))"),
       xml_play("<condition><playm mode=\"corner_our\"/></condition>" + std::string(kLead) + std::string(kFinish))},
      {sexpr_play(":leadPlayer a :transitions (list (finnish))"),
       xml_play(std::string(kLead) + "<transitions><finnish/></transitions>")},
      {sexpr_play(":leadPlayer a :transitions (list (shoot))"),
       xml_play(std::string(kLead) + "<transitions><shoot/></transitions>")},
      // values
      {sexpr_play(":leadPlayer a :transitions (list (finish))", ":waitTime -1"),
       xml_play(std::string(kLead) + std::string(kFinish), " waitTime=\"-1\"")},
      {sexpr_play(":leadPlayer a :transitions (list (nextStep :id 1.5))"),
       xml_play(std::string(kLead) + "<transitions><nextStep id=\"1.5\"/></transitions>")},
      {sexpr_play(":leadPlayer (player :team ours :number 3) :transitions (list (finish))"),
       xml_play("<leadPlayer><player team=\"ours\" number=\"3\"/></leadPlayer>" + std::string(kFinish))},
      {sexpr_play(":leadPlayer (player :team our :number 12) :transitions (list (finish))"),
       xml_play("<leadPlayer><player team=\"our\" number=\"12\"/></leadPlayer>" + std::string(kFinish))},
      {sexpr_play(":condition (time =< 3) :leadPlayer a :transitions (list (finish))"),
       xml_play("<condition><time op=\"=&lt;\" value=\"3\"/></condition>" + std::string(kLead) + std::string(kFinish))},
      {sexpr_play(":condition (bpos :region (pt :x 4.5.6 :y 0)) :leadPlayer a :transitions (list (finish))"),
       xml_play("<condition><bpos><region><pt x=\"4.5.6\" y=\"0\"/></region></bpos></condition>" + std::string(kLead) +
                std::string(kFinish))},
      // arity, alternatives
      {sexpr_play(":condition (not) :leadPlayer a :transitions (list (finish))"),
       xml_play("<condition><not/></condition>" + std::string(kLead) + std::string(kFinish))},
      {sexpr_play(":leadPlayer a :transitions (list (finish :directives (do :players a :actions (bto))))"),
       xml_play(std::string(kLead) + "<transitions><finish><directives><do><players><playerRole roleName=\"a\"/></players>"
                                     "<actions><bto/></actions></do></directives></finish></transitions>")},
      {sexpr_play(":condition (bpos :region (pt ball :x 1)) :leadPlayer a :transitions (list (finish))"),
       xml_play("<condition><bpos><region><pt x=\"1\"><ball/></pt></region></bpos></condition>" + std::string(kLead) +
                std::string(kFinish))},
      {sexpr_play(":condition (bpos :region (+ (pt ball) (pt ball) (pt ball))) :leadPlayer a :transitions (list (finish))"),
       xml_play("<condition><bpos><region><sum><pt><ball/></pt><pt><ball/></pt><pt><ball/></pt></sum></region></bpos>"
                "</condition>" + std::string(kLead) + std::string(kFinish))},
      {sexpr_play(":condition (bpos :region (+ (pt ball))) :leadPlayer a :transitions (list (finish))"),
       xml_play("<condition><bpos><region><sum><pt><ball/></pt></sum></region></bpos></condition>" + std::string(kLead) +
                std::string(kFinish))},
      {sexpr_play(":condition (bpos :region (triang :points (list (pt ball) (pt ball)))) :leadPlayer a :transitions (list (finish))"),
       xml_play("<condition><bpos><region><triang><points><pt><ball/></pt><pt><ball/></pt></points></triang></region></bpos>"
                "</condition>" + std::string(kLead) + std::string(kFinish))},
      // an empty list where one is required
      {sexpr_play(":leadPlayer a :transitions (list (finish :directives (do :players (list) :actions (shoot))))"),
       xml_play(std::string(kLead) + "<transitions><finish><directives><do><players/><actions><shoot/></actions>"
                                     "</do></directives></finish></transitions>")},
  };
  for (const Case& c : cases) {
    INFO(c.sexpr << "\n" << c.xml);
    auto s = read(c.sexpr);
    auto x = read(c.xml);
    CHECK_FALSE(s->codes().empty());
    CHECK(s->codes() == x->codes());
  }
}

TEST_CASE("XML positions: columns for tags and attributes, lines for text", "[xml]") {
  auto r = read(xml_play(std::string(kLead) + std::string(kFinish), " waitTime=\"x\""));
  REQUIRE(r->codes() == std::vector<std::string>{"SP0110"});
  const Diagnostic& d = r->diags.diagnostics()[0];
  CHECK(d.location.precision == Precision::column);
  CHECK(format_location(d.location, r->sources) == "t:4:31");

  auto t = read(xml_play(std::string(kLead) + "<transitions>hello</transitions>"));
  REQUIRE(t->codes() == std::vector<std::string>{"SP0306"});
  CHECK(t->diags.diagnostics()[0].location.precision == Precision::line);
  CHECK(format_location(t->diags.diagnostics()[0].location, t->sources) == "t:6");

  // IR ranges point at the element's `<name`.
  auto ok = read(xml_play(std::string(kLead) + std::string(kFinish)));
  REQUIRE(ok->codes().empty());
  const SourceFile& file = ok->sources.file(ok->book.file);
  auto at = file.line_column(ok->book.setplays[0].steps[0].range.begin);
  CHECK(at.line == 4);
  CHECK(at.column == 8);
}

TEST_CASE("comments attach to the same nodes as in the s-expression syntax", "[xml]") {
  auto r = read(
      "<!-- before the root -->\n"
      "<playbook xmlns=\"urn:setplaytool:setplay\" formatVersion=\"1\">\n"
      "<setplay name=\"s\"><players><playerRole roleName=\"a\"/></players>\n"
      "<steps><step id=\"0\"><participants><!-- p --><playerRole roleName=\"a\"/></participants>\n"
      "<!-- two\n lines -->\n"
      "<leadPlayer><!-- in a holder --><playerRole roleName=\"a\"/></leadPlayer>\n"
      "<condition><!-- the condition's --><true/></condition>\n"
      "<transitions/></step></steps></setplay>\n"
      "<!-- at the end -->\n"
      "</playbook>\n"
      "<!-- after the root -->\n");
  REQUIRE(r->codes().empty());
  const ir::Setplay& sp = r->book.setplays.at(0);
  CHECK(sp.comments == ir::Comments{" before the root"});
  const ir::Step& step = sp.steps.at(0);
  CHECK(step.participants.at(0).comments == ir::Comments{" p"});
  CHECK(step.comments == ir::Comments{" two", " lines", " in a holder"});
  CHECK(step.condition->comments == ir::Comments{" the condition's"});
  CHECK(r->book.trailing_comments == ir::Comments{" at the end", " after the root"});
}

TEST_CASE("comments survive XML whatever they hold", "[xml]") {
  // Random bodies over an alphabet of the awkward: `-`, `\`, `x`, CR, controls,
  // U+FFFE, multi-byte UTF-8.
  static const std::vector<std::string> kPieces = {"-", "--", "\\", "\\x", "x4", "\r", "\x01", "\x1F", "\t", " ",
                                                   "\xEF\xBF\xBE", "\xC3\xA9", "a", ">", "<", "&"};
  std::uint64_t state = 7;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<std::size_t>(state >> 33);
  };
  for (int round = 0; round < 500; ++round) {
    std::string body;
    std::size_t n = next() % 8;
    for (std::size_t i = 0; i < n; ++i) body += kPieces[next() % kPieces.size()];
    while (!body.empty() && body.back() == '\r') body.pop_back();  // what the s-expression reader drops
    ir::Playbook book;
    book.trailing_comments = {body, body + "-"};
    auto back = read(write_xml(book));
    INFO("round " << round << ": " << body);
    REQUIRE(back->codes().empty());
    CHECK(back->book.trailing_comments == book.trailing_comments);
  }
}

TEST_CASE("a DOCTYPE is refused at once, deep nesting before tinyxml2 recurses", "[xml]") {
  auto start = std::chrono::steady_clock::now();
  std::string laughs = "<!DOCTYPE l [<!ENTITY a \"aaaaaaaaaa\"><!ENTITY b \"&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;\">]><playbook>&b;</playbook>";
  CHECK(read(laughs)->codes() == std::vector<std::string>{"SP0302"});

  std::string deep = "<playbook xmlns=\"urn:setplaytool:setplay\" formatVersion=\"1\">";
  for (int i = 0; i < 1000000; ++i) deep += "<a>";
  for (int i = 0; i < 1000000; ++i) deep += "</a>";
  deep += "</playbook>";
  CHECK(read(deep)->codes() == std::vector<std::string>{"SP0103"});
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(10));

  // ReadOptions::max_depth lowers the limit.
  ReadOptions shallow;
  shallow.max_depth = 4;
  CHECK(read(xml_play(std::string(kLead) + std::string(kFinish)), shallow)->codes() == std::vector<std::string>{"SP0103"});
}

TEST_CASE("free text comes back verbatim and must balance", "[xml]") {
  for (std::string text : {"", " ", " \n\t\r ", "a\r\nb", "x < y && y > z ]]>", "(one (two)) three", "caf\xC3\xA9"}) {
    ir::Playbook book;
    ir::Setplay sp;
    sp.name = "s";
    sp.comment = ir::FreeText{text, {}};
    sp.players.items.push_back(ir::PlayerRef{ir::RoleRef{"a", false, {}}, {}});
    ir::Step step;
    step.participants.push_back(ir::Participation{ir::PlayerRef{ir::RoleRef{"a", true, {}}, {}}, std::nullopt, {}, {}});
    step.lead_player = ir::PlayerRef{ir::RoleRef{"a", true, {}}, {}};
    sp.steps.push_back(std::move(step));
    book.setplays.push_back(std::move(sp));
    auto back = read(write_xml(book));
    INFO("text: " << text);
    REQUIRE(back->codes().empty());
    CHECK(back->book.setplays.at(0).comment->text == text);
  }
  CHECK(read(xml_play(std::string(kLead) + std::string(kFinish), "", "<comment>a) (b</comment>"))->codes() ==
        std::vector<std::string>{"SP0307"});
}

TEST_CASE("a misspelt key gets no did-you-mean for a key the form gives already", "[xml]") {
  auto with = [](std::string_view attributes) {
    return fmt::format(
        "<playbook xmlns=\"urn:setplaytool:setplay\" formatVersion=\"1\">\n"
        "<setplay {}>\n"
        "<players><playerRole roleName=\"a\"/></players>\n"
        "<steps><step id=\"0\"><participants><playerRole roleName=\"a\"/></participants>\n"
        "<leadPlayer><playerRole roleName=\"a\"/></leadPlayer><transitions><finish/></transitions>\n"
        "</step></steps></setplay></playbook>\n",
        attributes);
  };
  SECTION("alone, `nme` means `name`") {
    auto r = read(with("nme=\"s\""));
    REQUIRE(r->codes() == std::vector<std::string>{"SP0105"});
    const Diagnostic& d = r->diags.diagnostics().front();
    CHECK(d.message.find("did you mean `name`") != std::string::npos);
    REQUIRE(d.fixits.size() == 1);
    CHECK(d.fixits[0].replacement == "name");
  }
  for (std::string_view attributes : {"nme=\"s\" name=\"t\"", "name=\"t\" nme=\"s\""}) {
    DYNAMIC_SECTION("beside `name`: " << attributes) {
      auto r = read(with(attributes));
      // Only the unknown key: neither a suggestion nor a `name` given twice.
      REQUIRE(r->codes() == std::vector<std::string>{"SP0105"});
      const Diagnostic& d = r->diags.diagnostics().front();
      CHECK(d.message.find("did you mean") == std::string::npos);
      CHECK(d.fixits.empty());
    }
  }
}

TEST_CASE("a misspelt element is renamed in its start and its end tag", "[xml]") {
  const std::string text = xml_play("<leadPlayer><playerRole roleName=\"a\"/></leadPlayer>"
                                    "<transitions><nextStp id=\"0\"><condition><true/></condition></nextStp>"
                                    "</transitions>");
  auto r = read(text);
  REQUIRE_FALSE(r->diags.diagnostics().empty());
  const Diagnostic& d = r->diags.diagnostics().front();
  CHECK(d.message.find("did you mean `<nextStep>`") != std::string::npos);
  REQUIRE(d.fixits.size() == 2);
  CHECK(d.fixits[0].location.range.begin == text.find("<nextStp") + 1);
  CHECK(d.fixits[1].location.range.begin == text.find("</nextStp") + 2);
  for (const FixIt& f : d.fixits) {
    CHECK(f.replacement == "nextStep");
    CHECK(f.location.range.end - f.location.range.begin == std::string_view("nextStp").size());
  }
  SECTION("an empty-element tag has one name to fix") {
    auto empty = read(xml_play("<leadPlayer><playerRole roleName=\"a\"/></leadPlayer><transitions><finsh/></transitions>"));
    REQUIRE_FALSE(empty->diags.diagnostics().empty());
    CHECK(empty->diags.diagnostics().front().fixits.size() == 1);
  }
}
