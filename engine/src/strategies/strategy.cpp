// The strategy interface: checks around do_command, parameter validation.
#include "dcv/engine/strategies/strategy.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace dcv {
namespace {

bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

void require(bool ok, const char* field, const char* rule) {
  if (!ok) {
    throw std::invalid_argument(std::string("StrategyParameters.") + field + " " + rule);
  }
}

}  // namespace

void validate(const StrategyParameters& s) {
  require(s.integration_range > 0 && !std::isnan(s.integration_range), "integration_range",
          "must be > 0");
  require(std::isfinite(s.epsilon) && s.epsilon >= 0, "epsilon", "must be finite and >= 0");
  require(std::isfinite(s.sigma) && s.sigma > 0, "sigma", "must be finite and > 0");
  require(std::isfinite(s.theta) && s.theta > 0, "theta", "must be finite and > 0");
  require(std::isfinite(s.voronoi_angular_step) && s.voronoi_angular_step > 0,
          "voronoi_angular_step", "must be finite and > 0");
  require(std::isfinite(s.orientation_node_spacing) && s.orientation_node_spacing > 0,
          "orientation_node_spacing", "must be finite and > 0");
  require(s.quadrature.max_evaluations > 0, "quadrature.max_evaluations", "must be > 0");
  require(std::isfinite(s.frontier_cell) && s.frontier_cell >= 0, "frontier_cell",
          "must be finite and >= 0");
}

Command Strategy::command(const WorldView& view, std::size_t i) const {
  if (i >= view.robot_count()) {
    throw std::out_of_range("Strategy::command: robot " + std::to_string(i) + " of " +
                            std::to_string(view.robot_count()));
  }
  const Vec2 p = view.position(i);
  if (view.indices().contracted().locate(p) == Side::kOutside) {
    throw std::invalid_argument("Strategy::command: robot " + std::to_string(i) +
                                " is outside Q");
  }
  Command c = do_command(view, i);
  if (!finite(c.target) || !finite(c.step) || !finite(c.velocity_direction) ||
      !finite(c.objective.gradient) || !std::isfinite(c.objective.gradient_norm) ||
      !std::isfinite(c.objective.H) ||
      !std::isfinite(c.heading)) {
    std::ostringstream msg;
    msg.precision(17);
    msg << "Strategy::command: " << name() << " produced a non-finite command for robot " << i
        << " at (" << p.x << ", " << p.y << "): target (" << c.target.x << ", " << c.target.y
        << "), gradient norm " << c.objective.gradient_norm << ", H " << c.objective.H
        << ", heading " << c.heading
        << ", frontier length " << c.frontier_length;
    throw std::logic_error(msg.str());
  }
  return c;
}

}  // namespace dcv
