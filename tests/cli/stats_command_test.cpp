// `discoverage stats`: the table, JSON and CSV of a hand-computed batch, the plots, the
// trajectory picture from kept traces, determinism and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_harness.h"

namespace dcv::test {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  return scratch_dir("stats_test_" + name);
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

/// One results line (docs/batch.md "Results") of batch `batch`.
std::string line(std::size_t index, const std::string& strategy, const std::string& status,
                 const std::vector<nlohmann::json>& milestones, double final_time,
                 const std::vector<double>& explored, const std::vector<double>& unemployment,
                 double wall, double time_optimal = 2.5, const std::string& batch = "00000000000000aa",
                 const std::string& trace = "") {
  nlohmann::ordered_json j;
  j["batch"] = batch;
  j["index"] = index;
  j["replicate"] = index / 2;
  j["seed"] = 100 + index;
  j["params"] = {{"strategy", strategy}};
  j["status"] = status;
  j["message"] = "";
  j["milestones"] = {{"0.9", milestones[0]}, {"0.95", milestones[1]}, {"0.98", milestones[2]},
                     {"1.0", milestones[3]}};
  j["final_time"] = final_time;
  j["mapping_updates"] = 10;
  j["wall_seconds"] = wall;
  j["time_optimal"] = time_optimal;
  j["sample_spacing"] = 1.0;
  j["explored"] = explored;
  j["unemployment"] = unemployment;
  if (!trace.empty()) j["trace"] = trace;
  return j.dump();
}

const nlohmann::json kNull = nullptr;
constexpr double kThird = 1.0 / 3.0;

/// The batch of tests/analysis/batch_statistics_test.cpp, with a blank line 5:
///   mindist (indices 0, 2, 4, 6): explored ×2, t_max, stalled;
///   centroidal (indices 1, 3): explored, failed.
std::vector<std::string> hand_lines() {
  return {
      line(3, "centroidal", "failed", {kNull, kNull, kNull, kNull}, 0.0, {}, {}, 0.25, 0.0),
      line(4, "mindist", "t_max", {kNull, kNull, kNull, kNull}, 2.0, {0.3, 0.4, 0.5},
           {0, kThird, kThird}, 1.0),
      line(0, "mindist", "explored", {1.9, 2.0, 2.6, 3.0}, 3.0, {0.2, 0.6, 0.95, 1.0},
           {0, kThird, kThird, 0}, 1.5),
      line(1, "centroidal", "explored", {0.8, 0.9, 0.95, 1.0}, 1.0, {0.5, 1.0}, {0, 0}, 0.5),
      "",
      line(6, "mindist", "stalled", {1.6, kNull, kNull, kNull}, 3.0, {0.4, 0.7, 0.92, 0.92},
           {0, kThird, 2 * kThird, 2 * kThird}, 2.0),
      line(2, "mindist", "explored", {2.0, 2.7, 2.9, 4.0}, 4.0, {0.1, 0.5, 0.9, 0.99, 1.0},
           {0, 0, 2 * kThird, kThird, 0}, 2.5),
  };
}

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

fs::path hand_file(const std::string& name) {
  const fs::path p = scratch(name) / "results.jsonl";
  write(p, join(hand_lines()));
  return p;
}

TEST(CliStats, MarkdownTableOfAHandComputedBatch) {
  const CliResult r = run_cli("stats " + hand_file("markdown").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // mindist 90 %: 1.9, 2.0, 1.6 → mean 1.8333, sample σ 0.2082 (n = 3 of 4 runs);
  // 95 %: 2.0, 2.7 → 2.35 ± 0.4950; 98 %: 2.6, 2.9 → 2.75 ± 0.2121; 100 %: 3, 4 → 3.5 ± 0.7071.
  // Wall 1.5 + 2.5 + 1.0 + 2.0 = 7.0 s. The bound (5.5) is the lines' time_optimal, 2.5.
  const std::string mindist =
      "| mindist | 4 | 2 | 1 | 1 | 0 | 0 | 1.83 ± 0.21 (n=3) | 2.35 ± 0.49 (n=2) | "
      "2.75 ± 0.21 (n=2) | 3.50 ± 0.71 (n=2) | 2.50 | 7.0 |";
  // centroidal: one explored run (σ undefined), one failed.
  const std::string centroidal =
      "| centroidal | 2 | 1 | 0 | 0 | 0 | 1 | 0.80 (n=1) | 0.90 (n=1) | 0.95 (n=1) | "
      "1.00 (n=1) | 2.50 | 0.8 |";
  const auto a = r.out.find(mindist), b = r.out.find(centroidal);
  ASSERT_NE(a, std::string::npos) << r.out;
  ASSERT_NE(b, std::string::npos) << r.out;
  EXPECT_LT(a, b);  // mindist holds index 0: first, although centroidal's line comes first
  EXPECT_EQ(r.out.rfind("| strategy | runs | explored | t_max | stalled | solver_failure | failed | "
                        "90 % | 95 % | 98 % | 100 % | optimum (5.5) | wall s |", 0), 0u)
      << r.out;
  EXPECT_NE(r.out.find("sample standard deviation"), std::string::npos);
}

TEST(CliStats, JsonGivesTheGroupsWithHandComputedStatistics) {
  const CliResult r = run_cli("stats " + hand_file("json").string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 2u);
  const nlohmann::json& g = j[0];
  for (const char* key : {"batch", "params", "runs", "status_counts", "milestones", "final_time",
                          "time_optimal", "sample_spacing", "wall_seconds", "unemployment_peak",
                          "band"}) {
    EXPECT_TRUE(g.contains(key)) << key;
  }
  EXPECT_EQ(g["params"], nlohmann::json({{"strategy", "mindist"}}));
  EXPECT_EQ(g["runs"], 4);
  EXPECT_EQ(g["status_counts"], nlohmann::json({{"explored", 2}, {"t_max", 1}, {"stalled", 1},
                                                {"solver_failure", 0}, {"failed", 0}}));
  const nlohmann::json& m90 = g["milestones"]["0.9"];
  EXPECT_EQ(m90["n"], 3);
  EXPECT_NEAR(m90["mean"].get<double>(), 5.5 / 3.0, 1e-12);
  // Σ(x − x̄)² = (0.2² + 0.5² + 0.7²)/9 = 0.78/9; / (n − 1) = 0.78/18.
  EXPECT_NEAR(m90["std"].get<double>(), std::sqrt(0.78 / 18.0), 1e-12);
  EXPECT_NEAR(g["milestones"]["1.0"]["std"].get<double>(), 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(g["milestones"]["1.0"]["n"], 2);
  EXPECT_TRUE(j[1]["milestones"]["0.9"]["std"].is_null());  // n = 1
  EXPECT_EQ(j[1]["final_time"]["n"], 1);                     // the failed run has none
  EXPECT_DOUBLE_EQ(g["time_optimal"].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(g["wall_seconds"]["total"].get<double>(), 7.0);
  EXPECT_DOUBLE_EQ(g["wall_seconds"]["mean"].get<double>(), 1.75);
  EXPECT_DOUBLE_EQ(g["unemployment_peak"]["t"].get<double>(), 2.0);
  EXPECT_NEAR(g["unemployment_peak"]["value"].get<double>(), 0.5, 1e-12);
  // Band (hand computation in batch_statistics_test.cpp): k = 2 sorted 0.5 0.9 0.92 0.95.
  const nlohmann::json& band = g["band"];
  EXPECT_EQ(band["runs"], 4);
  for (const char* key : {"t", "median", "q25", "q75", "best", "worst", "mean", "unemployment",
                          "running"}) {
    ASSERT_TRUE(band.contains(key)) << key;
    EXPECT_EQ(band[key].size(), 5u) << key;
  }
  EXPECT_NEAR(band["median"][2].get<double>(), 0.91, 1e-12);
  EXPECT_NEAR(band["q25"][2].get<double>(), 0.8, 1e-12);
  EXPECT_NEAR(band["q75"][2].get<double>(), 0.9275, 1e-12);
  EXPECT_NEAR(band["worst"][4].get<double>(), 0.5, 1e-12);  // the t_max run stays at 0.5
  EXPECT_NEAR(band["best"][4].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(band["median"][4].get<double>(), 0.96, 1e-12);  // run 0 counted 1.0 after its end
  EXPECT_NEAR(band["unemployment"][1].get<double>(), 0.25, 1e-12);
  EXPECT_NEAR(band["unemployment"][4].get<double>(), 0.0, 1e-12);
  EXPECT_EQ(band["running"], nlohmann::json({4, 4, 3, 1, 0}));
  EXPECT_FALSE(g.contains("svg"));  // only with --svg-dir
}

TEST(CliStats, CsvHasAHeaderAndOneRowPerGroupAtFullPrecision) {
  const CliResult r = run_cli("stats " + hand_file("csv").string() + " --csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::vector<std::string> rows;
  for (std::string l; std::getline(in, l);) rows.push_back(l);
  ASSERT_EQ(rows.size(), 3u) << r.out;
  EXPECT_EQ(rows[0].rfind("batch,strategy,runs,explored,t_max,stalled,solver_failure,failed,t90_n,"
                          "t90_mean,t90_std,",
                          0),
            0u)
      << rows[0];
  EXPECT_EQ(rows[1].rfind("00000000000000aa,mindist,4,2,1,1,0,0,3,1.8333333333333333,0.20816659994661", 0),
            0u)
      << rows[1];
  EXPECT_EQ(rows[2].rfind("00000000000000aa,centroidal,2,1,0,0,0,1,1,0.8,,0.8,", 0), 0u) << rows[2];
  EXPECT_EQ(run_cli("stats " + hand_file("csv2").string() + " --csv --json").exit_code, 2);
}

TEST(CliStats, SeveralBatchesAreGroupedApart) {
  const fs::path p = scratch("batches") / "results.jsonl";
  std::vector<std::string> lines = hand_lines();
  lines.push_back(line(0, "mindist", "explored", {1.0, 1.5, 2.0, 2.5}, 2.5, {0.5, 0.8, 1.0},
                       {0, 0, 0}, 1.0, 2.5, "00000000000000bb"));
  write(p, join(lines));
  const CliResult r = run_cli("stats " + p.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("| batch | strategy |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| 00000000000000bb | mindist | 1 | 1 |"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(run_cli("stats " + p.string() + " --json").out);
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j[2]["batch"], "00000000000000bb");
  EXPECT_EQ(j[0]["runs"], 4);  // batch aa's mindist runs are not mixed with bb's
}

TEST(CliStats, SvgDirWritesAPlotPerGroupAndTheTrajectoriesOfOneReplicate) {
  const fs::path dir = scratch("svg");
  // Two short runs from the same random starts (seed 5), kept as traces beside the results.
  for (const char* s : {"mindist", "centroidal"}) {
    const CliResult run = run_cli(std::string("run --map maps/library/four_rooms_15x10.json --time discrete "
                                              "--t-max 6 --robots 3 --seed 5 --strategy ") +
                                  s + " --out " + (dir / (std::string(s) + ".json")).string());
    ASSERT_EQ(run.exit_code, 0) << run.err;
  }
  std::vector<std::string> lines = hand_lines();
  // Replicate 0 of each strategy is traced: index 0 (mindist) and index 1 (centroidal).
  lines[2] = line(0, "mindist", "explored", {1.9, 2.0, 2.6, 3.0}, 3.0, {0.2, 0.6, 0.95, 1.0},
                  {0, kThird, kThird, 0}, 1.5, 2.5, "00000000000000aa", "mindist.json");
  lines[3] = line(1, "centroidal", "explored", {0.8, 0.9, 0.95, 1.0}, 1.0, {0.5, 1.0}, {0, 0}, 0.5,
                  2.5, "00000000000000aa", "centroidal.json");
  write(dir / "results.jsonl", join(lines));
  const fs::path out = dir / "plots";
  const CliResult r = run_cli("stats " + (dir / "results.jsonl").string() + " --json --svg-dir " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j[0]["svg"], "strategy-mindist.svg");
  EXPECT_EQ(j[1]["svg"], "strategy-centroidal.svg");
  EXPECT_EQ(j[0]["trajectories_svg"], "trajectories_all_replicate-0.svg");
  EXPECT_EQ(j[1]["trajectories_svg"], "trajectories_all_replicate-0.svg");
  const std::string plot = slurp(out / "strategy-mindist.svg");
  EXPECT_NE(plot.find("<svg"), std::string::npos);
  EXPECT_NE(plot.find("optimum (5.5) 2.50"), std::string::npos);
  EXPECT_NE(plot.find("<polygon"), std::string::npos);  // the 25–75 % band
  EXPECT_NE(plot.find("1.83 ± 0.21 (n=3)"), std::string::npos);  // the 90 % mark
  const std::string traj = slurp(out / "trajectories_all_replicate-0.svg");
  EXPECT_NE(traj.find(">mindist</text>"), std::string::npos);
  EXPECT_NE(traj.find(">centroidal</text>"), std::string::npos);
  EXPECT_LT(traj.find(">mindist</text>"), traj.find(">centroidal</text>"));  // Fig. 5.4's order
  EXPECT_NE(traj.find("(h) t = 6.0"), std::string::npos);  // 4 rows × 2 columns, the last (h)

  // A map path that resolves neither from the working directory nor from the results file's
  // folder: a warning naming --map-dir; with --map-dir the picture is drawn.
  nlohmann::json trace = nlohmann::json::parse(slurp(dir / "mindist.json"));
  trace["config"]["map"] = "elsewhere/four_rooms.json";
  write(dir / "mindist.json", trace.dump());
  fs::create_directories(dir / "maps" / "elsewhere");
  fs::copy_file(source_path("maps/library/four_rooms_15x10.json"), dir / "maps" / "elsewhere" / "four_rooms.json");
  const CliResult lost = run_cli("stats " + (dir / "results.jsonl").string() + " --svg-dir " + (dir / "p3").string());
  ASSERT_EQ(lost.exit_code, 0) << lost.err;
  EXPECT_NE(lost.err.find("give --map-dir"), std::string::npos) << lost.err;
  EXPECT_FALSE(fs::exists(dir / "p3" / "trajectories_all_replicate-0.svg"));
  const CliResult found = run_cli("stats " + (dir / "results.jsonl").string() + " --svg-dir " +
                                  (dir / "p4").string() + " --map-dir " + (dir / "maps").string());
  ASSERT_EQ(found.exit_code, 0) << found.err;
  EXPECT_EQ(found.err, "");  // centroidal's map is found from the working directory
  EXPECT_TRUE(fs::exists(dir / "p4" / "trajectories_all_replicate-0.svg"));

  // A trace that is missing: a warning, no picture, the statistics as before.
  fs::remove(dir / "centroidal.json");
  const fs::path out2 = dir / "plots2";
  const CliResult w = run_cli("stats " + (dir / "results.jsonl").string() + " --svg-dir " + out2.string());
  ASSERT_EQ(w.exit_code, 0) << w.err;
  EXPECT_NE(w.err.find("trajectory picture skipped"), std::string::npos) << w.err;
  EXPECT_TRUE(fs::exists(out2 / "strategy-centroidal.svg"));
  EXPECT_FALSE(fs::exists(out2 / "trajectories_all_replicate-0.svg"));
}

TEST(CliStats, SameInputGivesByteIdenticalOutputWhateverTheLineOrder) {
  const fs::path p = hand_file("determinism");
  const fs::path dir = p.parent_path();
  const CliResult a = run_cli("stats " + p.string() + " --json --svg-dir " + (dir / "a").string());
  const CliResult b = run_cli("stats " + p.string() + " --json --svg-dir " + (dir / "b").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(slurp(dir / "a" / "strategy-mindist.svg"), slurp(dir / "b" / "strategy-mindist.svg"));
  EXPECT_EQ(run_cli("stats " + p.string()).out, run_cli("stats " + p.string()).out);
  // The lines in index order (as one worker would write them): the same statistics.
  std::vector<std::string> lines = hand_lines();
  lines.erase(std::remove(lines.begin(), lines.end(), std::string()), lines.end());
  std::sort(lines.begin(), lines.end(), [](const std::string& x, const std::string& y) {
    return nlohmann::json::parse(x)["index"] < nlohmann::json::parse(y)["index"];
  });
  const fs::path sorted = dir / "sorted.jsonl";
  write(sorted, join(lines));
  EXPECT_EQ(run_cli("stats " + sorted.string() + " --json").out, run_cli("stats " + p.string() + " --json").out);
}

TEST(CliStats, BadInputIsExitTwoNamingTheFileAndLine) {
  const fs::path dir = scratch("bad");
  CliResult r = run_cli("stats " + (dir / "missing.jsonl").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.jsonl"), std::string::npos) << r.err;

  // Line 3 is not JSON (line 5 is blank and does not count as malformed).
  std::vector<std::string> lines = hand_lines();
  lines[2] = "{\"batch\": ";
  write(dir / "malformed.jsonl", join(lines));
  r = run_cli("stats " + (dir / "malformed.jsonl").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("malformed.jsonl:3"), std::string::npos) << r.err;

  // A key missing on line 6.
  lines = hand_lines();
  nlohmann::json j = nlohmann::json::parse(lines[5]);
  j.erase("explored");
  lines[5] = j.dump();
  write(dir / "missing_key.jsonl", join(lines));
  r = run_cli("stats " + (dir / "missing_key.jsonl").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing_key.jsonl:6: explored"), std::string::npos) << r.err;

  // An unknown status on line 2.
  lines = hand_lines();
  j = nlohmann::json::parse(lines[1]);
  j["status"] = "exploded";
  lines[1] = j.dump();
  write(dir / "status.jsonl", join(lines));
  r = run_cli("stats " + (dir / "status.jsonl").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("status.jsonl:2: status:"), std::string::npos) << r.err;

  // Index 0 twice (lines 3 and 7): names both lines.
  lines = hand_lines();
  lines.push_back(lines[2]);
  write(dir / "duplicate.jsonl", join(lines));
  r = run_cli("stats " + (dir / "duplicate.jsonl").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("duplicate.jsonl:8: index:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(line 3)"), std::string::npos) << r.err;

  // A sample spacing that differs from its group's (line 7 against line 3, index 0).
  lines = hand_lines();
  j = nlohmann::json::parse(lines[6]);
  j["sample_spacing"] = 0.5;
  lines[6] = j.dump();
  write(dir / "spacing.jsonl", join(lines));
  r = run_cli("stats " + (dir / "spacing.jsonl").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("spacing.jsonl:7: sample_spacing:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(line 3)"), std::string::npos) << r.err;

  r = run_cli("stats");
  EXPECT_EQ(r.exit_code, 2);
}

TEST(CliStats, StatisticsOfARealBatchWithTraces) {
  const fs::path dir = scratch("batch");
  write(dir / "batch.json",
        R"({ "base": { "map": "maps/library/four_rooms_15x10.json", "time": "discrete", "robots": 3,
                       "t_max": 8 },
             "vary": { "strategy": ["mindist", "centroidal"] },
             "runs": 2, "seed": 3, "keep": "trace" })");
  const fs::path results = dir / "results.jsonl";
  const CliResult b = run_cli("batch " + (dir / "batch.json").string() + " --jobs 1 --out " + results.string());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const CliResult r = run_cli("stats " + results.string() + " --json --svg-dir " + (dir / "plots").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["params"]["strategy"], "mindist");  // the batch's order (vary's array)
  EXPECT_EQ(j[1]["params"]["strategy"], "centroidal");
  for (const nlohmann::json& g : j) {
    EXPECT_EQ(g["runs"], 2);
    EXPECT_EQ(g["status_counts"]["t_max"], 2);
    EXPECT_EQ(g["band"]["t"].size(), 9u);  // t = 0, 1, …, 8
    // |Q| / (N·2·r·v) = 147.44 / (3·2·2·0.2) = 61.43 iterations (section 5.3's four rooms).
    EXPECT_NEAR(g["time_optimal"].get<double>(), 61.43, 0.01);
    EXPECT_TRUE(fs::exists(dir / "plots" / g["svg"].get<std::string>()));
    EXPECT_EQ(g["trajectories_svg"], "trajectories_all_replicate-0.svg");
  }
  EXPECT_TRUE(fs::exists(dir / "plots" / "trajectories_all_replicate-0.svg"));
}

TEST(CliStats, AnEmptyResultsFileHasNoGroups) {
  const fs::path p = scratch("empty") / "results.jsonl";
  write(p, "\n\n");
  const CliResult r = run_cli("stats " + p.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out), nlohmann::json::array());
}

}  // namespace
}  // namespace dcv::test
