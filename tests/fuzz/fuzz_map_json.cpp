// libFuzzer entry point: map files (dcv::parse_map, as `discoverage validate`).
// Built by clang with -DDCV_BUILD_FUZZERS=ON (-fsanitize=fuzzer,address,undefined);
// docs/fuzzing.md.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dcv::fuzz::map_json(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
