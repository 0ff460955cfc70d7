#pragma once
/// \file
/// Each subcommand of `discoverage` registers itself on the CLI11 app; its callback
/// throws dcv::InputError for bad input (exit 2) and returns normally otherwise.

namespace CLI {
class App;
}

namespace dcv::cli {

/// Thrown by a subcommand that has already printed its messages and only needs the
/// process to end with `code` (e.g. `validate` after reporting several bad maps).
struct ExitRequest {
  int code;
};

void add_validate_command(CLI::App& app);
void add_info_command(CLI::App& app);
void add_bounds_command(CLI::App& app);
void add_import_grid_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_lyapunov_command(CLI::App& app);
void add_field_command(CLI::App& app);
void add_verify_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_batch_command(CLI::App& app);
void add_stats_command(CLI::App& app);

}  // namespace dcv::cli
