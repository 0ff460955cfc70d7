#pragma once
// Runs the built `discoverage` executable and captures its exit code, stdout and stderr.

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

}  // namespace dcv::test
