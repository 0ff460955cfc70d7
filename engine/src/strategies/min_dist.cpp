// MinDist (section 5.2.1): nearest frontier point of the own share along e(p, q*).
#include "dcv/engine/strategies/min_dist.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "strategies/corner_heading.h"
#include "dcv/engine/strategies/centroidal.h"
#include "dcv/engine/strategies/frontier_cells.h"
#include "dcv/engine/strategies/grid_paths.h"

namespace dcv {

using corner_heading::leg_past_corner;
using corner_heading::pass_side;

MinDistStrategy::MinDistStrategy(StrategyParameters parameters)
    : parameters_(std::move(parameters)) {
  validate(parameters_);
}

MinDistStrategy::~MinDistStrategy() = default;

const GridPaths& MinDistStrategy::grid(const MapIndices& indices) const {
  const std::lock_guard<std::mutex> lock(grid_mutex_);
  if (!grid_ || grid_indices_ != &indices) {
    grid_ = std::make_unique<GridPaths>(indices, parameters_.frontier_cell, parameters_.epsilon);
    grid_indices_ = &indices;
  }
  return *grid_;
}

namespace {

/// The geodesically nearest of `cells` from p (ties: the first in the order of `cells`) and
/// the first point of its path; distance +∞ if no path reaches one. The cells are tried by
/// increasing Euclidean distance, a lower bound of d_g, until it exceeds the best found.
struct NearestCell {
  Vec2 cell{};
  GeodesicSource::Start start{std::numeric_limits<double>::infinity(), {}};
};
NearestCell nearest_cell(const GeodesicMap& map, Vec2 p, const std::vector<FrontierCell>& cells) {
  std::vector<std::size_t> order(cells.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::vector<double> euclid(cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k) euclid[k] = distance(p, cells[k].point);
  std::stable_sort(order.begin(), order.end(),
                   [&euclid](std::size_t a, std::size_t b) { return euclid[a] < euclid[b]; });
  const GeodesicSource source(map, p);
  NearestCell best;
  for (const std::size_t k : order) {
    if (euclid[k] >= best.start.length) break;
    const GeodesicSource::Start s = source.path_start(cells[k].point);
    if (s.length < best.start.length) best = {cells[k].point, s};
  }
  return best;
}

/// MinDist's command of (3.27) heading along the unit vector e with H = d (the distance to
/// q*): step d·e, gradient −e (norm 1).
void head_along(Command& c, Vec2 e, double d) {
  c.velocity_direction = e;
  c.step = d * e;
  c.objective.gradient = -1.0 * e;
  c.objective.gradient_norm = 1.0;
  c.heading = std::atan2(e.y, e.x);
}

}  // namespace

Command MinDistStrategy::do_command(const WorldView& view, std::size_t i) const {
  const WorldSnapshot& snapshot = view.snapshot();
  const FrontierShare& share = snapshot.share(i);
  if (share.empty()) return fallback_command(view, i, parameters_);
  const Vec2 p = view.position(i);
  if (parameters_.frontier_cell > 0.0) return grid_command(view, i);
  const SegmentDistance nearest = snapshot.share_field(i).query(p);
  // A share no path reaches: the fallback law (has_reachable_share).
  if (!std::isfinite(nearest.distance)) return fallback_command(view, i, parameters_);
  Command c;
  c.mode = RobotMode::kExplore;
  c.frontier_length = share.length;
  c.heading = view.heading(i);
  c.target = nearest.nearest;
  c.objective.H = nearest.distance;
  const Vec2 leg = nearest.first_waypoint - p;
  const double len = norm(leg);
  if (len > 0 && nearest.distance > 0) {
    Vec2 e = (1.0 / len) * leg;
    // With ε > 0 the robot moves in Q_ε (documented reading, docs/strategies.md): the path
    // of (3.27) bends at a reflex vertex w = first waypoint, or ends at an end of a frontier
    // segment (on a wall, often at a corner): the heading passes it at distance ε instead
    // of pointing at it, which at ∂Q_ε points into the wall.
    if (parameters_.epsilon > 0.0) {
      const MapCorners& corners = snapshot.indices().corners();
      if (nearest.first_waypoint != nearest.nearest) {
        const Vec2 w = nearest.first_waypoint;
        e = leg_past_corner(p, w, pass_side(p, w, nearest.nearest, corners),
                            parameters_.epsilon);
      } else if (nearest.segment >= 0) {
        const Segment2& s =
            snapshot.share_field(i).segments()[static_cast<std::size_t>(nearest.segment)];
        if (nearest.nearest == s.a || nearest.nearest == s.b) {
          const Vec2 other = nearest.nearest == s.a ? s.b : s.a;
          const Vec2 w = nearest.nearest;
          e = leg_past_corner(p, w, pass_side(p, w, other, corners), parameters_.epsilon);
        }
      }
    }
    head_along(c, e, nearest.distance);
  }
  return c;
}

Command MinDistStrategy::grid_command(const WorldView& view, std::size_t i) const {
  const WorldSnapshot& snapshot = view.snapshot();
  const FrontierShare& share = snapshot.share(i);
  const Vec2 p = view.position(i);
  const std::vector<FrontierCell> cells = frontier_cells(share, parameters_.frontier_cell);
  if (parameters_.grid_metric == GridMetric::kOctile) {
    const GridPaths::Path path = grid(snapshot.indices()).nearest(p, cells);
    // No free cell next to p sees p (a robot in a corner cell cut by walls): the exact
    // distances to the cells below.
    if (std::isfinite(path.length) && path.heading_point != p) {
      Command c;
      c.mode = RobotMode::kExplore;
      c.frontier_length = share.length;
      c.target = cells[path.target].point;
      c.objective.H = path.length;
      head_along(c, (1.0 / distance(path.heading_point, p)) * (path.heading_point - p),
                 path.length);
      return c;
    }
  }
  const NearestCell nearest = nearest_cell(snapshot.indices().geodesic(), p, cells);
  if (!std::isfinite(nearest.start.length)) return fallback_command(view, i, parameters_);
  Command c;
  c.mode = RobotMode::kExplore;
  c.frontier_length = share.length;
  c.heading = view.heading(i);
  c.target = nearest.cell;
  c.objective.H = nearest.start.length;
  const Vec2 leg = nearest.start.first - p;
  const double len = norm(leg);
  if (len > 0 && nearest.start.length > 0) {
    Vec2 e = (1.0 / len) * leg;
    if (parameters_.epsilon > 0.0 && nearest.start.first != nearest.cell) {
      // As for the exact frontier: pass a reflex vertex of the path at distance ε.
      const Vec2 w = nearest.start.first;
      e = leg_past_corner(p, w, pass_side(p, w, nearest.cell, snapshot.indices().corners()),
                          parameters_.epsilon);
    }
    head_along(c, e, nearest.start.length);
  }
  return c;
}

}  // namespace dcv
