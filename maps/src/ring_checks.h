#pragma once
/// \file
/// Internal: exact checks on the rings of a map as read from a file (double input, exact
/// predicates of CGAL's Epick kernel). Used by normalise_map (map_normalise.cpp).

#include <cstddef>
#include <string>
#include <vector>

#include "dcv/maps/map_limits.h"
#include "dcv/maps/polygon_map.h"

namespace dcv::detail {

/// A ring after dropping repeated consecutive vertices; `original_index[i]` is the index of
/// vertex i in the file (for messages), `path` its JSON path (`boundary`, `obstacles[2]`).
struct CheckedRing {
  std::string path;
  Ring vertices;
  std::vector<std::size_t> original_index;
};

/// The fault named when a vertex or start point lies outside |x|, |y| ≤ kMaxCoordinate.
inline constexpr const char* kOutOfRange =
    "lies outside the supported coordinate range |x|, |y| <= 1e6 m";
bool within_coordinate_range(Vec2 p);

/// Checks every coordinate is finite and within the coordinate range (map_limits.h),
/// drops repeated consecutive vertices (one note each), and refuses rings with fewer than
/// 3 distinct vertices or with all vertices collinear (zero area). Throws InputError(label, path[...], fault).
CheckedRing check_ring(const Ring& raw, const std::string& path, const std::string& label,
                       std::vector<std::string>* notes);

/// How two edges of different rings meet.
enum class ContactKind { kProperCrossing, kOverlap, kVertexOnEdge, kSharedVertex };

/// The first (lowest edge indices) contact between ring `a` and ring `b` (a < b).
struct RingContact {
  std::size_t a = 0, b = 0;
  ContactKind kind = ContactKind::kSharedVertex;
  std::size_t edge_a = 0, edge_b = 0;
  bool any_crossing = false;  ///< some pair of edges of a and b cross properly
  std::size_t cross_a = 0, cross_b = 0;  ///< that pair (valid if any_crossing)
};

struct ContactReport {
  std::vector<RingContact> contacts;  ///< one entry per pair of rings that meet, sorted
  std::vector<bool> pinched;          ///< ring passes through the same point twice
};

/// Finds every pair of edges that meet (exactly; candidate pairs by bounding boxes).
/// Throws InputError when a ring crosses or overlaps itself, or touches itself other
/// than at a shared vertex (a pinch), or crosses itself at a pinch.
ContactReport find_contacts(const std::vector<CheckedRing>& rings, const std::string& label);

/// Index of the first edge (i, i+1) of `ring` that contains `p`, or ring.size() if none.
std::size_t edge_containing(Vec2 p, const Ring& ring);

/// Removes vertices where the ring goes straight on, unless the point is also used by
/// another vertex of any ring in `all` (a pinch or contact must stay a vertex).
void drop_collinear_vertices(std::vector<Ring>& all);

/// Rotates a ring to start at its lexicographically smallest vertex (ties at a pinch:
/// smallest successor), so equal geometry gives equal vertex lists.
void rotate_to_canonical_start(Ring& ring);

/// "2–3": the edge from vertex i to its successor, with file indices.
std::string edge_name(const CheckedRing& ring, std::size_t edge);

/// Shortest decimal that reads back as the same double.
std::string format_number(double v);
std::string format_point(Vec2 p);

}  // namespace dcv::detail
