// `discoverage batch`: results lines, determinism whatever the workers, resume after a kill,
// shards and merge, MPI ranks, bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "cli_harness.h"

namespace dcv::test {
namespace {

std::filesystem::path scratch(const std::string& name) {
  return scratch_dir("batch_test_" + name);
}

std::vector<nlohmann::json> read_lines(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<nlohmann::json> out;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  }
  return out;
}

/// What a run's line says about the run itself (wall_seconds differs from run to run).
std::map<std::size_t, std::string> by_index(const std::vector<nlohmann::json>& lines) {
  std::map<std::size_t, std::string> out;
  for (nlohmann::json j : lines) {
    j.erase("wall_seconds");
    out[j["index"].get<std::size_t>()] = j.dump();
  }
  return out;
}

/// Runs a shell command line in the source directory, `CLI` standing for the executable.
int shell(std::string command) {
  const std::string cli = std::string("'") + DCV_CLI_PATH + "'";
  for (std::size_t at = command.find("CLI"); at != std::string::npos; at = command.find("CLI", at + cli.size())) {
    command.replace(at, 3, cli);
  }
  const int status = std::system(("cd '" + std::string(DCV_SOURCE_DIR) + "' && " + command).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string write_batch(const std::filesystem::path& dir, int runs, double t_max) {
  const std::string path = (dir / "batch.json").string();
  std::ofstream(path) << R"({"base": {"map": "maps/library/four_rooms_15x10.json", "time": "discrete",
    "robots": 2, "sagitta": 0.05, "t_max": )" << t_max << R"(},
    "vary": {"strategy": ["mindist", "centroidal"]}, "runs": )" << runs << R"(, "seed": 7})";
  return path;
}

TEST(CliBatch, LinesCarryTheNamedKeysAndDoNotDependOnTheWorkers) {
  const auto dir = scratch("keys");
  const std::string batch = write_batch(dir, 2, 12);
  const std::string one = (dir / "one.jsonl").string(), two = (dir / "two.jsonl").string();
  const CliResult r1 = run_cli("batch " + batch + " --out " + one + " --jobs 1");
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  EXPECT_NE(r1.out.find("4 runs, 0 already done, 4 run now (0 failed)"), std::string::npos) << r1.out;
  ASSERT_EQ(run_cli("batch " + batch + " --out " + two + " --jobs 2").exit_code, 0);
  const std::vector<nlohmann::json> lines = read_lines(one);
  ASSERT_EQ(lines.size(), 4u);
  for (const nlohmann::json& j : lines) {
    for (const char* key : {"batch", "index", "seed", "params", "status", "milestones", "final_time",
                            "mapping_updates", "explored", "unemployment", "time_optimal"}) {
      EXPECT_TRUE(j.contains(key)) << key;
    }
    EXPECT_EQ(j["explored"].size(), 13u);  // t = 0 … 12
    EXPECT_TRUE(j["params"].contains("strategy"));
  }
  // Run k is the same run whatever the number of workers; replicate r has the same seed (the
  // same random starts) under both strategies.
  EXPECT_EQ(by_index(lines), by_index(read_lines(two)));
  const auto runs = by_index(lines);
  EXPECT_EQ(nlohmann::json::parse(runs.at(0))["seed"], nlohmann::json::parse(runs.at(2))["seed"]);
  EXPECT_NE(nlohmann::json::parse(runs.at(0))["seed"], nlohmann::json::parse(runs.at(1))["seed"]);
  EXPECT_EQ(nlohmann::json::parse(runs.at(0))["params"]["strategy"], "mindist");
  EXPECT_EQ(nlohmann::json::parse(runs.at(2))["params"]["strategy"], "centroidal");
}

TEST(CliBatch, AKilledBatchResumesWithoutRepeatingARun) {
  const auto dir = scratch("resume");
  const std::string batch = write_batch(dir, 8, 60);  // 16 runs
  const std::string out = (dir / "r.jsonl").string();
  // SIGKILL once two runs are written: the runs in flight are lost, the written lines stay.
  // shell() runs `cd DIR && COMMAND`: the background job is that list, whose shell execs the
  // batch, so $! is the batch's own pid. (At most 30 s of polling.)
  shell("exec CLI batch " + batch + " --out " + out + " --jobs 1 2>/dev/null & pid=$!; n=0; "
        "while [ \"$(cat '" + out + "' 2>/dev/null | wc -l)\" -lt 2 ] && [ $n -lt 600 ]; do "
        "sleep 0.05; n=$((n+1)); done; kill -9 $pid; wait $pid");
  // Nothing writes to the file any more.
  const std::size_t after_kill = read_lines(out).size();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(read_lines(out).size(), after_kill) << "the killed batch is still running";
  const std::size_t before = after_kill;
  EXPECT_GE(before, 2u);
  EXPECT_LT(before, 16u);
  const CliResult again = run_cli("batch " + batch + " --out " + out + " --jobs 2");
  EXPECT_EQ(again.exit_code, 2);  // an existing results file needs --resume
  const CliResult resumed = run_cli("batch " + batch + " --out " + out + " --jobs 2 --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const std::vector<nlohmann::json> lines = read_lines(out);
  EXPECT_EQ(lines.size(), 16u);
  std::set<std::size_t> indices;
  for (const nlohmann::json& j : lines) indices.insert(j["index"].get<std::size_t>());
  EXPECT_EQ(indices.size(), 16u);
  // Another batch's results file is refused.
  std::filesystem::create_directories(dir / "other");
  const std::string other = write_batch(dir / "other", 1, 5);
  const CliResult foreign = run_cli("batch " + other + " --out " + out + " --resume");
  EXPECT_EQ(foreign.exit_code, 2);
  EXPECT_NE(foreign.err.find("holds a run of batch"), std::string::npos) << foreign.err;
}

TEST(CliBatch, ShardsMergeIntoTheWholeBatchAndDuplicatesAreRefused) {
  const auto dir = scratch("shards");
  const std::string batch = write_batch(dir, 2, 8);
  const std::string whole = (dir / "whole.jsonl").string();
  ASSERT_EQ(run_cli("batch " + batch + " --out " + whole).exit_code, 0);
  std::string shards;
  for (int k = 1; k <= 3; ++k) {
    const std::string s = (dir / ("s" + std::to_string(k) + ".jsonl")).string();
    const CliResult r = run_cli("batch " + batch + " --out " + s + " --shard " + std::to_string(k) + "/3");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    shards += " " + s;
  }
  const std::string merged = (dir / "merged.jsonl").string();
  const CliResult m = run_cli("batch merge" + shards + " --out " + merged);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(by_index(read_lines(merged)), by_index(read_lines(whole)));
  const CliResult dup = run_cli("batch merge" + shards + " " + (dir / "s1.jsonl").string() + " --out " +
                                (dir / "dup.jsonl").string());
  EXPECT_EQ(dup.exit_code, 2);
  EXPECT_NE(dup.err.find("is also in"), std::string::npos) << dup.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "dup.jsonl"));
  EXPECT_EQ(run_cli("batch " + batch + " --out " + (dir / "x.jsonl").string() + " --shard 4/3").exit_code, 2);
}

TEST(CliBatch, MpiRanksTakeRunsDynamically) {
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  const auto dir = scratch("mpi");
  const std::string batch = write_batch(dir, 2, 8);
  const std::string whole = (dir / "whole.jsonl").string(), mpi = (dir / "mpi.jsonl").string();
  ASSERT_EQ(run_cli("batch " + batch + " --out " + whole).exit_code, 0);
  // As root OpenMPI needs --allow-run-as-root; two ranks may exceed the slots of a small machine.
  const int code = shell("mpirun -n 2 --allow-run-as-root --oversubscribe CLI batch " + batch + " --out " +
                         mpi + " --mpi > /dev/null 2>&1");
  ASSERT_EQ(code, 0);
  EXPECT_EQ(by_index(read_lines(mpi)), by_index(read_lines(whole)));
}

TEST(CliBatch, BadBatchFilesAreBadInput) {
  const auto dir = scratch("bad");
  const auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
  };
  const std::string out = " --out " + (dir / "r.jsonl").string();
  CliResult r = run_cli("batch " + write("a.json", R"({"base": {"map": "maps/library/convex_15x10.json"}, "vary": {"sigma": [2, -1]}})") + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("sigma = -1"), std::string::npos) << r.err;
  r = run_cli("batch " + write("b.json", R"({"base": {}, "runs": 0})") + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("runs"), std::string::npos) << r.err;
  r = run_cli("batch " + write("c.json", R"({"base": {}, "vary": {"strategy": []}})") + out);
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli("batch " + write("d.json", R"({"base": {}, "extra": 1})") + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("extra"), std::string::npos) << r.err;
  r = run_cli("batch " + write("e.json", R"({"base": {"map": "no/such/map.json"}})") + out);
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli("batch " + write("f.json", R"({"base": {"map": "maps/library/convex_15x10.json"}})"));
  EXPECT_EQ(r.exit_code, 2);  // no --out
  EXPECT_FALSE(std::filesystem::exists(dir / "r.jsonl"));
}

}  // namespace
}  // namespace dcv::test
