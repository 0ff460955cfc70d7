// Steps and perturbations blocked by a wall (integrators/include/dcv/integrators/admissible_move.h),
// on the half-plane y ≥ 0 whose wall is the x-axis: a robot at the origin sits on it.
#include "dcv/integrators/admissible_move.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace dcv {
namespace {

constexpr double kStep = 0.05;

bool upper_half_plane(Vec2 /*from*/, Vec2 to) { return to.y >= 0.0; }

Vec2 direction(double degrees, double length = kStep) {
  const double a = degrees * std::numbers::pi / 180.0;
  return {length * std::cos(a), length * std::sin(a)};
}

TEST(AdmissibleMove, AFreeStepIsTakenAsItIs) {
  const Vec2 p{0.0, 1.0};
  const Vec2 d = direction(-60.0);
  EXPECT_EQ(admissible_move(upper_half_plane, p, d), p + d);
  EXPECT_EQ(perturbation_move(upper_half_plane, p, d), p + d);
}

TEST(AdmissibleMove, AStepAt40DegreesIntoTheWallSlidesAt45DegreesShortenedByTheCosine) {
  // ±15° and ±30° still point into the wall; +45° is the first rotation that leaves it.
  const Vec2 q = admissible_move(upper_half_plane, {0.0, 0.0}, direction(-40.0));
  EXPECT_NEAR(q.x, kStep * std::cos(std::numbers::pi / 4) * std::cos(5.0 * std::numbers::pi / 180),
              1e-15);
  EXPECT_GT(q.y, 0.0);
  EXPECT_NEAR(norm(q), kStep * std::cos(std::numbers::pi / 4), 1e-15);
  // A perturbation that moves the robot is the step itself.
  EXPECT_EQ(perturbation_move(upper_half_plane, {0.0, 0.0}, direction(-40.0)), q);
}

TEST(AdmissibleMove, APerturbationStraightIntoTheWallIsReversed) {
  // No slide of at most 75° and no halving leaves the wall: the step stays put.
  for (const double degrees : {-90.0, -80.0, -100.0}) {
    const Vec2 d = direction(degrees);
    EXPECT_EQ(admissible_move(upper_half_plane, {0.0, 0.0}, d), (Vec2{0.0, 0.0})) << degrees;
    // The perturbation goes the other way, at full length.
    const Vec2 q = perturbation_move(upper_half_plane, {0.0, 0.0}, d);
    EXPECT_EQ(q, -1.0 * d) << degrees;
    EXPECT_NEAR(norm(q), kStep, 1e-17) << degrees;
  }
}

TEST(AdmissibleMove, InASlotThePerturbationIsReversedAndWithNoRoomAtAllNothingMoves) {
  // A slot of zero width (only the x-axis itself) admits no step off the axis ...
  auto on_axis = [](Vec2, Vec2 to) { return to.y == 0.0 && std::abs(to.x) <= 1.0; };
  EXPECT_EQ(perturbation_move(on_axis, {1.0, 0.0}, direction(0.0)), (Vec2{1.0 - kStep, 0.0}));
  // ... and a point region none at all.
  auto nowhere = [](Vec2 from, Vec2 to) { return from == to; };
  EXPECT_EQ(perturbation_move(nowhere, {2.0, 3.0}, direction(10.0)), (Vec2{2.0, 3.0}));
}

}  // namespace
}  // namespace dcv
