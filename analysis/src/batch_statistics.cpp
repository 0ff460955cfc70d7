// Section 5.4's statistics over a batch of runs (batch_statistics.h, docs/stats.md).
#include "dcv/analysis/batch_statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <string>

namespace dcv {
namespace {

std::size_t status_slot(const std::string& status) {
  for (std::size_t s = 0; s < kBatchStatuses.size(); ++s) {
    if (status == kBatchStatuses[s]) return s;
  }
  return kBatchStatuses.size();
}

bool close(double a, double b, double relative) {
  return std::abs(a - b) <= relative * std::max(std::abs(a), std::abs(b));
}

std::string text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void check_run(const BatchRunResult& r, std::size_t at) {
  if (status_slot(r.status) == kBatchStatuses.size()) {
    throw BatchStatisticsError(at, "status",
                               "must be explored, t_max, stalled, solver_failure or failed, got '" +
                                   r.status + "'");
  }
  if (r.explored.size() != r.unemployment.size()) {
    throw BatchStatisticsError(at, "unemployment",
                               "has " + std::to_string(r.unemployment.size()) +
                                   " samples, explored " + std::to_string(r.explored.size()));
  }
  const auto finite_series = [&](const std::vector<double>& s, const char* key) {
    for (std::size_t k = 0; k < s.size(); ++k) {
      if (!std::isfinite(s[k])) {
        throw BatchStatisticsError(at, std::string(key) + "[" + std::to_string(k) + "]",
                                   "must be a finite number");
      }
    }
  };
  finite_series(r.explored, "explored");
  finite_series(r.unemployment, "unemployment");
  if (!r.explored.empty() && !(std::isfinite(r.sample_spacing) && r.sample_spacing > 0.0)) {
    throw BatchStatisticsError(at, "sample_spacing", "must be a positive number");
  }
  if (!std::isfinite(r.final_time)) {
    throw BatchStatisticsError(at, "final_time", "must be a finite number");
  }
  for (std::size_t m = 0; m < r.milestones.size(); ++m) {
    if (r.milestones[m] && !std::isfinite(*r.milestones[m])) {
      throw BatchStatisticsError(at, "milestones", "must be finite numbers or null");
    }
  }
}

/// Explored fraction and unemployment of run `r` at sample k (the convention of the header:
/// after its last sample a run keeps its final explored fraction, 1 if it ended explored, and
/// counts as employed).
double explored_at(const BatchRunResult& r, std::size_t k) {
  if (k < r.explored.size()) return r.explored[k];
  return r.status == "explored" ? 1.0 : r.explored.back();
}
double unemployment_at(const BatchRunResult& r, std::size_t k) {
  return k < r.unemployment.size() ? r.unemployment[k] : 0.0;
}

BandSeries band_of(const std::vector<BatchRunResult>& runs, const std::vector<std::size_t>& members,
                   double spacing) {
  BandSeries b;
  std::vector<const BatchRunResult*> in;
  std::size_t length = 0;
  for (const std::size_t m : members) {
    if (runs[m].explored.empty()) continue;
    in.push_back(&runs[m]);
    length = std::max(length, runs[m].explored.size());
  }
  b.runs = in.size();
  if (in.empty()) return b;
  std::vector<double> column(in.size());
  for (std::size_t k = 0; k < length; ++k) {
    const double t = static_cast<double>(k) * spacing;
    double unemployed = 0.0;
    std::size_t running = 0;
    for (std::size_t j = 0; j < in.size(); ++j) {
      column[j] = explored_at(*in[j], k);
      unemployed += unemployment_at(*in[j], k);
      if (t < in[j]->final_time) ++running;
    }
    // The mean in index order, before sorting, so that it is the same sum as summarise's.
    const double mean = std::accumulate(column.begin(), column.end(), 0.0) /
                        static_cast<double>(column.size());
    std::sort(column.begin(), column.end());
    b.t.push_back(t);
    b.worst.push_back(column.front());
    b.q25.push_back(quantile_type7(column, 0.25));
    b.median.push_back(quantile_type7(column, 0.5));
    b.q75.push_back(quantile_type7(column, 0.75));
    b.best.push_back(column.back());
    b.mean.push_back(mean);
    b.unemployment.push_back(unemployed / static_cast<double>(in.size()));
    b.running.push_back(running);
  }
  return b;
}

}  // namespace

double quantile_type7(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) throw std::invalid_argument("quantile_type7: no values");
  const double h = static_cast<double>(sorted.size() - 1) * std::clamp(p, 0.0, 1.0);
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

SampleSummary summarise(std::vector<double> values) {
  SampleSummary s;
  s.n = values.size();
  if (values.empty()) return s;
  const double n = static_cast<double>(values.size());
  const double mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  s.mean = mean;
  if (values.size() >= 2) {
    // Two passes: Σ (x − x̄)² / (n − 1), the sample variance.
    double squares = 0.0;
    for (const double v : values) squares += (v - mean) * (v - mean);
    s.stddev = std::sqrt(squares / (n - 1.0));
  }
  std::sort(values.begin(), values.end());
  s.min = values.front();
  s.median = quantile_type7(values, 0.5);
  s.max = values.back();
  return s;
}

std::vector<GroupStatistics> batch_statistics(const std::vector<BatchRunResult>& runs) {
  for (std::size_t i = 0; i < runs.size(); ++i) check_run(runs[i], i);

  // Batches in the order of first appearance; (batch, index) unique.
  std::vector<std::string> batches;
  std::map<std::pair<std::string, std::size_t>, std::size_t> seen;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (std::find(batches.begin(), batches.end(), runs[i].batch) == batches.end()) {
      batches.push_back(runs[i].batch);
    }
    const auto [it, fresh] = seen.emplace(std::make_pair(runs[i].batch, runs[i].index), i);
    if (!fresh) {
      throw BatchStatisticsError(i, "index",
                                 "run " + std::to_string(runs[i].index) + " of batch " +
                                     runs[i].batch + " appears twice",
                                 it->second);
    }
  }

  std::vector<GroupStatistics> out;
  for (const std::string& batch : batches) {
    // The batch's runs by index; a group starts at its smallest index.
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (runs[i].batch == batch) order.push_back(i);
    }
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return runs[a].index < runs[b].index; });
    std::vector<GroupStatistics> groups;
    for (const std::size_t i : order) {
      auto g = std::find_if(groups.begin(), groups.end(),
                            [&](const GroupStatistics& x) { return x.params == runs[i].params; });
      if (g == groups.end()) {
        GroupStatistics fresh;
        fresh.batch = batch;
        fresh.params = runs[i].params;
        groups.push_back(std::move(fresh));
        g = groups.end() - 1;
      }
      g->members.push_back(i);
    }
    for (GroupStatistics& g : groups) {
      g.runs = g.members.size();
      std::array<std::vector<double>, kMilestoneFractions.size()> times;
      std::vector<double> finals;
      std::optional<std::size_t> spacing_from, bound_from;
      for (const std::size_t i : g.members) {
        const BatchRunResult& r = runs[i];
        ++g.status_counts[status_slot(r.status)];
        for (std::size_t m = 0; m < times.size(); ++m) {
          if (r.milestones[m]) times[m].push_back(*r.milestones[m]);
        }
        if (r.status != "failed") finals.push_back(r.final_time);
        g.wall_seconds_total += r.wall_seconds;
        g.wall_seconds_max = std::max(g.wall_seconds_max, r.wall_seconds);
        if (!r.explored.empty()) {
          if (!spacing_from) {
            spacing_from = i;
            g.sample_spacing = r.sample_spacing;
          } else if (!close(r.sample_spacing, g.sample_spacing, 1e-12)) {
            throw BatchStatisticsError(i, "sample_spacing",
                                       "is " + text(r.sample_spacing) + ", the group's " +
                                           text(g.sample_spacing),
                                       spacing_from);
          }
        }
        // The bound (5.5) depends only on the map, N, r and v: one value per group.
        if (std::isfinite(r.time_optimal) && r.time_optimal > 0.0) {
          if (!bound_from) {
            bound_from = i;
            g.time_optimal = r.time_optimal;
          } else if (!close(r.time_optimal, *g.time_optimal, 1e-9)) {
            throw BatchStatisticsError(i, "time_optimal",
                                       "is " + text(r.time_optimal) + ", the group's " +
                                           text(*g.time_optimal),
                                       bound_from);
          }
        }
      }
      for (std::size_t m = 0; m < times.size(); ++m) g.milestones[m] = summarise(times[m]);
      g.final_time = summarise(finals);
      g.band = band_of(runs, g.members, g.sample_spacing);
      for (std::size_t k = 0; k < g.band.unemployment.size(); ++k) {
        if (!g.unemployment_peak || g.band.unemployment[k] > g.unemployment_peak->second) {
          g.unemployment_peak = std::make_pair(g.band.t[k], g.band.unemployment[k]);
        }
      }
    }
    for (GroupStatistics& g : groups) out.push_back(std::move(g));
  }
  return out;
}

}  // namespace dcv
