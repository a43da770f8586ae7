#include <regex>
#include <set>
#include <string>

#include <catch2/catch.hpp>

#include "setplay/diagnostics/engine.hpp"

using namespace setplay;

TEST_CASE("every diagnostic kind has a unique, well-formed code", "[registry]") {
  std::set<std::string> codes;
  const std::regex code_shape("SP[0-9]{4}");
  for (DiagnosticKind kind : all_diagnostic_kinds()) {
    const DiagnosticInfo& i = info(kind);
    INFO(i.name);
    CHECK(std::regex_match(std::string(i.code), code_shape));
    CHECK(codes.insert(std::string(i.code)).second);
    // House style: lower case start, no final period.
    REQUIRE_FALSE(i.format.empty());
    CHECK_FALSE(std::isupper(static_cast<unsigned char>(i.format.front())));
    CHECK(i.format.back() != '.');
  }
}

TEST_CASE("the engine counts, caps and hands over diagnostics", "[registry]") {
  DiagnosticEngine engine(2);
  engine.report(diag::nul_byte(Location{}));
  CHECK_FALSE(engine.limit_reached());
  engine.report(diag::nul_byte(Location{}));
  CHECK(engine.limit_reached());
  engine.report(diag::nul_byte(Location{}));  // dropped
  CHECK(engine.error_count() == 2);
  auto taken = engine.take();
  REQUIRE(taken.size() == 3);  // two errors and the "too many errors" notice
  CHECK(taken.back().kind == DiagnosticKind::too_many_errors);
  CHECK(taken.back().severity == Severity::note);
  CHECK(engine.diagnostics().empty());
}

TEST_CASE("factories format their message from the registry", "[registry]") {
  auto d = diag::unknown_keyword(Location{}, ":foo", "step");
  CHECK(d.message == "unknown keyword `:foo` in `step`");
  CHECK(d.code() == "SP0105");
  CHECK(d.severity == Severity::error);
}

// The group lines of the registry stand where the code ranges change: a row
// added under the wrong marker fails here.
TEST_CASE("every kind's group agrees with its code range", "[registry]") {
  auto expected = [](std::string_view code) {
    int hundreds = std::stoi(std::string(code.substr(2, 2)));
    if (hundreds <= 2) return DiagnosticGroup::reader;
    if (hundreds == 3) return DiagnosticGroup::xml;
    if (hundreds == 4) return DiagnosticGroup::binary;
    if (hundreds == 9) return DiagnosticGroup::driver;
    if (hundreds == 12) return DiagnosticGroup::league;
    if (hundreds == 13) return DiagnosticGroup::compat;
    return DiagnosticGroup::semantic;
  };
  for (DiagnosticKind kind : all_diagnostic_kinds()) {
    const DiagnosticInfo& i = info(kind);
    INFO(i.code << " is in group " << name(i.group));
    CHECK(i.group == expected(i.code));
    CHECK(is_check(i.group) == (i.code.substr(0, 3) == "SP1"));
  }
  CHECK(info(DiagnosticKind::compat_missing_id).group == DiagnosticGroup::compat);
  CHECK(info(DiagnosticKind::nul_byte).group == DiagnosticGroup::reader);
}
