// `discoverage field`: the known answer of Fig. 4.6a through a state file, the report's names,
// the picture, a trace's snapshot, Assumption 4.2's statistics, and bad input (exit 2, one
// line naming the file or flag).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_harness.h"

namespace dcv::test {
namespace {

std::filesystem::path scratch(const std::string& name) {
  return scratch_dir("field_test_" + name);
}

void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

/// An open 10 m × 6 m room and the state of Fig. 4.6a: one robot right after sensing at (5, 3).
struct Room {
  std::filesystem::path dir, map, state;
  explicit Room(const std::string& name) : dir(scratch(name)), map(dir / "room.json"), state(dir / "state.json") {
    write(map, R"({"name": "room", "boundary": [[0, 0], [10, 0], [10, 6], [0, 6]], "obstacles": []})");
    write(state, R"({"sensed": [[5, 3]], "robots": [[5, 3]]})");
  }
  std::string args() const {
    return "field --map '" + map.string() + "' --state '" + state.string() + "' --sensing-range 1 ";
  }
};

std::size_t lines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(CliField, FirstSensingStateHasOneMaximumAtTheRobotAndTheFieldPointsOutward) {
  const Room room("fig46a");
  const std::string svg = (room.dir / "field.svg").string();
  const CliResult r = run_cli(room.args() + "--resolution 0.25 --json --svg '" + svg + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"map", "strategy", "state", "parameters", "method", "grid",
                          "critical_points", "separatrix"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_FALSE(j.contains("assumption_4_2"));
  ASSERT_EQ(j["critical_points"].size(), 1u);
  const nlohmann::json& cp = j["critical_points"][0];
  EXPECT_EQ(cp["class"], "maximum");
  EXPECT_EQ(cp["robot"], 0);
  EXPECT_NEAR(cp["position"][0].get<double>(), 5.0, 1e-4);
  EXPECT_NEAR(cp["position"][1].get<double>(), 3.0, 1e-4);
  ASSERT_EQ(cp["eigenvalues"].size(), 2u);
  EXPECT_LT(cp["eigenvalues"][1].get<double>(), -cp["tolerance"].get<double>());
  EXPECT_EQ(j["method"]["hessian_step"].get<double>(), 5e-3);
  EXPECT_EQ(j["method"]["critical_threshold"].get<double>(), 1e-6);  // the run's default
  const nlohmann::json& points = j["grid"]["points"];
  EXPECT_GT(points.size(), 40u);
  for (const nlohmann::json& p : points) {
    const double x = p["position"][0].get<double>() - 5.0, y = p["position"][1].get<double>() - 3.0;
    const double fx = p["field"][0].get<double>(), fy = p["field"][1].get<double>();
    EXPECT_GT(fx * x + fy * y, 0.0) << p.dump();
  }
  EXPECT_EQ(j["state"]["kind"], "state");
  EXPECT_EQ(j["state"]["robots"][0]["mode"], "explore");
  const std::string picture = slurp(svg);
  EXPECT_NE(picture.find("<svg"), std::string::npos);
  EXPECT_NE(picture.find("maximum (unstable)"), std::string::npos);  // the legend
  EXPECT_NE(picture.find("separatrix"), std::string::npos);

  // The text summary names the class; the JSON written with --out equals the one printed.
  const std::string out = (room.dir / "field.json").string();
  const CliResult text = run_cli(room.args() + "--resolution 0.25 --out '" + out + "'");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("maximum, eigenvalues"), std::string::npos) << text.out;
  EXPECT_EQ(nlohmann::json::parse(slurp(out)), j);
}

TEST(CliField, AssumptionReportsItsStatistics) {
  const Room room("assumption");
  // A coarse disk (sagitta 5 cm) and grid keep the tight differences cheap.
  const CliResult r =
      run_cli(room.args() + "--sagitta 0.05 --resolution 0.5 --assumption --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("assumption_4_2"));
  const nlohmann::json& a = j["assumption_4_2"];
  for (const char* key : {"max_angle_deg", "median_relative_error", "share_over_90_deg"}) {
    ASSERT_TRUE(a.contains(key)) << key;
  }
  // A convex room: (4.7) is the exact gradient of H*, to the differences' error.
  EXPECT_GT(a["counted"].get<int>(), 5);
  EXPECT_LT(a["median_relative_error"].get<double>(), 1e-3);
  EXPECT_LT(a["max_angle_deg"].get<double>(), 0.1);
  EXPECT_EQ(a["share_over_90_deg"].get<double>(), 0.0);
  EXPECT_EQ(j["method"]["assumption_step"].get<double>(), 5e-4);
  EXPECT_TRUE(j["grid"]["points"][0].contains("assumption"));
}

TEST(CliField, EvaluatesTheSnapshotOfATraceAtATime) {
  const auto dir = scratch("trace");
  const std::string trace = (dir / "trace.json").string();
  const CliResult run = run_cli(
      "run --map maps/library/four_rooms_15x10.json --time discrete --t-max 4 --sagitta 0.05 "
      "--record-mapping-log true --out '" + trace + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const CliResult r = run_cli("field --trace '" + trace + "' --at 2.5 --robot 1 --resolution 0.5 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["state"]["kind"], "trace");
  EXPECT_EQ(j["state"]["entry_t"].get<double>(), 2.0);  // the snapshot in use at t = 2.5
  ASSERT_EQ(j["state"]["robots"].size(), 3u);
  EXPECT_FALSE(j["state"]["robots"][0]["evaluated"].get<bool>());
  EXPECT_TRUE(j["state"]["robots"][1]["evaluated"].get<bool>());
  ASSERT_FALSE(j["grid"]["points"].empty());
  for (const nlohmann::json& p : j["grid"]["points"]) EXPECT_EQ(p["robot"], 1);
  // Deterministic: the same report twice.
  EXPECT_EQ(run_cli("field --trace '" + trace + "' --at 2.5 --robot 1 --resolution 0.5 --json").out, r.out);

  const CliResult early = run_cli("field --trace '" + trace + "' --at -1");
  EXPECT_EQ(early.exit_code, 2);
  EXPECT_NE(early.err.find("--at"), std::string::npos) << early.err;
  EXPECT_NE(early.err.find("before the mapping log"), std::string::npos) << early.err;
  const std::string plain = (dir / "plain.json").string();
  ASSERT_EQ(run_cli("run --map maps/library/four_rooms_15x10.json --time discrete --t-max 2 "
                    "--sagitta 0.05 --out '" + plain + "'").exit_code, 0);
  const CliResult no_log = run_cli("field --trace '" + plain + "' --at 1");
  EXPECT_EQ(no_log.exit_code, 2);
  EXPECT_NE(no_log.err.find("mapping_log"), std::string::npos) << no_log.err;
  EXPECT_EQ(lines(no_log.err), 1u);
}

TEST(CliField, BadInputIsOneLineAndExitTwo) {
  const Room room("bad");
  const auto state = [&](const std::string& name, const std::string& text) {
    const auto p = room.dir / name;
    write(p, text);
    return "field --map '" + room.map.string() + "' --state '" + p.string() + "' ";
  };
  struct Case {
    std::string args, expect;
  };
  const Case cases[] = {
      {"field --map '" + room.map.string() + "' --state '" + (room.dir / "none.json").string() + "'",
       "cannot be read"},
      {state("outside.json", R"({"sensed": [[5, 3]], "robots": [[11, 3]]})"), "robots[0]"},
      {state("sensed_outside.json", R"({"sensed": [[-1, 3]], "robots": [[5, 3]]})"), "sensed[0]"},
      {state("not_json.json", R"({"sensed": [[5, 3]], )"), "not valid JSON"},
      {state("no_robots.json", R"({"sensed": [[5, 3]]})"), "robots: is required"},
      {state("bad_point.json", R"({"sensed": [[5]], "robots": [[5, 3]]})"), "sensed[0]"},
      {state("unknown.json", R"({"sensed": [], "robots": [[5, 3]], "speed": 1})"), "unknown key"},
      {room.args() + "--resolution 0", "--resolution"},
      {room.args() + "--resolution 1e-6", "grid nodes"},
      {room.args() + "--robot 4", "--robot"},
      {room.args() + "--strategy orientation --assumption", "--assumption"},
      {"field --map '" + room.map.string() + "'", "--state"},
  };
  for (const Case& c : cases) {
    const CliResult r = run_cli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(lines(r.err), 1u) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
  }
}

}  // namespace
}  // namespace dcv::test
