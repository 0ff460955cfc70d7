#pragma once
/// \file
/// Preparing a sensed polygon for the union (private to dcv::engine): recognise its wall
/// edges and push them into the obstacle by η, so that ∂U never runs along a wall.

#include <vector>

#include "dcv/maps/polygon_map.h"
#include "explored/explored_set_free_space.h"
#include "explored/explored_set_lattice.h"

namespace dcv::explored {

/// Finds the wall a sensed edge lies on: both endpoints within `tolerance` of one merged
/// wall segment. A uniform bucket grid keeps the query local.
class WallClassifier {
 public:
  WallClassifier(std::vector<WallEdge> walls, double cell_size, double tolerance);
  /// Index into walls() or -1.
  int wall_of(Vec2 a, Vec2 b) const;
  const std::vector<WallEdge>& walls() const { return walls_; }
  double tolerance() const { return tolerance_; }

 private:
  std::size_t cell_of(Vec2 p) const;
  std::vector<WallEdge> walls_;
  double tolerance_;
  double cell_size_;
  double x0_ = 0.0, y0_ = 0.0;
  std::size_t nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> cells_;
};

/// True iff the closed lattice path never turns clockwise as seen from c (every edge has
/// orientation ≥ 0 with c), passes nowhere through c, and winds exactly once around it: its
/// direction from c then sweeps every angle once, so its non-zero region is bounded by one
/// radial function of the angle and has winding number 1 (edges along a ray from c are
/// steps or zero-area spikes of it). Exact (128-bit orientations).
bool winds_once_around(const cl::Path& path, const cl::IntPoint& c);

/// \throws std::invalid_argument if the ring has < 3 vertices, a non-finite coordinate or
/// non-positive signed area (the precondition of pushed_polygon).
void check_sensed_ring(const Ring& sensed);

/// A pushed sensed polygon on the lattice, in the frame of `origin` (lattice coordinates
/// minus origin), with its bounding box in metres.
struct PushedPolygon {
  cl::Paths paths;
  cl::IntPoint origin;
  Vec2 lo, hi;
};

/// The sensed ring with its wall edges pushed outward by `eta` along the wall's normal (a
/// thin strip beyond each wall edge; corners of two wall edges get a bevel at convex and a
/// mitre at reflex turns), as the union (non-zero fill, Clipper on the lattice) of the pushed
/// ring, the sensed ring and one strip per wall edge: always a valid polygon set containing
/// the sensed ring, also where the pushed ring degenerates (wall edges shorter than η at a
/// needle). A ring that crosses itself contributes its non-zero winding region.
/// With `seen_from` (a point the ring is star-shaped around, e.g. the sensing position of an
/// r-limited visibility polygon), a pushed ring that winds exactly once around it without
/// turning back (checked exactly on the lattice) is that union by itself and is returned
/// without the overlay.
/// \pre check_sensed_ring(sensed) passed (ExploredSet::add_all checks every ring of a batch
/// before the set changes).
PushedPolygon pushed_polygon(const Ring& sensed, const WallClassifier& walls, double eta,
                             const Lattice& lattice, const Vec2* seen_from = nullptr);

}  // namespace dcv::explored
