// Runs the real `herdsim experiment standalone` and `herdsim compare` and checks their
// outputs against flockid called directly on the same scenes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "flockid/metrics.hpp"
#include "flockid/point_labeller.hpp"
#include "flockid/scene_generator.hpp"

namespace {

namespace fs = std::filesystem;
using herdsim::test::freshDir;
using herdsim::test::runHerdsim;
using herdsim::test::slurp;

using Row = std::map<std::string, std::string>;

std::vector<Row> readCsv(const fs::path& path) {
  std::istringstream in(slurp(path));
  std::vector<std::string> header;
  std::vector<Row> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    if (header.empty()) {
      header = cells;
      continue;
    }
    EXPECT_EQ(cells.size(), header.size()) << line;
    Row row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

// Runs with PATH pointing nowhere, so gnuplot cannot be found.
herdsim::test::CliResult runWithoutGnuplot(const std::vector<std::string>& args, const fs::path& dir) {
  const std::string old = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", (dir / "no-such-bin").c_str(), 1);
  auto result = runHerdsim(args, dir);
  ::setenv("PATH", old.c_str(), 1);
  return result;
}

TEST(ExperimentStandalone, RowsMatchFlockidOnTheSameScenes) {
  const fs::path dir = freshDir("herdsim-exp", "standalone");
  const auto r = runWithoutGnuplot({"experiment", "standalone", "--sets", "3", "--sizes", "6,10", "--methods",
                                    "grid,exact,perceived-centre", "--seed", "7", "--repeats", "1", "--out",
                                    (dir / "out").string()},
                                   dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = readCsv(dir / "out" / "standalone.csv");
  ASSERT_EQ(rows.size(), 2u * 3u * 3u);

  const std::vector<flockid::Method> methods{flockid::Method::Grid, flockid::Method::Exact,
                                             flockid::Method::PerceivedCentre};
  std::size_t k = 0;
  flockid::PointLabeller labeller;
  flockid::PointLabels labels;
  for (const int size : {6, 10}) {
    for (int set = 0; set < 3; ++set) {
      const flockid::Scene scene = flockid::generateScene(size, set, 7);
      for (const flockid::Method method : methods) {
        const Row& row = rows[k++];
        EXPECT_EQ(row.at("size"), std::to_string(size));
        EXPECT_EQ(row.at("set"), std::to_string(set));
        EXPECT_EQ(row.at("method"), flockid::methodName(method));
        // The documented rule: the scene's truth rule with the method swapped in.
        flockid::PointLabelConfig config = scene.truth_config;
        config.method = method;
        labeller.label(scene.sheep, scene.observers, config, labels);
        const auto m = flockid::comparePartitions(scene.truth, labels.flock_of);
        EXPECT_EQ(std::stoi(row.at("actual_flocks")), m.actual_flocks);
        EXPECT_EQ(std::stoi(row.at("detected_flocks")), m.detected_flocks);
        EXPECT_EQ(std::stoi(row.at("correct_flocks")), m.correct_flocks);
        EXPECT_NEAR(std::stod(row.at("flock_accuracy")), m.flock_accuracy, 1e-6);
        EXPECT_NEAR(std::stod(row.at("strict_flock_accuracy")), m.strict_flock_accuracy, 1e-6);
        EXPECT_NEAR(std::stod(row.at("member_accuracy")), m.member_accuracy, 1e-6);
        EXPECT_NEAR(std::stod(row.at("ari")), m.adjusted_rand, 1e-6);
        EXPECT_GT(std::stod(row.at("time_us")), 0.0);
      }
    }
  }

  // Summary: one row per size x method, mean of the rows above.
  const auto summary = readCsv(dir / "out" / "standalone-summary.csv");
  ASSERT_EQ(summary.size(), 2u * 3u);
  for (const Row& s : summary) {
    double sum = 0;
    int n = 0;
    for (const Row& row : rows) {
      if (row.at("size") == s.at("size") && row.at("method") == s.at("method")) {
        sum += std::stod(row.at("flock_accuracy"));
        ++n;
      }
    }
    EXPECT_EQ(n, 3);
    EXPECT_NEAR(std::stod(s.at("flock_accuracy_mean")), sum / n, 1e-6);
  }

  // Without gnuplot the report still appears and lists the figures as skipped.
  const std::string report = slurp(dir / "out" / "report.md");
  EXPECT_NE(report.find("Standalone flock identification"), std::string::npos);
  EXPECT_NE(report.find("skipped (gnuplot not found"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "out" / "figures" / "figures.gp"));
  EXPECT_FALSE(fs::exists(dir / "out" / "figures" / "fig6-flock-accuracy.png"));
  EXPECT_NE(r.err.find("skipped"), std::string::npos);
}

TEST(ExperimentStandalone, BadListsAreErrors) {
  const fs::path dir = freshDir("herdsim-exp", "badlists");
  auto r = runHerdsim({"experiment", "standalone", "--sizes", "6,x", "--out", (dir / "o").string()}, dir);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--sizes"), std::string::npos) << r.err;
  r = runHerdsim({"experiment", "standalone", "--methods", "grid,nope", "--out", (dir / "o").string()}, dir);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("nope"), std::string::npos) << r.err;
}

TEST(Compare, ReplayEqualsIntegratedTickForTick) {
  const fs::path dir = freshDir("herdsim-exp", "compare");
  const std::string scenario = std::string(HERDSIM_SOURCE_DIR) + "/scenarios/paper-40x40.yaml";
  const auto r = runHerdsim({"compare", scenario, "--runs", "2", "--set", "run.time_limit=3", "--quiet", "--out",
                             (dir / "out").string()},
                            dir);
  // Exit status 3 would mean the replay disagreed with the integrated labels.
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  const auto rows = readCsv(dir / "out" / "compare.csv");
  ASSERT_EQ(rows.size(), 3u);  // two runs and the mean
  EXPECT_EQ(rows[2].at("seed"), "mean");
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(rows[i].at("mismatches"), "0");
    const long calls = std::stol(rows[i].at("integrated_calls"));
    EXPECT_GT(calls, 0);
    EXPECT_EQ(std::stol(rows[i].at("standalone_calls")), calls);
    // Same labels on both sides, so the same accuracy.
    EXPECT_EQ(rows[i].at("integrated_flock_identification"), rows[i].at("standalone_flock_identification"));
    EXPECT_EQ(rows[i].at("integrated_correct_flocks"), rows[i].at("standalone_correct_flocks"));
    EXPECT_TRUE(fs::exists(dir / "out" / "runs" / ("seed-" + rows[i].at("seed")) / "summary.json"));
  }
  EXPECT_NE(std::stoull(rows[0].at("seed")), std::stoull(rows[1].at("seed")));
  EXPECT_NE(r.out.find("Flock identification"), std::string::npos);
}

TEST(Compare, BadScenarioIsReportedAtItsKeyAndNothingRuns) {
  const fs::path dir = freshDir("herdsim-exp", "compare-bad");
  const std::string scenario = std::string(HERDSIM_SOURCE_DIR) + "/scenarios/default.yaml";
  const auto r = runHerdsim({"compare", scenario, "--set", "sheep.count=5000", "--out", (dir / "out").string()}, dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("default.yaml:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sheep."), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "compare.csv"));
}

}  // namespace
