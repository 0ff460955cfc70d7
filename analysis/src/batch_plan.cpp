#include "dcv/analysis/batch_plan.h"

#include <stdexcept>

namespace dcv {

std::size_t combination_count(const std::vector<std::size_t>& sizes) {
  std::size_t n = 1;
  for (const std::size_t s : sizes) n *= s;
  return n;
}

std::vector<std::size_t> combination_values(std::size_t c, const std::vector<std::size_t>& sizes) {
  if (c >= combination_count(sizes)) throw std::out_of_range("combination index beyond the batch");
  std::vector<std::size_t> values(sizes.size());
  for (std::size_t k = sizes.size(); k-- > 0;) {
    values[k] = c % sizes[k];
    c /= sizes[k];
  }
  return values;
}

BatchRunIndex batch_run_index(std::size_t k, std::size_t runs) {
  if (runs == 0) throw std::invalid_argument("a batch needs at least one run per combination");
  return {k / runs, k % runs};
}

std::uint64_t batch_run_seed(std::uint64_t batch_seed, std::size_t replicate) {
  std::uint64_t z = batch_seed + 0x9e3779b97f4a7c15ull * (static_cast<std::uint64_t>(replicate) + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

bool in_shard(std::size_t k, Shard shard) {
  if (shard.parts == 0 || shard.part == 0 || shard.part > shard.parts) {
    throw std::invalid_argument("a shard is K/M with 1 <= K <= M");
  }
  return k % shard.parts == shard.part - 1;
}

}  // namespace dcv
