// Reading throughput: setplay::read_buffer on generated playbooks of 1, 10 and
// 100 MiB next to tinyxml2 and (when built with it) pugixml parsing the XML
// variant of the same playbook into a DOM, plus the hand-written examples.
// Inputs are generated (untimed) and verified once. All in memory: the
// process-level view, with I/O and start-up, is run_bench.py's.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <tinyxml2.h>
#ifdef SETPLAY_HAVE_PUGIXML
#include <pugixml.hpp>
#endif

#include "generator.hpp"
#include "setplay/diagnostics/engine.hpp"
#include "setplay/diagnostics/render.hpp"
#include "setplay/frontend/read.hpp"
#include "setplay/semantic/check.hpp"

namespace {

// run_bench.sh passes the same seed to setplay-gen: both see the same bytes.
constexpr std::uint64_t kSeed = 20100601;
constexpr std::size_t kMiB = std::size_t{1} << 20;

bool g_failed = false;  // a verification failed: the run must not look green

struct Input {
  std::string sexpr;
  std::string xml;
  std::size_t setplays = 0;
  std::string error;  // empty when the input verified
};

// Empty if `text` reads and checks without an error, else the first error.
// Warnings are allowed: the IR generator makes valid, not tidy, plays, and a
// warning does not change what the reader has to do.
std::string verify_sexpr(const std::string& text, std::size_t expected_setplays) {
  setplay::SourceManager sources;
  setplay::DiagnosticEngine diagnostics;
  auto playbook = setplay::read_buffer(text, "generated.setplay", sources, diagnostics);
  if (!diagnostics.has_errors()) setplay::check(playbook, diagnostics);
  if (diagnostics.has_errors()) {
    for (const auto& d : diagnostics.diagnostics()) {
      if (d.severity == setplay::Severity::error) {
        return "input has " + std::to_string(diagnostics.error_count()) + " errors, first: " +
               setplay::render(d, sources);
      }
    }
  }
  if (expected_setplays != 0 && playbook.setplays.size() != expected_setplays) {
    return "read " + std::to_string(playbook.setplays.size()) + " setplays, expected " +
           std::to_string(expected_setplays);
  }
  return {};
}

std::string verify_xml(const std::string& xml, std::size_t expected_setplays) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    return std::string("XML does not parse: ") + doc.ErrorStr();
  }
  std::size_t count = 0;
  for (auto* e = doc.RootElement()->FirstChildElement("setplay"); e != nullptr;
       e = e->NextSiblingElement("setplay")) {
    ++count;
  }
  if (count != expected_setplays) {
    return "XML holds " + std::to_string(count) + " setplays, expected " + std::to_string(expected_setplays);
  }
  return {};
}

// Generated on first use, kept for the whole run (benchmark functions are
// called several times while Google Benchmark picks iteration counts).
const Input& generated(std::size_t mib) {
  static std::map<std::size_t, Input> cache;
  auto it = cache.find(mib);
  if (it != cache.end()) return it->second;
  auto playbook = setplay::bench::generate_playbook(kSeed, mib * kMiB);
  Input in{std::move(playbook.sexpr), std::move(playbook.xml), playbook.setplays, {}};
  in.error = verify_sexpr(in.sexpr, in.setplays);
  if (in.error.empty()) in.error = verify_xml(in.xml, in.setplays);
  if (!in.error.empty()) {
    std::fprintf(stderr, "setplay-bench: generated %zu MiB input: %s\n", mib, in.error.c_str());
    g_failed = true;
  }
  return cache.emplace(mib, std::move(in)).first->second;
}

// examples/*.setplay in name order, concatenated into one playbook.
const Input& examples() {
  static const Input in = [] {
    Input r;
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(SETPLAY_EXAMPLES_DIR)) {
      if (entry.path().extension() == ".setplay") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      std::ifstream stream(file, std::ios::binary);
      std::ostringstream text;
      text << stream.rdbuf();
      r.sexpr += text.str();
      r.sexpr += '\n';
    }
    r.error = files.empty() ? "no examples in " SETPLAY_EXAMPLES_DIR : verify_sexpr(r.sexpr, 0);
    if (!r.error.empty()) {
      std::fprintf(stderr, "setplay-bench: examples: %s\n", r.error.c_str());
      g_failed = true;
    }
    return r;
  }();
  return in;
}

void read_setplay(benchmark::State& state, const Input& in) {
  if (!in.error.empty()) {
    state.SkipWithError(in.error.c_str());
    return;
  }
  for (auto _ : state) {
    // A fresh engine and source manager per read, as a tool run would have;
    // the IR is destroyed inside the loop, like the tinyxml2 document below.
    setplay::SourceManager sources;
    setplay::DiagnosticEngine diagnostics;
    auto playbook = setplay::read_buffer(in.sexpr, "bench.setplay", sources, diagnostics);
    benchmark::DoNotOptimize(playbook.setplays.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(in.sexpr.size()));
  state.counters["input_bytes"] = static_cast<double>(in.sexpr.size());
}

void parse_tinyxml2(benchmark::State& state, const Input& in) {
  if (!in.error.empty()) {
    state.SkipWithError(in.error.c_str());
    return;
  }
  for (auto _ : state) {
    tinyxml2::XMLDocument doc;
    auto error = doc.Parse(in.xml.data(), in.xml.size());
    benchmark::DoNotOptimize(error);
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(in.xml.size()));
  state.counters["input_bytes"] = static_cast<double>(in.xml.size());
}

#ifdef SETPLAY_HAVE_PUGIXML
// The default options, from a buffer the library copies (load_buffer, not
// load_buffer_inplace), so that each iteration parses the same untouched text.
void parse_pugixml(benchmark::State& state, const Input& in) {
  if (!in.error.empty()) {
    state.SkipWithError(in.error.c_str());
    return;
  }
  for (auto _ : state) {
    pugi::xml_document doc;
    pugi::xml_parse_result result = doc.load_buffer(in.xml.data(), in.xml.size());
    benchmark::DoNotOptimize(result.status);
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(in.xml.size()));
  state.counters["input_bytes"] = static_cast<double>(in.xml.size());
}
#endif

}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("read/setplay/examples", [](benchmark::State& s) { read_setplay(s, examples()); })
      ->Unit(benchmark::kMicrosecond);
  for (std::size_t mib : {1, 10, 100}) {
    // fmt, not `"/" + std::to_string(...)`: GCC 12 warns falsely (-Wrestrict) on the latter.
    std::string size = fmt::format("/{}MiB", mib);
    auto* ours = benchmark::RegisterBenchmark(("read/setplay" + size).c_str(),
                                              [mib](benchmark::State& s) { read_setplay(s, generated(mib)); });
    auto* theirs = benchmark::RegisterBenchmark(("read/tinyxml2" + size).c_str(),
                                                [mib](benchmark::State& s) { parse_tinyxml2(s, generated(mib)); });
    std::vector<benchmark::internal::Benchmark*> all{ours, theirs};
#ifdef SETPLAY_HAVE_PUGIXML
    all.push_back(benchmark::RegisterBenchmark(("read/pugixml" + size).c_str(),
                                               [mib](benchmark::State& s) { parse_pugixml(s, generated(mib)); }));
#endif
    for (auto* b : all) {
      b->Unit(benchmark::kMillisecond);
      // A 100 MiB read takes about a second: a fixed, small count keeps the run short.
      if (mib == 100) b->Iterations(3);
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return g_failed ? 1 : 0;
}
