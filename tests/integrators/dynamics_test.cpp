// Robot dynamics with state of their own: the unicycle (4.38) with its heading-tracking
// controller and the double integrator with its PD law (section 4.2.6): closed-form
// transients, the speed bounds, the wall terms, and short continuous exploration runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "dcv/integrators/cvode_integrator.h"
#include "dcv/integrators/closed_loop_model.h"
#include "dcv/integrators/run_exploration.h"
#include "dcv/integrators/robot_dynamics.h"
#include "dcv/maps/angles.h"
#include "dcv/maps/input_error.h"
#include "dcv/maps/map_io.h"
#include "support/library_maps.h"

namespace dcv {
namespace {

using test::library_map;

const WallClearance kFarFromWalls{100.0, Vec2{0.0, 1.0}};

/// A small ODE from a lambda, integrated to t_end with tight tolerances.
class LambdaSystem final : public OdeSystem {
 public:
  using Rhs = std::function<void(std::span<const double>, std::span<double>)>;
  LambdaSystem(int n, Rhs rhs) : n_(n), rhs_(std::move(rhs)) {}
  int dimension() const override { return n_; }
  void rhs(double, std::span<const double> x, std::span<double> dxdt) const override {
    rhs_(x, dxdt);
  }

 private:
  int n_;
  Rhs rhs_;
};

/// x(t) at each of `times` (increasing), with `check` called on every internal step.
std::vector<std::vector<double>> integrate(
    const OdeSystem& system, std::vector<double> x0, const std::vector<double>& times,
    const std::function<void(const std::vector<double>&)>& check = {}) {
  CvodeOptions options;
  options.relative_tolerance = 1e-9;
  options.absolute_tolerance = 1e-11;
  options.max_step = 0.05;
  CvodeIntegrator integrator(system, 0.0, x0, options);
  std::vector<std::vector<double>> out;
  for (const double t : times) {
    while (integrator.time() < t) {
      const StepResult r = integrator.step(t);
      EXPECT_NE(r.status, StepStatus::kFailure) << r.message;
      if (r.status == StepStatus::kFailure) return out;
      if (check) check(integrator.state());
    }
    out.push_back(integrator.state());
  }
  return out;
}

TEST(RobotDynamics, WallClearanceInConvexRoom) {
  const ContractedVisibility walls(library_map("convex_15x10"));  // [0, 15] × [0, 10]
  const WallClearance w = wall_clearance(walls, Vec2{2.0, 0.5}, 0.1);
  EXPECT_NEAR(w.clearance, 0.4, 1e-12);
  EXPECT_NEAR(w.normal.x, 0.0, 1e-12);
  EXPECT_NEAR(w.normal.y, 1.0, 1e-12);
  EXPECT_NEAR(wall_clearance(walls, Vec2{14.0, 5.0}, 0.0).clearance, 1.0, 1e-12);
}

// Constant δ_des = 0 and e(0) = 0.5 rad with k_ω = 2, ω_max = 2: |k_ω e| ≤ ω_max throughout,
// so e(t) = 0.5·exp(−2t). From e(0) = 2.5 rad the turn rate saturates until |e| = ω_max/k_ω
// = 1 rad at t = 0.75 s, then e(t) = exp(−2(t − 0.75)).
TEST(RobotDynamics, UnicycleHeadingConvergesAtTheControllerRate) {
  const UnicycleGains gains{2.0, 2.0};
  const Vec2 w{0.2, 0.0};
  const LambdaSystem heading(1, [&](std::span<const double> x, std::span<double> d) {
    d[0] = unicycle_input(w, x[0], kFarFromWalls, gains).omega;
  });
  const auto small = integrate(heading, {0.5}, {0.5, 1.0, 2.0});
  ASSERT_EQ(small.size(), 3u);
  EXPECT_NEAR(small[0][0], 0.5 * std::exp(-1.0), 1e-6);
  EXPECT_NEAR(small[1][0], 0.5 * std::exp(-2.0), 1e-6);
  EXPECT_NEAR(small[2][0], 0.5 * std::exp(-4.0), 1e-6);
  const auto large = integrate(heading, {-2.5}, {0.5, 0.75, 1.75});
  ASSERT_EQ(large.size(), 3u);
  EXPECT_NEAR(large[0][0], -1.5, 1e-6);
  EXPECT_NEAR(large[1][0], -1.0, 1e-6);
  EXPECT_NEAR(large[2][0], -std::exp(-2.0), 1e-6);
}

TEST(RobotDynamics, UnicycleInputsRespectTheirBounds) {
  const UnicycleGains gains{3.0, 1.5};
  for (int a = -20; a <= 20; ++a) {
    for (const double speed : {0.0, 0.05, 0.2}) {
      const double delta = 0.17 * a;
      const Vec2 w{speed * std::cos(0.3), speed * std::sin(0.3)};
      const UnicycleInput u = unicycle_input(w, delta, kFarFromWalls, gains);
      EXPECT_GE(u.v, 0.0);                           // never backwards
      EXPECT_LE(u.v, speed + 1e-15);                 // never faster than the reference
      EXPECT_LE(std::abs(u.omega), gains.max_turn_rate);
      const double e = wrap_angle(0.3 - delta);
      EXPECT_NEAR(u.v, speed * std::max(0.0, std::cos(e)), 1e-15);
      if (speed > 0) {
        EXPECT_NEAR(u.omega, std::clamp(3.0 * e, -1.5, 1.5), 1e-15);
      }
    }
  }
  const UnicycleInput rest = unicycle_input(Vec2{}, 1.0, kFarFromWalls, gains);
  EXPECT_EQ(rest.v, 0.0);
  EXPECT_EQ(rest.omega, 0.0);
}

// Heading straight at a wall 5 cm away (beyond ε): the approach speed is capped at k_ω·c.
TEST(RobotDynamics, UnicycleBarrierSlowsTowardAWall) {
  const UnicycleGains gains{2.0, 2.0};
  const WallClearance wall{0.05, Vec2{0.0, 1.0}};  // wall below the robot
  const double down = -std::numbers::pi / 2;
  const UnicycleInput u = unicycle_input(Vec2{0.0, -0.2}, down, wall, gains);
  EXPECT_NEAR(u.v, 2.0 * 0.05, 1e-15);
  // Moving along the wall is not slowed.
  EXPECT_NEAR(unicycle_input(Vec2{0.2, 0.0}, 0.0, wall, gains).v, 0.2, 1e-15);
}

// The continuous orientation law near ∂Q_ε (wall below the robot, n = (0, 1), slide distance
// r̄ = 0.3): unchanged beyond r̄; at 45° into the wall with clearance c the approach is capped
// at v·c/r̄ and the tangential part kept; on ∂Q_ε (c = 0) only the tangential part is left,
// v·sin 45°; moving away from or along the wall is never changed.
TEST(RobotDynamics, WallSlidingVelocityKeepsTheTangentialPartAndCapsTheApproach) {
  const double v = 0.2, rbar = 0.3, s = std::sqrt(0.5);
  const Vec2 down_right{v * s, -v * s};
  const auto slide = [&](Vec2 w, double c) { return wall_sliding_velocity(w, {c, {0.0, 1.0}}, rbar); };
  EXPECT_EQ(slide(down_right, 0.3).x, down_right.x);
  EXPECT_EQ(slide(down_right, 0.3).y, down_right.y);
  const Vec2 near = slide(down_right, 0.1);
  EXPECT_NEAR(near.x, v * s, 1e-15);
  EXPECT_NEAR(near.y, -v * 0.1 / rbar, 1e-15);
  const Vec2 on = slide(down_right, 0.0);
  EXPECT_NEAR(on.x, v * s, 1e-15);
  EXPECT_NEAR(on.y, 0.0, 1e-15);
  EXPECT_NEAR(slide(Vec2{0.0, -v}, -0.01).y, 0.0, 1e-15);  // outside Q_ε: no approach at all
  EXPECT_EQ(slide(Vec2{0.0, v}, 0.0).y, v);
  EXPECT_EQ(slide(Vec2{v, 0.0}, 0.0).x, v);
}

// Which laws slide (ControlSettings::wall_slide_distance = r̄): the two constant-speed heading
// laws in continuous time, orientation and MinDist; never the gradient laws (centroidal), never
// discrete time. On the convex 15 × 10 room a MinDist robot 0.1 m + 1e-9 above the bottom
// wall (ε = 0.1) heading 6° off the inward normal keeps v·sin 6° along the wall and approaches
// it at most at v·c/r̄, c = 1e-9 (the corner stall of docs/strategies.md: without the slide
// it pressed into ∂Q_ε at v·cos 6°).
TEST(RobotDynamics, MinDistAndOrientationSlideAlongWallsInContinuousTimeOnly) {
  RunConfig c;
  c.integration_range = 0.3;
  c.epsilon = 0.1;
  const auto slide_distance = [&](StrategyType s, TimeMode t) {
    c.strategy = s;
    c.time = t;
    return control_settings(c).wall_slide_distance;
  };
  EXPECT_EQ(slide_distance(StrategyType::kMinDist, TimeMode::kContinuous), 0.3);
  EXPECT_EQ(slide_distance(StrategyType::kOrientation, TimeMode::kContinuous), 0.3);
  EXPECT_EQ(slide_distance(StrategyType::kCentroidal, TimeMode::kContinuous), 0.0);
  EXPECT_EQ(slide_distance(StrategyType::kMinDist, TimeMode::kDiscrete), 0.0);

  const ContractedVisibility room(library_map("convex_15x10"));
  c.strategy = StrategyType::kMinDist;
  c.time = TimeMode::kContinuous;
  const ControlSettings control = control_settings(c);
  const double a = 6.0 * std::numbers::pi / 180.0;
  Command heading_into_wall;
  heading_into_wall.velocity_direction = Vec2{std::sin(a), -std::cos(a)};
  const Vec2 p{5.0, 0.1 + 1e-9};
  const Vec2 w = reference_velocity(heading_into_wall, p, control, room);
  EXPECT_NEAR(w.x, c.speed * std::sin(a), 1e-15);
  EXPECT_LE(-w.y, c.speed * 1e-9 / 0.3 + 1e-15);
  EXPECT_GE(-w.y, 0.0);
  // Far from walls the law is the thesis's: v·e(p, q*).
  const Vec2 free = reference_velocity(heading_into_wall, Vec2{5.0, 5.0}, control, room);
  EXPECT_NEAR(free.y, -c.speed * std::cos(a), 1e-15);
}

// From rest with w = (0.2, 0): unsaturated (k_d·0.2 = 0.4 ≤ a_max = 0.5) ṗ = 0.2(1 − e^{−2t});
// with a_max = 0.1 the acceleration saturates until ‖w − ṗ‖ = a_max/k_d = 0.05 (t = 1.5 s),
// then ṗ = 0.2 − 0.05·e^{−2(t − 1.5)}. The speed never exceeds v = 0.2.
TEST(RobotDynamics, DoubleIntegratorFromRestAcceleratesToTheReferenceSpeed) {
  const Vec2 w{0.2, 0.0};
  for (const double a_max : {0.5, 0.1}) {
    const DoubleIntegratorGains gains{2.0, a_max};
    const LambdaSystem robot(4, [&](std::span<const double> x, std::span<double> d) {
      const Vec2 a = double_integrator_acceleration(w, Vec2{x[2], x[3]}, kFarFromWalls, gains);
      d[0] = x[2];
      d[1] = x[3];
      d[2] = a.x;
      d[3] = a.y;
    });
    double previous = 0.0;
    const auto x = integrate(robot, {1.0, 1.0, 0.0, 0.0}, {1.0, 3.0, 10.0},
                             [&](const std::vector<double>& s) {
                               const double speed = std::hypot(s[2], s[3]);
                               EXPECT_LE(speed, 0.2 + 1e-9);
                               EXPECT_GE(speed, previous - 1e-9);  // accelerates monotonically
                               previous = speed;
                             });
    ASSERT_EQ(x.size(), 3u);
    if (a_max == 0.5) {
      EXPECT_NEAR(x[0][2], 0.2 * (1 - std::exp(-2.0)), 1e-7);
      // p(t) = 1 + 0.2(t − (1 − e^{−2t})/2)
      EXPECT_NEAR(x[1][0], 1.0 + 0.2 * (3.0 - 0.5 * (1 - std::exp(-6.0))), 1e-7);
    } else {
      EXPECT_NEAR(x[0][2], 0.1, 1e-7);
      EXPECT_NEAR(x[1][2], 0.2 - 0.05 * std::exp(-3.0), 1e-7);
    }
    EXPECT_NEAR(x[2][2], 0.2, 1e-6);
    EXPECT_NEAR(x[2][3], 0.0, 1e-12);
  }
}

// Worst case for momentum: the reference keeps pushing into the wall at full speed. The
// braking term keeps the approach speed a ≤ max(2k_d, a(0)/c(0))·c (here 2k_d·c = 4c), so the
// clearance c decays at most exponentially and stays positive.
TEST(RobotDynamics, DoubleIntegratorBrakesBeforeTheWall) {
  const ContractedVisibility walls(library_map("convex_15x10"));
  const double epsilon = 0.1;
  const DoubleIntegratorGains gains{2.0, 0.5};
  const LambdaSystem robot(4, [&](std::span<const double> x, std::span<double> d) {
    const WallClearance wall = wall_clearance(walls, Vec2{x[0], x[1]}, epsilon);
    const Vec2 a =
        double_integrator_acceleration(Vec2{0.0, -0.2}, Vec2{x[2], x[3]}, wall, gains);
    d[0] = x[2];
    d[1] = x[3];
    d[2] = a.x;
    d[3] = a.y;
  });
  double lowest = 1.0;
  double worst_ratio = 0.0;
  const auto x = integrate(robot, {5.0, 0.6, 0.0, -0.2}, {2.0, 3.5},
                           [&](const std::vector<double>& s) {
                             const double c = s[1] - epsilon;
                             lowest = std::min(lowest, c);
                             worst_ratio = std::max(worst_ratio, -s[3] / c);
                           });
  ASSERT_EQ(x.size(), 2u);
  EXPECT_GT(lowest, 1e-4);
  EXPECT_LE(worst_ratio, 2.0 * gains.velocity_gain * (1 + 1e-3));
  EXPECT_LT(x[1][1], epsilon + 0.02);  // it did get close: the barrier is local
  EXPECT_NEAR(x[0][0], 5.0, 1e-12);    // braking acts along the wall normal only
}

RunConfig short_run(DynamicsKind dynamics, double t_max) {
  RunConfig c;
  c.map = "convex_15x10";
  c.sagitta = 0.05;
  c.dynamics = dynamics;
  c.start = {{2.0, 2.0}};
  c.epsilon = 0.1;
  c.t_max = t_max;
  return c;
}

void expect_in_q_epsilon(const Trace& trace, const MapIndices& indices, double epsilon) {
  ASSERT_FALSE(trace.samples.empty());
  double previous = 0.0;
  for (const TraceSample& s : trace.samples) {
    EXPECT_GE(s.explored_fraction, previous) << "t = " << s.t;
    previous = s.explored_fraction;
    for (const RobotSample& r : s.robots) EXPECT_TRUE(in_q_epsilon(indices, r.position, epsilon));
  }
}

TEST(RobotDynamics, UnicycleExploresConvexRoomShortHorizon) {
  const MapIndices indices(library_map("convex_15x10"));
  const RunConfig c = short_run(DynamicsKind::kUnicycle, 3.0);
  const ExplorationResult r = run_continuous(c, indices, c.start);
  EXPECT_EQ(r.trace.status, RunStatus::kTMax) << r.trace.status_message;
  ASSERT_EQ(r.trace.samples.size(), 4u);  // t = 0, 1, 2, 3
  expect_in_q_epsilon(r.trace, indices, c.epsilon);
  EXPECT_GT(r.trace.samples.back().explored_fraction, r.trace.samples.front().explored_fraction);
  const double travelled = distance(r.final_positions[0], c.start[0]);
  // v·t, plus the seeded separatrix perturbations (a start at the centre of its first sensed
  // disk is a maximum of H_i, perturbed at t = 0).
  const double jumps = c.separatrix.perturbation * static_cast<double>(r.trace.solver.separatrix_perturbations);
  EXPECT_LE(travelled, c.speed * c.t_max + jumps + 1e-6);
  EXPECT_GT(travelled, 0.1 * c.speed * c.t_max);
  // The trace's heading is the unicycle's δ: 0 at the start, then turning toward the
  // direction of travel (the path's chord over the last second within 0.3 rad of δ).
  EXPECT_EQ(r.trace.samples[0].robots[0].heading, 0.0);
  const Vec2 a = r.trace.samples[2].robots[0].position;
  const Vec2 b = r.trace.samples[3].robots[0].position;
  const double chord = std::atan2(b.y - a.y, b.x - a.x);
  EXPECT_LT(std::abs(wrap_angle(chord - r.trace.samples[3].robots[0].heading)), 0.3);
}

TEST(RobotDynamics, DoubleIntegratorExploresConvexRoomShortHorizon) {
  const MapIndices indices(library_map("convex_15x10"));
  const RunConfig c = short_run(DynamicsKind::kDoubleIntegrator, 1.5);
  const ExplorationResult r = run_continuous(c, indices, c.start);
  EXPECT_EQ(r.trace.status, RunStatus::kTMax) << r.trace.status_message;
  ASSERT_EQ(r.trace.samples.size(), 3u);
  expect_in_q_epsilon(r.trace, indices, c.epsilon);
  EXPECT_GT(r.trace.samples.back().explored_fraction, r.trace.samples.front().explored_fraction);
  // From rest: slower than the normalised law's v·t, but well under way.
  const double travelled = distance(r.final_positions[0], c.start[0]);
  EXPECT_LT(travelled, c.speed * c.t_max);
  EXPECT_GT(travelled, 0.5 * c.speed * c.t_max);
  // Between samples the speed stays ≤ v.
  for (std::size_t k = 1; k < r.trace.samples.size(); ++k) {
    EXPECT_LE(distance(r.trace.samples[k].robots[0].position,
                       r.trace.samples[k - 1].robots[0].position),
              c.speed * 1.0 + 1e-6);
  }
}

TEST(RobotDynamics, ImpossibleParametersAreNamed) {
  const auto fault = [](const std::function<void(RunConfig&)>& change) {
    RunConfig c;
    c.map = "m.json";
    change(c);
    try {
      validate(c, "run.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(fault([](RunConfig& c) { c.unicycle.max_turn_rate = 0; }).find("unicycle.max_turn_rate"),
            std::string::npos);
  EXPECT_NE(fault([](RunConfig& c) { c.unicycle.turn_rate_gain = -1; })
                .find("unicycle.turn_rate_gain"),
            std::string::npos);
  EXPECT_NE(fault([](RunConfig& c) { c.double_integrator.max_acceleration = NAN; })
                .find("double_integrator.max_acceleration"),
            std::string::npos);
  EXPECT_NE(fault([](RunConfig& c) { c.double_integrator.velocity_gain = 0; })
                .find("double_integrator.velocity_gain"),
            std::string::npos);
  // Discrete time has no state of the robots' own: rejected, naming `dynamics`.
  EXPECT_NE(fault([](RunConfig& c) {
              c.dynamics = DynamicsKind::kUnicycle;
              c.time = TimeMode::kDiscrete;
            }).find("dynamics"),
            std::string::npos);
  EXPECT_EQ(fault([](RunConfig& c) { c.dynamics = DynamicsKind::kDoubleIntegrator; }), "");
}

}  // namespace
}  // namespace dcv
