// Hostile input through the executable: inputs that crashed `discoverage` (a JSON array
// nested 100 000 levels deep, coordinates near 1e308) and other limits of the input formats
// are exit code 2 with one line naming the file and the fault.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_harness.h"

namespace dcv::test {
namespace {

namespace fs = std::filesystem;

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

class HostileInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dcv_hostile_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }

  /// Exit code 2 and exactly one stderr line `discoverage: error: FILE: ...` containing `fault`.
  static void expect_one_line_error(const CliResult& r, const std::string& file,
                                    const std::string& fault) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err.substr(0, 2000);
    EXPECT_EQ(r.err.rfind("discoverage: error: " + file + ": ", 0), 0u) << r.err.substr(0, 2000);
    EXPECT_NE(r.err.find(fault), std::string::npos) << r.err.substr(0, 2000);
  }

  fs::path dir_;
};

std::string nested(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

const char* kHugeMap =
    R"({"boundary": [[0,0],[1e308,0],[1e308,1e308],[0,1e308]], "obstacles": [], "start": [[1,1]]})";

TEST_F(HostileInput, MapNestedAHundredThousandLevelsIsOneLineNotASegfault) {
  const std::string file = write("deep.json", nested(100000));
  for (const char* cmd : {"validate ", "info ", "validate --json "}) {
    const CliResult r = run_cli(cmd + file);
    if (std::string(cmd) == "validate --json ") {
      EXPECT_EQ(r.exit_code, 2);
      EXPECT_NE(r.out.find("JSON nested deeper than 64 levels"), std::string::npos) << r.out;
      continue;
    }
    expect_one_line_error(r, file, "JSON nested deeper than 64 levels (line 1, column 65)");
  }
  const std::string in_object = write("deep_boundary.json", "{\"boundary\": " + nested(100000) + "}");
  expect_one_line_error(run_cli("validate " + in_object), in_object,
                        "JSON nested deeper than 64 levels (line 1, column 77)");
}

TEST_F(HostileInput, RunConfigNestedAHundredThousandLevelsIsOneLine) {
  const std::string file =
      write("deep_run.json", "{\"map\": \"maps/library/convex_15x10.json\", \"solver\": " +
                                 nested(100000) + "}");
  expect_one_line_error(run_cli("run --config " + file), file,
                        "JSON nested deeper than 64 levels");
}

TEST_F(HostileInput, CoordinatesNearTheLargestDoubleNameTheVertex) {
  const std::string file = write("huge.json", kHugeMap);
  const std::string fault =
      "boundary[1]: (1e+308, 0) lies outside the supported coordinate range |x|, |y| <= 1e6 m";
  expect_one_line_error(run_cli("validate " + file), file, fault);
  expect_one_line_error(run_cli("info " + file), file, fault);  // printed area inf before
  // `run` on this map crashed before.
  expect_one_line_error(run_cli("run --map " + file + " --time discrete --t-max 5"), file, fault);
}

// The flags obey the config file's limits (they bypassed them before).
TEST_F(HostileInput, HugeFlagValuesNameTheField) {
  expect_one_line_error(
      run_cli("run --map maps/library/convex_15x10.json --time discrete --t-max 1e308"),
      "command line", "t_max: must be a finite number of magnitude at most 1e+07, got 1e+308");
  expect_one_line_error(
      run_cli("run --map maps/library/convex_15x10.json --time discrete --sigma 1e300"),
      "command line", "sigma: must be a finite number of magnitude at most 1e+07, got 1e+300");
}

TEST_F(HostileInput, HugeOrOverflowingConfigNumbersNameTheField) {
  const std::string huge =
      write("huge_sigma.json", R"({"map": "maps/library/convex_15x10.json", "sigma": 1e308})");
  expect_one_line_error(run_cli("run --config " + huge), huge,
                        "sigma: must be a finite number of magnitude at most 1e+07, got 1e+308");
  const std::string overflow = write(
      "overflow.json", R"({"map": "maps/library/convex_15x10.json", "solver": {"max_step": -1e999}})");
  expect_one_line_error(run_cli("run --config " + overflow), overflow,
                        "solver.max_step: not a finite number (number overflow parsing '-1e999')");
  const std::string robots =
      write("robots.json", R"({"map": "maps/library/convex_15x10.json", "robots": 4294967297})");
  expect_one_line_error(run_cli("run --config " + robots), robots,
                        "robots: must be an integer of magnitude at most 1000, got 4294967297");
}

TEST_F(HostileInput, GridImportKeepsTheMapInRange) {
  const std::string grid = write("g.txt", "...\n...\n");
  const std::string out = (dir_ / "g.json").string();
  expect_one_line_error(run_cli("import-grid --ascii " + grid + " --resolution 1e300 --out " + out),
                        grid, "3 x 2 cells of 1e+300 m from (0, 0) reach beyond the supported");
  EXPECT_FALSE(fs::exists(out));
  const std::string pgm = write("big.pgm", "P5 100000 100000 255\n\x01");
  const std::string yaml = write("big.yaml", "image: big.pgm\nresolution: 0.05\n");
  expect_one_line_error(run_cli("import-grid --ros " + yaml + " --out " + out), pgm,
                        "at most 50000000 cells");
}

TEST_F(HostileInput, RosKeysBeyondTheSevenAreANoteNotAnError) {
  const std::string out = (dir_ / "room.json").string();
  const CliResult r =
      run_cli("import-grid --ros tests/data/grids/room_map_type.yaml --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "tests/data/grids/room_map_type.yaml: note: line 9: map_type: unknown key ignored\n");
  EXPECT_EQ(run_cli("validate " + out).exit_code, 0);
}

}  // namespace
}  // namespace dcv::test
