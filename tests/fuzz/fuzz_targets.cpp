#include "fuzz_targets.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "dcv/integrators/run_config.h"
#include "dcv/maps/grid_import.h"
#include "dcv/maps/input_error.h"
#include "dcv/maps/map_io.h"
#include "run_config_json.h"

namespace dcv::fuzz {
namespace {

template <class F>
Outcome refusal_is_input_error(F&& parse) {
  try {
    parse();
  } catch (const InputError&) {
    return Outcome::kRejected;
  }
  return Outcome::kAccepted;
}

}  // namespace

Outcome map_json(std::string_view bytes) {
  return refusal_is_input_error([&] {
    std::vector<std::string> notes;
    const PolygonMap map = parse_map(std::string(bytes), "fuzz.json", &notes);
    try {
      parse_map(map_to_json(map), "fuzz.json (written)");
    } catch (const InputError& e) {
      throw std::logic_error(std::string("an accepted map does not load back: ") + e.what());
    }
  });
}

Outcome run_config(std::string_view bytes) {
  return refusal_is_input_error([&] {
    const RunConfig c = cli::parse_config_text(bytes, "fuzz.json");
    validate(c, "fuzz.json");
  });
}

Outcome ros_map(std::string_view bytes) {
  const std::size_t split = bytes.find('\0');
  const std::string yaml(bytes.substr(0, split));
  const std::string pgm(split == std::string_view::npos ? std::string_view{} : bytes.substr(split + 1));
  return refusal_is_input_error([&] {
    std::vector<std::string> notes;
    const OccupancyGrid grid = parse_ros_map(
        yaml, "fuzz.yaml", [&](const std::string&) { return RosImage{"fuzz.pgm", pgm}; }, &notes);
    grid_to_map(grid, {}, &notes);
  });
}

Outcome ascii_grid(std::string_view bytes) {
  return refusal_is_input_error([&] {
    std::vector<std::string> notes;
    grid_to_map(parse_ascii_grid(std::string(bytes), "fuzz.txt", 0.5), {}, &notes);
  });
}

}  // namespace dcv::fuzz
