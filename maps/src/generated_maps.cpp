#include "dcv/maps/generated_maps.h"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace dcv {
namespace {

/// Uniform in [0, 1) from the top 53 bits: identical on every platform, unlike
/// std::uniform_real_distribution whose algorithm is implementation-defined.
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

PolygonMap make_obstacle_field(double width, double height, int rows, int cols, int sides,
                               std::uint64_t seed) {
  if (rows < 1 || cols < 1 || sides < 3 || !(width > 0) || !(height > 0)) {
    throw std::invalid_argument("make_obstacle_field: need rows, cols >= 1, sides >= 3, size > 0");
  }
  std::mt19937_64 rng(seed);
  PolygonMap map;
  map.name = "obstacle_field_" + std::to_string(rows) + "x" + std::to_string(cols) + "_" +
             std::to_string(sides) + "gon_seed" + std::to_string(seed);
  map.description = "Generated: a grid of convex obstacles (tests and benchmarks)";
  map.boundary = {{0, 0}, {width, 0}, {width, height}, {0, height}};
  const double cw = width / cols, ch = height / rows;
  const double cell = std::min(cw, ch);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double radius = cell * (0.30 + 0.10 * unit(rng));
      const double jitter = 0.5 * cell - radius - 0.1 * cell;  // keeps a 20 % corridor
      const double cx = (c + 0.5) * cw + jitter * (2 * unit(rng) - 1);
      const double cy = (r + 0.5) * ch + jitter * (2 * unit(rng) - 1);
      const double phase = 2 * std::numbers::pi * unit(rng);
      Ring ring;
      for (int k = sides - 1; k >= 0; --k) {  // clockwise: obstacles are holes
        const double a = phase + 2 * std::numbers::pi * k / sides;
        ring.push_back({cx + radius * std::cos(a), cy + radius * std::sin(a)});
      }
      map.obstacles.push_back(std::move(ring));
    }
  }
  map.start = {{0.05 * cw, 0.05 * ch}};  // in the corridor along the bottom-left walls
  return map;
}

}  // namespace dcv
