// ArcRuns: the nearest chord found by angle is the exact minimum over every candidate.
#include "dcv/engine/geodesic/arc_runs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace dcv {
namespace {

/// Rounds to a lattice of 2⁻²⁰ m, as the explored set's integer lattice rounds its vertices.
Vec2 on_lattice(Vec2 p) {
  constexpr double kUnit = 1.0 / (1 << 20);
  return {std::round(p.x / kUnit) * kUnit, std::round(p.y / kUnit) * kUnit};
}

/// Chords of the circle (c, r) from angle a0 to a1 (a1 < a0: clockwise), `n` of them.
void add_arc(std::vector<Segment2>& out, Vec2 c, double r, double a0, double a1, int n) {
  Vec2 prev = on_lattice(c + r * Vec2{std::cos(a0), std::sin(a0)});
  for (int k = 1; k <= n; ++k) {
    const double a = a0 + (a1 - a0) * k / n;
    const Vec2 p = on_lattice(c + r * Vec2{std::cos(a), std::sin(a)});
    out.push_back({prev, p});
    prev = p;
  }
}

struct Scene {
  std::vector<Segment2> segments;
  std::vector<int> candidates;
  std::vector<double> lower;
};

/// Every segment a candidate, bounds taken about `center` as SegmentDistanceField::near does.
Scene candidates_about(std::vector<Segment2> segments, Vec2 center) {
  Scene s{std::move(segments), {}, {}};
  for (int k = 0; k < static_cast<int>(s.segments.size()); ++k) {
    s.candidates.push_back(k);
    s.lower.push_back(distance(center, nearest_on_segment(center, s.segments[k].a, s.segments[k].b)) -
                      1e-6);
  }
  return s;
}

double brute_force(const std::vector<Segment2>& segments, Vec2 q) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment2& s : segments) {
    const Vec2 y = nearest_on_segment(q, s.a, s.b);
    best = std::min(best, dot(q - y, q - y));
  }
  return best;
}

/// The frontier after two sensings: two overlapping sensing circles' outer arcs, a shadow
/// edge, a zig-zag and an isolated point.
std::vector<Segment2> two_sensings() {
  std::vector<Segment2> s;
  add_arc(s, {0.0, 0.0}, 2.0, 0.3, 5.9, 180);           // counter-clockwise, nearly closed
  add_arc(s, {1.0, 0.5}, 2.0, 1.2, -1.1, 70);           // clockwise
  s.push_back({{3.5, -1.0}, {4.5, 1.5}});               // a straight shadow edge
  for (int k = 0; k < 12; ++k) {
    s.push_back({{-3.0 + 0.1 * k, -2.5 + 0.05 * (k % 2)}, {-2.9 + 0.1 * k, -2.5 + 0.05 * ((k + 1) % 2)}});
  }
  s.push_back({{0.2, 2.6}, {0.2, 2.6}});                // a point
  // Straight chains split into pieces: a slanted one (on the lattice) and an axis-parallel
  // one (exactly collinear).
  for (int k = 0; k < 20; ++k) {
    s.push_back({on_lattice({-3.0 + 0.07 * k, 2.0 + 0.03 * k}), on_lattice({-2.93 + 0.07 * k, 2.03 + 0.03 * k})});
  }
  for (int k = 0; k < 16; ++k) s.push_back({{2.5, -3.0 + 0.125 * k}, {2.5, -2.875 + 0.125 * k}});
  return s;
}

TEST(ArcRuns, GroupsTheChordsOfSensingCircles) {
  const Scene s = candidates_about(two_sensings(), {0.3, 0.1});
  const ArcRuns runs(s.segments, s.candidates, s.lower);
  // The near-closed circle needs at least two runs (each below π), the second arc one,
  // each straight chain one.
  EXPECT_GE(runs.run_count(), 5u);
  // Nearly all of the 250 arc chords and the 36 straight pieces are in runs; the shadow
  // edge, zig-zag and point are not.
  EXPECT_GE(runs.chords_in_runs(), 276u);
  EXPECT_LE(runs.chords_in_runs(), 286u);
}

TEST(ArcRuns, NearestIsTheExactMinimumOverAllCandidates) {
  const Vec2 center{0.3, 0.1};
  const Scene s = candidates_about(two_sensings(), center);
  const ArcRuns runs(s.segments, s.candidates, s.lower);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.5, 3.5);
  int checked = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec2 q{u(rng), u(rng)};
    const ArcRuns::Nearest n = runs.nearest(q, distance(q, center));
    ASSERT_EQ(n.squared, brute_force(s.segments, q)) << "q = (" << q.x << ", " << q.y << ")";
    ASSERT_GE(n.segment, 0);
    const Vec2 y = nearest_on_segment(q, s.segments[n.segment].a, s.segments[n.segment].b);
    ASSERT_EQ(dot(q - y, q - y), n.squared);
    ASSERT_EQ(y, n.point);
    ++checked;
  }
  EXPECT_EQ(checked, 20000);
}

TEST(ArcRuns, WithinListsExactlyTheCandidatesCloserThanTheLimit) {
  const Vec2 center{0.3, 0.1};
  const Scene s = candidates_about(two_sensings(), center);
  const ArcRuns runs(s.segments, s.candidates, s.lower);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3.5, 3.5), l(0.0, 2.0);
  std::vector<ArcRuns::Nearest> found;
  for (int k = 0; k < 3000; ++k) {
    const Vec2 q{u(rng), u(rng)};
    const double limit = std::sqrt(brute_force(s.segments, q)) + l(rng);
    runs.within(q, distance(q, center), limit, found);
    std::vector<int> expected, got;
    for (int j = 0; j < static_cast<int>(s.segments.size()); ++j) {
      const Vec2 y = nearest_on_segment(q, s.segments[j].a, s.segments[j].b);
      if (dot(q - y, q - y) < limit * limit) expected.push_back(j);
    }
    for (const ArcRuns::Nearest& n : found) got.push_back(n.segment);
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got, expected) << "q = (" << q.x << ", " << q.y << "), limit " << limit;
  }
}

TEST(ArcRuns, QueriesAtTheCentresAndOnTheCircles) {
  const Vec2 center{0.3, 0.1};
  const Scene s = candidates_about(two_sensings(), center);
  const ArcRuns runs(s.segments, s.candidates, s.lower);
  // The circle centres (every chord about equally far), chord vertices and antipodes.
  std::vector<Vec2> queries{{0.0, 0.0}, {1.0, 0.5}, center};
  for (std::size_t k = 0; k < s.segments.size(); k += 7) {
    queries.push_back(s.segments[k].a);
    queries.push_back(Vec2{} - s.segments[k].a);
    queries.push_back(0.5 * (s.segments[k].a + s.segments[k].b));
  }
  for (const Vec2 q : queries) {
    EXPECT_EQ(runs.nearest(q, distance(q, center)).squared, brute_force(s.segments, q))
        << "q = (" << q.x << ", " << q.y << ")";
  }
}

TEST(ArcRuns, OnlyPolylinesFormRuns) {
  // The chords of one circle listed out of order are not a chain: no run, the same answers.
  std::vector<Segment2> arc;
  add_arc(arc, {0.0, 0.0}, 2.0, 0.0, 2.0, 40);
  std::vector<Segment2> shuffled;
  for (int k = 0; k < 40; k += 2) shuffled.push_back(arc[k]);
  for (int k = 1; k < 40; k += 2) shuffled.push_back(arc[k]);
  const Scene s = candidates_about(shuffled, {0.0, 0.0});
  const ArcRuns runs(s.segments, s.candidates, s.lower);
  EXPECT_EQ(runs.run_count(), 0u);
  for (const Vec2 q : {Vec2{0.5, 0.5}, Vec2{-1.0, 3.0}, Vec2{2.5, 0.1}}) {
    EXPECT_EQ(runs.nearest(q, norm(q)).squared, brute_force(shuffled, q));
  }
}

TEST(ArcRuns, EmptyHasNoNearest) {
  const std::vector<Segment2> none;
  const ArcRuns runs(none, {}, {});
  EXPECT_EQ(runs.nearest({0.0, 0.0}, 0.0).segment, -1);
  EXPECT_TRUE(std::isinf(runs.nearest({0.0, 0.0}, 0.0).squared));
}

}  // namespace
}  // namespace dcv
