// Grid → polygon map: free space = union of the free cells of one 4-connected component,
// traced exactly on the integer lattice of cell corners.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dcv/maps/grid_import.h"
#include "dcv/maps/input_error.h"
#include "dcv/maps/map_io.h"
#include "grid_checks.h"

namespace dcv {
namespace {

struct Lattice {
  long i = 0, j = 0;
};

// Directions 0:+x 1:+y 2:−x 3:−y; turning left is +1.
constexpr std::array<Lattice, 4> kStep{{{1, 0}, {0, 1}, {-1, 0}, {0, -1}}};

std::string format_area(double a) {
  std::string s = std::to_string(a);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

/// Labels the 4-connected components of the free cells; returns their sizes (cells).
std::vector<long> label_components(const OccupancyGrid& g, std::vector<int>& label) {
  label.assign(g.cells.size(), -1);
  std::vector<long> sizes;
  std::vector<std::size_t> stack;
  for (std::size_t start = 0; start < g.cells.size(); ++start) {
    if (g.cells[start] != GridCell::kFree || label[start] >= 0) continue;
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    label[start] = id;
    stack.push_back(start);
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      stack.pop_back();
      ++sizes.back();
      const long i = static_cast<long>(c % g.width), j = static_cast<long>(c / g.width);
      for (const Lattice d : kStep) {
        const long ni = i + d.i, nj = j + d.j;
        if (ni < 0 || nj < 0 || ni >= g.width || nj >= g.height) continue;
        const std::size_t n = static_cast<std::size_t>(nj * g.width + ni);
        if (g.cells[n] == GridCell::kFree && label[n] < 0) {
          label[n] = id;
          stack.push_back(n);
        }
      }
    }
  }
  return sizes;
}

/// Traces the boundary of component `id` into rings of lattice corners with the component
/// on the left (outer ring counter-clockwise, holes clockwise). At a corner where the
/// component's cells meet diagonally the walk turns left, hugging the cell it follows, so
/// the two cells stay separate and the ring passes through that corner twice.
std::vector<std::vector<Lattice>> trace(const OccupancyGrid& g, const std::vector<int>& label, int id) {
  const long w = g.width, h = g.height, cw = w + 1;
  auto inside = [&](long i, long j) {
    return i >= 0 && j >= 0 && i < w && j < h && label[static_cast<std::size_t>(j * w + i)] == id;
  };
  // out[corner][dir]: a boundary edge leaves `corner` in direction dir (not yet traced).
  std::vector<std::array<bool, 4>> out(static_cast<std::size_t>(cw * (h + 1)), {false, false, false, false});
  auto corner = [&](long i, long j) { return static_cast<std::size_t>(j * cw + i); };
  for (long j = 0; j < h; ++j) {
    for (long i = 0; i < w; ++i) {
      if (!inside(i, j)) continue;
      if (!inside(i, j - 1)) out[corner(i, j)][0] = true;          // bottom, +x
      if (!inside(i + 1, j)) out[corner(i + 1, j)][1] = true;      // right, +y
      if (!inside(i, j + 1)) out[corner(i + 1, j + 1)][2] = true;  // top, −x
      if (!inside(i - 1, j)) out[corner(i, j + 1)][3] = true;      // left, −y
    }
  }
  std::vector<std::vector<Lattice>> rings;
  for (long sj = 0; sj <= h; ++sj) {
    for (long si = 0; si <= w; ++si) {
      for (int sd = 0; sd < 4; ++sd) {
        if (!out[corner(si, sj)][sd]) continue;
        std::vector<Lattice> ring;
        Lattice p{si, sj};
        int d = sd;
        out[corner(p.i, p.j)][d] = false;
        const int first_dir = d;
        for (;;) {
          const Lattice q{p.i + kStep[d].i, p.j + kStep[d].j};
          auto& next = out[corner(q.i, q.j)];
          int nd = -1;
          bool closed = false;
          for (int turn : {1, 0, 3}) {  // left, straight, right
            const int dir = (d + turn) % 4;
            if (q.i == si && q.j == sj && dir == first_dir) {
              closed = true;
              break;
            }
            if (next[dir]) {
              nd = dir;
              break;
            }
          }
          const int leaving = closed ? first_dir : nd;
          if (leaving != d) ring.push_back(q);  // a corner of the ring; straight runs merge
          if (closed) break;
          if (nd < 0) throw std::logic_error("grid_to_map: boundary walk reached a dead end");
          next[nd] = false;
          p = q;
          d = nd;
        }
        rings.push_back(std::move(ring));
      }
    }
  }
  return rings;
}

/// Starts a ring at its lexicographically smallest corner (ties at a pinch: the smaller
/// successor), so the output does not depend on the scan order.
void rotate_to_smallest(std::vector<Lattice>& r) {
  auto less = [](Lattice a, Lattice b) { return a.i < b.i || (a.i == b.i && a.j < b.j); };
  auto same = [](Lattice a, Lattice b) { return a.i == b.i && a.j == b.j; };
  const std::size_t n = r.size();
  std::size_t best = 0;
  for (std::size_t k = 1; k < n; ++k) {
    if (less(r[k], r[best]) || (same(r[k], r[best]) && less(r[(k + 1) % n], r[(best + 1) % n]))) best = k;
  }
  std::rotate(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(best), r.end());
}

long twice_area(const std::vector<Lattice>& r) {
  long a = 0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    const Lattice u = r[k], v = r[(k + 1) % r.size()];
    a += u.i * v.j - v.i * u.j;
  }
  return a;
}

}  // namespace

PolygonMap grid_to_map(const OccupancyGrid& input, const GridImportOptions& options,
                       std::vector<std::string>* notes) {
  const std::string& file = input.label;
  if (input.width <= 0 || input.height <= 0 ||
      input.cells.size() != static_cast<std::size_t>(input.width) * input.height) {
    throw InputError(file, "", "empty or inconsistent grid");
  }
  check_grid_size(input.width, input.height, input.resolution, input.origin, file, "");
  const int k = opening_cells(options.min_width, input.resolution);
  const double cell_area = input.resolution * input.resolution;
  const auto list_areas = [&](const std::vector<long>& sizes) {
    std::string s;
    for (std::size_t n = 0; n < sizes.size() && n < 10; ++n) {
      s += (n ? ", " : "") + format_area(static_cast<double>(sizes[n]) * cell_area);
    }
    if (sizes.size() > 10) s += ", …";
    return s + " m\u00b2";
  };
  // The component (or, with min_width, the part of the k × k blocks) that becomes the map:
  // sizes in cells, and the label of the cell containing options.point.
  const auto choose = [&](const std::vector<long>& sizes, const char* what,
                          const std::function<int(int, int)>& label_at) -> int {
    switch (options.component) {
      case ComponentChoice::kLargest:
        return static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
      case ComponentChoice::kRequireSingle:
        if (sizes.size() > 1) {
          throw InputError(file, "",
                           std::string("the free cells form ") + std::to_string(sizes.size()) +
                               " separate " + what + " (areas " + list_areas(sizes) +
                               "); choose one (largest, or the one containing a point)");
        }
        return 0;
      case ComponentChoice::kContainingPoint: {
        const Vec2 p = options.point;
        const double ci = std::floor((p.x - input.origin.x) / input.resolution);
        const double cj = std::floor((p.y - input.origin.y) / input.resolution);
        if (!(ci >= 0 && cj >= 0 && ci < input.width && cj < input.height)) {
          throw InputError(file, "", "point (" + format_area(p.x) + ", " + format_area(p.y) +
                                         ") lies outside the grid");
        }
        const int id = label_at(static_cast<int>(ci), static_cast<int>(cj));
        if (id < 0) {
          throw InputError(file, "cell (" + std::to_string(static_cast<long>(ci)) + ", " +
                                     std::to_string(static_cast<long>(cj)) + ")",
                           std::string("the given point lies in a cell that is not free") +
                               (k > 1 ? " or in a feature narrower than --min-width" : ""));
        }
        return id;
      }
    }
    return 0;
  };
  OccupancyGrid opened;
  if (k > 1) {
    // Opening (features narrower than k cells), then one part of the k × k blocks: what a
    // robot of width k cells reaches from the others only through a narrower neck goes too.
    opened = input;
    const long removed = open_free_cells(opened, k);
    if (notes) {
      notes->push_back("min-width " + format_area(options.min_width) + " m (" +
                       std::to_string(k) + " x " + std::to_string(k) + " cells): removed " +
                       std::to_string(removed) + " free cells (" +
                       format_area(static_cast<double>(removed) * cell_area) +
                       " m\u00b2) in narrower features");
    }
    const BlockParts parts = block_parts(input, k);
    if (parts.cells.empty()) {
      throw InputError(file, "", "no " + std::to_string(k) + " x " + std::to_string(k) +
                                     " block of free cells: --min-width is wider than every "
                                     "free feature of the grid");
    }
    const int part = choose(parts.cells, "parts at least min-width wide",
                            [&](int i, int j) { return part_covering(parts, i, j); });
    const long cut = keep_block_part(opened, parts, part);
    if (parts.cells.size() > 1 && notes) {
      notes->push_back("min-width: the remaining free space forms " +
                       std::to_string(parts.cells.size()) + " parts joined only through necks "
                       "narrower than " + format_area(options.min_width) + " m (areas " +
                       list_areas(parts.cells) + "): kept one of " +
                       format_area(static_cast<double>(parts.cells[part]) * cell_area) +
                       " m\u00b2, removed " + std::to_string(cut) + " more cells (" +
                       format_area(static_cast<double>(cut) * cell_area) + " m\u00b2)");
    }
  }
  const OccupancyGrid& grid = k > 1 ? opened : input;
  std::vector<int> label;
  const std::vector<long> sizes = label_components(grid, label);
  if (sizes.empty()) throw InputError(file, "", "the grid has no free cell");
  const int keep = choose(sizes, "components", [&](int i, int j) {
    return label[static_cast<std::size_t>(j) * grid.width + static_cast<std::size_t>(i)];
  });
  if (sizes.size() > 1 && notes) {
    notes->push_back("the free cells form " + std::to_string(sizes.size()) +
                     " components (areas " + list_areas(sizes) + "): kept one of " +
                     format_area(static_cast<double>(sizes[static_cast<std::size_t>(keep)]) * cell_area) +
                     " m\u00b2");
  }

  auto rings = trace(grid, label, keep);
  for (auto& r : rings) rotate_to_smallest(r);
  auto to_metres = [&](Lattice c) {
    return Vec2{grid.origin.x + static_cast<double>(c.i) * grid.resolution,
                grid.origin.y + static_cast<double>(c.j) * grid.resolution};
  };
  PolygonMap map;
  map.name = options.name.empty() ? std::filesystem::path(file).stem().string() : options.name;
  map.source = file;
  map.description = "Imported from an occupancy grid of " + std::to_string(grid.width) + " x " +
                    std::to_string(grid.height) + " cells of " + format_area(grid.resolution) +
                    " m (free space = union of the free cells).";
  int outer = 0;
  for (const auto& r : rings) {
    Ring ring;
    for (const Lattice c : r) ring.push_back(to_metres(c));
    if (twice_area(r) > 0) {
      map.boundary = std::move(ring);
      ++outer;
    } else {
      map.obstacles.push_back(std::move(ring));
    }
  }
  if (outer != 1) throw std::logic_error("grid_to_map: a 4-connected component has one outer ring");
  return normalise_map(map, file, notes);
}

PolygonMap import_ros_map(const std::filesystem::path& yaml_file, const GridImportOptions& options,
                          std::vector<std::string>* notes) {
  return grid_to_map(read_ros_map(yaml_file, notes), options, notes);
}

PolygonMap import_ascii_grid(const std::filesystem::path& file, double resolution,
                             const GridImportOptions& options, std::vector<std::string>* notes) {
  return grid_to_map(read_ascii_grid(file, resolution), options, notes);
}

}  // namespace dcv
