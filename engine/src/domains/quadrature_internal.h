#pragma once
/// \file
/// Private helpers shared by the quadrature translation units.

#include <array>

#include "dcv/engine/domains/quadrature.h"

namespace dcv::detail {

/// Largest ρ over 5 samples per sector (the length scale of the error norm); throws
/// std::invalid_argument(where + ": domain is unbounded") if a sample is +∞.
double radius_scale(const StarDomain& domain, const char* where);

/// Moments about p as (mass, ∫(q−p)_x, ∫(q−p)_y, ∫|q−p|²) converted to WeightedMoments.
WeightedMoments to_moments(const std::array<double, 4>& about_p, Vec2 p, double error,
                           double radius, int evaluations, bool converged);

}  // namespace dcv::detail
