#pragma once
/// \file
/// Each subcommand of `discoverage` registers itself on the CLI11 app; its callback
/// throws dcv::InputError for bad input (exit 2) and returns normally otherwise.

namespace CLI {
class App;
}

namespace dcv::cli {

void add_validate_command(CLI::App& app);
void add_info_command(CLI::App& app);
void add_bounds_command(CLI::App& app);
void add_import_grid_command(CLI::App& app);

}  // namespace dcv::cli
