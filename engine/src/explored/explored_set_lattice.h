#pragma once
/// \file
/// The integer lattice of the explored set (private to dcv::engine; docs/explored-set.md).
///
/// U is stored as polygons with int64 vertices on the lattice {i · 2^-k m}, and every union,
/// intersection and difference is done by Clipper 6.4.2, whose integer algorithm is robust by
/// construction: its result is always a valid polygon set, the only error being the rounding
/// of new intersection vertices to the nearest lattice point (≤ √2/2 · 2^-k). The scale is a
/// power of two, so a lattice coordinate times 2^-k is an exact double for |i| < 2^53.
///
/// Each tile keeps its polygons in its own frame: lattice coordinates minus an integer origin
/// at the tile's centre. Translating between frames is then exact integer addition, and the
/// coordinates a tile works with stay below Clipper's "low range" (2^30), where it uses
/// 64-bit instead of 128-bit products.

#include <polyclipping/clipper.hpp>

#include <cstdint>
#include <vector>

#include "dcv/maps/polygon_map.h"

namespace dcv::explored {

namespace cl = ClipperLib;

/// Lattice spacing 2^-k m and conversions between metres and lattice coordinates.
class Lattice {
 public:
  /// The coarsest power-of-two spacing ≤ `finest_needed` m whose coordinates of points within
  /// `frame_half_extent` m of a frame origin stay below 2^30; if no spacing satisfies both,
  /// the one that satisfies `finest_needed` (Clipper then uses its 128-bit products).
  /// \throws std::invalid_argument if coordinates up to `max_abs_coordinate` m would exceed
  /// Clipper's range (2^62) or the exact-double range (2^53) at that spacing.
  Lattice(double finest_needed, double frame_half_extent, double max_abs_coordinate);

  double unit() const { return unit_; }   ///< spacing, m
  int exponent() const { return k_; }     ///< k of 2^-k

  /// Nearest lattice point of v, minus `origin`.
  cl::IntPoint to_lattice(Vec2 v, cl::IntPoint origin = {0, 0}) const;
  /// The point p + origin in metres (exact).
  Vec2 to_metres(cl::IntPoint p, cl::IntPoint origin = {0, 0}) const;

  cl::Path to_path(const Ring& ring, cl::IntPoint origin = {0, 0}) const;
  Ring to_ring(const cl::Path& path, cl::IntPoint origin = {0, 0}) const;

  /// Area in m² of a set of paths (outer rings positive, holes negative).
  double area(const cl::Paths& paths) const;
  /// Total boundary length in m (for the rounding bound of a Clipper result).
  double perimeter(const cl::Paths& paths) const;

 private:
  int k_ = 0;
  double scale_ = 1.0;  // 2^k
  double unit_ = 1.0;   // 2^-k
};

/// The paths translated by (dx, dy) lattice units (exact).
cl::Paths translated(const cl::Paths& paths, cl::cInt dx, cl::cInt dy);

/// An axis-aligned box as a counter-clockwise path.
cl::Path box_path(cl::IntPoint lo, cl::IntPoint hi);

/// The paths made cheaper to intersect with the closed box [lo, hi], with the same
/// intersection. A vertex whose two edges each lie strictly on the outer side of one of the
/// box's four lines (each edge's two ends beyond the same line: Cohen–Sutherland's trivial
/// rejection) is clamped onto the box grown by one unit; then repeated vertices, and vertices
/// between two neighbours on the same line of the grown box, are dropped. Every edge stays
/// strictly beyond its line while the vertices slide (a half-plane is convex), so no edge
/// ever crosses the box and the winding number of every point of the box is unchanged: the
/// paths' intersection with the box is the same set. The edges that cross the box keep their
/// exact end points, so Clipper computes the same crossing vertices; its rounding of one to a
/// lattice point can still differ by one unit, rarely, because that rounding also depends on
/// the scanbeams of the whole input (5 of 2000 random stars in the test). Runs of a sensed
/// polygon far outside a tile collapse to a few vertices on the grown box.
cl::Paths clamped_outside(const cl::Paths& paths, cl::IntPoint lo, cl::IntPoint hi);

/// a ∪ b, a ∩ b, a \ b of two polygon sets (non-zero fill). The results are valid by
/// construction; the union is also checked against max(|a|, |b|) ≤ |a ∪ b| ≤ |a| + |b| up to
/// the rounding of new vertices (unit × the operands' perimeters) and a failure is an
/// internal error (std::logic_error), never a retry.
cl::Paths union_of(const cl::Paths& a, const cl::Paths& b, const Lattice& lattice);
cl::Paths intersection_of(const cl::Paths& a, const cl::Paths& b);
cl::Paths difference_of(const cl::Paths& a, const cl::Paths& b);

}  // namespace dcv::explored
