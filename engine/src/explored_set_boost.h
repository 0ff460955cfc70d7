#pragma once
/// \file
/// Boost.Geometry types of the explored set (private to dcv::engine).
///
/// The point type is our own, so every Boost.Geometry template instantiated here is unique
/// to the explored set. Boost 1.74 rescales double inputs of set operations to a 1e7 integer
/// range by default, i.e. a resolution of ~1e-7 of the operands' extent — as coarse as the
/// wall margin η. BOOST_GEOMETRY_NO_ROBUSTNESS turns that off: vertices keep full double
/// precision. Include this header first in every file that uses Boost.Geometry for S.

#ifndef BOOST_GEOMETRY_NO_ROBUSTNESS
#define BOOST_GEOMETRY_NO_ROBUSTNESS
#endif

#include "explored_set_boost_types.h"

namespace dcv::explored {

/// bg::union_ without rescaling, checked; on an inconsistent result (Boost 1.74 without
/// rescaling occasionally drops parts of a valid operand) it retries with Boost's integer
/// rescaling (explored_set_union_fallback.cpp). \throws std::runtime_error if both fail.
BMulti checked_union(const BMulti& a, const BMulti& b);
/// |a ∩ b| for a growing a and a fixed b: checked to lie in [previous, min(|a|, |b|)].
double checked_intersection_area(const BMulti& a, const BMulti& b, double previous);

/// Boost's union with its default integer rescaling (its own point type, its own TU).
BMulti union_with_rescaling(const BMulti& a, const BMulti& b);

}  // namespace dcv::explored
