#include "dcv/analysis/range_bounds.h"

#include <cmath>
#include <string>

#include "dcv/maps/input_error.h"

namespace dcv {
namespace {

void require_positive(double v, const char* field) {
  if (!std::isfinite(v) || v <= 0.0) {
    throw InputError("", field, "must be a positive finite number, got " + std::to_string(v));
  }
}

Condition make_condition(std::string equation, std::string quantity, std::string relation,
                         double value, double limit) {
  bool holds = false;
  if (relation == ">") holds = value > limit;
  else if (relation == ">=") holds = value >= limit;
  else if (relation == "<=") holds = value <= limit;
  return {std::move(equation), std::move(quantity), std::move(relation), value, limit, holds};
}

}  // namespace

RangeBounds evaluate_range_bounds(const MapFacts& facts, const BoundsQuery& query) {
  if (query.robots < 1) throw InputError("", "robots", "must be at least 1");
  require_positive(query.integration_range, "integration-range");
  if (query.sensing_range) require_positive(*query.sensing_range, "sensing-range");
  if (query.robot_diameter) require_positive(*query.robot_diameter, "robot-diameter");
  if (query.speed) require_positive(*query.speed, "speed");
  if (!std::isfinite(query.epsilon) || query.epsilon < 0.0) {
    throw InputError("", "epsilon", "must be a finite number >= 0");
  }

  const double N = query.robots;
  const double rbar = query.integration_range;
  const double eps = query.epsilon;
  const double half_angle_share = std::sin(facts.smallest_interior_angle / (2.0 * N));

  RangeBounds out;
  if (facts.convex) {
    // (4.8): r̄_min = diam_robot / 2 — necessary for a safety distance to ∂Q (Thm 4.1).
    out.integration_range_min = query.robot_diameter ? *query.robot_diameter / 2.0 : 0.0;
    // (4.9): r̄_max = δ_max, so that Q_r̄ is non-empty.
    out.integration_range_max = facts.delta_max;
    // (4.10): r_min = r̄ / sin(α / 2N).
    out.sensing_range_min = rbar / half_angle_share;
    if (query.robot_diameter) {
      out.conditions.push_back(make_condition("4.8", "integration_range", ">=", rbar,
                                              out.integration_range_min));
    }
    out.conditions.push_back(
        make_condition("4.9", "integration_range", "<=", rbar, *out.integration_range_max));
  } else {
    // (4.28): in Q_ε no lower bound beyond r̄ > 0.
    out.integration_range_min = 0.0;
    out.conditions.push_back(make_condition("4.28", "integration_range", ">", rbar, 0.0));
    if (facts.narrowest_passage) {
      // (4.29) one robot: (d_pass − 2ε)/2; (4.30) N robots: (d_pass − 2ε)/(2N).
      out.integration_range_max = (*facts.narrowest_passage - 2.0 * eps) / (2.0 * N);
      out.conditions.push_back(make_condition(query.robots == 1 ? "4.29" : "4.30",
                                              "integration_range", "<=", rbar,
                                              *out.integration_range_max));
    } else {
      // Q_δ never splits: the only upper limit is that Q_{ε+r̄} be non-empty (as in 4.9).
      out.integration_range_max = facts.delta_max - eps;
      out.notes.push_back(
          "Q_delta never splits before it vanishes: r̄_max = delta_max - epsilon (as in 4.9)");
      out.conditions.push_back(
          make_condition("4.9", "integration_range", "<=", rbar, *out.integration_range_max));
    }
    // (4.31): r_min = (ε + r̄) / sin(α / 2N).
    out.sensing_range_min = (eps + rbar) / half_angle_share;
    if (query.robot_diameter) {
      // (4.26): ε ≥ diam_robot / 2 for collision avoidance (Cor. 4.5).
      out.conditions.push_back(
          make_condition("4.26", "epsilon", ">=", eps, *query.robot_diameter / 2.0));
    }
  }
  if (query.sensing_range) {
    out.conditions.push_back(make_condition(facts.convex ? "4.10" : "4.31", "sensing_range",
                                            ">=", *query.sensing_range, out.sensing_range_min));
    if (query.speed) {
      // (5.4)/(5.5): a robot sweeping a strip of width 2r at speed v covers 2rv per
      // iteration, so #it >= |Q| / (N 2 r v).
      out.time_optimal_iterations = facts.area / (N * 2.0 * *query.sensing_range * *query.speed);
    }
  }
  return out;
}

}  // namespace dcv
