#pragma once
/// \file
/// The arithmetic of a batch (docs/batch.md): which combination and replicate run k is, its
/// seed, and which shard it belongs to. Pure functions of the batch file's numbers, so run k
/// is the same run whatever the order, the number of workers or the shard.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace dcv {

/// The number of combinations of the varied keys' values (the product of `sizes`; 1 for none).
std::size_t combination_count(const std::vector<std::size_t>& sizes);

/// Combination c as one value index per varied key, the last key varying fastest (an odometer).
/// \pre c < combination_count(sizes).
std::vector<std::size_t> combination_values(std::size_t c, const std::vector<std::size_t>& sizes);

/// Run k of a batch with `runs` replicates per combination: combination k / runs, replicate
/// k mod runs.
struct BatchRunIndex {
  std::size_t combination = 0;
  std::size_t replicate = 0;
};
BatchRunIndex batch_run_index(std::size_t k, std::size_t runs);

/// The seed of replicate r: SplitMix64 (Steele, Lea, Flood 2014) of batch_seed + r·φ64, so
/// that replicate r of every combination starts from the same random positions (paired
/// comparisons of strategies, Figs. 5.4/5.6) and neighbouring replicates are uncorrelated.
std::uint64_t batch_run_seed(std::uint64_t batch_seed, std::size_t replicate);

/// `--shard K/M`: part K (1 ≤ K ≤ M) of M holds the runs k with k mod M = K − 1.
struct Shard {
  std::size_t part = 1;
  std::size_t parts = 1;
};
bool in_shard(std::size_t k, Shard shard);

}  // namespace dcv
