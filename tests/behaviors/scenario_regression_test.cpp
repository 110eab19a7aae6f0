// Scenario regression tests of the behaviours: the real CLI (HERDSIM_BIN) runs the bundled
// behaviour scenarios for several seeds and the outcome in summary.json is counted.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;

// Runs `scenario` (name in scenarios/) with `seed`; true when summary.json says success.
bool succeeds(const std::string& scenario, int seed) {
  const char* bin = std::getenv("HERDSIM_BIN");
  EXPECT_NE(bin, nullptr) << "HERDSIM_BIN is not set";
  if (bin == nullptr) return false;
  const fs::path out = fs::temp_directory_path() /
                       ("herdsim-behaviors-" + scenario + "-" + std::to_string(seed) + "-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string file = std::string(HERDSIM_SOURCE_DIR) + "/scenarios/" + scenario + ".yaml";
  const std::string command = std::string(bin) + " run '" + file + "' --seed " + std::to_string(seed) + " --out '" +
                              out.string() + "' --quiet > '" + out.string() + ".log' 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << command;
  std::ifstream in(out / "summary.json");
  EXPECT_TRUE(in.good()) << "no summary.json in " << out;
  if (!in.good()) return false;
  const nlohmann::json summary = nlohmann::json::parse(in);
  const bool success = summary.at("outcome") == "success";
  fs::remove_all(out);
  fs::remove(out.string() + ".log");
  return success;
}

TEST(ScenarioRegression, StrombomN50SucceedsForAtLeastNineOfTenSeeds) {
  int successes = 0;
  for (int seed = 1; seed <= 10; ++seed) successes += succeeds("strombom-N50", seed) ? 1 : 0;
  EXPECT_GE(successes, 9);
}

TEST(ScenarioRegression, BitmapMazeFlockIsDrivenThroughTheMaze) {
  int successes = 0;
  for (int seed = 1; seed <= 2; ++seed) successes += succeeds("bitmap-maze", seed) ? 1 : 0;
  EXPECT_EQ(successes, 2);
}

}  // namespace
