#pragma once
/// \file
/// Angle reduction, one convention for the whole engine: headings, bearings and angle
/// differences live in (−π, π]; offsets within a star domain's sector range in [0, 2π).
/// Every reduction here is exact: the shifts by 2π are exact subtractions for |a| ≤ 4π
/// (Sterbenz's lemma), and std::remainder, the fallback for larger inputs, is exact too.

#include <cmath>
#include <numbers>

namespace dcv {

/// a shifted by a multiple of 2π into (−π, π] (π = the double nearest to π). One shift for
/// |a| ≤ 3π, the common case (a difference of two wrapped angles); std::remainder beyond.
inline double wrap_angle(double a) {
  constexpr double kPi = std::numbers::pi, kTwoPi = 2.0 * std::numbers::pi;
  if (a > -kPi && a <= kPi) return a;
  // a ∓ 2π is exact for π ≤ |a| ≤ 4π (Sterbenz), so it is the value remainder would give.
  if (std::abs(a) <= 4.0 * kPi) {
    const double r = a > 0.0 ? a - kTwoPi : a + kTwoPi;
    if (r > -kPi && r <= kPi) return r;
  }
  double r = std::remainder(a, kTwoPi);  // exact, in [−π, π]
  if (r <= -kPi) r += kTwoPi;
  return r;
}

/// a shifted by a multiple of 2π into (reference − π, reference + π], up to the rounding
/// of the final addition.
inline double wrap_near(double a, double reference) {
  return reference + wrap_angle(a - reference);
}

/// θ − θ₀ reduced to [0, 2π): how far θ lies counter-clockwise of θ₀.
inline double angle_offset(double theta, double theta0) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double r = std::fmod(theta - theta0, kTwoPi);
  if (r < 0.0) r += kTwoPi;
  if (r >= kTwoPi) r -= kTwoPi;
  return r;
}

}  // namespace dcv
