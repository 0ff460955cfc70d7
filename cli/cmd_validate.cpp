// `discoverage validate MAP...`: load every map; one summary line per valid map.
// Exit 0 if all are valid; otherwise the first error (exit 2) after the valid ones.

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.h"
#include "commands.h"
#include "dcv/maps/input_error.h"
#include "dcv/maps/ring.h"

namespace dcv::cli {

void add_validate_command(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand("validate", "Check map files; print a summary line per map");
  cmd->add_option("maps", *files, "Map files (JSON, see docs/map-format.md)")->required();
  cmd->callback([files] {
    std::vector<std::string> errors;
    for (const std::string& file : *files) {
      try {
        const PolygonMap map = load_map_reporting(file);
        std::size_t vertices = map.boundary.size();
        for (const Ring& o : map.obstacles) vertices += o.size();
        std::cout << file << ": ok: " << map.name << ", area " << fixed(free_area(map), 4)
                  << " m^2, " << vertices << " vertices, " << map.obstacles.size()
                  << " obstacles, " << map.start.size() << " start points\n";
      } catch (const InputError& e) {
        errors.push_back(e.what());
      }
    }
    if (errors.empty()) return;
    for (const std::string& e : errors) std::cerr << "discoverage: error: " << e << "\n";
    throw ExitRequest{2};
  });
}

}  // namespace dcv::cli
