// Geodesic Voronoi cells as polygons to a tolerance h, and the Voronoi neighbour graph
// (Def. 2.12, section 4.1), by labelling a conforming Delaunay mesh of Q.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <array>
#include <cmath>
#include <list>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

#include "dcv/engine/geodesic/voronoi.h"
#include "geodesic/geodesic_impl.h"

namespace dcv {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;
using Face = CDT::Face_handle;

Vec2 v2(const K::Point_2& p) { return {p.x(), p.y()}; }

/// Rings of Q reconstructed from the vertex occurrences (each ring is a `next` cycle).
std::vector<Ring> rings_of(const SegmentVisibility& vis) {
  const auto& occ = vis.vertices();
  std::vector<bool> done(occ.size(), false);
  std::vector<Ring> rings;
  for (std::size_t s = 0; s < occ.size(); ++s) {
    if (done[s]) continue;
    Ring r;
    for (int k = static_cast<int>(s); !done[k]; k = occ[k].next) done[k] = true, r.push_back(occ[k].p);
    rings.push_back(std::move(r));
  }
  return rings;
}

/// Marks the faces of Q: nesting level by flood fill across constrained edges (odd = in Q).
void mark_domain(CDT& cdt) {
  for (Face f : cdt.all_face_handles()) f->set_in_domain(false);
  std::map<Face, int> level;
  std::list<std::pair<Face, int>> frontier{{cdt.infinite_face(), 0}};
  while (!frontier.empty()) {
    auto [start, lvl] = frontier.front();
    frontier.pop_front();
    if (level.count(start)) continue;
    std::list<Face> queue{start};
    while (!queue.empty()) {
      Face f = queue.front();
      queue.pop_front();
      if (level.count(f)) continue;
      level[f] = lvl;
      f->set_in_domain(lvl % 2 == 1);
      for (int e = 0; e < 3; ++e) {
        Face g = f->neighbor(e);
        if (level.count(g)) continue;
        if (cdt.is_constrained({f, e})) frontier.push_back({g, lvl + 1});
        else queue.push_back(g);
      }
    }
  }
}

struct LabelledMesh {
  CDT cdt;
  std::vector<int> label;  ///< per vertex info index
};

LabelledMesh build_mesh(const GeodesicMap::Impl& m, const GeodesicVoronoi& vor, double h) {
  if (!(h > 0)) throw std::invalid_argument("Voronoi cells: mesh size h must be > 0");
  LabelledMesh mesh;
  CDT& cdt = mesh.cdt;
  for (const Ring& r : rings_of(m.vis)) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      const Vec2 a = r[k], b = r[(k + 1) % r.size()];
      cdt.insert_constraint(K::Point_2(a.x, a.y), K::Point_2(b.x, b.y));
    }
  }
  CGAL::refine_Delaunay_mesh_2(cdt, Criteria(0.125, h));
  mark_domain(cdt);
  int index = 0;
  for (auto v : cdt.finite_vertex_handles()) v->info() = index++;
  mesh.label.assign(index, -2);  // −2: not a vertex of Q's mesh
  for (Face f : cdt.finite_face_handles()) {
    if (!f->is_in_domain()) continue;
    for (int k = 0; k < 3; ++k) {
      auto v = f->vertex(k);
      if (mesh.label[v->info()] != -2) continue;
      int lab = vor.owner(v2(v->point()));
      if (lab < 0) {
        // A Steiner point on a slanted wall may round off Q by an ulp: label it by the
        // owner of its (interior) face centroid.
        const Vec2 c = (1.0 / 3) * (v2(f->vertex(0)->point()) + v2(f->vertex(1)->point()) +
                                    v2(f->vertex(2)->point()));
        lab = vor.owner(c);
      }
      mesh.label[v->info()] = lab;
    }
  }
  return mesh;
}

}  // namespace

std::vector<std::vector<Ring>> GeodesicVoronoi::cells(double h) const {
  const LabelledMesh mesh = build_mesh(map_->impl(), *this, h);
  const int nr = static_cast<int>(robots_.size());
  // Cut point of a mesh edge whose endpoints have different owners, computed once per edge
  // from its canonical orientation so that both incident triangles share it exactly.
  std::map<std::pair<int, int>, Vec2> cuts;
  auto cut = [&](CDT::Vertex_handle a, CDT::Vertex_handle b) {
    if (a->info() > b->info()) std::swap(a, b);
    auto [it, fresh] = cuts.try_emplace({a->info(), b->info()});
    if (!fresh) return it->second;
    const Vec2 pa = v2(a->point()), pb = v2(b->point());
    const int la = mesh.label[a->info()], lb = mesh.label[b->info()];
    double lo = 0, hi = 1;  // g(s) = d_la − d_lb: ≤ 0 at a, ≥ 0 at b
    for (int it2 = 0; it2 < 30; ++it2) {
      const double mid = 0.5 * (lo + hi);
      const Vec2 x = pa + mid * (pb - pa);
      (distance(la, x) - distance(lb, x) <= 0 ? lo : hi) = mid;
    }
    it->second = pa + (0.5 * (lo + hi)) * (pb - pa);
    return it->second;
  };
  // Pieces of each cell; the union boundary = directed piece edges without a reverse twin.
  using Key = std::tuple<double, double, double, double>;
  std::vector<std::map<Key, int>> edges(nr);
  auto add_piece = [&](int lab, const std::vector<Vec2>& piece) {
    if (lab < 0 || lab >= nr) return;
    for (std::size_t k = 0; k < piece.size(); ++k) {
      const Vec2 a = piece[k], b = piece[(k + 1) % piece.size()];
      if (a == b) continue;
      auto rev = edges[lab].find({b.x, b.y, a.x, a.y});
      if (rev != edges[lab].end()) {
        if (--rev->second == 0) edges[lab].erase(rev);
      } else {
        ++edges[lab][{a.x, a.y, b.x, b.y}];
      }
    }
  };
  for (Face f : mesh.cdt.finite_face_handles()) {
    if (!f->is_in_domain()) continue;
    std::array<CDT::Vertex_handle, 3> v{f->vertex(0), f->vertex(1), f->vertex(2)};  // CCW
    std::array<int, 3> l{mesh.label[v[0]->info()], mesh.label[v[1]->info()],
                         mesh.label[v[2]->info()]};
    std::array<Vec2, 3> p{v2(v[0]->point()), v2(v[1]->point()), v2(v[2]->point())};
    if (l[0] == l[1] && l[1] == l[2]) {
      add_piece(l[0], {p[0], p[1], p[2]});
    } else if (l[0] != l[1] && l[1] != l[2] && l[0] != l[2]) {
      const Vec2 centre = (1.0 / 3) * (p[0] + p[1] + p[2]);
      for (int k = 0; k < 3; ++k) {
        const int kp = (k + 2) % 3, kn = (k + 1) % 3;
        add_piece(l[k], {cut(v[kp], v[k]), p[k], cut(v[k], v[kn]), centre});
      }
    } else {
      // Two labels: walk the triangle, inserting cut points on mixed edges.
      std::vector<std::pair<Vec2, int>> walk;  // point, label (−3 for a cut point)
      for (int k = 0; k < 3; ++k) {
        const int kn = (k + 1) % 3;
        walk.push_back({p[k], l[k]});
        if (l[k] != l[kn]) walk.push_back({cut(v[k], v[kn]), -3});
      }
      for (int lab : std::set<int>(l.begin(), l.end())) {
        std::vector<Vec2> piece;
        for (const auto& [q, ql] : walk) {
          if (ql == lab || ql == -3) piece.push_back(q);
        }
        add_piece(lab, piece);
      }
    }
  }
  std::vector<std::vector<Ring>> result(nr);
  for (int lab = 0; lab < nr; ++lab) {
    std::multimap<std::pair<double, double>, Vec2> out;
    for (const auto& [key, count] : edges[lab]) {
      for (int c = 0; c < count; ++c) {
        out.insert({{std::get<0>(key), std::get<1>(key)}, {std::get<2>(key), std::get<3>(key)}});
      }
    }
    while (!out.empty()) {
      Ring ring;
      auto it = out.begin();
      const Vec2 start{it->first.first, it->first.second};
      Vec2 cur = start;
      while (true) {
        auto e = out.find({cur.x, cur.y});
        if (e == out.end()) break;
        ring.push_back(cur);
        cur = e->second;
        out.erase(e);
        if (cur == start) break;
      }
      // Drop vertices collinear with their neighbours (mesh points along straight pieces).
      Ring simple;
      for (std::size_t k = 0; k < ring.size(); ++k) {
        const Vec2 a = ring[(k + ring.size() - 1) % ring.size()], b = ring[k],
                   c = ring[(k + 1) % ring.size()];
        if (CGAL::orientation(K::Point_2(a.x, a.y), K::Point_2(b.x, b.y), K::Point_2(c.x, c.y)) !=
            CGAL::COLLINEAR) {
          simple.push_back(b);
        }
      }
      if (simple.size() >= 3) result[lab].push_back(std::move(simple));
    }
  }
  return result;
}

std::vector<std::pair<int, int>> GeodesicVoronoi::neighbours(double h) const {
  const LabelledMesh mesh = build_mesh(map_->impl(), *this, h);
  std::set<std::pair<int, int>> pairs;
  for (Face f : mesh.cdt.finite_face_handles()) {
    if (!f->is_in_domain()) continue;
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.label[f->vertex(k)->info()], b = mesh.label[f->vertex((k + 1) % 3)->info()];
      if (a >= 0 && b >= 0 && a != b) pairs.insert({std::min(a, b), std::max(a, b)});
    }
  }
  return {pairs.begin(), pairs.end()};
}

}  // namespace dcv
