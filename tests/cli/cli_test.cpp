// End-to-end tests of the `discoverage` executable: exit codes, one-line errors, and the
// known answers of the map library through `info` and `bounds`.

#include <gtest/gtest.h>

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

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(Cli, UnknownSubcommandIsBadInput) {
  const CliResult r = run_cli("no-such-command");
  EXPECT_EQ(r.exit_code, 2);
}

TEST(Cli, VersionPrintsAndSucceeds) {
  const CliResult r = run_cli("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("discoverage"), std::string::npos);
}

TEST(CliValidate, EveryLibraryMapIsValid) {
  const CliResult r = run_cli("validate maps/library/*.json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_lines(r.out), 7) << r.out;
  EXPECT_NE(r.out.find("four_rooms_15x10.json: ok: four_rooms_15x10, area 147.4400 m^2"),
            std::string::npos)
      << r.out;
}

TEST(CliValidate, JsonReportsEveryFileAndKeepsExitCode) {
  const CliResult r = run_cli(
      "validate maps/library/convex_15x10.json tests/data/maps/zero_area.json --json");
  EXPECT_EQ(r.exit_code, 2);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_TRUE(j[0]["valid"].get<bool>());
  EXPECT_NEAR(j[0]["area"].get<double>(), 150.0, 1e-12);
  EXPECT_FALSE(j[1]["valid"].get<bool>());
  EXPECT_NE(j[1]["error"].get<std::string>().find("obstacles[0]: zero area"), std::string::npos);
}

// A file name that is not valid UTF-8 (byte 0xFF) is reported with U+FFFD in the JSON, not
// an internal error (exit 1 before).
TEST(CliValidate, JsonWithANonUtf8FileNameReplacesTheBadByte) {
  const auto dir = std::filesystem::temp_directory_path() / "dcv_cli_non_utf8_test";
  std::filesystem::create_directories(dir);
  const std::string name = (dir / "map\xff.json").string();
  std::filesystem::copy_file(std::string(DCV_SOURCE_DIR) + "/maps/library/convex_15x10.json", name,
                             std::filesystem::copy_options::overwrite_existing);
  const CliResult r = run_cli("validate --json '" + name + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 1u);
  EXPECT_TRUE(j[0]["valid"].get<bool>());
  EXPECT_NE(r.out.find("map\xef\xbf\xbd.json"), std::string::npos) << r.out;  // U+FFFD
  std::filesystem::remove_all(dir);
}

struct CorpusRow {
  std::string file;
  bool loads = false;
  std::string substring;
};

/// The corpus table of tests/data/maps/README.md: one source of truth for both the
/// library test and this one.
std::vector<CorpusRow> read_corpus_table() {
  std::ifstream in(source_path("tests/data/maps/README.md"));
  std::vector<CorpusRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("| ", 0) != 0 || line.find(".json") == std::string::npos) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    std::string cell;
    while (std::getline(ss, cell, '|')) {
      const auto b = cell.find_first_not_of(' '), e = cell.find_last_not_of(' ');
      cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    if (cells.size() < 3) continue;
    std::string sub = cells[2];
    if (sub.size() >= 2 && sub.front() == '`' && sub.back() == '`') sub = sub.substr(1, sub.size() - 2);
    rows.push_back({cells[0], cells[1] == "loads", sub});
  }
  return rows;
}

TEST(CliValidate, MalformedCorpusGivesExitCodeAndOneLineMessage) {
  const std::vector<CorpusRow> rows = read_corpus_table();
  ASSERT_GE(rows.size(), 18u);
  for (const CorpusRow& row : rows) {
    const std::string path = "tests/data/maps/" + row.file;
    const CliResult r = run_cli("validate " + path);
    EXPECT_NE(r.err.find(row.substring), std::string::npos)
        << row.file << ": stderr was: " << r.err;
    if (row.loads) {
      EXPECT_EQ(r.exit_code, 0) << row.file << ": " << r.err;
      EXPECT_EQ(count_lines(r.out), 1) << row.file;
    } else {
      EXPECT_EQ(r.exit_code, 2) << row.file << ": " << r.err;
      EXPECT_EQ(count_lines(r.err), 1) << row.file << ": " << r.err;
      EXPECT_EQ(r.err.rfind("discoverage: error: " + path, 0), 0u) << r.err;
    }
  }
}

nlohmann::json info(const std::string& map) {
  const CliResult r = run_cli("info maps/library/" + map + ".json --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

TEST(CliInfo, FourRoomsKnownAnswers) {
  const nlohmann::json j = info("four_rooms_15x10");
  EXPECT_EQ(j["name"], "four_rooms_15x10");
  EXPECT_NEAR(j["area"].get<double>(), 147.44, 1e-9);
  EXPECT_EQ(j["holes"], 1);
  EXPECT_EQ(j["vertices"], 32);
  EXPECT_FALSE(j["convex"].get<bool>());
  EXPECT_NEAR(j["smallest_interior_angle_deg"].get<double>(), 90.0, 1e-9);
  EXPECT_NEAR(j["narrowest_passage"].get<double>(), 3.0, 1e-3);
  for (const char* key : {"perimeter", "reflex_vertices", "delta_max"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
}

TEST(CliInfo, PassagesOfTheLibrary) {
  EXPECT_NEAR(info("narrow_passage_0.6")["narrowest_passage"].get<double>(), 0.6, 1e-3);
  EXPECT_NEAR(info("passage_1.2")["narrowest_passage"].get<double>(), 1.2, 1e-3);
  const nlohmann::json convex = info("convex_15x10");
  EXPECT_TRUE(convex["narrowest_passage"].is_null());
  EXPECT_NEAR(convex["delta_max"].get<double>(), 5.0, 1e-3);
  EXPECT_TRUE(convex["convex"].get<bool>());
}

TEST(CliBounds, ReproducesThesisEquations56And57) {
  const CliResult r = run_cli(
      "bounds maps/library/four_rooms_15x10.json --robots 3 --integration-range 0.5 "
      "--epsilon 0 --sensing-range 2 --speed 0.2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // every condition holds: no warning
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["sensing_range_min"].get<double>(), 1.93, 5e-3);  // (5.6)
  EXPECT_NEAR(j["integration_range_max"].get<double>(), 0.5, 1e-3);  // (5.7)
  EXPECT_NEAR(j["time_optimal_iterations"].get<double>(), 147.44 / 2.4, 1e-9);
  bool saw_430 = false;
  for (const auto& c : j["conditions"]) {
    EXPECT_TRUE(c["holds"].get<bool>()) << c.dump();
    saw_430 |= c["equation"] == "4.30";
  }
  EXPECT_TRUE(saw_430);
}

TEST(CliBounds, FailingConditionIsAWarningNotAnError) {
  const CliResult r = run_cli(
      "bounds maps/library/four_rooms_15x10.json --robots 3 --integration-range 0.8 "
      "--sensing-range 1");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.err.find("warning: condition (4.30) fails"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("warning: condition (4.31) fails"), std::string::npos) << r.err;
}

TEST(CliBounds, ImpossibleParameterIsExitTwoNamingTheFlag) {
  const CliResult r = run_cli(
      "bounds maps/library/four_rooms_15x10.json --robots 3 --integration-range -0.5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--integration-range"), std::string::npos) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
}

TEST(CliImportGrid, AsciiGridToMapAndBack) {
  const auto dir = std::filesystem::temp_directory_path() / "dcv_cli_import_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream g(dir / "grid.txt");
    // 4 × 3 free cells with one obstacle cell in the middle row: 11 free cells.
    g << "....\n.#..\n....\n";
  }
  const std::string out = (dir / "grid.json").string();
  const CliResult r =
      run_cli("import-grid --ascii " + (dir / "grid.txt").string() + " --resolution 0.5 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CliResult again = run_cli("import-grid --ascii " + (dir / "grid.txt").string() +
                                  " --resolution 0.5 --json --out " + out);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(nlohmann::json::parse(again.out)["vertices"], 8);
  const CliResult v = run_cli("info " + out + " --json");
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const nlohmann::json j = nlohmann::json::parse(v.out);
  EXPECT_NEAR(j["area"].get<double>(), 11 * 0.25, 1e-12);
  EXPECT_EQ(j["holes"], 1);
  EXPECT_EQ(j["vertices"], 8);
  std::filesystem::remove_all(dir);
}

// --min-width 1 at 0.5 m cells opens the free cells with 2 × 2 blocks: the one-cell slit
// above the 4 × 3 room goes (12 free cells remain, a plain rectangle); a negative width is
// bad input naming the flag.
TEST(CliImportGrid, MinWidthRemovesASlitAndRejectsANegativeWidth) {
  const auto dir = std::filesystem::temp_directory_path() / "dcv_cli_import_min_width_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream g(dir / "grid.txt");
    g << "#.##\n#.##\n....\n....\n....\n";
  }
  const std::string grid = (dir / "grid.txt").string(), out = (dir / "grid.json").string();
  const CliResult r = run_cli("import-grid --ascii " + grid +
                              " --resolution 0.5 --min-width 1 --json --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["area"].get<double>(), 12 * 0.25, 1e-12);
  EXPECT_EQ(j["vertices"], 4);
  EXPECT_NE(r.err.find("removed 2 free cells"), std::string::npos) << r.err;
  const CliResult bad = run_cli("import-grid --ascii " + grid +
                                " --resolution 0.5 --min-width -1 --out " + out);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--min-width"), std::string::npos) << bad.err;
  std::filesystem::remove_all(dir);
}

TEST(CliImportGrid, AsciiWithoutResolutionIsBadInput) {
  const CliResult r = run_cli("import-grid --ascii tests/data/maps/README.md --out /tmp/x.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--resolution"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace dcv::test
