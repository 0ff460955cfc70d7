#pragma once
/// \file
/// Where a step or a perturbation of a robot may take it, given the admissibility test of a
/// run ("the end point is in Q_ε and the segment stays in Q"; ExplorationLoop::admissible).
/// Pure rules on a predicate, so that they can be tested on any region.

#include <functional>

#include "dcv/maps/vec2.h"

namespace dcv {

/// admissible(from, to): may a robot at `from` move straight to `to`?
using AdmissibleStep = std::function<bool(Vec2 from, Vec2 to)>;

/// p + d if admissible; else a step blocked by ∂Q_ε slides along it: d rotated by ±15°,
/// ±30°, …, ±75° and shortened to |d|·cos of the angle (the projection of the step onto a
/// wall at that angle), the smallest rotation first, the counter-clockwise one first at equal
/// angles; else d halved (≤ 30 times); else p.
Vec2 admissible_move(const AdmissibleStep& admissible, Vec2 p, Vec2 d);

/// The seeded perturbation of §5.3 / Cor. 4.2, 4.4 in direction d: admissible_move(p, d),
/// and if that leaves the robot where it is, admissible_move(p, −d). A robot on ∂Q_ε whose
/// random direction points into the wall (no slide of at most 75° leaves the wall, no
/// halving helps) is then moved away from the wall instead of not at all, so every
/// perturbation of a robot with room to move on one side moves it (docs/time-integration.md).
Vec2 perturbation_move(const AdmissibleStep& admissible, Vec2 p, Vec2 d);

}  // namespace dcv
