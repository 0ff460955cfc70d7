// `discoverage info MAP [--json]`: the geometry of the map alone (area, vertex classes,
// smallest interior angle α, narrowest passage d_pass = 2 δ_split, δ_max).

#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "cli_common.h"
#include "commands.h"

namespace dcv::cli {
namespace {

struct InfoOptions {
  std::string map;
  bool json = false;
};

nlohmann::ordered_json info_json(const PolygonMap& map, const MapReport& report) {
  const MapMetrics& m = report.metrics;
  nlohmann::ordered_json j;
  j["name"] = map.name;
  j["area"] = m.area;
  j["perimeter"] = m.perimeter;
  j["vertices"] = m.vertices;
  j["holes"] = m.holes;
  j["reflex_vertices"] = m.reflex_vertices;
  j["convex"] = m.convex;
  j["smallest_interior_angle_deg"] = m.smallest_interior_angle * 180.0 / std::numbers::pi;
  const auto d_pass = report.passages.narrowest_passage();
  j["narrowest_passage"] = d_pass ? nlohmann::ordered_json(*d_pass) : nlohmann::ordered_json();
  j["delta_split"] = report.passages.delta_split
                         ? nlohmann::ordered_json(*report.passages.delta_split)
                         : nlohmann::ordered_json();
  j["delta_max"] = report.passages.delta_max;
  j["start_points"] = map.start.size();
  return j;
}

void print_text(const PolygonMap& map, const MapReport& report) {
  const MapMetrics& m = report.metrics;
  std::cout << "map                 " << map.name << "\n"
            << "area                " << fixed(m.area, 4) << " m^2\n"
            << "perimeter           " << fixed(m.perimeter, 4) << " m\n"
            << "vertices            " << m.vertices << " (" << m.reflex_vertices << " reflex)\n"
            << "holes               " << m.holes << "\n"
            << "convex              " << (m.convex ? "yes" : "no") << "\n"
            << "smallest angle α    "
            << fixed(m.smallest_interior_angle * 180.0 / std::numbers::pi, 3) << " deg\n";
  if (const auto d = report.passages.narrowest_passage()) {
    std::cout << "narrowest passage   " << fixed(*d, 4) << " m (Q_δ splits at δ = "
              << fixed(*report.passages.delta_split, 4) << " m)\n";
  } else {
    std::cout << "narrowest passage   none (Q_δ never splits before it vanishes)\n";
  }
  std::cout << "δ_max               " << fixed(report.passages.delta_max, 4) << " m\n";
}

}  // namespace

void add_info_command(CLI::App& app) {
  auto opt = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand("info", "Geometry of a map: area, angles, passages");
  cmd->add_option("map", opt->map, "Map file")->required();
  cmd->add_flag("--json", opt->json, "Machine-readable output");
  cmd->callback([opt] {
    const PolygonMap map = load_map_reporting(opt->map);
    const MapReport report = analyse_map(map);
    if (opt->json) {
      std::cout << json_text(info_json(map, report), 2) << "\n";
    } else {
      print_text(map, report);
    }
  });
}

}  // namespace dcv::cli
