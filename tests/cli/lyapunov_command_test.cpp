// `discoverage lyapunov` and `run --analyse`: the report's names, its agreement with the
// trace's own analysis, and bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_harness.h"

namespace dcv::test {
namespace {

std::filesystem::path scratch(const std::string& name) {
  return scratch_dir("lyapunov_test_" + name);
}

const std::string kAnalysedRun =
    "run --map maps/library/four_rooms_15x10.json --time discrete --t-max 8 --seed 3 "
    "--sagitta 0.05 --analyse ";

TEST(CliLyapunov, RunAnalyseWritesTheLogAndTheReportIntoTheTrace) {
  const auto dir = scratch("analyse");
  const std::string trace = (dir / "trace.json").string();
  const CliResult r = run_cli(kAnalysedRun + "--out " + trace);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("lyapunov: intervals 8"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(trace));
  ASSERT_TRUE(j.contains("mapping_log"));
  EXPECT_EQ(j["mapping_log"].size(), 9u);  // the start and 8 iterations
  EXPECT_EQ(j["config"]["record_mapping_log"], true);
  const nlohmann::json& entry = j["mapping_log"][1];
  for (const char* key : {"t", "positions", "headings", "sensed"}) EXPECT_TRUE(entry.contains(key)) << key;
  const nlohmann::json& report = j["analysis"]["lyapunov"];
  for (const char* key : {"objective", "intervals", "flow_violations", "largest_flow_increase",
                          "tolerance", "sign_disagreement_share", "jumps", "violations"}) {
    EXPECT_TRUE(report.contains(key)) << key;
  }
  for (const char* key : {"count", "positive", "negative", "largest"}) {
    EXPECT_TRUE(report["jumps"].contains(key)) << key;
  }
  EXPECT_EQ(report["intervals"], 8);

  // The offline analysis of the same trace gives the same report, and its plot.
  const std::string svg = (dir / "h.svg").string();
  const CliResult offline = run_cli("lyapunov " + trace + " --json --svg " + svg);
  ASSERT_EQ(offline.exit_code, 0) << offline.err;
  EXPECT_EQ(nlohmann::json::parse(offline.out), report);
  EXPECT_NE(slurp(svg).find("<svg"), std::string::npos);
  const CliResult text = run_cli("lyapunov " + trace);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("intervals 8, flow violations"), std::string::npos) << text.out;
}

TEST(CliLyapunov, ATraceWithoutMappingLogIsBadInput) {
  const auto dir = scratch("nolog");
  const std::string trace = (dir / "trace.json").string();
  ASSERT_EQ(run_cli("run --map maps/library/four_rooms_15x10.json --time discrete --t-max 3 "
                    "--out " + trace).exit_code, 0);
  const CliResult r = run_cli("lyapunov " + trace);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("mapping_log"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--analyse"), std::string::npos) << r.err;
}

TEST(CliLyapunov, MalformedTracesAndWrongMapsAreBadInput) {
  const auto dir = scratch("bad");
  const std::string trace = (dir / "trace.json").string();
  ASSERT_EQ(run_cli(kAnalysedRun + "--out " + trace).exit_code, 0);
  nlohmann::json j = nlohmann::json::parse(slurp(trace));
  j["mapping_log"][2]["sensed"][0] = {7, 1.0, 1.0};  // robot 7 of 3
  const std::string bad = (dir / "bad.json").string();
  std::ofstream(bad) << j.dump();
  CliResult r = run_cli("lyapunov " + bad);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("mapping_log[2].sensed[0]"), std::string::npos) << r.err;
  r = run_cli("lyapunov " + trace + " --map maps/library/convex_15x10.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is not the map"), std::string::npos) << r.err;
  r = run_cli("lyapunov " + (dir / "missing.json").string());
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli("run --map maps/library/four_rooms_15x10.json --record-mapping-log yes");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--record-mapping-log"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace dcv::test
