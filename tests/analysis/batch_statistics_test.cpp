// Section 5.4's statistics (batch_statistics.h) against a small batch computed by hand.
#include "dcv/analysis/batch_statistics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace dcv {
namespace {

constexpr double kTol = 1e-12;
constexpr double kThird = 1.0 / 3.0;

BatchRunResult make_run(std::size_t index, const std::string& strategy, const std::string& status,
                        std::array<std::optional<double>, 4> milestones, double final_time,
                        std::vector<double> explored, std::vector<double> unemployment,
                        double wall, double time_optimal = 2.5) {
  BatchRunResult r;
  r.batch = "00000000000000aa";
  r.index = index;
  r.replicate = index / 2;
  r.seed = 100 + index;
  r.params = {{"strategy", "\"" + strategy + "\""}};
  r.status = status;
  r.milestones = milestones;
  r.final_time = final_time;
  r.wall_seconds = wall;
  r.time_optimal = time_optimal;
  r.sample_spacing = 1.0;
  r.explored = std::move(explored);
  r.unemployment = std::move(unemployment);
  return r;
}

/// Group A ("mindist", indices 0, 2, 4, 6) and group B ("centroidal", indices 1, 3), Δ = 1.
/// The file order is shuffled on purpose: B's index 3 comes first, A's runs out of order.
std::vector<BatchRunResult> hand_batch() {
  std::vector<BatchRunResult> v;
  // B, index 3: failed before its first sample (no series, no bound).
  v.push_back(make_run(3, "centroidal", "failed", {}, 0.0, {}, {}, 0.25, 0.0));
  // A, index 4: t_max, reached nothing.
  v.push_back(make_run(4, "mindist", "t_max", {}, 2.0, {0.3, 0.4, 0.5}, {0, kThird, kThird}, 1.0));
  // A, index 0: explored at t = 3.
  v.push_back(make_run(0, "mindist", "explored", {1.9, 2.0, 2.6, 3.0}, 3.0, {0.2, 0.6, 0.95, 1.0},
                       {0, kThird, kThird, 0}, 1.5));
  // B, index 1: explored at t = 1.
  v.push_back(make_run(1, "centroidal", "explored", {0.8, 0.9, 0.95, 1.0}, 1.0, {0.5, 1.0}, {0, 0},
                       0.5));
  // A, index 6: stalled at 92 %.
  v.push_back(make_run(6, "mindist", "stalled", {1.6, std::nullopt, std::nullopt, std::nullopt},
                       3.0, {0.4, 0.7, 0.92, 0.92}, {0, kThird, 2 * kThird, 2 * kThird}, 2.0));
  // A, index 2: explored at t = 4.
  v.push_back(make_run(2, "mindist", "explored", {2.0, 2.7, 2.9, 4.0}, 4.0,
                       {0.1, 0.5, 0.9, 0.99, 1.0}, {0, 0, 2 * kThird, kThird, 0}, 2.5));
  return v;
}

TEST(BatchStatistics, QuantileType7InterpolatesBetweenOrderStatistics) {
  // h = (n − 1)p: [1, 2, 3, 4] at p = 0.25 → h = 0.75 → 1 + 0.75·(2 − 1) = 1.75.
  const std::vector<double> x{1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(quantile_type7(x, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile_type7(x, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile_type7(x, 0.75), 3.25);
  EXPECT_DOUBLE_EQ(quantile_type7(x, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile_type7(x, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(quantile_type7({7.0}, 0.3), 7.0);
  // [0, 10, 20, 30, 40] at p = 0.3: h = 1.2 → 10 + 0.2·10 = 12.
  EXPECT_DOUBLE_EQ(quantile_type7({0, 10, 20, 30, 40}, 0.3), 12.0);
  EXPECT_THROW(quantile_type7({}, 0.5), std::invalid_argument);
}

TEST(BatchStatistics, SummaryUsesTheSampleStandardDeviation) {
  // 1.9, 2.0, 1.6: mean 5.5/3; deviations (0.2/3, 0.5/3, −0.7/3), squares sum 0.78/9;
  // sample variance (n − 1 = 2) 0.78/18 = 0.04333…, σ = 0.208167; population σ would be 0.16997.
  const SampleSummary s = summarise({1.9, 2.0, 1.6});
  EXPECT_EQ(s.n, 3u);
  EXPECT_NEAR(*s.mean, 5.5 / 3.0, kTol);
  EXPECT_NEAR(*s.stddev, std::sqrt(0.78 / 18.0), kTol);
  EXPECT_NEAR(*s.stddev, 0.2081666, 1e-6);
  EXPECT_DOUBLE_EQ(*s.min, 1.6);
  EXPECT_DOUBLE_EQ(*s.median, 1.9);
  EXPECT_DOUBLE_EQ(*s.max, 2.0);
  const SampleSummary one = summarise({4.0});
  EXPECT_EQ(one.n, 1u);
  EXPECT_DOUBLE_EQ(*one.mean, 4.0);
  EXPECT_FALSE(one.stddev.has_value());  // σ of one run is undefined, not 0
  const SampleSummary none = summarise({});
  EXPECT_EQ(none.n, 0u);
  EXPECT_FALSE(none.mean.has_value());
  EXPECT_FALSE(none.median.has_value());
}

TEST(BatchStatistics, GroupsOrderedByBatchIndexWithTheirCountsAndMilestones) {
  const std::vector<GroupStatistics> groups = batch_statistics(hand_batch());
  ASSERT_EQ(groups.size(), 2u);
  // A holds index 0: it comes first although B's run is the file's first line.
  const GroupStatistics& a = groups[0];
  const GroupStatistics& b = groups[1];
  ASSERT_EQ(a.params.size(), 1u);
  EXPECT_EQ(a.params[0].second, "\"mindist\"");
  EXPECT_EQ(b.params[0].second, "\"centroidal\"");
  EXPECT_EQ(a.runs, 4u);
  EXPECT_EQ(b.runs, 2u);
  // Members in index order: indices 0, 2, 4, 6 are input positions 2, 5, 1, 4.
  EXPECT_EQ(a.members, (std::vector<std::size_t>{2, 5, 1, 4}));
  // explored, t_max, stalled, solver_failure, failed
  EXPECT_EQ(a.status_counts, (std::array<std::size_t, 5>{2, 1, 1, 0, 0}));
  EXPECT_EQ(b.status_counts, (std::array<std::size_t, 5>{1, 0, 0, 0, 1}));

  // 90 %: runs 0, 2, 6 reached it at 1.9, 2.0, 1.6 (n = 3): mean 1.8333, σ = 0.208167.
  EXPECT_EQ(a.milestones[0].n, 3u);
  EXPECT_NEAR(*a.milestones[0].mean, 5.5 / 3.0, kTol);
  EXPECT_NEAR(*a.milestones[0].stddev, std::sqrt(0.78 / 18.0), kTol);
  // 95 %: 2.0 and 2.7: mean 2.35, σ = |2.7 − 2.0|/√2 = 0.494975.
  EXPECT_EQ(a.milestones[1].n, 2u);
  EXPECT_NEAR(*a.milestones[1].mean, 2.35, kTol);
  EXPECT_NEAR(*a.milestones[1].stddev, 0.7 / std::sqrt(2.0), kTol);
  // 98 %: 2.6 and 2.9: mean 2.75, σ = 0.3/√2 = 0.212132.
  EXPECT_NEAR(*a.milestones[2].mean, 2.75, kTol);
  EXPECT_NEAR(*a.milestones[2].stddev, 0.3 / std::sqrt(2.0), kTol);
  // 100 %: 3.0 and 4.0: mean 3.5, σ = 1/√2 = 0.707107; min 3, median 3.5, max 4.
  EXPECT_EQ(a.milestones[3].n, 2u);
  EXPECT_NEAR(*a.milestones[3].mean, 3.5, kTol);
  EXPECT_NEAR(*a.milestones[3].stddev, 1.0 / std::sqrt(2.0), kTol);
  EXPECT_DOUBLE_EQ(*a.milestones[3].min, 3.0);
  EXPECT_DOUBLE_EQ(*a.milestones[3].median, 3.5);
  EXPECT_DOUBLE_EQ(*a.milestones[3].max, 4.0);
  // B: one run reached each milestone: σ undefined.
  EXPECT_EQ(b.milestones[0].n, 1u);
  EXPECT_DOUBLE_EQ(*b.milestones[0].mean, 0.8);
  EXPECT_FALSE(b.milestones[0].stddev.has_value());

  // Final times 3, 4, 2, 3: mean 3, σ = √((0 + 1 + 1 + 0)/3) = 0.816497, median 3.
  EXPECT_EQ(a.final_time.n, 4u);
  EXPECT_NEAR(*a.final_time.mean, 3.0, kTol);
  EXPECT_NEAR(*a.final_time.stddev, std::sqrt(2.0 / 3.0), kTol);
  EXPECT_DOUBLE_EQ(*a.final_time.median, 3.0);
  EXPECT_EQ(b.final_time.n, 1u);  // the failed run has no final time

  EXPECT_DOUBLE_EQ(*a.time_optimal, 2.5);
  EXPECT_DOUBLE_EQ(*b.time_optimal, 2.5);  // the failed run's 0 is not a bound
  EXPECT_DOUBLE_EQ(a.wall_seconds_total, 7.0);
  EXPECT_DOUBLE_EQ(a.wall_seconds_max, 2.5);
  EXPECT_DOUBLE_EQ(b.wall_seconds_total, 0.75);
}

TEST(BatchStatistics, BandHoldsFinishedRunsAtTheirFinalValueAndCountsThemEmployed) {
  const std::vector<GroupStatistics> groups = batch_statistics(hand_batch());
  const BandSeries& band = groups[0].band;
  // Explored fraction per sample k (after a run's last sample: 1 if explored, else its last):
  //   run 0 (explored, 4 samples): 0.2 0.6 0.95 1.0  1.0
  //   run 2 (explored, 5 samples): 0.1 0.5 0.9  0.99 1.0
  //   run 4 (t_max,    3 samples): 0.3 0.4 0.5  0.5  0.5
  //   run 6 (stalled,  4 samples): 0.4 0.7 0.92 0.92 0.92
  // Sorted per k, type 7 with n = 4: q25 at h = 0.75, median at 1.5, q75 at 2.25.
  //   k = 0: 0.1 0.2 0.3 0.4    → q25 0.175, median 0.25, q75 0.325, mean 0.25
  //   k = 1: 0.4 0.5 0.6 0.7    → q25 0.475, median 0.55, q75 0.625, mean 0.55
  //   k = 2: 0.5 0.9 0.92 0.95  → q25 0.8,   median 0.91, q75 0.9275, mean 0.8175
  //   k = 3: 0.5 0.92 0.99 1.0  → q25 0.815, median 0.955, q75 0.9925, mean 0.8525
  //   k = 4: 0.5 0.92 1.0 1.0   → q25 0.815, median 0.96, q75 1.0,   mean 0.855
  EXPECT_EQ(band.runs, 4u);
  ASSERT_EQ(band.t.size(), 5u);
  const std::vector<double> t{0, 1, 2, 3, 4};
  const std::vector<double> worst{0.1, 0.4, 0.5, 0.5, 0.5};
  const std::vector<double> q25{0.175, 0.475, 0.8, 0.815, 0.815};
  const std::vector<double> median{0.25, 0.55, 0.91, 0.955, 0.96};
  const std::vector<double> q75{0.325, 0.625, 0.9275, 0.9925, 1.0};
  const std::vector<double> best{0.4, 0.7, 0.95, 1.0, 1.0};
  const std::vector<double> mean{0.25, 0.55, 0.8175, 0.8525, 0.855};
  // Unemployment per k (0 after a run's last sample):
  //   run 0: 0 1/3 1/3 0   0
  //   run 2: 0 0   2/3 1/3 0
  //   run 4: 0 1/3 1/3 0   0
  //   run 6: 0 1/3 2/3 2/3 0
  //   mean:  0 1/4 1/2 1/4 0
  const std::vector<double> unemployment{0, 0.25, 0.5, 0.25, 0};
  // Still running (t_k < final time 3, 4, 2, 3): 4 4 3 1 0.
  const std::vector<std::size_t> running{4, 4, 3, 1, 0};
  for (std::size_t k = 0; k < 5; ++k) {
    SCOPED_TRACE("k = " + std::to_string(k));
    EXPECT_NEAR(band.t[k], t[k], kTol);
    EXPECT_NEAR(band.worst[k], worst[k], kTol);
    EXPECT_NEAR(band.q25[k], q25[k], kTol);
    EXPECT_NEAR(band.median[k], median[k], kTol);
    EXPECT_NEAR(band.q75[k], q75[k], kTol);
    EXPECT_NEAR(band.best[k], best[k], kTol);
    EXPECT_NEAR(band.mean[k], mean[k], kTol);
    EXPECT_NEAR(band.unemployment[k], unemployment[k], kTol);
    EXPECT_EQ(band.running[k], running[k]);
  }
  ASSERT_TRUE(groups[0].unemployment_peak.has_value());
  EXPECT_DOUBLE_EQ(groups[0].unemployment_peak->first, 2.0);
  EXPECT_NEAR(groups[0].unemployment_peak->second, 0.5, kTol);

  // B: the failed run has no samples and stays out of the band.
  const BandSeries& b = groups[1].band;
  EXPECT_EQ(b.runs, 1u);
  EXPECT_EQ(b.median, (std::vector<double>{0.5, 1.0}));
}

TEST(BatchStatistics, LineOrderDoesNotChangeTheResult) {
  std::vector<BatchRunResult> sorted = hand_batch();
  std::sort(sorted.begin(), sorted.end(),
            [](const BatchRunResult& x, const BatchRunResult& y) { return x.index < y.index; });
  const auto g1 = batch_statistics(hand_batch());
  const auto g2 = batch_statistics(sorted);
  ASSERT_EQ(g1.size(), g2.size());
  for (std::size_t k = 0; k < g1.size(); ++k) {
    EXPECT_EQ(g1[k].params, g2[k].params);
    EXPECT_EQ(*g1[k].milestones[0].mean, *g2[k].milestones[0].mean);  // bitwise: same sums
    EXPECT_EQ(g1[k].band.mean, g2[k].band.mean);
    EXPECT_EQ(g1[k].band.median, g2[k].band.median);
    EXPECT_EQ(g1[k].band.unemployment, g2[k].band.unemployment);
  }
}

TEST(BatchStatistics, BatchesAreGroupedApart) {
  std::vector<BatchRunResult> v = hand_batch();
  BatchRunResult other = v[2];  // same params as group A, another batch
  other.batch = "00000000000000bb";
  v.push_back(other);
  const auto groups = batch_statistics(v);
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[2].batch, "00000000000000bb");
  EXPECT_EQ(groups[2].runs, 1u);
  EXPECT_EQ(groups[0].runs, 4u);
}

TEST(BatchStatistics, InconsistentRunsNameTheRunAndTheKey) {
  const auto expect_error = [](std::vector<BatchRunResult> v, std::size_t run, const char* key,
                               std::optional<std::size_t> related) {
    try {
      batch_statistics(v);
      ADD_FAILURE() << "no error for " << key;
    } catch (const BatchStatisticsError& e) {
      EXPECT_EQ(e.run(), run) << e.what();
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_EQ(e.related(), related) << e.what();
    }
  };
  std::vector<BatchRunResult> v = hand_batch();
  v[4].status = "exploded";
  expect_error(v, 4, "status", std::nullopt);
  v = hand_batch();
  v[5].index = 0;  // index 0 again (position 2 holds it)
  expect_error(v, 5, "index", 2);
  v = hand_batch();
  v[5].sample_spacing = 0.5;  // group A's first member by index is position 2
  expect_error(v, 5, "sample_spacing", 2);
  v = hand_batch();
  v[1].time_optimal = 3.0;
  expect_error(v, 1, "time_optimal", 2);
  v = hand_batch();
  v[1].unemployment.pop_back();
  expect_error(v, 1, "unemployment", std::nullopt);
  v = hand_batch();
  v[1].explored[1] = std::nan("");
  expect_error(v, 1, "explored[1]", std::nullopt);
}

}  // namespace
}  // namespace dcv
