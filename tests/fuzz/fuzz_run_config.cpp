// libFuzzer entry point: run configs (cli::parse_config_text + validate, as `discoverage run --config`).
// Built by clang with -DDCV_BUILD_FUZZERS=ON (-fsanitize=fuzzer,address,undefined);
// docs/fuzzing.md.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dcv::fuzz::run_config(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
