#pragma once
/// \file
/// A plain segment of the plane (a frontier piece).

#include "dcv/maps/vec2.h"

namespace dcv {

/// A plain segment [a, b] (a frontier piece); a == b is a point.
struct Segment2 {
  Vec2 a;
  Vec2 b;
};

}  // namespace dcv
