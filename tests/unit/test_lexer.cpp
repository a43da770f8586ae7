#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "lexer.hpp"

using namespace setplay;
using setplay::sexpr::Lexer;
using setplay::sexpr::TokenKind;

namespace {
struct Lexed {
  std::vector<std::pair<TokenKind, std::string>> tokens;
  std::vector<std::string> codes;
};

Lexed lex(std::string_view text) {
  DiagnosticEngine diags;
  Lexer lexer(text, 0, diags);
  Lexed out;
  for (auto t = lexer.next(); t.kind != TokenKind::eof; t = lexer.next()) out.tokens.emplace_back(t.kind, t.text);
  for (const auto& d : diags.diagnostics()) out.codes.emplace_back(d.code());
  return out;
}
}  // namespace

TEST_CASE("a name ends at a colon: `shooter:actions` is two tokens", "[lexer]") {
  auto l = lex("shooter:actions");
  REQUIRE(l.tokens.size() == 2);
  CHECK(l.tokens[0] == std::pair{TokenKind::name, std::string("shooter")});
  CHECK(l.tokens[1] == std::pair{TokenKind::keyword, std::string("actions")});
}

TEST_CASE("numbers: sign, fraction, exponent", "[lexer]") {
  for (std::string n : {"52", "-3.5", "4.5", "1e3", "+2", "-0.25E-2"}) {
    auto l = lex(n);
    REQUIRE(l.tokens.size() == 1);
    CHECK(l.tokens[0].first == TokenKind::number);
    CHECK(l.tokens[0].second == n);
  }
}

TEST_CASE("malformed numbers are one error token", "[lexer]") {
  for (std::string n : {"4.5.6", "12ab", "5."}) {
    auto l = lex(n);
    REQUIRE(l.tokens.size() == 1);
    CHECK(l.tokens[0].first == TokenKind::error);
    CHECK(l.codes == std::vector<std::string>{"SP0005"});
  }
}

TEST_CASE("names may hold digits, `_` and `-`; operators stand alone", "[lexer]") {
  auto l = lex("sl_1 far-left <= != + >");
  REQUIRE(l.tokens.size() == 6);
  CHECK(l.tokens[0].first == TokenKind::name);
  CHECK(l.tokens[1].second == "far-left");
  CHECK(l.tokens[2] == std::pair{TokenKind::op, std::string("<=")});
  CHECK(l.tokens[4] == std::pair{TokenKind::op, std::string("+")});
}

TEST_CASE("`:comment` takes balanced free text spanning lines", "[lexer]") {
  auto l = lex(":comment (Only (left) side.\n Pass: to shooter) :name");
  REQUIRE(l.tokens.size() == 3);
  CHECK(l.tokens[1] == std::pair{TokenKind::free_text, std::string("Only (left) side.\n Pass: to shooter")});
  CHECK(l.tokens[2].first == TokenKind::keyword);
}

TEST_CASE("unterminated free text is reported", "[lexer]") {
  auto l = lex(":comment (never closed");
  CHECK(l.codes == std::vector<std::string>{"SP0006"});
}

TEST_CASE("line comments are kept on the next token", "[lexer]") {
  DiagnosticEngine diags;
  Lexer lexer("; first\n;second\n(", 0, diags);
  auto t = lexer.next();
  CHECK(t.kind == TokenKind::lparen);
  ir::Comments comments;
  lexer.comments(t, comments);
  CHECK(comments == std::vector<std::string>{" first", "second"});
  CHECK(t.line_start);
  CHECK(t.column == 1);
}

TEST_CASE("bad bytes: NUL, broken UTF-8, quoted strings, stray characters", "[lexer]") {
  CHECK(lex(std::string("a\0b", 3)).codes == std::vector<std::string>{"SP0001"});
  CHECK(lex("a \xC3\x28 b").codes == std::vector<std::string>{"SP0002"});
  CHECK(lex("a \xff\xfe\xfd b").codes == std::vector<std::string>{"SP0002"});  // one per run
  CHECK(lex("\"text\"").codes == std::vector<std::string>{"SP0004"});
  CHECK(lex("a $ b").codes == std::vector<std::string>{"SP0003"});
  CHECK(lex("; caf\xC3\xA9 ok\n").codes.empty());  // UTF-8 is fine in comments
  CHECK(lex("; bad \xC0\xAF\n").codes == std::vector<std::string>{"SP0002"});  // overlong
}
