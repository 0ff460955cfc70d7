// `discoverage run`: outputs, determinism, bad input.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_harness.h"

namespace dcv::test {
namespace {

std::filesystem::path scratch(const std::string& name) {
  return scratch_dir("run_test_" + name);
}

const std::string kShortRun =
    "run --map maps/library/four_rooms_15x10.json --time discrete --t-max 6 --seed 3 ";

TEST(CliRun, WritesTraceAndPictureAndSummary) {
  const auto dir = scratch("outputs");
  const std::string trace = (dir / "trace.json").string();
  const std::string svg = (dir / "picture.svg").string();
  const CliResult r = run_cli(kShortRun + "--out " + trace + " --svg " + svg);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("status t_max"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mapping updates"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(trace));
  for (const char* key : {"config", "map", "engine", "samples", "events", "milestones", "solver",
                          "status"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["status"], "t_max");
  EXPECT_EQ(j["map"]["name"], "four_rooms_15x10");
  ASSERT_EQ(j["samples"].size(), 7u);  // t = 0 … 6
  EXPECT_EQ(j["samples"][0]["robots"].size(), 3u);
  EXPECT_EQ(j["solver"]["steps"], 6);
  EXPECT_TRUE(j["milestones"].contains("0.9"));
  const std::string picture = slurp(svg);
  EXPECT_NE(picture.find("<svg"), std::string::npos);
  EXPECT_NE(picture.find("</svg>"), std::string::npos);
  // Each robot is drawn as three concentric circles: sensing range r, integration range r̄
  // and its marker, so 9 circles, in robot order, whose radii are in the ratio r : r̄.
  std::vector<std::array<double, 3>> circles;  // cx, cy, r
  for (std::size_t at = picture.find("<circle"); at != std::string::npos;
       at = picture.find("<circle", at + 1)) {
    const auto attribute = [&](const char* name) {
      const std::size_t k = picture.find(std::string(" ") + name + "=\"", at);
      return std::stod(picture.substr(k + std::strlen(name) + 3));
    };
    circles.push_back({attribute("cx"), attribute("cy"), attribute("r")});
  }
  ASSERT_EQ(circles.size(), 9u);
  const double ratio = j["config"]["sensing_range"].get<double>() /
                       j["config"]["integration_range"].get<double>();
  for (std::size_t robot = 0; robot < 3; ++robot) {
    const auto& sensing = circles[3 * robot];
    const auto& integration = circles[3 * robot + 1];
    const auto& marker = circles[3 * robot + 2];
    EXPECT_EQ(sensing[0], marker[0]) << robot;
    EXPECT_EQ(sensing[1], marker[1]) << robot;
    EXPECT_EQ(integration[0], marker[0]) << robot;
    EXPECT_NEAR(sensing[2] / integration[2], ratio, 1e-2 * ratio) << robot;
  }
  // Distinct robots sit at distinct points of the picture.
  EXPECT_FALSE(circles[0][0] == circles[3][0] && circles[0][1] == circles[3][1]);
}

TEST(CliRun, SameConfigAndSeedGiveByteIdenticalTraces) {
  const auto dir = scratch("determinism");
  const std::string a = (dir / "a.json").string(), b = (dir / "b.json").string();
  const std::string args = kShortRun + "--robots 2 --strategy mindist --out ";
  ASSERT_EQ(run_cli(args + a).exit_code, 0);
  ASSERT_EQ(run_cli(args + b).exit_code, 0);
  const std::string ta = slurp(a), tb = slurp(b);
  ASSERT_FALSE(ta.empty());
  EXPECT_EQ(ta, tb);
}

TEST(CliRun, ProgressLinesOnStderrLeaveTheTraceUnchanged) {
  const auto dir = scratch("progress");
  const std::string a = (dir / "a.json").string(), b = (dir / "b.json").string();
  const std::string args = kShortRun + "--robots 2 --strategy mindist --out ";
  const CliResult plain = run_cli(args + a);
  const CliResult watched = run_cli(args + b + " --progress 2");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  ASSERT_EQ(watched.exit_code, 0) << watched.err;
  EXPECT_EQ(plain.err.find("progress:"), std::string::npos);
  // Discrete time, t = 1 … 6: lines at the first updates of t = 2, 4 and 6.
  std::size_t lines = 0;
  for (std::size_t at = watched.err.find("progress: t = "); at != std::string::npos;
       at = watched.err.find("progress: t = ", at + 1)) {
    ++lines;
  }
  EXPECT_EQ(lines, 3u) << watched.err;
  EXPECT_NE(watched.err.find("progress: t = 2.00, explored "), std::string::npos) << watched.err;
  EXPECT_EQ(slurp(a), slurp(b));
  const CliResult bad = run_cli(kShortRun + "--progress 0");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("progress: must be finite and > 0"), std::string::npos) << bad.err;
}

TEST(CliRun, ConfigFileAndFlagsOverrideIt) {
  const auto dir = scratch("config");
  const auto cfg = dir / "run.json";
  std::ofstream(cfg) << R"({"map": "maps/library/convex_15x10.json", "time": "discrete",
                           "t_max": 5, "start": [[2, 2]]})";
  const std::string trace = (dir / "trace.json").string();
  const CliResult r = run_cli("run --config " + cfg.string() + " --t-max 3 --out " + trace);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(trace));
  EXPECT_EQ(j["config"]["t_max"], 3.0);
  EXPECT_EQ(j["final_time"], 3.0);
}

TEST(CliRun, BadConfigIsExitTwoNamingTheKey) {
  const auto dir = scratch("bad");
  const auto cfg = dir / "run.json";
  std::ofstream(cfg) << R"({"map": "maps/library/convex_15x10.json", "sigma_typo": 1})";
  const CliResult r = run_cli("run --config " + cfg.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("sigma_typo"), std::string::npos) << r.err;
  const CliResult s = run_cli(kShortRun + "--sigma -1");
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE(s.err.find("sigma"), std::string::npos) << s.err;
  const CliResult d = run_cli(kShortRun + "--dynamics unicycle");
  EXPECT_EQ(d.exit_code, 2);
  EXPECT_NE(d.err.find("continuous time only"), std::string::npos) << d.err;
  const CliResult p = run_cli(kShortRun + "--start 0.1,0.1 --epsilon 0.5");
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("start[0]"), std::string::npos) << p.err;
}

// Every field of the config list (run_config_fields.h) is a flag: `--` + its key with `_` →
// `-`, nested keys with their group (`--solver.max-step`). A flag overrides the file, goes
// through the same reader (types, limits), and the --robots / --start rule holds.
TEST(CliRun, EveryConfigFieldIsAFlag) {
  const auto dir = scratch("flags");
  const auto cfg = dir / "run.json";
  std::ofstream(cfg) << R"({"map": "maps/library/convex_15x10.json", "time": "discrete",
                           "t_max": 5, "robots": 3, "solver": {"max_step": 0.4}})";
  const std::string trace = (dir / "trace.json").string();
  const CliResult r = run_cli(
      "run --config " + cfg.string() + " --start 2,2 --solver.max-step 0.25 "
      "--separatrix.stall-escape none --quadrature.max-evaluations 5000 "
      "--heading-search global --unicycle.turn-rate-gain 3 --target-fraction 0.5 --out " +
      trace);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json c = nlohmann::json::parse(slurp(trace))["config"];
  EXPECT_EQ(c["solver"]["max_step"], 0.25);
  EXPECT_EQ(c["separatrix"]["stall_escape"], "none");
  EXPECT_EQ(c["quadrature"]["max_evaluations"], 5000);
  EXPECT_EQ(c["heading_search"], "global");
  EXPECT_EQ(c["unicycle"]["turn_rate_gain"], 3.0);
  EXPECT_EQ(c["target_fraction"], 0.5);
  EXPECT_TRUE(c["robots"].is_null());  // --start without --robots drops the file's count
  ASSERT_EQ(c["start"].size(), 1u);
  // The help lists them.
  const CliResult help = run_cli("run --help");
  for (const char* flag : {"--sensing-range", "--solver.min-step", "--separatrix.perturbation",
                           "--double-integrator.max-acceleration", "--density", "-N"}) {
    EXPECT_NE(help.out.find(flag), std::string::npos) << flag;
  }
}

TEST(CliRun, BadFlagValuesAreExitTwoNamingTheFlag) {
  const CliResult n = run_cli(kShortRun + "--sigma two");
  EXPECT_EQ(n.exit_code, 2);
  EXPECT_NE(n.err.find("command line: --sigma: must be a finite number, got 'two'"),
            std::string::npos) << n.err;
  const CliResult i = run_cli(kShortRun + "--robots 2.5");
  EXPECT_EQ(i.exit_code, 2);
  EXPECT_NE(i.err.find("--robots: must be an integer"), std::string::npos) << i.err;
  const CliResult c = run_cli(kShortRun + "--separatrix.stall-escape sometimes");
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_NE(c.err.find("separatrix.stall_escape: unknown value \"sometimes\"; allowed: "
                       "nearest-frontier, none"),
            std::string::npos) << c.err;
  const CliResult l = run_cli(kShortRun + "--solver.max-step 1e30");
  EXPECT_EQ(l.exit_code, 2);
  EXPECT_NE(l.err.find("command line: solver.max_step: must be a finite number of magnitude"),
            std::string::npos) << l.err;
}

TEST(CliRun, FailureFlagStopsTheRobotAndMarksTheTrace) {
  const auto dir = scratch("failure");
  const std::string trace = (dir / "trace.json").string();
  const CliResult r = run_cli(kShortRun + "--robots 2 --failure 1@3 --out " + trace);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(trace));
  EXPECT_EQ(j["config"]["failures"].dump(), R"([{"robot":1,"t":3.0}])");
  for (const auto& s : j["samples"]) {
    // The sample at t = 3 is the iterate the failure stops at: still working.
    const std::string mode = s["t"].get<double>() <= 3 ? "explore" : "failed";
    EXPECT_EQ(s["robots"][1]["mode"], mode) << s["t"];
  }
  const CliResult bad = run_cli(kShortRun + "--robots 2 --failure 1:3");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--failure[0]: must be ROBOT@T"), std::string::npos) << bad.err;
  const CliResult analysed = run_cli(kShortRun + "--robots 2 --failure 1@3 --analyse");
  EXPECT_EQ(analysed.exit_code, 2);
  EXPECT_NE(analysed.err.find("record_mapping_log: is not supported with failures"),
            std::string::npos)
      << analysed.err;
}

}  // namespace
}  // namespace dcv::test
