// `discoverage verify`: the conditions as `bounds` writes them, the prediction, the seeded
// simulation (JSON keys, counterexamples, the seed rule, determinism), bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_harness.h"

namespace dcv::test {
namespace {

/// Two robots in the 1.2 m passage of Fig. 4.13 with the scenario tests' coarse chords.
const std::string kPassage =
    "verify maps/library/passage_1.2.json -N 2 --sensing-range 2 --sagitta 0.05 "
    "--target-fraction 0.999 --sample-spacing 10 ";

nlohmann::json parse(const CliResult& r) {
  try {
    return nlohmann::json::parse(r.out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what() << "\n" << r.out << r.err;
    return {};
  }
}

// Below r̄_max = 0.3 m of (4.30): "complete", and two continuous runs from random starts
// explore; the conditions are `bounds --json`'s, object for object.
TEST(CliVerify, BelowTheBoundPredictsCompleteAndRunsExplore) {
  const CliResult r = run_cli(kPassage + "--integration-range 0.25 --t-max 300 --simulate 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  const nlohmann::json j = parse(r);
  for (const char* key : {"conditions", "prediction", "reasons", "simulation", "notes",
                          "conditions_hold", "theorem", "config"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["prediction"], "complete");
  EXPECT_EQ(j["theorem"], "Thm 4.10");
  EXPECT_TRUE(j["reasons"].empty());
  const CliResult b = run_cli(
      "bounds maps/library/passage_1.2.json --robots 2 --integration-range 0.25 "
      "--sensing-range 2 --json");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(j["conditions"], parse(b)["conditions"]);
  EXPECT_NEAR(j["integration_range_max"].get<double>(), 0.3, 1e-9);  // d_pass / (2N)

  const nlohmann::json& s = j["simulation"];
  for (const char* key : {"runs", "explored", "stalled", "t_max", "failed", "counterexamples",
                          "results", "base_seed", "seed_rule", "stalled_positions"}) {
    EXPECT_TRUE(s.contains(key)) << key;
  }
  EXPECT_EQ(s["runs"], 2);
  EXPECT_EQ(s["explored"], 2);
  EXPECT_EQ(s["stalled"], 0);
  EXPECT_EQ(s["t_max"], 0);
  EXPECT_EQ(s["failed"], 0);
  EXPECT_TRUE(s["counterexamples"].empty());
  ASSERT_EQ(s["results"].size(), 2u);
  EXPECT_EQ(s["results"][0]["seed"], 1);  // the default seed S = 1, run k: S + k
  EXPECT_EQ(s["results"][1]["seed"], 2);
  EXPECT_EQ(s["results"][1]["status"], "explored");
  EXPECT_EQ(s["results"][1]["starts"].size(), 2u);
  EXPECT_GE(s["results"][1]["explored_fraction"].get<double>(), 0.999);
}

// Run k is `discoverage run --robots N --seed S+k` with the same flags: the same summary.
TEST(CliVerify, RunKIsTheRunWithSeedSPlusK) {
  const CliResult r =
      run_cli(kPassage + "--integration-range 0.25 --t-max 300 --seed 5 --simulate 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = parse(r);
  ASSERT_EQ(j["simulation"]["results"].size(), 2u);
  const nlohmann::json& second = j["simulation"]["results"][1];
  EXPECT_EQ(second["seed"], 6);
  const CliResult run = run_cli(
      "run --map maps/library/passage_1.2.json --robots 2 --seed 6 --integration-range 0.25 "
      "--sensing-range 2 --sagitta 0.05 --target-fraction 0.999 --t-max 300 "
      "--sample-spacing 10");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  char expected[128];
  std::snprintf(expected, sizeof expected, "status explored, t = %.2f, explored %.6f",
                second["final_time"].get<double>(), second["explored_fraction"].get<double>());
  EXPECT_EQ(run.out.rfind(expected, 0), 0u) << run.out << " vs " << expected;
}

// Above r̄_max (r̄ = 0.5 > 0.3 of (4.29)), the thesis's loop in discrete time: "not
// guaranteed" with the reasons, a warning, and the deadlocks of Fig. 4.12a with their
// positions — findings, exit 0.
TEST(CliVerify, AboveTheBoundIsNotGuaranteedAndStalls) {
  const CliResult r = run_cli(
      "verify maps/library/narrow_passage_0.6.json -N 1 --integration-range 0.5 "
      "--sensing-range 2 --sagitta 0.05 --target-fraction 0.999 --t-max 300 --time discrete "
      "--separatrix.stall-escape none --simulate 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("discoverage: warning: condition (4.29) fails"), std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("(4.29) integration_range 0.5000 <= 0.3000: FAILS"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("prediction: complete exploration not guaranteed\n"
                       "  because (4.29) fails: integration_range 0.5 is not <= 0.3"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("  because time discrete: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 runs from random starts, seeds 1 + k: 0 explored, 2 stalled"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("run 1 seed 2: stalled, t = "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(", at ("), std::string::npos) << r.out;  // the stalled position
  EXPECT_EQ(r.out.find("counterexample"), std::string::npos) << r.out;
}

// Every condition holds and the runs end at t_max = 5 s: counterexamples (a finding, exit 0)
// with their seed and a config that `run --config` repeats.
TEST(CliVerify, CounterexampleCarriesSeedAndConfig) {
  const std::string args = kPassage + "--integration-range 0.25 --t-max 5 --simulate 1";
  const CliResult text = run_cli(args);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("counterexample: seed 1, t_max at t = 5.00"), std::string::npos)
      << text.out;
  const CliResult r = run_cli(args + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = parse(r);
  EXPECT_EQ(j["prediction"], "complete");
  ASSERT_EQ(j["simulation"]["counterexamples"].size(), 1u);
  const nlohmann::json& c = j["simulation"]["counterexamples"][0];
  EXPECT_EQ(c["seed"], 1);
  EXPECT_EQ(c["status"], "t_max");
  EXPECT_EQ(c["config"]["seed"], 1);
  EXPECT_EQ(c["config"]["robots"], 2);
  const auto file = std::filesystem::temp_directory_path() / "dcv_verify_counterexample.json";
  std::ofstream(file) << c["config"].dump();
  const CliResult again = run_cli("run --config '" + file.string() + "'");
  std::filesystem::remove(file);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  char expected[128];
  std::snprintf(expected, sizeof expected, "status t_max, t = 5.00, explored %.6f",
                c["explored_fraction"].get<double>());
  EXPECT_EQ(again.out.rfind(expected, 0), 0u) << again.out << " vs " << expected;
}

TEST(CliVerify, SameCommandGivesByteIdenticalOutput) {
  const std::string args = kPassage + "--integration-range 0.25 --t-max 20 --simulate 2 --json";
  const CliResult a = run_cli(args);
  const CliResult b = run_cli(args);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  const CliResult text = run_cli(kPassage + "--integration-range 0.25");  // no simulation
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("prediction: complete exploration guaranteed (Thm 4.10)"),
            std::string::npos)
      << text.out;
  EXPECT_EQ(text.out.find("\nsimulation: "), std::string::npos) << text.out;
  const nlohmann::json j = parse(run_cli(kPassage + "--integration-range 0.25 --json"));
  EXPECT_FALSE(j.contains("simulation"));
}

TEST(CliVerify, BadInputExitsTwoNamingTheFlag) {
  const std::string map = "verify maps/library/passage_1.2.json ";
  const struct {
    std::string args;
    std::string names;
  } cases[] = {
      {"verify maps/library/no_such_map.json -N 2 --integration-range 0.25 --sensing-range 2",
       "no_such_map.json"},
      {map + "-N 0 --integration-range 0.25 --sensing-range 2", "robots"},
      {map + "-N two --integration-range 0.25 --sensing-range 2", "--robots"},
      {map + "-N 2 --integration-range 0 --sensing-range 2", "integration_range"},
      {map + "-N 2 --integration-range -0.5 --sensing-range 2", "integration_range"},
      {map + "-N 2 --integration-range 0.25 --sensing-range 2 --simulate -1", "--simulate"},
      {map + "-N 2 --integration-range 0.25 --sensing-range 2 --epsilon -1", "epsilon"},
      {map + "--integration-range 0.25 --sensing-range 2", "--robots"},
      {map + "-N 2 --integration-range 0.25", "--sensing-range"},
  };
  for (const auto& c : cases) {
    const CliResult r = run_cli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args << "\n" << r.out;
  }
}

}  // namespace
}  // namespace dcv::test
