// `discoverage compare`: JSON keys, the text table, the plot, reproducibility, bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_harness.h"

namespace dcv::test {
namespace {

std::filesystem::path scratch(const std::string& name) {
  return scratch_dir("compare_test_" + name);
}

/// Two robots from the map's starts through the 1.2 m passage, r̄ = 0.25 m below the bound
/// of (4.30): both loops explore within a minute (≈ 1 s of wall time).
const std::string kPassage =
    "compare --map maps/library/passage_1.2.json --integration-range 0.25 --sagitta 0.05 "
    "--target-fraction 0.999 --t-max 120 --sample-spacing 2 ";

nlohmann::json parse(const CliResult& r) {
  try {
    return nlohmann::json::parse(r.out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what() << "\n" << r.out << r.err;
    return {};
  }
}

TEST(CliCompare, JsonHasBothLoopsWithMilestonesInSeconds) {
  const CliResult r = run_cli(kPassage + "--steps 0.2,0.4 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = parse(r);
  ASSERT_TRUE(j.contains("continuous"));
  ASSERT_TRUE(j.contains("discrete"));
  const nlohmann::json& c = j["continuous"];
  for (const char* key : {"milestones", "path_length", "status", "final_time", "steps",
                          "mapping_updates", "final_positions", "lyapunov_rise_share",
                          "samples", "path_lengths"}) {
    EXPECT_TRUE(c.contains(key)) << key;
  }
  EXPECT_EQ(c["status"], "explored");
  for (const char* key : {"0.9", "0.95", "0.98", "1.0"}) {
    EXPECT_TRUE(c["milestones"][key].is_number()) << key;
  }
  EXPECT_EQ(c["milestones"]["1.0"], c["final_time"]);
  EXPECT_DOUBLE_EQ(j["speed"].get<double>(), 0.2);
  ASSERT_EQ(j["starts"].size(), 2u);
  EXPECT_EQ(j["starts"][0], nlohmann::json::parse("[1.0, 1.0]"));  // the map's start points

  ASSERT_EQ(j["discrete"].size(), 2u);
  const double steps[] = {0.2, 0.4};
  for (std::size_t k = 0; k < 2; ++k) {
    const nlohmann::json& d = j["discrete"][k];
    for (const char* key : {"step", "tau", "milestones", "path_length", "status",
                            "lyapunov_rise_share", "iterations", "trajectory", "final_time"}) {
      EXPECT_TRUE(d.contains(key)) << key;
    }
    EXPECT_DOUBLE_EQ(d["step"].get<double>(), steps[k]);
    EXPECT_DOUBLE_EQ(d["tau"].get<double>(), steps[k] / 0.2);
    EXPECT_EQ(d["status"], "explored");
    // Seconds: iterations × τ.
    EXPECT_DOUBLE_EQ(d["final_time"].get<double>(),
                     d["iterations"].get<double>() * d["tau"].get<double>());
    EXPECT_EQ(d["milestones"]["1.0"], d["final_time"]);
    const double share = d["lyapunov_rise_share"].get<double>();
    EXPECT_GE(share, 0.0);
    EXPECT_LE(share, 1.0);
    const nlohmann::json& t = d["trajectory"];
    for (const char* key : {"parting_threshold", "parting_time", "max_distance_before_parting",
                            "max_distance_time", "compared_until", "compared_times"}) {
      EXPECT_TRUE(t.contains(key)) << key;
    }
    EXPECT_DOUBLE_EQ(t["parting_threshold"].get<double>(), 0.25);  // r̄
    EXPECT_LE(t["max_distance_before_parting"].get<double>(), 0.25);
    EXPECT_EQ(d["samples"]["t"].size(), d["samples"]["H"].size());
  }
}

TEST(CliCompare, TextTableAndPlotAreReproducible) {
  const auto dir = scratch("plot");
  const std::string svg = (dir / "compare.svg").string();
  const std::string args = kPassage + "--steps 0.4 --json --svg " + svg;
  const CliResult a = run_cli(args);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const std::string picture = slurp(svg);
  const CliResult b = run_cli(args);
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(a.out, b.out);  // the same numbers, byte for byte
  EXPECT_EQ(slurp(svg), picture);
  EXPECT_NE(picture.find("<svg"), std::string::npos);
  EXPECT_NE(picture.find("</svg>"), std::string::npos);
  EXPECT_NE(picture.find("continuous explored"), std::string::npos);
  EXPECT_NE(picture.find("step 0.400 m H"), std::string::npos);
  const CliResult text = run_cli(kPassage + "--steps 0.4");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("loop         step    tau status"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("\ncontinuous      -      - explored"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("\ndiscrete    0.400  2.000 explored"), std::string::npos) << text.out;
  // The table's t_end is the JSON's final time.
  const nlohmann::json j = parse(a);
  char t_end[48];
  std::snprintf(t_end, sizeof t_end, "2.000 %-9s %8.2f ", "explored",
                j["discrete"][0]["final_time"].get<double>());
  EXPECT_NE(text.out.find(t_end), std::string::npos) << text.out << " vs " << t_end;
  std::filesystem::remove_all(dir);
}

// Random starts come from the config's seed, once for all runs.
TEST(CliCompare, RandomStartsFollowTheSeed) {
  const std::string base =
      "compare --map maps/library/passage_1.2.json --robots 2 --sagitta 0.05 --t-max 4 "
      "--steps 0.4 --json ";
  const nlohmann::json a = parse(run_cli(base + "--seed 4"));
  const nlohmann::json b = parse(run_cli(base + "--seed 5"));
  ASSERT_EQ(a["starts"].size(), 2u);
  EXPECT_NE(a["starts"], b["starts"]);
  EXPECT_EQ(a["continuous"]["status"], "t_max");
  EXPECT_EQ(a["discrete"][0]["iterations"], 2);  // ⌈4 s / 2 s⌉
}

TEST(CliCompare, BadInputExitsTwoNamingTheFlag) {
  const auto dir = scratch("bad");
  const struct {
    std::string args;
    std::string names;
  } cases[] = {
      {kPassage + "--steps 0", "--steps"},
      {kPassage + "--steps -0.1", "--steps"},
      {kPassage + "--steps 0.1,,0.2", "--steps"},
      {kPassage + "--steps 0.1,x", "--steps"},
      {kPassage + "--steps ''", "--steps"},
      {kPassage + "--steps 1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1", "--steps"},
      {kPassage + "--dynamics unicycle", "--dynamics"},
      {"compare --map maps/library/no_such_map.json", "no_such_map.json"},
      {"compare --steps 0.2", "map"},
      {kPassage + "--svg " + (dir / "missing" / "plot.svg").string(), "plot.svg"},
  };
  for (const auto& c : cases) {
    const CliResult r = run_cli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args << "\n" << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "missing"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dcv::test
