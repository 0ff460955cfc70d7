// The seeded mutation test (docs/fuzzing.md): for each input parser, mutants of the seed
// files go through the same entry point as the libFuzzer programs. Every input must be
// accepted or refused with InputError: no other exception (std::bad_alloc, std::logic_error,
// nlohmann's), no crash, no input slower than kSlowSeconds. Deterministic: the same mutants
// on every run; DCV_MUTATIONS=N asks for N mutants per parser instead of the default.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dcv/maps/grid_import.h"
#include "fuzz_targets.h"
#include "mutator.h"

namespace dcv::fuzz {
namespace {

namespace fs = std::filesystem;
using Parse = Outcome (*)(std::string_view);

const fs::path kSource = DCV_SOURCE_DIR;
constexpr int kDefaultMutants = 2000;  // per parser
constexpr double kSlowSeconds = 2.0;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The files of `dir` whose names end in `suffix`, sorted (a stable seed order).
std::vector<fs::path> files_in(const fs::path& dir, const std::string& suffix) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.size() >= suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// Crashing inputs found earlier, kept as regression files (tests/data/fuzz/<target>/).
std::vector<std::string> regressions(const std::string& target) {
  std::vector<std::string> out;
  for (const fs::path& p : files_in(kSource / "tests" / "data" / "fuzz" / target, "")) {
    if (p.filename() != "README.md") out.push_back(slurp(p));
  }
  return out;
}

std::vector<std::string> read_all(const std::vector<fs::path>& files) {
  std::vector<std::string> out;
  for (const fs::path& p : files) out.push_back(slurp(p));
  return out;
}

int mutant_count() {
  if (const char* n = std::getenv("DCV_MUTATIONS")) return std::max(1, std::atoi(n));
  return kDefaultMutants;
}

struct Campaign {
  int runs = 0, accepted = 0, rejected = 0;
  double slowest = 0.0;          ///< s
  std::vector<std::string> failures;  ///< one line each, naming the saved input
};

/// Runs every seed as is, then `mutants` mutants of them, through `parse`.
Campaign run_campaign(const std::string& name, Parse parse, const std::vector<std::string>& seeds,
                      int mutants, std::uint64_t seed) {
  Campaign c;
  Mutator mutator(seed);
  auto run_one = [&](const std::string& input, const std::string& what) {
    ++c.runs;
    std::string failure;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      (parse(input) == Outcome::kAccepted ? c.accepted : c.rejected)++;
    } catch (const std::bad_alloc&) {
      failure = "std::bad_alloc";
    } catch (const std::exception& e) {
      failure = std::string("exception other than InputError: ") + e.what();
    } catch (...) {
      failure = "a non-std exception";
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    c.slowest = std::max(c.slowest, seconds);
    if (failure.empty() && seconds > kSlowSeconds) failure = "took " + std::to_string(seconds) + " s";
    if (failure.empty()) return;
    const fs::path saved = fs::temp_directory_path() /
                           ("dcv_mutation_" + name + "_" + std::to_string(c.runs) + ".bin");
    std::ofstream(saved, std::ios::binary) << input;
    c.failures.push_back(what + ": " + failure + " (input saved as " + saved.string() + ")");
  };
  for (std::size_t i = 0; i < seeds.size(); ++i) run_one(seeds[i], "seed " + std::to_string(i));
  for (int i = 0; i < mutants; ++i) {
    const std::size_t from = static_cast<std::size_t>(mutator.below(seeds.size()));
    run_one(mutator.mutate(seeds[from]), "mutant " + std::to_string(i) + " of seed " + std::to_string(from));
  }
  return c;
}

void expect_clean(const std::string& name, Parse parse, std::vector<std::string> seeds,
                  std::uint64_t seed) {
  ASSERT_GE(seeds.size(), 3u) << name << ": seed files missing";
  for (std::string& r : regressions(name)) seeds.push_back(std::move(r));
  const Campaign c = run_campaign(name, parse, seeds, mutant_count(), seed);
  for (std::size_t i = 0; i < c.failures.size() && i < 10; ++i) ADD_FAILURE() << name << ": " << c.failures[i];
  EXPECT_TRUE(c.failures.empty()) << c.failures.size() << " of " << c.runs << " inputs failed";
  // Both outcomes occur: the mutants neither all break the syntax nor all miss the checks.
  EXPECT_GT(c.accepted, 0) << name;
  EXPECT_GT(c.rejected, 0) << name;
  std::cout << "[ mutation ] " << name << ": " << c.runs << " inputs, " << c.accepted
            << " accepted, " << c.rejected << " refused (InputError), slowest "
            << c.slowest * 1e3 << " ms\n";
}

TEST(Mutation, MapJson) {
  std::vector<fs::path> files = files_in(kSource / "tests" / "data" / "maps", ".json");
  for (const fs::path& p : files_in(kSource / "maps" / "library", ".json")) files.push_back(p);
  expect_clean("map_json", &map_json, read_all(files), 0x6d61705f6a736f6eULL);
}

TEST(Mutation, RunConfig) {
  expect_clean("run_config", &run_config,
               read_all(files_in(kSource / "tests" / "data" / "configs", ".json")), 0x72756e5f636667ULL);
}

TEST(Mutation, RosMap) {
  std::vector<std::string> seeds;
  for (const fs::path& yaml : files_in(kSource / "tests" / "data" / "grids", ".yaml")) {
    // The YAML, a NUL, the image it names (fuzz_targets.h).
    const std::string image = parse_ros_yaml(slurp(yaml), yaml.string()).image;
    seeds.push_back(slurp(yaml) + '\0' + slurp(yaml.parent_path() / image));
  }
  expect_clean("ros_map", &ros_map, seeds, 0x726f735f6d6170ULL);
}

TEST(Mutation, AsciiGrid) {
  expect_clean("ascii_grid", &ascii_grid,
               read_all(files_in(kSource / "tests" / "data" / "grids", ".txt")), 0x61736369ULL);
}

// The harness itself: a parser that throws anything but InputError, or hangs, is caught.
Outcome throws_bad_alloc(std::string_view s) {
  if (s.find('[') != std::string_view::npos) throw std::bad_alloc();
  return Outcome::kRejected;
}
Outcome throws_logic_error(std::string_view) { throw std::logic_error("boom"); }
Outcome is_slow(std::string_view) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(kSlowSeconds * 1.1);
  while (std::chrono::steady_clock::now() < until) {
  }
  return Outcome::kAccepted;
}

TEST(MutationHarness, ReportsForeignExceptionsAndSlowInputs) {
  const Campaign a = run_campaign("self_test", &throws_bad_alloc, {"[1]", "2"}, 20, 1);
  ASSERT_FALSE(a.failures.empty());
  EXPECT_NE(a.failures[0].find("seed 0: std::bad_alloc"), std::string::npos) << a.failures[0];
  const Campaign b = run_campaign("self_test", &throws_logic_error, {"x"}, 0, 1);
  ASSERT_EQ(b.failures.size(), 1u);
  EXPECT_NE(b.failures[0].find("exception other than InputError: boom"), std::string::npos);
  const Campaign c = run_campaign("self_test", &is_slow, {"x"}, 0, 1);
  ASSERT_EQ(c.failures.size(), 1u);
  EXPECT_NE(c.failures[0].find("took"), std::string::npos);
}

TEST(MutationHarness, MutantsAreDeterministicAndVaried) {
  Mutator a(7), b(7);
  const std::string seed = R"({"boundary": [[0,0],[4,0],[4,4],[0,4]], "obstacles": []})";
  std::vector<std::string> seen;
  for (int i = 0; i < 200; ++i) {
    const std::string m = a.mutate(seed);
    EXPECT_EQ(m, b.mutate(seed));
    seen.push_back(m);
  }
  std::sort(seen.begin(), seen.end());
  EXPECT_GT(std::unique(seen.begin(), seen.end()) - seen.begin(), 150);
}

}  // namespace
}  // namespace dcv::fuzz
