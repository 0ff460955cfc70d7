#pragma once
/// \file
/// A batch file (docs/batch.md): a base run config, what varies (a cartesian product
/// `vary` or an explicit `list`), the runs per combination, the batch seed and what each run
/// keeps. Parsed and every combination's config validated before anything runs.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "dcv/integrators/run_config.h"

namespace dcv::cli {

enum class BatchKeep { kSummary, kTrace };

struct BatchCombination {
  /// What this combination sets, (config key, value as compact JSON), keys sorted.
  std::vector<std::pair<std::string, std::string>> params;
  RunConfig config;  ///< base + params, validated
};

struct BatchSpec {
  std::string id;    ///< 16 hex digits: FNV-1a of the file's canonical JSON (sorted keys)
  std::vector<BatchCombination> combinations;
  std::size_t runs = 1;     ///< replicates per combination
  std::uint64_t seed = 1;   ///< the batch seed (batch_plan.h derives each run's)
  BatchKeep keep = BatchKeep::kSummary;
  std::size_t total_runs() const { return combinations.size() * runs; }
};

/// Reads and checks a batch file. \throws InputError naming the file and the key: not an
/// object, unknown keys, `vary` values that are not non-empty arrays, both `vary` and `list`,
/// `runs` < 1, a combination whose config is invalid (named by its params).
BatchSpec read_batch_file(const std::string& path);

}  // namespace dcv::cli
