#include <catch2/catch.hpp>

#include "setplay/ir/ir.hpp"

using namespace setplay::ir;

TEST_CASE("every kick type and comparison operator parses back from its name", "[names]") {
  for (KickType t : {KickType::normal, KickType::fast, KickType::slow}) {
    auto parsed = parse_kick_type(name(t));
    REQUIRE(parsed.has_value());
    CHECK(*parsed == t);
  }
  for (CompareOp op : {CompareOp::lt, CompareOp::le, CompareOp::eq, CompareOp::ne, CompareOp::ge, CompareOp::gt}) {
    auto parsed = parse_compare_op(name(op));
    REQUIRE(parsed.has_value());
    CHECK(*parsed == op);
  }
  CHECK_FALSE(parse_kick_type("Fast").has_value());  // case matters
  CHECK_FALSE(parse_kick_type("").has_value());
  CHECK_FALSE(parse_compare_op("=").has_value());
}

TEST_CASE("operators from other languages suggest the one meant", "[names]") {
  CHECK(suggest_compare_op("=") == "==");
  CHECK(suggest_compare_op("=<") == "<=");
  CHECK(suggest_compare_op("<>") == "!=");
  CHECK(suggest_compare_op("ge") == ">=");
  // Every suggestion is itself an operator.
  for (auto alias : {"=", "=<", "=>", "<>", "=!", "lt", "le", "eq", "ne", "ge", "gt"}) {
    auto meant = suggest_compare_op(alias);
    REQUIRE(meant.has_value());
    CHECK(parse_compare_op(*meant).has_value());
  }
  CHECK_FALSE(suggest_compare_op("<=").has_value());  // already valid
  CHECK_FALSE(suggest_compare_op("~").has_value());
}
