// Centroid of one robot's star domain (docs/integration.md): constant density (closed form)
// and a Gaussian frontier-like density whose evaluation computes the distance to 40 segments,
// on a disk of radius r̄ = 1 and on a clipped domain (wall, ε-disk, geodesic bisector).
// Reported: time per centroid, density evaluations per centroid, time per evaluation.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "dcv/engine/domains/density.h"
#include "dcv/engine/domains/quadrature.h"
#include "dcv/engine/domains/star_domain_ops.h"

namespace dcv {
namespace {

/// Frontier stand-in: 40 segments on a ring of radius ~1.3 around the origin.
std::vector<LineSegment> synthetic_frontier() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.1, 0.1);
  std::vector<LineSegment> segs;
  for (int k = 0; k < 40; ++k) {
    const double a = 2 * std::numbers::pi * k / 40, b = 2 * std::numbers::pi * (k + 0.6) / 40;
    const double r1 = 1.3 + jitter(rng), r2 = 1.3 + jitter(rng);
    segs.push_back({{r1 * std::cos(a), r1 * std::sin(a)}, {r2 * std::cos(b), r2 * std::sin(b)}});
  }
  return segs;
}

double distance_to_segments(const std::vector<LineSegment>& segs, Vec2 q) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& s : segs) {
    const Vec2 d = s.b - s.a;
    const double t = std::clamp(dot(q - s.a, d) / dot(d, d), 0.0, 1.0);
    best = std::min(best, distance(q, s.a + t * d));
  }
  return best;
}

StarDomain clipped_domain() {
  StarDomain d = make_disk({0.1, -0.2}, 1.0);
  d = clip(d, RadialBound::line({0.7, 0}, {1, 0}));
  d = clip(d, RadialBound::disk_entry({-0.3, 0.9}, 0.25));
  d = clip(d, RadialBound::geodesic_bisector({-1.1, -0.9}, 0.3));
  return d;
}

const std::vector<LineSegment>& frontier() {
  static const std::vector<LineSegment> segs = synthetic_frontier();
  return segs;
}

FrontierDensity frontier_density() {
  return FrontierDensity([](Vec2 q) { return distance_to_segments(frontier(), q); },
                         [](Vec2) { return true; }, 0.5);
}

/// state.range(0) = k: relative tolerance 10^-k.
void run_centroid(benchmark::State& state, const StarDomain& d, const Density& phi) {
  const QuadratureTolerance tol{1e-14, std::pow(10.0, -static_cast<double>(state.range(0))),
                                1000000};
  int evaluations = 0;
  for (auto _ : state) {
    const WeightedMoments m = weighted_moments(d, phi, tol);
    benchmark::DoNotOptimize(m.centroid());
    evaluations = m.evaluations;
  }
  state.counters["evals_per_centroid"] = evaluations;
  state.counters["sectors"] = static_cast<double>(d.sectors.size());
}

void BM_CentroidConstantDisk(benchmark::State& state) {
  run_centroid(state, make_disk({0.1, -0.2}, 1.0), ConstantDensity(1.0));
}
void BM_CentroidConstantClipped(benchmark::State& state) {
  run_centroid(state, clipped_domain(), ConstantDensity(1.0));
}
void BM_CentroidFrontierDisk(benchmark::State& state) {
  run_centroid(state, make_disk({0.1, -0.2}, 1.0), frontier_density());
}
void BM_CentroidFrontierClipped(benchmark::State& state) {
  run_centroid(state, clipped_domain(), frontier_density());
}
void BM_CentroidGaussianMixtureClipped(benchmark::State& state) {
  run_centroid(state, clipped_domain(),
               GaussianMixtureDensity({{{1, 3}, 0.5, 1.0}, {{0.5, 0.2}, 0.4, 1.0}}));
}
void BM_FrontierDensityEvaluation(benchmark::State& state) {
  const FrontierDensity phi = frontier_density();
  double x = 0.0;
  for (auto _ : state) {
    x += 1e-7;
    benchmark::DoNotOptimize(phi.value({x, 0.3}));
  }
}
void BM_ClipDiskThreeBounds(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(clipped_domain());
}

BENCHMARK(BM_CentroidConstantDisk)->Arg(6);
BENCHMARK(BM_CentroidConstantClipped)->Arg(6);
BENCHMARK(BM_CentroidFrontierDisk)->Arg(3)->Arg(4)->Arg(6)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CentroidFrontierClipped)->Arg(3)->Arg(4)->Arg(6)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CentroidGaussianMixtureClipped)->Arg(4)->Arg(6)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FrontierDensityEvaluation);
BENCHMARK(BM_ClipDiskThreeBounds);

}  // namespace
}  // namespace dcv
