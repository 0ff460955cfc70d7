#pragma once
/// \file
/// The Euclidean-nearest point of a set of frontier segments for many query points, with
/// the segments that are chords of one circle searched by angle instead of one by one.
///
/// A frontier is mostly arcs of sensing circles, each replaced by ~100 chords (1 mm
/// sagitta at r = 2 m). `SegmentDistanceField::Near` asks for the nearest of ~200 such
/// chords millions of times per run. ArcRuns groups consecutive chords that follow one
/// circle (c, R) closely into a run, with every point of a chord within `slack` of the
/// circle at the same angle about c; then, for a query q, the distance from q to the circle
/// point at angle ψ minus `slack` bounds every chord at angle ψ or farther (in angle from
/// q) from below, because the distance from q to a circle point grows with the angle
/// between them. A run is scanned from the chord at q's angle outwards and left at the
/// first chord that cannot be nearer. The answer is the exact minimum over the chords (the
/// same value as a scan of every segment); which run a chain forms decides only the speed.
/// Used by SegmentDistanceField::Near (docs/geodesic-distance.md, "Frontier arcs").

#include <cstddef>
#include <limits>
#include <vector>

#include "dcv/engine/geodesic/segment2.h"

namespace dcv {

class ArcRuns {
 public:
  ArcRuns() = default;
  /// `candidates`: indices into `segments` with `lower[k]` a lower bound of the distance
  /// from a centre point to segment candidates[k]. Consecutive indices whose segments
  /// share an end (segments[s].b == segments[s + 1].a, a polyline) are grouped into runs
  /// where they follow a circle. Keeps a pointer to `segments`.
  ArcRuns(const std::vector<Segment2>& segments, const std::vector<int>& candidates,
          const std::vector<double>& lower);

  struct Nearest {
    double squared = std::numeric_limits<double>::infinity();  ///< |q − point|²
    Vec2 point{};
    int segment = -1;
  };
  /// The nearest candidate point to q, for q at distance `delta` from the centre (an item
  /// whose lower bound less delta exceeds the best distance found is not opened).
  Nearest nearest(Vec2 q, double delta) const;
  /// Every candidate whose nearest point to q is closer than `limit` (strictly), with that
  /// point, in no particular order, into `out` (cleared first).
  void within(Vec2 q, double delta, double limit, std::vector<Nearest>& out) const;

  std::size_t run_count() const { return runs_.size(); }
  /// Every candidate, in runs or single.
  std::size_t candidate_count() const { return chord_.size() + items_.size() - runs_.size(); }
  /// Chords inside runs (the rest of the candidates are scanned one by one).
  std::size_t chords_in_runs() const { return chord_.size(); }

 private:
  struct Run {
    Vec2 center;
    double slack;      ///< every chord point lies within slack of the circle at its angle
    Vec2 ref;          ///< unit direction of angle 0
    int first_vertex;  ///< psi_/on_circle_ [first_vertex, first_vertex + chords]
    int first_chord;   ///< chord_ [first_chord, first_chord + chords)
    int chords;
    bool line;  ///< a straight run: center is its origin, ref its direction, psi_ parameters
  };
  struct Item {
    double lower;
    int run;      ///< ≥ 0: a run
    int segment;  ///< a single segment when run < 0
  };
  Nearest point_of(int segment, Vec2 q) const;
  template <class Visit, class Limit>
  void scan(Vec2 q, double delta, Visit&& visit, Limit&& limit) const;
  template <class Visit, class Limit>
  void scan_run(const Run& run, Vec2 q, Visit&& visit, Limit&& limit) const;

  const std::vector<Segment2>* segments_ = nullptr;
  std::vector<Item> items_;      ///< by lower bound, least first
  std::vector<Run> runs_;
  /// Run vertices: a strictly increasing function of their angle about the centre from
  /// ref (a line: their parameter along it).
  std::vector<double> psi_;
  std::vector<Vec2> on_circle_;  ///< run vertices moved onto the run's circle (or line)
  std::vector<int> chord_;       ///< run chords (segment indices) in order of increasing angle
};

}  // namespace dcv
