// The state diagram's DOT has none of the edge patterns that made `dot` slow
// (issue 19; docs/performance.md, "State diagrams"), over every example and
// generated playbooks:
// - no node but a step receives edges from more than one step (a shared
//   finish or abort sink with an edge from every step made 100 steps take
//   minutes);
// - no edge has a `label` (real labels double the ranks and route a wide
//   virtual node along every long edge): numbers are tail labels;
// - one edge per transition plus the start edge, nothing for abortTime or
//   abortCond;
// - one setplay is not wrapped in a cluster, several are packed.
#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "ir_generator.hpp"
#include "setplay/backends/dot_writer.hpp"
#include "setplay/frontend/read.hpp"

using namespace setplay;

namespace {

struct Edge {
  std::string from, to, attributes;
};

std::vector<Edge> edges_of(const std::string& dot) {
  static const std::regex edge(R"(^\s*(\S+) -> (\S+) \[(.*)\];$)");
  std::vector<Edge> out;
  std::istringstream lines(dot);
  std::string line;
  std::smatch m;
  while (std::getline(lines, line)) {
    if (std::regex_match(line, m, edge)) out.push_back({m[1], m[2], m[3]});
  }
  return out;
}

bool is_step(const std::string& node) {
  static const std::regex step(R"(sp\d+_s\d+)");
  return std::regex_match(node, step);
}

std::size_t expected_edges(const ir::Playbook& book) {
  std::size_t n = 0;
  for (const ir::Setplay& sp : book.setplays) {
    if (!sp.steps.empty()) ++n;  // start
    for (const ir::Step& step : sp.steps) n += step.transitions.size();
  }
  return n;
}

void check_shape(const ir::Playbook& book) {
  const std::string dot = write_dot(book);
  const std::vector<Edge> edges = edges_of(dot);
  CHECK(edges.size() == expected_edges(book));
  std::map<std::string, std::set<std::string>> sources;
  static const std::regex label(R"((^|[ ,])label=)");
  for (const Edge& e : edges) {
    INFO(e.from << " -> " << e.to << " [" << e.attributes << "]");
    CHECK_FALSE(std::regex_search(e.attributes, label));
    if (!is_step(e.to)) sources[e.to].insert(e.from);
  }
  for (const auto& [node, from] : sources) {
    INFO(node << " has edges from " << from.size() << " nodes");
    CHECK(from.size() == 1);
  }
  // Stubs are one per transition: no two edges end in the same one.
  std::map<std::string, int> into;
  for (const Edge& e : edges) {
    if (!is_step(e.to)) CHECK(++into[e.to] == 1);
  }
  const bool clustered = dot.find("subgraph cluster_") != std::string::npos;
  CHECK(clustered == (book.setplays.size() > 1));
  CHECK((dot.find("pack=true") != std::string::npos) == (book.setplays.size() != 1));
}

}  // namespace

TEST_CASE("the DOT of every example has no slow edge pattern", "[dot]") {
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SETPLAY_EXAMPLES_DIR)) {
    if (entry.path().extension() != ".setplay") continue;
    INFO(entry.path());
    SourceManager sources;
    DiagnosticEngine diagnostics;
    auto book = read_file(entry.path().string(), sources, diagnostics);
    REQUIRE(book.has_value());
    check_shape(*book);
    ++files;
  }
  CHECK(files >= 5);
}

TEST_CASE("the DOT of generated playbooks has no slow edge pattern", "[dot]") {
  testing::GeneratorOptions options;
  options.max_setplays = 4;
  options.max_steps = 12;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    INFO("seed " << seed);
    check_shape(testing::generate_playbook(seed, options));
  }
}

TEST_CASE("steps that all finish or abort get a stub each, and abortTime no edge", "[dot]") {
  SourceManager sources;
  DiagnosticEngine diagnostics;
  std::string text =
      "(setplay :name s :id 1 :players (list (playerRole :roleName a)) :abortCond (time > 90)\n :steps (seq\n";
  for (int i = 0; i < 20; ++i) {
    text += "(step :id " + std::to_string(i) + " :abortTime 5 :participants (list a) :leadPlayer a :transitions (list " +
            (i + 1 < 20 ? "(nextStep :id " + std::to_string(i + 1) + " :condition (time > 1)) " : std::string()) +
            "(finish :condition (time > 2)) (abort :condition (time > 3))))\n";
  }
  text += "))\n";
  auto book = read_buffer(text, "s.setplay", sources, diagnostics);
  REQUIRE_FALSE(diagnostics.has_errors());
  check_shape(book);
  const std::string dot = write_dot(book);
  CHECK(dot.find("abort after 5") != std::string::npos);
  CHECK(dot.find("abortCond") != std::string::npos);
}
