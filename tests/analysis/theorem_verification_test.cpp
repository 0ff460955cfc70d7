// The prediction of Thm 4.4/4.10 (which conditions and which loops make it "not guaranteed",
// and the reason text) and its test by seeded simulation on the maps of Fig. 4.12/4.13.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>

#include "dcv/analysis/theorem_verification.h"
#include "dcv/engine/geometry/contraction.h"
#include "dcv/engine/geometry/map_geometry.h"
#include "dcv/maps/input_error.h"
#include "support/library_maps.h"

namespace dcv {
namespace {

using test::library_map;

/// The four-room facts of the bounds tests: α = 90°, d_pass = 3 m (section 5.3).
MapFacts four_rooms_facts() {
  MapFacts f;
  f.convex = false;
  f.area = 147.44;
  f.smallest_interior_angle = std::numbers::pi / 2;
  f.narrowest_passage = 3.0;
  f.delta_max = 2.45;
  return f;
}

/// The section 5.3 loop: centroidal DisCoverage, continuous time, r = 2, r̄ = 0.5, ε = 0.
RunConfig thesis_config() {
  RunConfig c;
  c.map = "four_rooms_15x10";
  return c;
}

MapFacts facts_of(const PolygonMap& map) {
  const MapMetrics m = measure_map(map);
  const PassageAnalysis p = analyse_passages(map);
  MapFacts f;
  f.convex = m.convex;
  f.area = m.area;
  f.smallest_interior_angle = m.smallest_interior_angle;
  f.narrowest_passage = p.narrowest_passage();
  f.delta_max = p.delta_max;
  return f;
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

bool mentions(const std::vector<std::string>& lines, const std::string& part) {
  for (const std::string& l : lines) {
    if (l.find(part) != std::string::npos) return true;
  }
  return false;
}

TEST(TheoremVerification, ThesisFourRoomsIsPredictedComplete) {
  // (5.6) r_min = 0.5/sin(15°) = 1.93 ≤ 2, (5.7) r̄_max = 0.5: every condition holds.
  const TheoremPrediction p = predict_exploration(four_rooms_facts(), thesis_config(), 3);
  EXPECT_TRUE(p.conditions_hold);
  EXPECT_TRUE(p.loop_in_scope);
  EXPECT_EQ(p.prediction, Prediction::kComplete);
  EXPECT_STREQ(to_string(p.prediction), "complete");
  EXPECT_EQ(p.theorem, "Thm 4.10");
  EXPECT_TRUE(p.reasons.empty());
  ASSERT_EQ(p.bounds.conditions.size(), 3u);  // (4.28), (4.30), (4.31): those of `bounds`
  EXPECT_EQ(p.bounds.conditions[1].equation, "4.30");
  ASSERT_TRUE(p.bounds.time_optimal_iterations);  // v = 0.2 from the config
  EXPECT_NEAR(*p.bounds.time_optimal_iterations, 147.44 / (3 * 2 * 2 * 0.2), 1e-12);
  // Readings, not reasons: ε = 0 as the limit, the normalised law, the stall escape.
  EXPECT_TRUE(mentions(p.notes, "ε = 0"));
  EXPECT_TRUE(mentions(p.notes, "normalised"));
  EXPECT_TRUE(mentions(p.notes, "stall escape"));
}

TEST(TheoremVerification, FailingPassageBoundIsTheReason) {
  RunConfig c = thesis_config();
  c.integration_range = 0.6;  // above r̄_max = 3 / (2·3) = 0.5 of (4.30)
  const TheoremPrediction p = predict_exploration(four_rooms_facts(), c, 3);
  EXPECT_FALSE(p.conditions_hold);
  EXPECT_TRUE(p.loop_in_scope);
  EXPECT_EQ(p.prediction, Prediction::kNotGuaranteed);
  EXPECT_STREQ(to_string(p.prediction), "not_guaranteed");
  // r_min = 0.6/sin(15°) = 2.318 > 2: (4.31) fails too, one reason each, in `bounds` order.
  ASSERT_EQ(p.reasons.size(), 2u);
  EXPECT_TRUE(starts_with(p.reasons[0], "(4.30) fails: integration_range 0.6 is not <= 0.5; "))
      << p.reasons[0];
  EXPECT_NE(p.reasons[0].find("Thm 4.7"), std::string::npos) << p.reasons[0];
  EXPECT_TRUE(starts_with(p.reasons[1], "(4.31) fails: sensing_range 2 is not >= 2.31822; "))
      << p.reasons[1];
  EXPECT_NE(p.reasons[1].find("Thm 4.8"), std::string::npos) << p.reasons[1];
}

TEST(TheoremVerification, OneRobotUsesTheSingleRobotBound) {
  RunConfig c = thesis_config();
  c.integration_range = 1.6;  // (4.29): r̄_max = 3/2 = 1.5; r = 3 ≥ 1.6/sin(45°) = 2.26 holds
  c.sensing_range = 3.0;
  const TheoremPrediction p = predict_exploration(four_rooms_facts(), c, 1);
  ASSERT_EQ(p.reasons.size(), 1u);
  EXPECT_TRUE(starts_with(p.reasons[0], "(4.29) fails: integration_range 1.6 is not <= 1.5; "))
      << p.reasons[0];
  EXPECT_NE(p.reasons[0].find("Cor. 4.6"), std::string::npos);
}

TEST(TheoremVerification, ConvexMapUsesTheorem44AndDeltaMax) {
  MapFacts f;
  f.convex = true;
  f.area = 150;
  f.smallest_interior_angle = std::numbers::pi / 2;
  f.delta_max = 5.0;
  RunConfig c = thesis_config();
  TheoremPrediction p = predict_exploration(f, c, 3);
  EXPECT_EQ(p.prediction, Prediction::kComplete);
  EXPECT_EQ(p.theorem, "Thm 4.4");
  EXPECT_FALSE(mentions(p.notes, "ε = 0"));  // Thm 4.4 needs no ε-contraction
  c.integration_range = 5.5;
  c.sensing_range = 30;
  p = predict_exploration(f, c, 3);
  ASSERT_EQ(p.reasons.size(), 1u);
  EXPECT_TRUE(starts_with(p.reasons[0], "(4.9) fails: integration_range 5.5 is not <= 5; "))
      << p.reasons[0];
}

TEST(TheoremVerification, RobotDiameterAddsCollisionCondition) {
  const TheoremPrediction p =
      predict_exploration(four_rooms_facts(), thesis_config(), 3, /*robot_diameter=*/0.2);
  ASSERT_EQ(p.reasons.size(), 1u);  // ε = 0 < 0.1
  EXPECT_TRUE(starts_with(p.reasons[0], "(4.26) fails: epsilon 0 is not >= 0.1; "))
      << p.reasons[0];
}

// The conditions hold, but the loop is not the theorems': the prediction is "not guaranteed"
// and says why, one reason per departure.
TEST(TheoremVerification, LoopsOutsideTheTheoremsAreNotGuaranteed) {
  const auto predict = [](RunConfig c) {
    return predict_exploration(four_rooms_facts(), c, 3);
  };
  RunConfig c = thesis_config();
  c.time = TimeMode::kDiscrete;
  TheoremPrediction p = predict(c);
  EXPECT_TRUE(p.conditions_hold);
  EXPECT_FALSE(p.loop_in_scope);
  EXPECT_EQ(p.prediction, Prediction::kNotGuaranteed);
  ASSERT_EQ(p.reasons.size(), 1u);
  EXPECT_TRUE(starts_with(p.reasons[0], "time discrete: ")) << p.reasons[0];
  EXPECT_NE(p.reasons[0].find("section 6.7"), std::string::npos);

  c = thesis_config();
  c.strategy = StrategyType::kOrientation;
  p = predict(c);
  ASSERT_EQ(p.reasons.size(), 1u);
  EXPECT_TRUE(starts_with(p.reasons[0], "strategy orientation: ")) << p.reasons[0];
  EXPECT_NE(p.reasons[0].find("section 6.3"), std::string::npos);

  c.strategy = StrategyType::kMinDist;
  EXPECT_TRUE(starts_with(predict(c).reasons.at(0), "strategy mindist: "));
  c.strategy = StrategyType::kCoverageCover;
  EXPECT_TRUE(starts_with(predict(c).reasons.at(0), "strategy coverage-cover: static coverage"));

  c = thesis_config();
  c.dynamics = DynamicsKind::kUnicycle;
  p = predict(c);
  ASSERT_EQ(p.reasons.size(), 1u);
  EXPECT_TRUE(starts_with(p.reasons[0], "dynamics unicycle: ")) << p.reasons[0];
  c.dynamics = DynamicsKind::kSingleIntegrator;  // (4.24) itself
  EXPECT_EQ(predict(c).prediction, Prediction::kComplete);
  EXPECT_FALSE(mentions(predict(c).notes, "normalised"));

  // Conditions first, then the loop.
  c = thesis_config();
  c.time = TimeMode::kDiscrete;
  c.integration_range = 0.55;
  c.sensing_range = 3;
  p = predict(c);
  ASSERT_EQ(p.reasons.size(), 2u);
  EXPECT_TRUE(starts_with(p.reasons[0], "(4.30) fails"));
  EXPECT_TRUE(starts_with(p.reasons[1], "time discrete"));

  c = thesis_config();
  c.separatrix.stall_escape = StallEscape::kNone;
  EXPECT_FALSE(mentions(predict(c).notes, "stall escape"));
}

TEST(TheoremVerification, ImpossibleParametersAreInputErrors) {
  EXPECT_THROW(predict_exploration(four_rooms_facts(), thesis_config(), 0), InputError);
  RunConfig c = thesis_config();
  c.integration_range = -1;
  EXPECT_THROW(predict_exploration(four_rooms_facts(), c, 3), InputError);
}

TEST(TheoremVerification, SimulationSeedsAreBasePlusIndex) {
  EXPECT_EQ(simulation_seed(7, 0), 7u);
  EXPECT_EQ(simulation_seed(7, 5), 12u);
  EXPECT_EQ(simulation_seed(std::numeric_limits<std::uint64_t>::max(), 1), 0u);  // mod 2^64
  RunConfig c = thesis_config();
  c.start = {{1, 1}, {2, 2}, {3, 3}};
  c.seed = 40;
  c.out = "trace.json";
  const RunConfig k2 = simulation_config(c, 3, 2);
  EXPECT_EQ(k2.seed, 42u);
  ASSERT_TRUE(k2.robots);
  EXPECT_EQ(*k2.robots, 3);
  EXPECT_TRUE(k2.start.empty());
  EXPECT_TRUE(k2.out.empty());
}

RunConfig passage_config(const std::string& map, double rbar) {
  RunConfig c;
  c.map = map;
  c.integration_range = rbar;
  c.sagitta = 0.05;  // the scenario tests' coarse chords
  c.target_fraction = 0.999;
  c.t_max = 300;
  c.sample_spacing = 10;
  return c;
}

// Fig. 4.12: one robot, d_pass = 0.6 m, r̄_max = 0.3 m (4.29). Below it the prediction is
// "complete" and two continuous runs from random starts explore; above it (the thesis's
// loop, no stall escape) it is "not guaranteed" and the discrete runs deadlock in front of
// the passage — no counterexample either way.
TEST(TheoremVerification, NarrowPassagePredictionAgreesWithSimulation) {
  const PolygonMap map = library_map("narrow_passage_0.6");
  const MapIndices indices(map);
  const MapFacts facts = facts_of(map);

  RunConfig below = passage_config("narrow_passage_0.6", 0.25);
  const TheoremPrediction pb = predict_exploration(facts, below, 1);
  EXPECT_EQ(pb.prediction, Prediction::kComplete);
  ASSERT_TRUE(pb.bounds.integration_range_max);
  EXPECT_NEAR(*pb.bounds.integration_range_max, 0.3, 1e-3);
  const SimulationReport sb = simulate_exploration(below, indices, 1, 2, pb.conditions_hold);
  EXPECT_EQ(sb.runs, 2u);
  EXPECT_EQ(sb.explored, 2u);
  EXPECT_TRUE(sb.counterexamples.empty());
  ASSERT_EQ(sb.results.size(), 2u);
  EXPECT_EQ(sb.results[1].seed, 2u);  // seeds 1, 2
  for (const SimulationRun& r : sb.results) {
    EXPECT_GE(r.explored_fraction, 0.999) << "seed " << r.seed;
    ASSERT_TRUE(r.milestones[3]);
    EXPECT_EQ(*r.milestones[3], r.final_time);
  }

  RunConfig above = passage_config("narrow_passage_0.6", 0.5);
  above.time = TimeMode::kDiscrete;
  above.separatrix.stall_escape = StallEscape::kNone;
  const TheoremPrediction pa = predict_exploration(facts, above, 1);
  EXPECT_EQ(pa.prediction, Prediction::kNotGuaranteed);
  EXPECT_FALSE(pa.conditions_hold);
  EXPECT_TRUE(starts_with(pa.reasons.at(0), "(4.29) fails: integration_range 0.5 is not <= 0.3"))
      << pa.reasons.at(0);
  const SimulationReport sa = simulate_exploration(above, indices, 1, 3, pa.conditions_hold);
  EXPECT_EQ(sa.stalled, 3u);
  EXPECT_TRUE(sa.counterexamples.empty());  // a condition fails: stalls are the prediction
  for (const SimulationRun& r : sa.results) {
    EXPECT_LT(r.explored_fraction, 0.9) << "seed " << r.seed;
    ASSERT_EQ(r.final_positions.size(), 1u);
    // Deadlocked in front of the passage (x ∈ [3.9, 4.1], y ∈ [1.7, 2.3]), outside it: the
    // r̄-disk does not fit into the 0.6 m gap (Fig. 4.12a).
    const Vec2 p = r.final_positions[0];
    EXPECT_TRUE(p.x < 3.9 || p.x > 4.1) << "seed " << r.seed << " at " << p.x;
    EXPECT_LT(std::abs(p.x - 4.0), 0.5) << "seed " << r.seed << " at " << p.x;
    EXPECT_LT(std::abs(p.y - 2.0), 0.3) << "seed " << r.seed << " at " << p.y;
  }
}

// Fig. 4.13: two robots, d_pass = 1.2 m, r̄_max = 1.2/(2·2) = 0.3 m (4.30). Below it every
// run explores; above it (r̄ = 0.55) some random starts deadlock at the passage, others get
// through one after the other: not guaranteed, and the simulation shows both.
TEST(TheoremVerification, PassagePredictionAgreesWithSimulation) {
  const PolygonMap map = library_map("passage_1.2");
  const MapIndices indices(map);
  const MapFacts facts = facts_of(map);

  RunConfig below = passage_config("passage_1.2", 0.25);
  const TheoremPrediction pb = predict_exploration(facts, below, 2);
  EXPECT_EQ(pb.prediction, Prediction::kComplete);
  const SimulationReport sb = simulate_exploration(below, indices, 2, 2, pb.conditions_hold);
  EXPECT_EQ(sb.explored, 2u);
  EXPECT_TRUE(sb.counterexamples.empty());

  RunConfig above = passage_config("passage_1.2", 0.55);
  above.time = TimeMode::kDiscrete;
  above.separatrix.stall_escape = StallEscape::kNone;
  const TheoremPrediction pa = predict_exploration(facts, above, 2);
  EXPECT_EQ(pa.prediction, Prediction::kNotGuaranteed);
  EXPECT_TRUE(starts_with(pa.reasons.at(0), "(4.30) fails: integration_range 0.55 is not <= 0.3"))
      << pa.reasons.at(0);
  // Seeds 1–6: 1–5 explore, 6 deadlocks (both robots start in the right room); 5 and 6 here.
  above.seed = 5;
  const SimulationReport sa = simulate_exploration(above, indices, 2, 2, pa.conditions_hold);
  ASSERT_EQ(sa.results.size(), 2u);
  EXPECT_EQ(sa.results[0].status, RunStatus::kExplored);
  EXPECT_EQ(sa.results[1].status, RunStatus::kStalled);
  EXPECT_EQ(sa.results[1].seed, 6u);
  EXPECT_LT(sa.results[1].explored_fraction, 0.7);
  EXPECT_TRUE(sa.counterexamples.empty());
}

// A run that does not explore while every condition holds is a counterexample: here the
// horizon is too short (t_max = 5 s), which the report must not hide.
TEST(TheoremVerification, RunThatDoesNotExploreUnderTheConditionsIsACounterexample) {
  const PolygonMap map = library_map("passage_1.2");
  const MapIndices indices(map);
  RunConfig c = passage_config("passage_1.2", 0.25);
  c.t_max = 5;
  const TheoremPrediction p = predict_exploration(facts_of(map), c, 2);
  ASSERT_TRUE(p.conditions_hold);
  const SimulationReport s = simulate_exploration(c, indices, 2, 2, p.conditions_hold);
  EXPECT_EQ(s.t_max, 2u);
  ASSERT_EQ(s.counterexamples.size(), 2u);
  EXPECT_EQ(s.counterexamples[1], 1u);
  EXPECT_TRUE(s.results[1].counterexample);
  EXPECT_EQ(s.results[1].status, RunStatus::kTMax);
  EXPECT_EQ(s.results[1].final_time, 5.0);
  // The same call again: the same report (seeded starts and perturbations).
  const SimulationReport again = simulate_exploration(c, indices, 2, 2, p.conditions_hold);
  ASSERT_EQ(again.results.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(again.results[k].explored_fraction, s.results[k].explored_fraction);
    EXPECT_EQ(again.results[k].final_positions[0].x, s.results[k].final_positions[0].x);
    EXPECT_EQ(again.results[k].starts[1].y, s.results[k].starts[1].y);
  }
}

}  // namespace
}  // namespace dcv
