#pragma once
/// \file
/// MinDist (section 5.2.1; objective (3.27)): toward the geodesically nearest point q* of
/// the robot's own frontier share s̃_i, along the first path segment e(p, q*).

#include <memory>
#include <mutex>
#include <string>

#include "dcv/engine/strategies/strategy.h"

namespace dcv {

class GridPaths;

/// q* = argmin_{q ∈ s̃_i} d_g(p, q) and the first waypoint w of the shortest path from the
/// share's distance field (SegmentDistanceField::query, exact in structure). Command:
/// target = q*, velocity_direction = e(p, q*) = (w − p)/|w − p|, step = d_g(p, q*)·e(p, q*)
/// = T_p(q*) − p (Def. 4.1), H = d_g(p, q*), gradient = ∂d_g/∂p = −e (norm 1; 0 at q*).
/// Empty share → fallback (section 5.2.2).
/// With parameters.frontier_cell = h > 0 the frontier is the grid simulator's
/// (frontier_cells.h): q* is the geodesically nearest of the share's frontier cells, one
/// point per cell of size h, and the path starts from GeodesicSource (grid_metric geodesic)
/// or q* is the nearest cell on the 8-connected grid and the robot heads for the second cell
/// of that grid path (grid_metric octile, grid_paths.h).
class MinDistStrategy final : public Strategy {
 public:
  explicit MinDistStrategy(StrategyParameters parameters);
  ~MinDistStrategy() override;

 private:
  Command do_command(const WorldView& view, std::size_t i) const override;
  /// The command toward the nearest frontier cell (parameters_.frontier_cell > 0).
  Command grid_command(const WorldView& view, std::size_t i) const;
  std::string do_name() const override { return "mindist"; }
  /// The grid of grid_metric kOctile, built on first use for the map of the first view.
  const GridPaths& grid(const MapIndices& indices) const;
  StrategyParameters parameters_;
  mutable std::mutex grid_mutex_;
  mutable const MapIndices* grid_indices_ = nullptr;
  mutable std::unique_ptr<GridPaths> grid_;
};

}  // namespace dcv
