#pragma once
// Runs the built `discoverage` executable and captures its exit code, stdout and stderr.

#include <filesystem>
#include <string>

namespace dcv::test {

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Runs `discoverage ARGS` (ARGS is passed to /bin/sh, quote as needed) from the source dir.
CliResult run_cli(const std::string& args);

/// Absolute path of a file in the source tree.
std::string source_path(const std::string& relative);

/// The whole content of a file, bytes as they are ("" if it cannot be read).
std::string slurp(const std::filesystem::path& file);

/// A fresh, empty folder <temp>/dcv_<name> (removed first if it exists).
std::filesystem::path scratch_dir(const std::string& name);

}  // namespace dcv::test
