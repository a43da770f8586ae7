// verify runs pan once per property in one directory: a trail an earlier run
// left there must be gone before the next one starts, or a stale
// counterexample of another property would be replayed as this one's.
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>

#include "temp_files.hpp"
#include "verify_spin.hpp"

using namespace setplay::cli;

TEST_CASE("run_pan removes the trails an earlier pan left, and nothing else", "[verify]") {
  TempFiles files;
  const std::string model = files.write("model.pml", "init { skip }\n");
  const std::string dir = std::filesystem::path(model).parent_path().string();
  for (const char* name : {"model.pml.trail", "model.pml1.trail", "model.pml12.trail"}) files.write(name, "stale\n");
  files.write("model.pml.trail.json", "a trail document, not pan's\n");
  // `pan` here lists the directory as it finds it
  const ProcessResult run = run_pan({"sh", "-c", "ls"}, dir, 30);
  REQUIRE(run.exit_code == 0);
  CHECK(run.output.find("model.pml.trail\n") == std::string::npos);
  CHECK(run.output.find("model.pml1.trail") == std::string::npos);
  CHECK(run.output.find("model.pml12.trail") == std::string::npos);
  CHECK(run.output.find("model.pml.trail.json") != std::string::npos);
  CHECK(std::filesystem::exists(model));
}
