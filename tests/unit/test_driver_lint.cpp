// driver::lint without the CLI: a consumer that collects what it is handed.
#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "setplay/driver/lint.hpp"
#include "temp_files.hpp"

using namespace setplay;

namespace {

const std::string kExample = std::string(SETPLAY_EXAMPLES_DIR) + "/fig10-simpleCorner.setplay";

// Fig. 10 as the paper prints it, without the example's `:id 0`: SP1301 under --compat.
std::string without_id(TempFiles& temp) {
  std::ifstream in(kExample, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  s.erase(s.find(" :id 0"), 6);
  return temp.write("fig10-no-id.setplay", s);
}

std::size_t count(const std::vector<Diagnostic>& found, DiagnosticKind kind) {
  return static_cast<std::size_t>(
      std::count_if(found.begin(), found.end(), [&](const Diagnostic& d) { return d.kind == kind; }));
}

std::vector<std::string> codes_and_messages(const std::vector<Diagnostic>& found) {
  std::vector<std::string> out;
  for (const Diagnostic& d : found) out.push_back(std::string(d.code()) + " " + d.message);
  return out;
}

}  // namespace

TEST_CASE("lint reads, checks and reports through a consumer", "[driver]") {
  TempFiles temp;
  const std::string broken = temp.write("broken.setplay", "(setplay :name broken :bogus 1)\n");
  driver::LintOptions options;
  options.checks.compat_libsetplay = true;  // no `:id`: SP1301, a warning
  driver::CollectingConsumer collected;
  driver::LintResult result = driver::lint({without_id(temp), broken}, options, collected);

  CHECK(collected.finished == 1);
  CHECK(collected.summary.files == 2);
  CHECK(collected.diagnostics.size() == result.diagnostics.size());
  CHECK(result.has_errors());
  CHECK_FALSE(result.io_failed);
  CHECK(count(result.diagnostics, DiagnosticKind::compat_missing_id) == 1);
  CHECK(count(result.diagnostics, DiagnosticKind::unknown_keyword) == 1);
  CHECK(result.summary.warnings >= 1);
  // Reported in input order: every finding of the first file comes first.
  auto first_of_second = std::find_if(result.diagnostics.begin(), result.diagnostics.end(),
                                      [](const Diagnostic& d) { return d.location.file == 1; });
  CHECK(std::all_of(first_of_second, result.diagnostics.end(), [](const Diagnostic& d) { return d.location.file == 1; }));
  CHECK(first_of_second != result.diagnostics.begin());
}

TEST_CASE("lint applies the policy once, to the merged findings", "[driver]") {
  TempFiles temp;
  const std::string broken = temp.write("broken.setplay", "(setplay :name broken :bogus 1)\n");
  driver::LintOptions options;
  options.checks.compat_libsetplay = true;
  const std::string example = without_id(temp);
  SourceManager plain_sources;
  driver::LintResult plain = driver::lint({example, broken}, options, plain_sources);
  REQUIRE(plain.summary.warnings > 0);

  SECTION("--werror makes every warning an error") {
    options.policy.warnings_as_errors = true;
    SourceManager sources;
    driver::LintResult strict = driver::lint({example, broken}, options, sources);
    CHECK(strict.summary.warnings == 0);
    CHECK(strict.summary.errors == plain.summary.errors + plain.summary.warnings);
  }
  SECTION("--disable drops a warning") {
    options.policy.disabled = {"SP1301"};
    SourceManager sources;
    driver::LintResult quiet = driver::lint({example, broken}, options, sources);
    CHECK(count(quiet.diagnostics, DiagnosticKind::compat_missing_id) == 0);
    CHECK(quiet.summary.warnings == plain.summary.warnings - 1);
  }
  SECTION("the error cap counts the whole run, and says so once") {
    const std::string also_broken = temp.write("also.setplay", "(setplay :name also :bogus 1)\n");
    options.max_errors = 1;
    SourceManager sources;
    driver::LintResult capped = driver::lint({broken, also_broken}, options, sources);
    CHECK(capped.summary.errors == 1);
    CHECK(count(capped.diagnostics, DiagnosticKind::too_many_errors) == 1);
    CHECK(capped.diagnostics.back().kind == DiagnosticKind::too_many_errors);
  }
}

TEST_CASE("lint's findings do not depend on the number of jobs", "[driver]") {
  TempFiles temp;
  std::vector<std::string> paths;
  for (int i = 0; i < 6; ++i) {
    paths.push_back(temp.write("f" + std::to_string(i) + ".setplay",
                               "(setplay :name s" + std::to_string(i) + " :bogus " + std::to_string(i) + ")\n"));
  }
  paths.push_back(kExample);
  driver::LintOptions options;
  options.max_errors = 0;
  options.jobs = 1;
  SourceManager one_sources, many_sources;
  driver::LintResult one = driver::lint(paths, options, one_sources);
  options.jobs = 4;
  driver::LintResult many = driver::lint(paths, options, many_sources);
  CHECK(codes_and_messages(one.diagnostics) == codes_and_messages(many.diagnostics));
  CHECK(one.summary.errors >= 6);
}

TEST_CASE("lint reports a path it cannot read, and the JSON consumer counts files", "[driver]") {
  TempFiles temp;
  const std::string missing = temp.write("present.setplay", "") + ".missing";
  driver::LintOptions options;
  SourceManager sources;
  driver::LintResult result = driver::lint({missing, kExample}, options, sources);
  CHECK(result.io_failed);
  CHECK(count(result.diagnostics, DiagnosticKind::cannot_read) == 1);

  std::ostringstream out;
  driver::JsonConsumer json(out);
  driver::report(result, sources, json);
  auto document = nlohmann::json::parse(out.str());
  CHECK(document["summary"]["files"] == 1);
  CHECK(document["diagnostics"][0]["code"] == "SP0901");
}

TEST_CASE("lint_text finds what lint finds in the same text", "[driver]") {
  const std::string text = "(setplay :name broken :bogus 1)\n";
  std::vector<Diagnostic> found = driver::lint_text("broken.setplay", text, {});
  REQUIRE_FALSE(found.empty());
  CHECK(found.front().kind == DiagnosticKind::unknown_keyword);
}
