#pragma once
/// \file
/// The thesis's conditions on the integration range r̄, the sensing range r and the
/// ε-contraction, evaluated on one map (sections 4.2.3, 4.2.4, 5.2; eq. 4.8–4.10,
/// 4.26, 4.28–4.31, 5.4/5.5).

#include <optional>
#include <string>
#include <vector>

namespace dcv {

/// What the bounds need to know about the map (from MapMetrics and PassageAnalysis).
struct MapFacts {
  bool convex = false;
  double area = 0.0;                         ///< |Q|, m²
  double smallest_interior_angle = 0.0;      ///< α, radians
  std::optional<double> narrowest_passage;   ///< d_pass = 2 δ_split, m (empty: never splits)
  double delta_max = 0.0;                    ///< δ_max, m
};

/// The team and its parameters.
struct BoundsQuery {
  int robots = 1;                            ///< N ≥ 1
  double integration_range = 0.0;            ///< r̄ > 0, m
  std::optional<double> sensing_range;       ///< r > 0, m
  double epsilon = 0.0;                      ///< ε ≥ 0, m
  std::optional<double> robot_diameter;      ///< diam_robot > 0, m
  std::optional<double> speed;               ///< v > 0, m per iteration (or m/s)
};

/// One condition: `value relation limit`, e.g. r̄ ≤ r̄_max.
struct Condition {
  std::string equation;   ///< the thesis's equation number, e.g. "4.30"
  std::string quantity;   ///< what is compared, e.g. "integration_range"
  std::string relation;   ///< ">", ">=", "<=" — how value must relate to limit
  double value = 0.0;
  double limit = 0.0;
  bool holds = false;
};

struct RangeBounds {
  double integration_range_min = 0.0;                ///< r̄_min (4.8 / 4.28)
  std::optional<double> integration_range_max;       ///< r̄_max (4.9 / 4.29 / 4.30)
  double sensing_range_min = 0.0;                    ///< r_min (4.10 / 4.31)
  std::optional<double> time_optimal_iterations;     ///< |Q| / (N·2·r·v) (5.4 / 5.5)
  std::vector<Condition> conditions;
  std::vector<std::string> notes;                    ///< readings taken, e.g. "no passage"
};

/// Evaluates every condition that applies to `facts` and `query`. Throws InputError
/// (field name in the message) for impossible parameters: N < 1, r̄ ≤ 0, r ≤ 0, ε < 0,
/// diam ≤ 0, v ≤ 0, or non-finite values. A condition that fails is reported, not thrown.
RangeBounds evaluate_range_bounds(const MapFacts& facts, const BoundsQuery& query);

}  // namespace dcv
