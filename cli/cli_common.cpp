#include "cli_common.h"

#include <cstdint>
#include <cstdio>
#include <iostream>
#include <vector>

#include "dcv/maps/map_io.h"

namespace dcv::cli {

PolygonMap load_map_reporting(const std::filesystem::path& file) {
  std::vector<std::string> notes;
  PolygonMap map = load_map(file, &notes);
  for (const std::string& note : notes) std::cerr << file.string() << ": note: " << note << "\n";
  return map;
}

MapReport analyse_map(const PolygonMap& map) {
  return {measure_map(map), analyse_passages(map)};
}

MapFacts MapReport::facts() const {
  MapFacts f;
  f.convex = metrics.convex;
  f.area = metrics.area;
  f.smallest_interior_angle = metrics.smallest_interior_angle;
  f.narrowest_passage = passages.narrowest_passage();
  f.delta_max = passages.delta_max;
  return f;
}

nlohmann::ordered_json conditions_json(const RangeBounds& bounds) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const Condition& c : bounds.conditions) {
    a.push_back({{"equation", c.equation},
                 {"quantity", c.quantity},
                 {"relation", c.relation},
                 {"value", c.value},
                 {"limit", c.limit},
                 {"holds", c.holds}});
  }
  return a;
}

std::string content_hash(std::string_view text) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string fixed(double value, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, value);
  return buf;
}

}  // namespace dcv::cli
