#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dcv/analysis/range_bounds.h"
#include "dcv/maps/input_error.h"

namespace dcv {
namespace {

const Condition* find(const RangeBounds& b, const std::string& eq) {
  for (const auto& c : b.conditions) {
    if (c.equation == eq) return &c;
  }
  return nullptr;
}

MapFacts four_rooms_facts() {
  MapFacts f;
  f.convex = false;
  f.area = 147.44;
  f.smallest_interior_angle = std::numbers::pi / 2;
  f.narrowest_passage = 3.0;
  f.delta_max = 2.45;
  return f;
}

TEST(RangeBounds, ReproducesThesisFourRoomValues) {
  // Section 5.3: N = 3, r̄ = 0.5, ε = 0, r = 2, v = 0.2 → (5.6) r_min ≈ 1.93, (5.7) r̄_max = 0.5.
  BoundsQuery q;
  q.robots = 3;
  q.integration_range = 0.5;
  q.sensing_range = 2.0;
  q.speed = 0.2;
  const RangeBounds b = evaluate_range_bounds(four_rooms_facts(), q);
  EXPECT_NEAR(b.sensing_range_min, 0.5 / std::sin(std::numbers::pi / 12), 1e-12);
  EXPECT_NEAR(b.sensing_range_min, 1.93, 5e-3);
  ASSERT_TRUE(b.integration_range_max);
  EXPECT_DOUBLE_EQ(*b.integration_range_max, 0.5);
  ASSERT_NE(find(b, "4.30"), nullptr);
  EXPECT_TRUE(find(b, "4.30")->holds);  // r̄ = r̄_max is allowed (≤)
  ASSERT_NE(find(b, "4.31"), nullptr);
  EXPECT_TRUE(find(b, "4.31")->holds);
  ASSERT_TRUE(b.time_optimal_iterations);
  EXPECT_NEAR(*b.time_optimal_iterations, 147.44 / (3 * 2 * 2 * 0.2), 1e-12);
}

TEST(RangeBounds, ViolationsAreReportedNotThrown) {
  BoundsQuery q;
  q.robots = 3;
  q.integration_range = 0.6;
  q.sensing_range = 1.5;
  q.epsilon = 0.05;
  q.robot_diameter = 0.2;
  const RangeBounds b = evaluate_range_bounds(four_rooms_facts(), q);
  EXPECT_FALSE(find(b, "4.30")->holds);
  EXPECT_NEAR(find(b, "4.30")->limit, (3.0 - 0.1) / 6.0, 1e-12);
  EXPECT_FALSE(find(b, "4.31")->holds);
  EXPECT_NEAR(b.sensing_range_min, 0.65 / std::sin(std::numbers::pi / 12), 1e-12);
  EXPECT_FALSE(find(b, "4.26")->holds);  // ε = 0.05 < d/2 = 0.1
}

TEST(RangeBounds, ConvexUsesDeltaMaxAndRobotDiameter) {
  MapFacts f;
  f.convex = true;
  f.area = 150;
  f.smallest_interior_angle = std::numbers::pi / 2;
  f.delta_max = 5.0;
  BoundsQuery q;
  q.robots = 1;
  q.integration_range = 0.5;
  q.robot_diameter = 0.4;
  q.sensing_range = 0.6;
  const RangeBounds b = evaluate_range_bounds(f, q);
  EXPECT_DOUBLE_EQ(b.integration_range_min, 0.2);
  EXPECT_TRUE(find(b, "4.8")->holds);
  EXPECT_DOUBLE_EQ(*b.integration_range_max, 5.0);
  // (4.10) with N = 1: r̄ / sin(π/4).
  EXPECT_NEAR(b.sensing_range_min, 0.5 * std::sqrt(2.0), 1e-12);
  EXPECT_FALSE(find(b, "4.10")->holds);
  EXPECT_FALSE(b.time_optimal_iterations);  // no speed given
}

TEST(RangeBounds, ImpossibleParametersAreInputErrors) {
  BoundsQuery q;
  q.robots = 3;
  q.integration_range = -0.5;
  EXPECT_THROW(evaluate_range_bounds(four_rooms_facts(), q), InputError);
  q.integration_range = 0.5;
  q.robots = 0;
  EXPECT_THROW(evaluate_range_bounds(four_rooms_facts(), q), InputError);
  q.robots = 2;
  q.epsilon = -1;
  EXPECT_THROW(evaluate_range_bounds(four_rooms_facts(), q), InputError);
  q.epsilon = 0;
  q.sensing_range = std::nan("");
  EXPECT_THROW(evaluate_range_bounds(four_rooms_facts(), q), InputError);
}

}  // namespace
}  // namespace dcv
