#pragma once
/// \file
/// The first leg of a path in Q_ε past a corner (ε > 0): MinDist's heading and the
/// directions of orientation's frontier nodes behind a corner (docs/strategies.md, "MinDist
/// with ε > 0 moves in Q_ε"). Internal to the strategies.

#include "dcv/engine/geometry/map_corners.h"
#include "dcv/maps/vec2.h"

namespace dcv::corner_heading {

/// A frontier end that the explored set cut at a corner of Q lies within its wall margin η
/// (≤ 1e-7 m, explored_set.h) and a lattice unit of that corner: the corner lookup's
/// tolerance, m.
inline constexpr double kCornerTolerance = 2e-7;

/// The side the walls at w put the obstacle on, seen from p: when w is a vertex v of Q
/// (MapCorners, within kCornerTolerance) and every edge leaving v lies left of the line from
/// p through v, or on it beyond v, the obstacle is on the left: +1 (pass with v on the
/// robot's left, away from the obstacle); on the right: −1. 0 when the walls do not decide
/// (w inside an edge, edges on both sides of the line, an edge running back toward p).
/// Exact orientation predicates.
int walls_side(Vec2 p, Vec2 w, const MapCorners& corners);

/// The side of the turn p → w → next: +1 left, −1 right, 0 straight (exact predicate). A
/// shortest path bends round a reflex vertex with the obstacle inside the turn.
int turn_side(Vec2 p, Vec2 w, Vec2 next);

/// walls_side, or turn_side where the walls do not decide. The walls come first because at
/// a frontier end on a corner `next` is the frontier segment's other end, no continuation
/// of the path: a shadow edge cast by the corner is nearly collinear with p and w, and the
/// turn's sign there is rounding noise.
int pass_side(Vec2 p, Vec2 w, Vec2 next, const MapCorners& corners);

/// The same with the walls' side already known (walls = walls_side(p, w, corners)), for a
/// caller that asks about many `next` behind one corner (orientation's frontier nodes).
int pass_side(int walls, Vec2 p, Vec2 w, Vec2 next);

/// The tangent from p to the circle of radius ε about w on side `side` (+1: w on the
/// robot's left, e(p, w) turned clockwise by β = asin(min(1, ε/|w − p|)); −1 the other way;
/// 0: e(p, w) itself). Q_ε's boundary is that circle at a reflex vertex (Cor. 2.1). \pre
/// w ≠ p.
Vec2 leg_past_corner(Vec2 p, Vec2 w, int side, double epsilon);

}  // namespace dcv::corner_heading
