#pragma once
/// \file
/// The map model: an allowable environment Q = B \ ∪_k o_k (Def. 2.6), in metres.

#include <string>
#include <vector>

#include "dcv/maps/vec2.h"

namespace dcv {

/// A closed polygonal ring; the closing edge back to the first vertex is implicit
/// (the first vertex is never repeated at the end).
using Ring = std::vector<Vec2>;

/// A validated, normalised allowable environment.
///
/// Invariants after `load_map` / `normalise_map` (see docs/map-format.md):
///  - `boundary` is counter-clockwise, `obstacles` are clockwise, so free space is
///    always on the left of every directed edge;
///  - no two consecutive vertices coincide; no ring has zero area;
///  - rings are weakly simple: edges meet only at shared vertices. A ring may pass
///    through the same vertex twice (a pinch, e.g. two grid obstacles meeting at a
///    diagonal corner after merging), and an obstacle ring may touch another ring
///    only at isolated vertices;
///  - the free space is connected and every `start` point lies in its interior.
struct PolygonMap {
  std::string name;
  std::string description;
  std::string source;
  Ring boundary;
  std::vector<Ring> obstacles;
  std::vector<Vec2> start;
};

}  // namespace dcv
