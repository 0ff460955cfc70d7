#include "dcv/engine/domains/density.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dcv/maps/input_error.h"

namespace dcv {
namespace {

TEST(Density, ConstantReportsItsValue) {
  const ConstantDensity c(2.5);
  EXPECT_EQ(c.value({3, 4}), 2.5);
  ASSERT_TRUE(c.constant_value().has_value());
  EXPECT_EQ(*c.constant_value(), 2.5);
  EXPECT_THROW(ConstantDensity(std::numeric_limits<double>::infinity()), InputError);
}

TEST(Density, FrontierDensityIsGaussianInExploredSpaceAndOneOutside) {
  // Frontier: the line x = 0; explored: x < 0 (eq. 4.5).
  int distance_calls = 0;
  const FrontierDensity phi(
      [&](Vec2 q) {
        ++distance_calls;
        return std::abs(q.x);
      },
      [](Vec2 q) { return q.x < 0; }, 0.5);
  EXPECT_DOUBLE_EQ(phi.value({-1.0, 3.0}), std::exp(-1.0 / (2 * 0.25)));
  EXPECT_DOUBLE_EQ(phi.value({-0.0, 0.0}), 1.0);  // unexplored side of the boundary
  EXPECT_EQ(phi.value({-1e-300, 0.0}), 1.0);      // on the frontier d = 0
  distance_calls = 0;
  EXPECT_EQ(phi.value({2.0, 0.0}), 1.0);
  EXPECT_EQ(distance_calls, 0);  // the distance is not evaluated in unexplored space
  EXPECT_FALSE(phi.constant_value().has_value());
}

TEST(Density, FrontierDensityRejectsBadSigma) {
  auto d = [](Vec2) { return 0.0; };
  auto s = [](Vec2) { return true; };
  EXPECT_THROW(FrontierDensity(d, s, 0.0), InputError);
  EXPECT_THROW(FrontierDensity(d, s, -1.0), InputError);
  EXPECT_THROW(FrontierDensity(d, s, std::nan("")), InputError);
  EXPECT_THROW(FrontierDensity(nullptr, s, 1.0), InputError);
  try {
    FrontierDensity(d, s, -2.0);
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "sigma");
  }
}

TEST(Density, NegativeDistanceIsMinusTheDistance) {
  const NegativeDistanceDensity phi([](Vec2 q) { return norm(q); });  // eq. 4.6
  EXPECT_DOUBLE_EQ(phi.value({3, 4}), -5.0);
  EXPECT_EQ(phi.value({0, 0}), 0.0);
}

TEST(Density, GaussianMixtureOfSection433) {
  // A-priori density of §4.3.3: Gaussians at (1, 3) and (3, 1).
  const GaussianMixtureDensity phi({{{1, 3}, 0.5, 1.0}, {{3, 1}, 0.5, 1.0}});
  EXPECT_DOUBLE_EQ(phi.value({1, 3}), 1.0 + std::exp(-8.0 / 0.5));
  EXPECT_DOUBLE_EQ(phi.value({2, 2}), 2.0 * std::exp(-2.0 / 0.5));
  EXPECT_DOUBLE_EQ(phi.value({0.5, 2.0}), phi.value({2.0, 0.5}));  // mirror symmetry
  const GaussianMixtureDensity weighted({{{0, 0}, 2.0, 3.0}});
  EXPECT_DOUBLE_EQ(weighted.value({2, 0}), 3.0 * std::exp(-4.0 / 8.0));
}

TEST(Density, GaussianMixtureRejectsBadComponentWithItsIndex) {
  try {
    GaussianMixtureDensity({{{0, 0}, 1.0, 1.0}, {{1, 1}, 0.0, 1.0}});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "components[1].sigma");
  }
  EXPECT_THROW(GaussianMixtureDensity({{{0, 0}, 1.0, std::nan("")}}), InputError);
}

}  // namespace
}  // namespace dcv
