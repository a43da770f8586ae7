#include <regex>
#include <set>
#include <string>
#include <vector>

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

namespace {
// Warnings and errors, a long quote to elide, a file's cap notice.
std::vector<Diagnostic> batch() {
  std::vector<Diagnostic> out;
  out.push_back(diag::unreachable_step(Location{}, 1));
  out.push_back(diag::unused_role(Location{}, std::string(300, 'r')));
  out.push_back(diag::nul_byte(Location{}));
  out.push_back(diag::too_many_errors(Location{}, 7));
  out.push_back(diag::unreachable_step(Location{}, 2));
  out.push_back(diag::nul_byte(Location{}));
  out.push_back(diag::unused_role(Location{}, "b"));
  return out;
}

std::vector<std::string> messages(const std::vector<Diagnostic>& ds) {
  std::vector<std::string> out;
  for (const Diagnostic& d : ds) out.push_back(std::string(d.code()) + " " + std::string(name(d.severity)) + " " + d.message);
  return out;
}
}  // namespace

// report_all and merge keep a batch's own array when nothing is kept yet:
// the result is that of reporting (admitting) each in turn, with the policy
// and the cap, into an empty engine and into one that holds some already.
TEST_CASE("a batch is reported as its diagnostics one by one", "[registry]") {
  for (std::size_t cap : {0, 1, 2, 3}) {
    for (bool werror : {false, true}) {
      for (std::size_t before : {0, 1}) {
        INFO("cap " << cap << ", werror " << werror << ", before " << before);
        DiagnosticPolicy policy{{"SP1101"}, {}, werror};
        DiagnosticEngine one(cap, policy), all(cap, policy), one_merged(cap, policy), merged(cap, policy);
        for (std::size_t i = 0; i < before; ++i) {
          for (DiagnosticEngine* e : {&one, &all, &one_merged, &merged}) e->report(diag::unused_role(Location{}, "x"));
        }
        for (Diagnostic& d : batch()) one.report(std::move(d));
        all.report_all(batch());
        for (Diagnostic& d : batch()) {
          if (d.kind == DiagnosticKind::too_many_errors) continue;
          if (d.message.size() > 256) continue;  // merge does not elide: compared below
          one_merged.report(std::move(d));
        }
        std::vector<Diagnostic> file = batch();
        file.erase(file.begin() + 1);
        merged.merge(std::move(file));
        CHECK(messages(all.diagnostics()) == messages(one.diagnostics()));
        CHECK(all.error_count() == one.error_count());
        CHECK(all.warning_count() == one.warning_count());
        CHECK(all.limit_reached() == one.limit_reached());
        CHECK(messages(merged.diagnostics()) == messages(one_merged.diagnostics()));
        CHECK(merged.error_count() == one_merged.error_count());
        CHECK(merged.limit_reached() == one_merged.limit_reached());
      }
    }
  }
  // The long quote is elided as report() does.
  DiagnosticEngine engine;
  engine.report_all(batch());
  CHECK(engine.diagnostics()[1].message.size() < 100);
}
