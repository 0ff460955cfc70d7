#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dcv/engine/domains/star_domain.h"

namespace dcv {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(RadialBound, LineAtKnownDistance) {
  // Wall x = 3 seen from the origin: ρ(θ) = 3 / cos θ.
  const auto wall = RadialBound::line({3, 0}, {1, 0});
  EXPECT_DOUBLE_EQ(radial_distance(wall, {0, 0}, 0.0), 3.0);
  EXPECT_NEAR(radial_distance(wall, {0, 0}, kPi / 4), 3.0 * std::sqrt(2.0), 1e-14);
  EXPECT_TRUE(std::isinf(radial_distance(wall, {0, 0}, kPi)));
}

TEST(RadialBound, DiskEntryIsFirstIntersection) {
  const auto disk = RadialBound::disk_entry({5, 0}, 1.0);
  EXPECT_NEAR(radial_distance(disk, {0, 0}, 0.0), 4.0, 1e-14);
  EXPECT_TRUE(std::isinf(radial_distance(disk, {0, 0}, kPi / 2)));
}

TEST(RadialBound, BisectorWithZeroOffsetIsPerpendicularBisector) {
  // Robots at (0,0) and (4,0): bisector x = 2, so ρ(θ) = 2 / cos θ.
  const auto b = RadialBound::geodesic_bisector({4, 0}, 0.0);
  EXPECT_NEAR(radial_distance(b, {0, 0}, 0.3), 2.0 / std::cos(0.3), 1e-13);
}

TEST(RadialBound, GeodesicBisectorSatisfiesItsEquation) {
  const Vec2 p{0, 0}, a{3, 1};
  const double D = 1.5;
  const auto b = RadialBound::geodesic_bisector(a, D);
  for (double th : {-0.4, 0.0, 0.2, 0.5}) {
    const double t = radial_distance(b, p, th);
    const Vec2 q{t * std::cos(th), t * std::sin(th)};
    EXPECT_NEAR(t, D + distance(a, q), 1e-12) << th;
  }
}

}  // namespace
}  // namespace dcv
