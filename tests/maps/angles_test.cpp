// Angle reduction (maps/include/dcv/maps/angles.h): the one convention, its boundaries, and
// exactness against std::remainder.
#include "dcv/maps/angles.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace dcv {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Angles, WrapAngleLandsInTheHalfOpenIntervalMinusPiToPi) {
  EXPECT_EQ(wrap_angle(0.5), 0.5);
  EXPECT_EQ(wrap_angle(kPi), kPi);                   // the upper end is kept
  EXPECT_EQ(wrap_angle(-kPi), kPi);                  // the lower end is not
  EXPECT_EQ(wrap_angle(3 * kPi), kPi);               // 3π − 2π, exact
  EXPECT_EQ(wrap_angle(-3 * kPi), kPi);
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(7.0), 7.0 - 2 * kPi, 1e-15);
  EXPECT_NEAR(wrap_angle(1000.0), 1000.0 - 159 * 2 * kPi, 1e-12);
}

TEST(Angles, EveryShiftIsExactTheSameDoubleAsRemainder) {
  // Inside the half-open interval, wrap_angle is std::remainder(a, 2π) bit for bit, on the
  // fast path (|a| ≤ 3π) and beyond it.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> near(-3 * kPi, 3 * kPi), far(-1e4, 1e4);
  for (int k = 0; k < 20000; ++k) {
    for (const double a : {near(rng), far(rng)}) {
      double r = std::remainder(a, 2 * kPi);
      if (r <= -kPi) r += 2 * kPi;
      ASSERT_EQ(wrap_angle(a), r) << a;
      ASSERT_GT(wrap_angle(a), -kPi);
      ASSERT_LE(wrap_angle(a), kPi);
    }
  }
}

TEST(Angles, WrapNearAndAngleOffset) {
  EXPECT_NEAR(wrap_near(-3.0, 3.0), 2 * kPi - 3.0, 1e-15);  // within π of the reference
  EXPECT_NEAR(wrap_near(0.25, 10.0), 0.25 + 4 * kPi, 1e-14);
  EXPECT_EQ(angle_offset(1.0, 1.0), 0.0);
  EXPECT_NEAR(angle_offset(-0.5, 0.0), 2 * kPi - 0.5, 1e-15);  // counter-clockwise from θ₀
  EXPECT_NEAR(angle_offset(7.0, 0.5), 6.5 - 2 * kPi, 1e-15);
  EXPECT_LT(angle_offset(-1e-17, 0.0), 2 * kPi);                // never 2π itself
}

}  // namespace
}  // namespace dcv
