// Validation and normalisation of an allowable environment (Def. 2.6): the checks and
// repairs documented in docs/map-format.md. Decisions are exact (ring_checks.cpp: exact
// predicates on the double input; free_space.cpp: Epeck boolean operations).

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "dcv/maps/input_error.h"
#include "dcv/maps/map_io.h"
#include "dcv/maps/ring.h"
#include "free_space.h"
#include "ring_checks.h"
#include "dcv/maps/point_location.h"

namespace dcv {
namespace {

using detail::CheckedRing;
using detail::ContactKind;

std::string obstacle_path(std::size_t k) { return "obstacles[" + std::to_string(k) + "]"; }
std::string start_path(std::size_t i) { return "start[" + std::to_string(i) + "]"; }

struct Bounds {
  double x0, y0, x1, y1;
  bool within(const Bounds& o) const { return x0 >= o.x0 && y0 >= o.y0 && x1 <= o.x1 && y1 <= o.y1; }
};

Bounds bounds_of(const Ring& r) {
  Bounds b{r[0].x, r[0].y, r[0].x, r[0].y};
  for (const Vec2& v : r) {
    b.x0 = std::min(b.x0, v.x), b.y0 = std::min(b.y0, v.y);
    b.x1 = std::max(b.x1, v.x), b.y1 = std::max(b.y1, v.y);
  }
  return b;
}

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

std::string list_areas(const detail::FreeSpace& fs) {
  std::string s;
  for (const auto& c : fs.components) s += (s.empty() ? "" : ", ") + detail::format_number(c.area);
  return s + " m\u00b2";
}

bool ring_less(const Ring& a, const Ring& b) {
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), [](Vec2 u, Vec2 v) {
    return u.x < v.x || (u.x == v.x && u.y < v.y);
  });
}

/// Rejects a start point that is not in the interior of Q (exact, against the input rings).
void check_start(std::size_t i, Vec2 p, const std::vector<CheckedRing>& rings,
                 const std::string& label) {
  const std::string at = detail::format_point(p);
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
    throw InputError(label, start_path(i), "coordinate is not a finite number");
  }
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const std::size_t e = detail::edge_containing(p, rings[r].vertices);
    if (e == rings[r].vertices.size()) continue;
    const std::string edge = detail::edge_name(rings[r], e);
    if (r == 0) {
      throw InputError(label, start_path(i),
                       at + " lies on the boundary (edge " + edge + "); a start must be inside Q");
    }
    throw InputError(label, start_path(i),
                     at + " lies on the wall of " + obstacle_path(r - 1) + " (edge " + edge +
                         "); a start must be inside Q");
  }
  if (locate(p, rings[0].vertices) != Side::kInside) {
    throw InputError(label, start_path(i), at + " lies outside the boundary");
  }
  for (std::size_t r = 1; r < rings.size(); ++r) {
    if (locate(p, rings[r].vertices) == Side::kInside) {
      throw InputError(label, start_path(i), at + " lies inside " + obstacle_path(r - 1));
    }
  }
}

/// One pass of validation and normalisation. Returns true in *rebuilt when the geometry
/// went through the boolean operations (and so must be checked to be a fixed point).
PolygonMap normalise_once(const PolygonMap& raw, const std::string& label,
                          std::vector<std::string>* notes, bool* rebuilt) {
  std::vector<CheckedRing> rings;
  rings.push_back(detail::check_ring(raw.boundary, "boundary", label, notes));
  for (std::size_t k = 0; k < raw.obstacles.size(); ++k) {
    rings.push_back(detail::check_ring(raw.obstacles[k], obstacle_path(k), label, notes));
  }
  const detail::ContactReport report = detail::find_contacts(rings, label);
  for (const CheckedRing& r : rings) {
    if (detail::exact_area_sign(r.vertices) == 0) throw InputError(label, r.path, "zero area");
  }

  const std::size_t m = raw.obstacles.size();
  std::vector<bool> boundary_contact(m, false);
  std::vector<std::size_t> parent(m);
  std::iota(parent.begin(), parent.end(), 0);
  bool merge_needed = std::any_of(report.pinched.begin(), report.pinched.end(), [](bool b) { return b; });
  for (const detail::RingContact& c : report.contacts) {
    merge_needed = true;
    if (c.a == 0) {
      boundary_contact[c.b - 1] = true;
    } else {
      parent[find_root(parent, c.a - 1)] = find_root(parent, c.b - 1);
    }
  }
  // Obstacles against the boundary.
  std::vector<bool> folded(m, false);
  for (std::size_t k = 0; k < m; ++k) {
    const CheckedRing& o = rings[k + 1];
    if (!boundary_contact[k]) {
      if (locate(o.vertices[0], rings[0].vertices) == Side::kInside) continue;
      if (locate(rings[0].vertices[0], o.vertices) == Side::kInside) {
        throw InputError(label, o.path, "encloses the whole boundary; obstacles must lie inside it");
      }
      throw InputError(label, o.path, "lies outside the boundary");
    }
    const auto contact = std::find_if(report.contacts.begin(), report.contacts.end(),
                                      [&](const auto& c) { return c.a == 0 && c.b == k + 1; });
    if (contact->any_crossing) {
      throw InputError(label, o.path,
                       "crosses the boundary: edge " + detail::edge_name(o, contact->cross_b) +
                           " crosses boundary edge " + detail::edge_name(rings[0], contact->cross_a));
    }
    switch (detail::obstacle_containment(o.vertices, rings[0].vertices)) {
      case detail::Containment::kInside:
        folded[k] = true;
        break;
      case detail::Containment::kOutside:
        throw InputError(label, o.path, "lies outside the boundary (touching it)");
      case detail::Containment::kPartlyOutside:
        throw InputError(label, o.path, "extends outside the boundary (along or through its edges)");
    }
  }
  // Obstacles nested in others without their edges meeting.
  std::vector<Bounds> box;
  for (std::size_t k = 0; k < m; ++k) box.push_back(bounds_of(rings[k + 1].vertices));
  for (std::size_t j = 0; j < m; ++j) {
    for (std::size_t k = 0; k < m; ++k) {
      if (j == k || !box[k].within(box[j]) || find_root(parent, j) == find_root(parent, k)) continue;
      if (locate(rings[k + 1].vertices[0], rings[j + 1].vertices) == Side::kInside) {
        parent[find_root(parent, k)] = find_root(parent, j);
        merge_needed = true;
      }
    }
  }
  for (std::size_t i = 0; i < raw.start.size(); ++i) check_start(i, raw.start[i], rings, label);

  PolygonMap out;
  out.name = raw.name;
  out.description = raw.description;
  out.source = raw.source;
  out.start = raw.start;
  *rebuilt = merge_needed;
  if (!merge_needed) {
    // Disjoint simple obstacles strictly inside a simple boundary: Q is connected; only
    // the orientation is normalised.
    out.boundary = rings[0].vertices;
    if (detail::exact_area_sign(out.boundary) < 0) std::reverse(out.boundary.begin(), out.boundary.end());
    for (std::size_t k = 0; k < m; ++k) {
      Ring o = rings[k + 1].vertices;
      if (detail::exact_area_sign(o) > 0) std::reverse(o.begin(), o.end());
      out.obstacles.push_back(std::move(o));
    }
    return out;
  }

  if (notes) {
    for (std::size_t k = 0; k < m; ++k) {
      std::vector<std::size_t> group;
      for (std::size_t j = 0; j < m; ++j)
        if (find_root(parent, j) == find_root(parent, k)) group.push_back(j);
      if (group.size() > 1 && group.front() == k) {
        std::string names;
        for (std::size_t j : group) names += (names.empty() ? "" : ", ") + obstacle_path(j);
        notes->push_back(names + " touch or overlap: merged into one obstacle");
      }
    }
    for (std::size_t k = 0; k < m; ++k) {
      if (folded[k]) notes->push_back(obstacle_path(k) + " touches the boundary: folded into the boundary");
    }
  }

  std::vector<Ring> obstacle_rings;
  for (std::size_t k = 0; k < m; ++k) obstacle_rings.push_back(rings[k + 1].vertices);
  const detail::FreeSpace fs = detail::compute_free_space(rings[0].vertices, obstacle_rings, raw.start);
  if (fs.components.empty()) {
    throw InputError(label, "obstacles", "the obstacles cover the whole boundary: the free space is empty");
  }
  std::size_t keep = 0;
  if (fs.components.size() > 1) {
    const std::string count = std::to_string(fs.components.size());
    if (raw.start.empty()) {
      throw InputError(label, "",
                       "the free space falls into " + count + " connected components (areas " +
                           list_areas(fs) +
                           "); add \"start\" points inside the one to keep, or open the walls between them");
    }
    for (std::size_t i = 0; i < raw.start.size(); ++i) {
      if (fs.point_component[i] != fs.point_component[0]) {
        throw InputError(label, start_path(i),
                         "lies in a different connected component of the free space than start[0] "
                         "(components' areas " + list_areas(fs) + ")");
      }
    }
    if (fs.point_component[0] < 0) throw InputError(label, start_path(0), "lies outside the free space");
    keep = static_cast<std::size_t>(fs.point_component[0]);
    if (notes) {
      notes->push_back("the free space falls into " + count + " connected components (areas " +
                       list_areas(fs) + "): kept the one holding the start points (area " +
                       detail::format_number(fs.components[keep].area) + " m\u00b2)");
    }
  }
  std::vector<Ring> all{fs.components[keep].boundary};
  all.insert(all.end(), fs.components[keep].obstacles.begin(), fs.components[keep].obstacles.end());
  detail::drop_collinear_vertices(all);
  for (Ring& r : all) detail::rotate_to_canonical_start(r);
  out.boundary = all[0];
  out.obstacles.assign(all.begin() + 1, all.end());
  std::sort(out.obstacles.begin(), out.obstacles.end(), ring_less);
  return out;
}

/// The measures the engine derives first, |Q| and the squared diagonal of the bounding box,
/// must be positive finite doubles: within the coordinate range they cannot overflow, but a
/// map a few hundred orders of magnitude below a metre underflows them to zero.
void check_measurable(const PolygonMap& map, const std::string& label) {
  const double area = free_area(map);
  if (!(std::isfinite(area) && area > 0.0)) {
    throw InputError(label, "", "the area of the free space is not a positive finite number in "
                                "double precision (" + detail::format_number(area) +
                                " m\u00b2); scale the map to metres");
  }
  const Bounds b = bounds_of(map.boundary);
  const double dx = b.x1 - b.x0, dy = b.y1 - b.y0, diagonal2 = dx * dx + dy * dy;
  if (!(std::isfinite(diagonal2) && diagonal2 > 0.0)) {
    throw InputError(label, "boundary",
                     "the squared diagonal of the bounding box is not a positive finite number "
                     "in double precision (" + detail::format_number(diagonal2) +
                         " m\u00b2); scale the map to metres");
  }
}

/// normalise_once until the geometry is a fixed point (see normalise_map).
PolygonMap settle(const PolygonMap& raw, const std::string& label,
                  std::vector<std::string>* notes) {
  bool rebuilt = false;
  PolygonMap map = normalise_once(raw, label, notes, &rebuilt);
  // A rebuilt map is checked again until it is a fixed point, so that saving and reloading
  // it gives the same geometry (new vertices were rounded to double).
  for (int pass = 0; rebuilt && pass < 3; ++pass) {
    bool again = false;
    PolygonMap next;
    try {
      next = normalise_once(map, label, nullptr, &again);
    } catch (const InputError& e) {
      throw InputError(label, "",
                       "rounding the merged geometry to double precision makes it invalid (" +
                           e.fault() + "); separate the obstacles or let them overlap more");
    }
    if (next.boundary == map.boundary && next.obstacles == map.obstacles) return map;
    map = std::move(next);
  }
  if (rebuilt) {
    throw InputError(label, "", "the merged geometry does not settle after rounding to double precision");
  }
  return map;
}

}  // namespace

PolygonMap normalise_map(const PolygonMap& raw, const std::string& label,
                         std::vector<std::string>* notes) {
  PolygonMap map = settle(raw, label, notes);
  check_measurable(map, label);
  return map;
}

}  // namespace dcv
