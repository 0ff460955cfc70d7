#pragma once
/// \file
/// One entry point per input parser (docs/fuzzing.md), shared by the libFuzzer programs
/// (fuzz_*.cpp) and the seeded mutation test (mutation_test.cpp). Each calls the function
/// the CLI uses, on bytes held in memory. A refusal is an InputError, caught here; any other
/// exception escapes (libFuzzer reports it as a crash, the mutation test as a failure).

#include <string_view>

namespace dcv::fuzz {

enum class Outcome { kAccepted, kRejected };

/// A map file: parse_map (as `validate`, `info`, `run` load maps); an accepted map must
/// also load again from map_to_json (the format's round trip).
Outcome map_json(std::string_view bytes);

/// A run config: parse_config_text then validate (as `run --config`).
Outcome run_config(std::string_view bytes);

/// A ROS map: the YAML text, a NUL byte, then the PGM image (no NUL: an empty image);
/// parse_ros_map with the image from memory, then grid_to_map (as `import-grid --ros`).
Outcome ros_map(std::string_view bytes);

/// An ASCII grid at 0.5 m cells: parse_ascii_grid then grid_to_map (as `import-grid --ascii`).
Outcome ascii_grid(std::string_view bytes);

}  // namespace dcv::fuzz
