// The arithmetic of a batch: the odometer of combinations, seeds, shards.
#include <gtest/gtest.h>

#include <set>

#include "dcv/analysis/batch_plan.h"

namespace dcv {
namespace {

TEST(BatchPlan, CombinationsAreAnOdometerWithTheLastKeyFastest) {
  const std::vector<std::size_t> sizes{2, 3};
  ASSERT_EQ(combination_count(sizes), 6u);
  EXPECT_EQ(combination_values(0, sizes), (std::vector<std::size_t>{0, 0}));
  EXPECT_EQ(combination_values(1, sizes), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(combination_values(3, sizes), (std::vector<std::size_t>{1, 0}));
  EXPECT_EQ(combination_values(5, sizes), (std::vector<std::size_t>{1, 2}));
  EXPECT_THROW(combination_values(6, sizes), std::out_of_range);
  EXPECT_EQ(combination_count({}), 1u);
  EXPECT_TRUE(combination_values(0, {}).empty());
}

TEST(BatchPlan, RunIndexIsCombinationMajor) {
  EXPECT_EQ(batch_run_index(0, 4).combination, 0u);
  EXPECT_EQ(batch_run_index(7, 4).combination, 1u);
  EXPECT_EQ(batch_run_index(7, 4).replicate, 3u);
  EXPECT_THROW(batch_run_index(0, 0), std::invalid_argument);
}

TEST(BatchPlan, SeedsDependOnTheReplicateOnlyAndDiffer) {
  // The reference value of SplitMix64's first output for state 0 (Vigna's splitmix64.c).
  EXPECT_EQ(batch_run_seed(0, 0), 0xe220a8397b1dcdafull);
  std::set<std::uint64_t> seeds;
  for (std::size_t r = 0; r < 1000; ++r) seeds.insert(batch_run_seed(1, r));
  EXPECT_EQ(seeds.size(), 1000u);
  EXPECT_NE(batch_run_seed(1, 0), batch_run_seed(2, 0));
}

TEST(BatchPlan, ShardsPartitionTheRuns) {
  for (std::size_t k = 0; k < 50; ++k) {
    int owners = 0;
    for (std::size_t part = 1; part <= 3; ++part) owners += in_shard(k, {part, 3});
    EXPECT_EQ(owners, 1) << k;
  }
  EXPECT_TRUE(in_shard(4, {2, 3}));
  EXPECT_THROW(in_shard(0, {0, 3}), std::invalid_argument);
  EXPECT_THROW(in_shard(0, {4, 3}), std::invalid_argument);
}

}  // namespace
}  // namespace dcv
