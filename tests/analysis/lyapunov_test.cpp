// The Lyapunov analysis against known answers: a gradient flow of a shared density never
// raises H (Thm 3.x/4.3 hold exactly there), a motion reversed in one interval is flagged at
// that interval, a controller that ascends H is flagged throughout.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dcv/analysis/lyapunov.h"
#include "dcv/integrators/run_exploration.h"
#include "support/library_maps.h"

namespace dcv {
namespace {

/// Lloyd's continuous-time law on H_cover (3.14), φ ≡ 1, in the convex room: the theorem's
/// own setting (every robot has the same density), so Ḣ = −Σ 2A k‖p − m‖² ≤ 0 exactly.
RunConfig coverage_config() {
  RunConfig c;
  c.map = "convex_15x10";
  c.strategy = StrategyType::kCoverageCover;
  c.dynamics = DynamicsKind::kSingleIntegrator;
  c.time = TimeMode::kContinuous;
  c.start = {{2.0, 2.0}, {4.0, 2.5}, {3.0, 4.0}};
  c.t_max = 12;
  c.record_mapping_log = true;
  return c;
}

/// One centroidal explorer from `start` on library map `name`, its mapping log recorded.
RunConfig single_explorer(const std::string& name, Vec2 start, double t_max) {
  RunConfig c;
  c.map = name;
  c.sagitta = 0.05;
  c.start = {start};
  c.t_max = t_max;
  c.record_mapping_log = true;
  return c;
}

class LyapunovOnCoverage : public ::testing::Test {
 protected:
  LyapunovOnCoverage() : indices_(test::library_map("convex_15x10")), config_(coverage_config()) {
    log_ = run_exploration(config_, indices_, config_.start).trace.mapping_log;
  }
  MapIndices indices_;
  RunConfig config_;
  std::vector<MappingLogEntry> log_;
};

TEST_F(LyapunovOnCoverage, GradientFlowOfASharedDensityNeverRaisesH) {
  ASSERT_GT(log_.size(), 20u);
  const LyapunovReport r = analyse_lyapunov(config_, indices_, log_);
  EXPECT_EQ(r.intervals, log_.size() - 1);
  EXPECT_EQ(r.flow_violations, 0u) << "largest increase " << r.largest_flow_increase;
  EXPECT_EQ(r.sign_disagreement_share, 0.0);
  EXPECT_EQ(r.jumps.count, 0u);  // coverage has no frontier: mapping updates do not change H
  // The prediction ∫Ḣ dt (trapezoid) matches the measured decrease: over the run to 2 %.
  double measured = 0.0, predicted = 0.0;
  for (const LyapunovInterval& iv : r.series) measured += iv.flow_change, predicted += iv.predicted_change;
  EXPECT_LT(measured, 0.0);
  EXPECT_NEAR(predicted / measured, 1.0, 0.02);
  // The tolerance comes from the cubature's error estimate: φ ≡ 1 has closed-form moments.
  EXPECT_LT(r.tolerance, 1e-6);
}

TEST_F(LyapunovOnCoverage, MotionReversedInOneIntervalIsFlaggedThere) {
  // Interval k's motion reversed: the robots go from p(t_k) to p(t_k) − (p(t_{k+1}) − p(t_k)),
  // away from their centroids; interval k + 1 then starts there.
  const std::size_t k = 6;
  std::vector<MappingLogEntry> log = log_;
  for (std::size_t i = 0; i < log[k].positions.size(); ++i) {
    log[k + 1].positions[i] = log[k].positions[i] - (log_[k + 1].positions[i] - log_[k].positions[i]);
  }
  const LyapunovReport r = analyse_lyapunov(config_, indices_, log);
  ASSERT_EQ(r.flow_violations, 1u);
  EXPECT_EQ(r.violations[0].interval, k);
  EXPECT_DOUBLE_EQ(r.violations[0].t0, log[k].t);
  EXPECT_GT(r.violations[0].delta_H, r.violations[0].tolerance);
  // The prediction (Ḣ of the law at the two ends) still says "decrease": a sign disagreement.
  EXPECT_GT(r.sign_disagreement_share, 0.0);
}

TEST_F(LyapunovOnCoverage, ControllerThatAscendsHIsFlaggedThroughout) {
  // Gradient ascent: every step of the recorded descent mirrored (q_{j+1} = q_j − Δp_j),
  // i.e. the robots are driven away from their centroids. The room is large enough that no
  // robot reaches a wall in the 12 s.
  std::vector<MappingLogEntry> log = log_;
  for (std::size_t j = 0; j + 1 < log.size(); ++j) {
    for (std::size_t i = 0; i < log[j].positions.size(); ++i) {
      log[j + 1].positions[i] = log[j].positions[i] - (log_[j + 1].positions[i] - log_[j].positions[i]);
    }
  }
  for (const MappingLogEntry& e : log) {
    for (const Vec2 p : e.positions) ASSERT_TRUE(p.x > 0 && p.y > 0) << "left the room";
  }
  const LyapunovReport r = analyse_lyapunov(config_, indices_, log);
  std::size_t moving = 0;  // intervals with a change above the tolerance
  for (const LyapunovInterval& iv : r.series) moving += std::abs(iv.flow_change) > iv.tolerance;
  ASSERT_GT(moving, 10u);
  EXPECT_EQ(r.flow_violations, moving);
  EXPECT_GT(r.largest_flow_increase, 0.0);
}

TEST(Lyapunov, SingleExplorerInAConvexRoomDescendsH41BetweenMappingUpdates) {
  // Theorem 4.3's setting with one robot (no Voronoi neighbours): H_discover (4.1) with its
  // r̄² term never rises along the flow; mapping updates make it jump.
  const MapIndices indices(test::library_map("convex_15x10"));
  const RunConfig c = single_explorer("convex_15x10", {2.0, 2.0}, 10);
  const std::vector<MappingLogEntry> log = run_exploration(c, indices, c.start).trace.mapping_log;
  const LyapunovReport r = analyse_lyapunov(c, indices, log);
  EXPECT_NE(r.objective.find("(4.1)"), std::string::npos) << r.objective;
  EXPECT_GT(r.intervals, 20u);
  EXPECT_EQ(r.flow_violations, 0u) << "largest increase " << r.largest_flow_increase;
  EXPECT_GT(r.jumps.count, 0u);
}

TEST(Lyapunov, RefusesALogWithoutAnInterval) {
  const MapIndices indices(test::library_map("convex_15x10"));
  std::vector<MappingLogEntry> log(1);
  log[0].positions = {{2.0, 2.0}};
  log[0].headings = {0.0};
  RunConfig c;
  EXPECT_THROW(analyse_lyapunov(c, indices, log), std::invalid_argument);
}

TEST(Lyapunov, Objective422RisesAlongItsOwnGradientFlowAndTheCompletedObjectiveDoesNot) {
  // One explorer in four rooms (nonconvex: (4.22) and (4.23)), far from walls and without
  // neighbours: (4.22) omits the r̄-circle's boundary term of its own derivative, so it rises
  // along the law's flow in every interval; with the r̄²·A_φ term of (4.1) (the completed
  // objective) it never does (docs/analysis.md, finding 1).
  const MapIndices indices(test::library_map("four_rooms_15x10"));
  const RunConfig c = single_explorer("four_rooms_15x10", {3.0, 2.5}, 8);
  const std::vector<MappingLogEntry> log = run_exploration(c, indices, c.start).trace.mapping_log;
  const LyapunovReport r = analyse_lyapunov(c, indices, log);
  EXPECT_NE(r.objective.find("(4.22)"), std::string::npos) << r.objective;
  ASSERT_GT(r.intervals, 20u);
  EXPECT_GT(r.flow_violations, r.intervals / 2);
  EXPECT_EQ(r.reduced_violations, 0u);
}

}  // namespace
}  // namespace dcv
