// libFuzzer entry point: ROS map_server maps (YAML, a NUL byte, the PGM image; dcv::parse_ros_map + grid_to_map).
// Built by clang with -DDCV_BUILD_FUZZERS=ON (-fsanitize=fuzzer,address,undefined);
// docs/fuzzing.md.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dcv::fuzz::ros_map(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
