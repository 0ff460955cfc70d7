// MapIndices, WorldSnapshot (frozen frontier shares, Assumption 4.1) and WorldView.
#include "dcv/engine/strategies/world_snapshot.h"

#include <cmath>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <utility>

namespace dcv {
namespace {

bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

void check_positions(const std::vector<Vec2>& positions, const char* where) {
  if (positions.empty()) throw std::invalid_argument(std::string(where) + ": no robots");
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (!finite(positions[i])) {
      throw std::invalid_argument(std::string(where) + ": position of robot " +
                                  std::to_string(i) + " is not finite");
    }
  }
}

}  // namespace

MapIndices::MapIndices(PolygonMap map)
    : map_(std::move(map)),
      visibility_(map_),
      contracted_(map_),
      geodesic_(map_),
      corners_(map_),
      convex_(geodesic_.reflex_vertices().empty()) {}

std::vector<Segment2> polyline_segments(const std::vector<Polyline>& polylines) {
  std::vector<Segment2> out;
  for (const Polyline& line : polylines) {
    for (std::size_t k = 0; k + 1 < line.size(); ++k) {
      if (line[k] != line[k + 1]) out.push_back({line[k], line[k + 1]});
    }
  }
  return out;
}

/// The share fields of a snapshot and its copies, each built on first use.
struct WorldSnapshot::LazyFields {
  explicit LazyFields(std::size_t n) : built(n), fields(n), near(n) {}
  std::vector<std::once_flag> built;
  std::vector<std::optional<SegmentDistanceField>> fields;
  /// The last Near per robot (share_near), with the centre and radius it was asked for.
  struct KeptNear {
    std::shared_ptr<const SegmentDistanceField::Near> near;
    Vec2 center{};
    double radius = 0.0;
  };
  std::mutex near_mutex;
  std::vector<KeptNear> near;
};

WorldSnapshot::WorldSnapshot(const MapIndices& indices, std::vector<Polyline> frontier,
                             ExploredPredicate is_explored, std::vector<Vec2> positions,
                             SnapshotOptions options)
    : indices_(&indices),
      frontier_(std::move(frontier)),
      is_explored_(std::move(is_explored)),
      positions_(std::move(positions)) {
  check_positions(positions_, "WorldSnapshot");
  if (!is_explored_) throw std::invalid_argument("WorldSnapshot: empty explored predicate");
  if (!(options.split_tolerance > 0) || !(options.split_spacing > 0)) {
    throw std::invalid_argument("WorldSnapshot: split tolerance and spacing must be > 0");
  }
  const std::size_t n = positions_.size();
  if (n == 1) {
    FrontierShare all;
    for (const Polyline& line : frontier_) {
      if (line.size() < 2) continue;
      all.pieces.push_back(line);
      all.length += polyline_length(line);
    }
    shares_.push_back(std::move(all));
  } else {
    const GeodesicVoronoi partition(indices.geodesic(), positions_);
    shares_ = split_frontier(
        frontier_, n,
        [&](Vec2 q) {
          const int i = partition.owner(q);  // −1: no finite geodesic distance (q ∉ Q)
          return i < 0 ? kNoOwner : static_cast<std::size_t>(i);
        },
        options.split_tolerance, options.split_spacing);
  }
  fields_ = std::make_shared<LazyFields>(n);
}

const SegmentDistanceField& WorldSnapshot::share_field(std::size_t i) const {
  const FrontierShare& s = shares_.at(i);
  std::call_once(fields_->built[i], [&] {
    fields_->fields[i].emplace(indices_->geodesic(), polyline_segments(s.pieces));
  });
  return *fields_->fields[i];
}

std::shared_ptr<const SegmentDistanceField::Near> WorldSnapshot::share_near(
    std::size_t i, Vec2 center, double radius, double clear) const {
  const SegmentDistanceField& field = share_field(i);
  {
    const std::lock_guard<std::mutex> lock(fields_->near_mutex);
    const LazyFields::KeptNear& kept = fields_->near.at(i);
    if (kept.near && kept.radius == radius && distance(kept.center, center) <= kNearReuse) {
      return kept.near;
    }
  }
  auto near = std::make_shared<const SegmentDistanceField::Near>(
      field.near(center, radius + kNearReuse, clear));
  const std::lock_guard<std::mutex> lock(fields_->near_mutex);
  fields_->near.at(i) = {near, center, radius};
  return near;
}

WorldSnapshot WorldSnapshot::from_explored_set(const MapIndices& indices,
                                               const ExploredSet& explored,
                                               std::vector<Vec2> positions,
                                               SnapshotOptions options) {
  auto copy = std::make_shared<const ExploredSet>(explored);
  ExploredPredicate predicate = [copy](Vec2 q) { return copy->locate(q) != Side::kOutside; };
  WorldSnapshot snapshot(indices, copy->frontier(), std::move(predicate), std::move(positions),
                         options);
  snapshot.is_explored_interior_ = [copy](Vec2 q) {
    return copy->locate_interior(q) != Side::kOutside;
  };
  return snapshot;
}

WorldView::WorldView(const WorldSnapshot& snapshot, std::vector<Vec2> positions,
                     std::vector<double> headings)
    : snapshot_(&snapshot),
      positions_((check_positions(positions, "WorldView"), std::move(positions))),
      headings_(headings.empty() ? std::vector<double>(positions_.size(), 0.0)
                                 : std::move(headings)),
      voronoi_(snapshot.indices().geodesic(), positions_) {
  if (positions_.size() != snapshot.robot_count()) {
    throw std::invalid_argument("WorldView: " + std::to_string(positions_.size()) +
                                " positions for a snapshot of " +
                                std::to_string(snapshot.robot_count()) + " robots");
  }
  if (headings_.size() != positions_.size()) {
    throw std::invalid_argument("WorldView: heading count differs from position count");
  }
  for (double h : headings_) {
    if (!std::isfinite(h)) throw std::invalid_argument("WorldView: heading is not finite");
  }
}

}  // namespace dcv
