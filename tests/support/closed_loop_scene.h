#pragma once
/// \file
/// One fixed state of the closed loop, shared by the right-hand-side benchmark
/// (bench/closed_loop_bench.cpp) and the physics reference test
/// (tests/integrators/physics_reference_test.cpp), so that the speed measured and the
/// physics pinned are those of the same state: three robots in four rooms after each sensed
/// along the first metre of its path (r = 2 m, sagitta 1 mm, the README main job's setting).

#include <memory>
#include <vector>

#include "dcv/engine/explored/explored_set.h"
#include "dcv/engine/strategies/world_snapshot.h"
#include "support/library_maps.h"

namespace dcv::test {

struct ClosedLoopScene {
  ClosedLoopScene() : indices(library_map("four_rooms_15x10")), explored(indices.map()) {
    // The map's starts (2, 2), (13, 2), (7.5, 8.5), each robot sensing along 1 m of its path.
    const std::vector<Vec2> starts = indices.map().start;
    const std::vector<Vec2> steps = {{0.05, 0.05}, {-0.05, 0.05}, {0.0, -0.07}};
    for (int k = 0; k <= 14; ++k) {
      for (std::size_t i = 0; i < starts.size(); ++i) {
        explored.add(indices.visibility().limited_visibility_polygon(
            starts[i] + static_cast<double>(k) * steps[i], 2.0, 1e-3));
      }
    }
    for (std::size_t i = 0; i < starts.size(); ++i) positions.push_back(starts[i] + 14.0 * steps[i]);
    snapshot = std::make_unique<WorldSnapshot>(
        WorldSnapshot::from_explored_set(indices, explored, positions));
  }
  MapIndices indices;
  ExploredSet explored;
  std::vector<Vec2> positions;
  std::unique_ptr<WorldSnapshot> snapshot;
};

/// The scene, built once per program.
inline const ClosedLoopScene& closed_loop_scene() {
  static const ClosedLoopScene s;
  return s;
}

}  // namespace dcv::test
