// Explored-set hot path (the mapping update S ← S ∪ V*_r(p)): is the k-th update as cheap as
// the first ones? Two long scripted sweeps of 1000 updates each:
//  - convex_15x10: r = 2 m 64-gon disks clipped to the room along a lawnmower path;
//  - make_obstacle_field(40, 40, 8, 8, 16, 1) (1028 vertices, 64 holes): visibility-like
//    polygons from 64 rays of range 2 m cut at the first wall (hit points rounded), along a
//    lawnmower path through the free space.
// BM_SweepProfile times every update of a full sweep and reports the median over updates
// 6..15 ("10th") and 991..1000 ("1000th") and their ratio. BM_Update/<k> times the k-th
// update alone on a copy of the set after k−1 updates. BM_Frontier copies out s̃.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <vector>

#include "dcv/engine/explored/explored_set.h"
#include "dcv/engine/strategies/world_snapshot.h"
#include "dcv/maps/generated_maps.h"

namespace {

using dcv::ExploredSet;
using dcv::PolygonMap;
using dcv::Ring;
using dcv::Vec2;

constexpr int kUpdates = 1000;

PolygonMap convex_15x10() {
  PolygonMap map;
  map.name = "convex_15x10";
  map.boundary = {{0, 0}, {15, 0}, {15, 10}, {0, 10}};
  return map;
}

Ring disk_clipped_to_room(Vec2 c, double r, double w, double h) {
  Ring out;
  for (int k = 0; k < 64; ++k) {
    const double t = 2.0 * std::numbers::pi * k / 64;
    out.push_back({c.x + r * std::cos(t), c.y + r * std::sin(t)});
  }
  auto clip = [&](auto inside, auto cut) {
    Ring in = out;
    out.clear();
    for (std::size_t i = 0; i < in.size(); ++i) {
      const Vec2 a = in[i], b = in[(i + 1) % in.size()];
      if (inside(a)) out.push_back(a);
      if (inside(a) != inside(b)) out.push_back(cut(a, b));
    }
  };
  auto at_x = [](Vec2 a, Vec2 b, double x) { return Vec2{x, a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x)}; };
  auto at_y = [](Vec2 a, Vec2 b, double y) { return Vec2{a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y), y}; };
  clip([](Vec2 p) { return p.x >= 0; }, [&](Vec2 a, Vec2 b) { return at_x(a, b, 0); });
  clip([&](Vec2 p) { return p.x <= w; }, [&](Vec2 a, Vec2 b) { return at_x(a, b, w); });
  clip([](Vec2 p) { return p.y >= 0; }, [&](Vec2 a, Vec2 b) { return at_y(a, b, 0); });
  clip([&](Vec2 p) { return p.y <= h; }, [&](Vec2 a, Vec2 b) { return at_y(a, b, h); });
  return out;
}

/// Lawnmower points over [0,w] × [0,h]: rows `row_gap` apart, `step` along the rows.
std::vector<Vec2> lawnmower(double w, double h, double row_gap, double step) {
  std::vector<Vec2> out;
  int row = 0;
  for (double y = 0.5 * row_gap; y < h; y += row_gap, ++row) {
    const int n = static_cast<int>(std::floor(w / step));
    for (int k = 0; k <= n; ++k) {
      const double x = 0.25 + (w - 0.5) * k / n;
      out.push_back({row % 2 == 0 ? x : w - x, y});
    }
  }
  return out;
}

bool in_ring(const Ring& ring, Vec2 q) {  // crossing number (double; fine for picking paths)
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    if ((ring[i].y > q.y) != (ring[j].y > q.y) &&
        q.x < (ring[j].x - ring[i].x) * (q.y - ring[i].y) / (ring[j].y - ring[i].y) + ring[i].x) {
      in = !in;
    }
  }
  return in;
}

Ring ray_cast(const PolygonMap& map, Vec2 p, double r, int rays) {
  std::vector<std::pair<Vec2, Vec2>> walls;
  auto add = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) walls.push_back({ring[i], ring[(i + 1) % ring.size()]});
  };
  add(map.boundary);
  for (const Ring& o : map.obstacles) add(o);
  Ring ring;
  for (int k = 0; k < rays; ++k) {
    const double t = 2.0 * std::numbers::pi * k / rays;
    const Vec2 u{std::cos(t), std::sin(t)};
    double best = r;
    for (const auto& [a, b] : walls) {
      if (std::min(a.x, b.x) > p.x + r || std::max(a.x, b.x) < p.x - r ||
          std::min(a.y, b.y) > p.y + r || std::max(a.y, b.y) < p.y - r) {
        continue;
      }
      const Vec2 e = b - a;
      const double den = dcv::cross(u, e);
      if (den == 0.0) continue;
      const double s = dcv::cross(a - p, e) / den;
      const double v = dcv::cross(a - p, u) / den;
      if (s > 0.0 && v >= 0.0 && v <= 1.0) best = std::min(best, s);
    }
    ring.push_back(p + best * u);
  }
  return ring;
}

struct Scenario {
  PolygonMap map;
  std::vector<Ring> sensed;  // kUpdates polygons
};

const Scenario& convex_scenario() {
  static const Scenario s = [] {
    Scenario out{convex_15x10(), {}};
    const auto path = lawnmower(15, 10, 1.4, 0.1);
    for (int k = 0; k < kUpdates; ++k) {
      out.sensed.push_back(disk_clipped_to_room(path[static_cast<std::size_t>(k) % path.size()], 2.0, 15, 10));
    }
    return out;
  }();
  return s;
}

const Scenario& field_scenario() {
  static const Scenario s = [] {
    Scenario out{dcv::make_obstacle_field(40, 40, 8, 8, 16, 1), {}};
    for (Vec2 p : lawnmower(40, 40, 2.5, 0.3)) {
      bool free = true;
      for (const Ring& o : out.map.obstacles) free = free && !in_ring(o, p);
      if (!free) continue;
      out.sensed.push_back(ray_cast(out.map, p, 2.0, 64));
      if (out.sensed.size() == kUpdates) break;
    }
    return out;
  }();
  return s;
}

const Scenario& scenario(int id) { return id == 0 ? convex_scenario() : field_scenario(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void BM_SweepProfile(benchmark::State& state) {
  const Scenario& sc = scenario(static_cast<int>(state.range(0)));
  std::vector<double> early, late;
  double frontier_us = 0.0;
  for (auto _ : state) {
    ExploredSet s(sc.map);
    std::vector<double> t(sc.sensed.size());
    for (std::size_t k = 0; k < sc.sensed.size(); ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      s.add(sc.sensed[k]);
      t[k] = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    }
    const auto f0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(s.frontier());
    frontier_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - f0).count();
    early.assign(t.begin() + 5, t.begin() + 15);
    late.assign(t.end() - 10, t.end());
    state.counters["explored_fraction"] = s.explored_fraction();
    state.counters["frontier_m"] = s.frontier_length();
    state.counters["tiles"] = static_cast<double>(s.tile_count());
    state.counters["median_all_us"] = median(t);
  }
  state.counters["median_10th_us"] = median(early);
  state.counters["median_1000th_us"] = median(late);
  state.counters["ratio_1000th_over_10th"] = median(late) / median(early);
  state.counters["frontier_copy_us"] = frontier_us;
  state.SetLabel(state.range(0) == 0 ? "convex_15x10 disks" : "obstacle_field raycast");
}
BENCHMARK(BM_SweepProfile)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);

/// The k-th update alone: copy the set after k−1 updates (not timed), time add().
void BM_Update(benchmark::State& state) {
  const Scenario& sc = scenario(static_cast<int>(state.range(0)));
  const auto k = static_cast<std::size_t>(state.range(1));
  if (k > sc.sensed.size()) {
    state.SkipWithError("scenario has fewer updates than requested");
    return;
  }
  ExploredSet before(sc.map);
  for (std::size_t j = 0; j + 1 < k; ++j) before.add(sc.sensed[j]);
  for (auto _ : state) {
    ExploredSet s = before;
    const auto t0 = std::chrono::steady_clock::now();
    s.add(sc.sensed[k - 1]);
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  state.SetLabel(state.range(0) == 0 ? "convex_15x10 disks" : "obstacle_field raycast");
}
BENCHMARK(BM_Update)
    ->ArgsProduct({{0, 1}, {10, 1000}})
    ->UseManualTime()
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMicrosecond);

/// A snapshot rebuild after k updates (WorldSnapshot::from_explored_set: the set shared or
/// copied, the frontier extracted and split into three robots' shares), for k = 10 and
/// 1000: does it stay flat as the run goes on? The robots sit at the last three sensing
/// points of the path; the shares' distance fields are built lazily, on first use, and are
/// not part of it.
void BM_SnapshotRebuild(benchmark::State& state) {
  const Scenario& sc = scenario(static_cast<int>(state.range(0)));
  const auto k = static_cast<std::size_t>(state.range(1));
  static const dcv::MapIndices* indices[2] = {nullptr, nullptr};
  const auto id = static_cast<std::size_t>(state.range(0));
  if (!indices[id]) indices[id] = new dcv::MapIndices(sc.map);
  ExploredSet set(sc.map);
  for (std::size_t j = 0; j < k; ++j) set.add(sc.sensed[j]);
  // The sensing points: the centroids of the last three sensed polygons.
  std::vector<Vec2> robots;
  for (std::size_t j = k - 3; j < k; ++j) {
    Vec2 c{0, 0};
    for (Vec2 v : sc.sensed[j]) c = c + v;
    robots.push_back((1.0 / static_cast<double>(sc.sensed[j].size())) * c);
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(dcv::WorldSnapshot::from_explored_set(*indices[id], set, robots));
  }
  state.counters["frontier_polylines"] = static_cast<double>(set.frontier().size());
  state.SetLabel(state.range(0) == 0 ? "convex_15x10" : "obstacle_field");
}
BENCHMARK(BM_SnapshotRebuild)
    ->ArgsProduct({{0, 1}, {10, 1000}})
    ->Repetitions(3)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMicrosecond);

void BM_Frontier(benchmark::State& state) {
  const Scenario& sc = scenario(static_cast<int>(state.range(0)));
  ExploredSet s(sc.map);
  for (std::size_t j = 0; j < sc.sensed.size() / 2; ++j) s.add(sc.sensed[j]);
  for (auto _ : state) benchmark::DoNotOptimize(s.frontier());
  state.counters["polylines"] = static_cast<double>(s.frontier().size());
  state.SetLabel(state.range(0) == 0 ? "convex_15x10, 500 updates" : "obstacle_field, 500 updates");
}
BENCHMARK(BM_Frontier)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_ExploredFraction(benchmark::State& state) {
  const Scenario& sc = scenario(1);
  ExploredSet s(sc.map);
  for (std::size_t j = 0; j < sc.sensed.size() / 2; ++j) s.add(sc.sensed[j]);
  for (auto _ : state) benchmark::DoNotOptimize(s.explored_fraction());
}
BENCHMARK(BM_ExploredFraction)->Unit(benchmark::kMicrosecond);

void BM_Locate(benchmark::State& state) {
  const Scenario& sc = scenario(1);
  ExploredSet s(sc.map);
  for (std::size_t j = 0; j < sc.sensed.size() / 2; ++j) s.add(sc.sensed[j]);
  std::vector<Vec2> q;
  for (int i = 0; i < 1024; ++i) q.push_back({0.5 + 39.0 * ((i * 37) % 1024) / 1024.0, 0.5 + 39.0 * i / 1024.0});
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(s.locate(q[i++ % q.size()]));
}
BENCHMARK(BM_Locate);

}  // namespace
