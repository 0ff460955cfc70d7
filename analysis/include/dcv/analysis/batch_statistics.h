#pragma once
/// \file
/// The statistics of section 5.4 over a batch of runs (docs/stats.md): per group of runs
/// with the same varied parameters, the mean ± σ of the times to 90/95/98/100 % (Tables
/// 5.1/5.2), the status counts, and per sample time the median, the 25–75 % band, the best
/// and worst case of the explored fraction and the mean unemployment (Figures 5.3/5.5), with
/// the time-optimal bound (5.4)/(5.5) as reference.
///
/// Conventions (the same in docs/stats.md):
///  - A group is one batch id and one `params` list; runs within a group are taken in the
///    order of their batch index, groups in the order of their smallest index within a batch,
///    batches in the order they first appear. The result therefore does not depend on the
///    order in which parallel workers wrote the lines.
///  - σ is the sample standard deviation (divisor n − 1): the tables estimate the spread of
///    the distribution of the times from n runs; it is undefined (empty) for n = 1.
///  - Quantiles are Hyndman–Fan type 7 (linear interpolation between order statistics,
///    h = (n − 1)p; R's and NumPy's default): q25, median, q75 of the explored fraction.
///  - Runs end at different times. Sample k of a run with L samples is its recorded value for
///    k < L; from k = L on, the explored fraction stays at its final value — 1 for a run that
///    ended `explored` (its last value is ≥ the target fraction) — and the unemployment is 0
///    (§5.4: robots of a finished run "are open for new tasks"). A run without samples (a
///    run that failed before its first sample) is left out of the band.

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dcv/analysis/batch_run.h"

namespace dcv {

/// The run statuses a results line may carry, in the order they are reported.
inline constexpr std::array<const char*, 5> kBatchStatuses{"explored", "t_max", "stalled",
                                                           "solver_failure", "failed"};

/// Summary of one sample of times (a milestone's, or the final times): the runs that have a
/// value only.
struct SampleSummary {
  std::size_t n = 0;              ///< how many runs have a value
  std::optional<double> mean;     ///< empty if n = 0
  std::optional<double> stddev;   ///< sample σ (n − 1); empty if n < 2
  std::optional<double> min;
  std::optional<double> median;   ///< type 7
  std::optional<double> max;
};

/// Per sample time t_k = k·Δ the distribution of the explored fraction over the group's runs
/// (the box plot of Fig. 5.3/5.5) and the mean unemployment (the curve of §5.4).
struct BandSeries {
  std::size_t runs = 0;              ///< runs with samples (those in the band)
  std::vector<double> t;             ///< k·Δ
  std::vector<double> median;
  std::vector<double> q25;
  std::vector<double> q75;
  std::vector<double> best;          ///< max over runs
  std::vector<double> worst;         ///< min over runs
  std::vector<double> mean;          ///< mean explored fraction
  std::vector<double> unemployment;  ///< mean unemployment (0 for runs that have ended)
  std::vector<std::size_t> running;  ///< runs with t_k < final_time
};

struct GroupStatistics {
  std::string batch;
  std::vector<std::pair<std::string, std::string>> params;  ///< as in BatchRunResult
  std::size_t runs = 0;
  /// Counts per kBatchStatuses entry.
  std::array<std::size_t, kBatchStatuses.size()> status_counts{};
  /// Per kMilestoneFractions entry: the runs that reached it (Tables 5.1/5.2).
  std::array<SampleSummary, kMilestoneFractions.size()> milestones{};
  SampleSummary final_time;          ///< over the runs that did not fail
  /// The time-optimal bound (5.5) |Q|/(N·2·r·v) of the group's runs (the runs that report a
  /// positive one; they must agree), empty if none does.
  std::optional<double> time_optimal;
  double sample_spacing = 1.0;       ///< Δ (the runs with samples must agree)
  double wall_seconds_total = 0.0;
  double wall_seconds_max = 0.0;
  BandSeries band;
  /// The peak of the mean unemployment and its first time (§5.4's discussion), empty if the
  /// band is empty.
  std::optional<std::pair<double, double>> unemployment_peak;  ///< (t, value)
  /// Positions in the input vector of the group's runs, in index order.
  std::vector<std::size_t> members;
};

/// A run that cannot enter the statistics: an unknown status, a sample spacing or bound that
/// disagrees with its group's, non-finite samples, a repeated (batch, index).
class BatchStatisticsError : public std::invalid_argument {
 public:
  BatchStatisticsError(std::size_t run, std::string key, const std::string& fault,
                       std::optional<std::size_t> related = std::nullopt)
      : std::invalid_argument(fault), run_(run), key_(std::move(key)), related_(related) {}
  std::size_t run() const { return run_; }           ///< position in the input vector
  const std::string& key() const { return key_; }    ///< the field at fault
  /// The run it disagrees with (the group's first, or the earlier duplicate), if any.
  std::optional<std::size_t> related() const { return related_; }

 private:
  std::size_t run_;
  std::string key_;
  std::optional<std::size_t> related_;
};

/// Linear-interpolation quantile (Hyndman–Fan type 7) of sorted values, 0 ≤ p ≤ 1:
/// h = (n − 1)p, x_⌊h⌋ + (h − ⌊h⌋)(x_⌊h⌋+1 − x_⌊h⌋). \pre !sorted.empty()
double quantile_type7(const std::vector<double>& sorted, double p);

/// n, mean, sample σ (n − 1), min, median, max of the values (any order).
SampleSummary summarise(std::vector<double> values);

/// The groups' statistics (conventions above). \throws BatchStatisticsError naming the run.
std::vector<GroupStatistics> batch_statistics(const std::vector<BatchRunResult>& runs);

}  // namespace dcv
