// `discoverage import-grid`: an occupancy grid (ROS map_server YAML + PGM, or a plain ASCII
// grid) to a polygon map file whose free space is the exact union of the free cells.

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_common.h"
#include "commands.h"
#include "dcv/maps/grid_import.h"
#include "dcv/maps/input_error.h"
#include "dcv/maps/map_io.h"
#include "dcv/maps/ring.h"

namespace dcv::cli {
namespace {

struct ImportOptions {
  std::string ros;
  std::string ascii;
  double resolution = 0.0;
  std::string out;
  std::string name;
  std::string keep = "largest";
  std::vector<double> point;
  double min_width = 0.0;
  bool json = false;
};

}  // namespace

void add_import_grid_command(CLI::App& app) {
  auto opt = std::make_shared<ImportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "import-grid", "Convert an occupancy grid (ROS YAML+PGM or ASCII) into a map file");
  auto* ros = cmd->add_option("--ros", opt->ros, "ROS map_server YAML file");
  auto* ascii = cmd->add_option("--ascii", opt->ascii,
                                "ASCII grid: '#' obstacle, '.' free, first line = top row");
  ros->excludes(ascii);
  cmd->add_option("--resolution", opt->resolution, "Cell size of an ASCII grid [m]");
  cmd->add_option("--out", opt->out, "Map file to write (JSON)")->required();
  cmd->add_option("--name", opt->name, "Map name (default: the input file's stem)");
  cmd->add_option("--keep", opt->keep,
                  "Which free component to keep: largest (default), single (fail if "
                  "several), point (the one containing --point)")
      ->check(CLI::IsMember({"largest", "single", "point"}));
  cmd->add_option("--point", opt->point, "x,y of a point in the component to keep [m]")
      ->delimiter(',')
      ->expected(2);
  cmd->add_option("--min-width", opt->min_width,
                  "Remove free-space features narrower than this [m] (opening of the free "
                  "cells with a square of this side, in whole cells): slits and crevices no "
                  "robot enters; e.g. 2·ε (default 0: off)");
  cmd->add_flag("--json", opt->json, "Machine-readable summary of the written map");
  cmd->callback([opt] {
    GridImportOptions options;
    options.name = opt->name;
    options.min_width = opt->min_width;
    if (opt->keep == "single") options.component = ComponentChoice::kRequireSingle;
    if (opt->keep == "point") {
      if (opt->point.size() != 2) throw InputError("", "--point", "required with --keep point");
      options.component = ComponentChoice::kContainingPoint;
      options.point = {opt->point[0], opt->point[1]};
    }
    std::vector<std::string> notes;
    PolygonMap map;
    std::string source;
    if (!opt->ros.empty()) {
      map = import_ros_map(opt->ros, options, &notes);
      source = opt->ros;
    } else if (!opt->ascii.empty()) {
      if (!(opt->resolution > 0.0)) {
        throw InputError("", "--resolution", "a positive cell size is required for --ascii");
      }
      map = import_ascii_grid(opt->ascii, opt->resolution, options, &notes);
      source = opt->ascii;
    } else {
      throw InputError("", "import-grid", "give --ros MAP.yaml or --ascii GRID.txt");
    }
    for (const std::string& note : notes) std::cerr << source << ": note: " << note << "\n";
    save_map(map, opt->out);
    std::size_t vertices = map.boundary.size();
    for (const Ring& o : map.obstacles) vertices += o.size();
    if (opt->json) {
      const nlohmann::ordered_json j{{"out", opt->out},        {"name", map.name},
                                     {"area", free_area(map)}, {"vertices", vertices},
                                     {"obstacles", map.obstacles.size()}, {"notes", notes}};
      std::cout << json_text(j, 2) << "\n";
      return;
    }
    std::cout << opt->out << ": wrote " << map.name << ", area " << fixed(free_area(map), 4)
              << " m^2, " << vertices << " vertices, " << map.obstacles.size()
              << " obstacles\n";
  });
}

}  // namespace dcv::cli
