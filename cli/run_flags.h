#pragma once
/// \file
/// The run config as command-line flags, shared by every subcommand that runs or evaluates
/// the closed loop (`run`, `field`, `compare`, `verify`): `--config FILE` and one flag per
/// field of integrators/run_config_fields.h (`--` + the key with `_` → `-`, e.g.
/// `--sensing-range`, `--solver.max-step`), which override the file's values.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dcv/integrators/run_config.h"

namespace CLI {
class App;
}

namespace dcv::cli {

/// What the flags of add_run_config_flags() collect.
struct RunFlags {
  std::string config;
  /// The raw text of every field's flag that was given, by the field's key
  /// (run_config_fields.h); std::map: the references CLI11 holds stay valid.
  std::map<std::string, std::optional<std::string>> fields;
  std::vector<std::string> start;  ///< --start x,y (repeatable)
  std::vector<std::string> failures;  ///< --failure ROBOT@T (repeatable)
};

/// Registers `--config` and one flag per config field on `cmd`, storing into `flags` (which
/// must outlive the parse). `skip` names field keys not to register (a subcommand that sets
/// them itself, e.g. `map` given positionally).
void add_run_config_flags(CLI::App& cmd, RunFlags& flags, const std::vector<std::string>& skip = {});

/// The given flags on top of `config` (a config read elsewhere, e.g. a trace's), except the
/// top-level keys in `ignore`; not validated. \throws InputError naming the flag.
void apply_flags(RunConfig& config, const RunFlags& flags, const std::vector<std::string>& ignore = {});

/// The config file of `flags` (or the defaults), the given flags on top, validated.
/// \throws InputError naming the file or the flag and the field.
RunConfig assemble_config(const RunFlags& flags);

}  // namespace dcv::cli
