// `discoverage validate MAP... [--json]`: load every map; one summary line per valid map.
// Exit 0 if all are valid; otherwise every error is printed and the exit code is 2.

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_common.h"
#include "commands.h"
#include "dcv/maps/input_error.h"
#include "dcv/maps/map_io.h"
#include "dcv/maps/ring.h"

namespace dcv::cli {
namespace {

struct ValidateOptions {
  std::vector<std::string> files;
  bool json = false;
};

std::size_t vertex_count(const PolygonMap& map) {
  std::size_t n = map.boundary.size();
  for (const Ring& o : map.obstacles) n += o.size();
  return n;
}

}  // namespace

void add_validate_command(CLI::App& app) {
  auto opt = std::make_shared<ValidateOptions>();
  CLI::App* cmd = app.add_subcommand("validate", "Check map files; print a summary line per map");
  cmd->add_option("maps", opt->files, "Map files (JSON, see docs/map-format.md)")->required();
  cmd->add_flag("--json", opt->json, "Machine-readable output: one entry per file");
  cmd->callback([opt] {
    std::vector<std::string> errors;
    nlohmann::ordered_json report = nlohmann::ordered_json::array();
    for (const std::string& file : opt->files) {
      nlohmann::ordered_json entry{{"file", file}};
      try {
        std::vector<std::string> notes;
        const PolygonMap map = load_map(file, &notes);
        for (const std::string& note : notes) std::cerr << file << ": note: " << note << "\n";
        entry["valid"] = true;
        entry["name"] = map.name;
        entry["area"] = free_area(map);
        entry["vertices"] = vertex_count(map);
        entry["obstacles"] = map.obstacles.size();
        entry["start_points"] = map.start.size();
        entry["notes"] = notes;
        if (!opt->json) {
          std::cout << file << ": ok: " << map.name << ", area " << fixed(free_area(map), 4)
                    << " m^2, " << vertex_count(map) << " vertices, " << map.obstacles.size()
                    << " obstacles, " << map.start.size() << " start points\n";
        }
      } catch (const InputError& e) {
        entry["valid"] = false;
        entry["error"] = e.what();
        errors.push_back(e.what());
      }
      report.push_back(std::move(entry));
    }
    if (opt->json) std::cout << json_text(report, 2) << "\n";
    if (errors.empty()) return;
    for (const std::string& e : errors) std::cerr << "discoverage: error: " << e << "\n";
    throw ExitRequest{2};
  });
}

}  // namespace dcv::cli
