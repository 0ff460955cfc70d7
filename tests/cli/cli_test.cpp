#include <gtest/gtest.h>

#include "cli_harness.h"

namespace dcv::test {
namespace {

TEST(Cli, UnknownSubcommandIsBadInput) {
  const CliResult r = run_cli("no-such-command");
  EXPECT_EQ(r.exit_code, 2);
}

TEST(Cli, VersionPrintsAndSucceeds) {
  const CliResult r = run_cli("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("discoverage"), std::string::npos);
}

}  // namespace
}  // namespace dcv::test
