// The physics the speed work must keep (issue "Ten times faster", "Keep the physics"): the
// commands and the right-hand side of the closed loop at one fixed state and snapshot, as
// this code computed them when the test was written (printed with 17 digits), within the
// tolerance the quadrature states. A faster right-hand side that changes the physics fails
// here; one that only changes rounding passes.
//
// The state is tests/support/closed_loop_scene.h's, which bench/closed_loop_bench.cpp times:
// three robots in four rooms after each sensed along the first metre of its path (r = 2 m,
// sagitta 1 mm, the main job's quadrature tolerance 1e-4).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "dcv/engine/strategies/strategy_factory.h"
#include "dcv/integrators/closed_loop_model.h"
#include "dcv/integrators/control_settings.h"
#include "support/closed_loop_scene.h"

namespace dcv {
namespace {

struct Reference {
  Vec2 target;
  double heading;
  double H;
};

std::vector<Command> commands_of(StrategyType type, std::vector<double>* dxdt = nullptr) {
  const test::ClosedLoopScene& s = test::closed_loop_scene();
  RunConfig config;
  config.map = "four_rooms_15x10";
  config.strategy = type;
  const auto strategy = make_strategy(type, strategy_parameters(config));
  const ClosedLoopModel model(*s.snapshot, *strategy, control_settings(config),
                              std::vector<double>(s.positions.size(), 0.0),
                              config.separatrix.gradient_threshold);
  const std::vector<double> x = pack_positions(s.positions);
  if (dxdt) {
    dxdt->assign(x.size(), 0.0);
    model.rhs(0.0, x, *dxdt);
  }
  return model.commands(x);
}

/// The commands as computed on 2026-12-18 after commit 1045a51 (the speed changes of that
/// day kept the main job's trace byte-identical, so these are also the values before them).
const Reference kMinDist[] = {
    {{4.6901414285676513, 2.8881237591681486}, 0.094247782688293036, 1.9990131201332437},
    {{12.111876240831856, 4.6901414285676521}, 1.6650441094831876, 1.9990131201332444},
    {{7.5999999999999996, 9.0000000055134244}, 1.5033313022729922, 1.4833745367765174},
};
const Reference kCentroidal[] = {
    {{2.7060590891128227, 2.7060590891128227}, 0.78539816339744828, 0.069186576776090608},
    {{12.293940910887178, 2.7060590891128227}, 2.3561944901923111, 0.069186576776090594},
    {{7.5, 7.5213067976710155}, 1.5707963267948966, 0.080361737788094648},
};
const Reference kOrientation[] = {
    {{3.0286529545243446, 2.3231880635085731}, -0.85355801236111728, 1.5392627053375476},
    {{12.67681193760715, 3.0286529532451314}, 0.71723831103894709, 1.5392627054033321},
    {{7.4999999999986349, 7.0199999999999996}, -1.5707963267976264, 2.0073928380203965},
};

/// ṗ_i of the normalised law (section 5.2) for the command heading δ: v·(cos δ, sin δ).
void expect_velocity(const std::vector<double>& dxdt, std::size_t i, double heading,
                     double heading_tolerance) {
  const double v = RunConfig{}.speed;
  EXPECT_NEAR(dxdt[2 * i], v * std::cos(heading), v * heading_tolerance) << "robot " << i;
  EXPECT_NEAR(dxdt[2 * i + 1], v * std::sin(heading), v * heading_tolerance) << "robot " << i;
}

// MinDist is geometry only: the nearest frontier point q*, the heading of e(p, q*), d_g.
TEST(PhysicsReference, MinDistCommandsAreTheGeometrys) {
  std::vector<double> dxdt;
  const std::vector<Command> cs = commands_of(StrategyType::kMinDist, &dxdt);
  ASSERT_EQ(cs.size(), 3u);
  for (std::size_t i = 0; i < cs.size(); ++i) {
    EXPECT_NEAR(cs[i].target.x, kMinDist[i].target.x, 1e-9) << "robot " << i;
    EXPECT_NEAR(cs[i].target.y, kMinDist[i].target.y, 1e-9) << "robot " << i;
    EXPECT_NEAR(cs[i].heading, kMinDist[i].heading, 1e-9) << "robot " << i;
    EXPECT_NEAR(cs[i].objective.H, kMinDist[i].H, 1e-9) << "robot " << i;
    expect_velocity(dxdt, i, kMinDist[i].heading, 1e-9);
  }
}

// Centroidal DisCoverage (4.22)/(4.23): m_φ from the adaptive cubature at relative tolerance
// ρ = 1e-4, whose centroid is accurate to 2·ρ·r̄ (quadrature.h: 2·error·R/|A_φ| with
// error ≤ ρ·|A_φ|, R = r̄) and J_φ to 2·ρ relative; the heading of m_φ − p then to
// 2·ρ·r̄ / ‖m_φ − p‖.
TEST(PhysicsReference, CentroidalCommandsWithinTheQuadratureTolerance) {
  const RunConfig config;
  const double target_tolerance = 2.0 * config.quadrature.relative * config.integration_range;
  std::vector<double> dxdt;
  const std::vector<Command> cs = commands_of(StrategyType::kCentroidal, &dxdt);
  ASSERT_EQ(cs.size(), 3u);
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const Reference& r = kCentroidal[i];
    EXPECT_NEAR(cs[i].target.x, r.target.x, target_tolerance) << "robot " << i;
    EXPECT_NEAR(cs[i].target.y, r.target.y, target_tolerance) << "robot " << i;
    EXPECT_NEAR(cs[i].objective.H, r.H, 2.0 * config.quadrature.relative * r.H) << "robot " << i;
    const double step = distance(r.target, test::closed_loop_scene().positions[i]);
    ASSERT_GT(step, 10.0 * target_tolerance);
    EXPECT_NEAR(cs[i].heading, r.heading, target_tolerance / step) << "robot " << i;
    expect_velocity(dxdt, i, r.heading, target_tolerance / step);
  }
}

// Orientation DisCoverage (4.39)/(4.44): δ* of the local search from δ = 0 and H_orient(δ*)
// from the fixed Gauss–Legendre rule over s̃_i (node spacing 5 cm); the target p + ρ·u(δ*).
TEST(PhysicsReference, OrientationCommandsKeepTheirHeadings) {
  std::vector<double> dxdt;
  const std::vector<Command> cs = commands_of(StrategyType::kOrientation, &dxdt);
  ASSERT_EQ(cs.size(), 3u);
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const Reference& r = kOrientation[i];
    EXPECT_NEAR(cs[i].heading, r.heading, 1e-3) << "robot " << i;
    EXPECT_NEAR(cs[i].objective.H, r.H, 1e-3 * r.H) << "robot " << i;
    EXPECT_NEAR(distance(cs[i].target, r.target), 0.0, 1e-3) << "robot " << i;
    expect_velocity(dxdt, i, r.heading, 1e-3);
  }
}

}  // namespace
}  // namespace dcv
