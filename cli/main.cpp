// discoverage — command-line front end of the DisCoverage Engine.
// Exit codes: 0 success (whatever a run's status), 2 bad input, 1 internal failure.

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "commands.h"
#include "dcv/maps/input_error.h"

int main(int argc, char** argv) {
  CLI::App app{"DisCoverage Engine: multi-robot exploration on exact polygonal maps"};
  app.set_version_flag("--version", std::string("discoverage ") + DCV_VERSION);
  app.require_subcommand(1);
  dcv::cli::add_validate_command(app);
  dcv::cli::add_info_command(app);
  dcv::cli::add_bounds_command(app);
  dcv::cli::add_import_grid_command(app);
  dcv::cli::add_run_command(app);
  dcv::cli::add_lyapunov_command(app);
  dcv::cli::add_field_command(app);
  dcv::cli::add_verify_command(app);
  dcv::cli::add_compare_command(app);
  dcv::cli::add_batch_command(app);
  dcv::cli::add_stats_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help / --version exit 0; a usage error is bad input: exit 2.
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const dcv::cli::ExitRequest& e) {
    return e.code;
  } catch (const dcv::InputError& e) {
    std::cerr << "discoverage: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "discoverage: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
