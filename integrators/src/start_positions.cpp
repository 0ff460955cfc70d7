// Start positions of a run: random uniform in Q_ε (seeded), configured, or the map's.
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "dcv/integrators/start_positions.h"
#include "dcv/maps/input_error.h"

namespace dcv {

bool in_q_epsilon(const MapIndices& indices, Vec2 p, double epsilon) {
  const ContractedVisibility& cv = indices.contracted();
  return cv.locate(p) == Side::kInside && cv.boundary_distance(p) >= epsilon;
}

std::vector<Vec2> random_starts(const MapIndices& indices, int robots, double epsilon,
                                std::uint64_t seed) {
  const Ring& boundary = indices.map().boundary;
  if (boundary.empty()) throw std::invalid_argument("random_starts: empty map boundary");
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Vec2& v : boundary) {
    x0 = std::min(x0, v.x);
    x1 = std::max(x1, v.x);
    y0 = std::min(y0, v.y);
    y1 = std::max(y1, v.y);
  }
  std::mt19937_64 rng(seed);
  // Portable: the standard distributions are implementation-defined, this mapping is not.
  const auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<Vec2> starts;
  for (int i = 0; i < robots; ++i) {
    bool found = false;
    for (int attempt = 0; attempt < 1000000 && !found; ++attempt) {
      const Vec2 p{x0 + (x1 - x0) * uniform(), y0 + (y1 - y0) * uniform()};
      if (in_q_epsilon(indices, p, epsilon)) {
        starts.push_back(p);
        found = true;
      }
    }
    if (!found) throw std::runtime_error("random_starts: no point of Q_eps found");
  }
  return starts;
}

void check_failures(const RunConfig& config, std::size_t robots, const std::string& where) {
  for (std::size_t k = 0; k < config.failures.size(); ++k) {
    const int robot = config.failures[k].robot;
    if (robot < 0 || static_cast<std::size_t>(robot) >= robots) {
      throw InputError(where, "failures[" + std::to_string(k) + "].robot",
                       "robot " + std::to_string(robot) + " does not exist (the run has " +
                           std::to_string(robots) + " robots, numbered from 0)");
    }
  }
  if (!config.failures.empty() && config.failures.size() >= robots) {
    throw InputError(where, "failures",
                     "all " + std::to_string(robots) +
                         " robots would fail: at least one must survive to finish the run");
  }
}

std::vector<Vec2> start_positions(const RunConfig& config, const MapIndices& indices,
                                  const std::string& where) {
  std::vector<Vec2> starts;
  if (config.robots && config.start.empty()) {
    starts = random_starts(indices, *config.robots, config.epsilon, config.seed);
    check_failures(config, starts.size(), where);
    return starts;
  }
  starts = !config.start.empty() ? config.start : indices.map().start;
  if (starts.empty()) {
    throw InputError(where, "start",
                     "the map has no start points: give `robots` (random starts) or `start`");
  }
  for (std::size_t i = 0; i < starts.size(); ++i) {
    if (!in_q_epsilon(indices, starts[i], config.epsilon)) {
      throw InputError(where, "start[" + std::to_string(i) + "]",
                       "(" + std::to_string(starts[i].x) + ", " + std::to_string(starts[i].y) +
                           ") is not in Q_eps (inside Q, at least epsilon = " +
                           std::to_string(config.epsilon) + " m from every wall)");
    }
  }
  check_failures(config, starts.size(), where);
  return starts;
}

}  // namespace dcv
