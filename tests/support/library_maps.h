#pragma once
/// \file
/// The maps of maps/library/ for tests, loaded as the CLI loads them (load_map: validated,
/// obstacles clockwise), once per test binary. Use these instead of typing a library map's
/// coordinates into a test.

#include <map>
#include <mutex>
#include <string>

#include "dcv/maps/map_io.h"
#include "dcv/maps/polygon_map.h"

namespace dcv::test {

/// maps/library/<name>.json, e.g. library_map("four_rooms_15x10").
inline PolygonMap library_map(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, PolygonMap> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(name);
  if (it == cache.end()) {
    const std::string file = std::string(DCV_SOURCE_DIR) + "/maps/library/" + name + ".json";
    it = cache.emplace(name, load_map(file)).first;
  }
  return it->second;
}

}  // namespace dcv::test
