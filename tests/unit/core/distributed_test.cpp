#include <gtest/gtest.h>

#include <numeric>

#include <sylva/core/distributed.hpp>

namespace sylva {
namespace {

// The blocks cover [0, n) in order, start on chunk boundaries, and owner() agrees with them.
TEST(Blocks, CoverTheItemsInWholeChunksAndOwnerAgrees) {
  for (std::size_t n : {0u, 1u, 5u, 127u, 128u, 129u, 1000u, 4097u})
    for (std::size_t chunk : {1u, 7u, 128u})
      for (int parts : {1, 2, 3, 5, 64}) {
        const Blocks b(n, chunk, parts);
        ASSERT_EQ(b.begin(0), 0u);
        ASSERT_EQ(b.end(parts - 1), n);
        for (int r = 0; r < parts; ++r) {
          ASSERT_LE(b.begin(r), b.end(r));
          if (r + 1 < parts) {
            ASSERT_EQ(b.end(r), b.begin(r + 1));
          }
          if (b.begin(r) < n) {
            ASSERT_EQ(b.begin(r) % chunk, 0u) << "block " << r << " of " << parts;
          }
          for (std::size_t i = b.begin(r); i < b.end(r); ++i) ASSERT_EQ(b.owner(i), r) << "item " << i << " of " << n;
        }
      }
}

// More parts than chunks leaves some blocks empty and every item still owned once.
TEST(Blocks, MorePartsThanWorkLeaveEmptyBlocks) {
  const Blocks b(300, 128, 5);  // 3 chunks over 5 parts
  std::size_t covered = 0, empty = 0;
  for (int r = 0; r < 5; ++r) {
    covered += b.end(r) - b.begin(r);
    empty += b.end(r) == b.begin(r);
  }
  EXPECT_EQ(covered, 300u);
  EXPECT_EQ(empty, 2u);
}

// On one rank the collectives leave the data as it is, and the ordered sum is the chunks' sum in order.
TEST(Ranks, OneRankIsANoOpAndOrderedSumAddsChunksInOrder) {
  const Ranks& r = ranks();
  ASSERT_FALSE(r.distributed()) << "the unit tests run as one process";
  EXPECT_EQ(r.rank(), 0);
  std::vector<double> data{1, 2, 3, 4, 5, 6};
  r.share_blocks(std::span<double>(data), Blocks(3, 1, 1), 2);
  EXPECT_EQ(data, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  const Blocks chunks(6, 2, 1);  // 3 chunks of 2 items
  std::vector<double> partials{0.1, 1, 0.2, 2, 0.3, 3};  // 3 chunks x width 2
  const std::vector<double> total = r.ordered_sum(partials, chunks, 2);
  EXPECT_EQ(total[0], (0.0 + 0.1) + 0.2 + 0.3);
  EXPECT_EQ(total[1], 6.0);
  std::vector<std::int64_t> ints{3, -4};
  r.sum_exact(std::span<std::int64_t>(ints));
  EXPECT_EQ(ints, (std::vector<std::int64_t>{3, -4}));
  EXPECT_TRUE(r.all(true));
  EXPECT_FALSE(r.all(false));
  const auto back = r.exchange({{7, 8}});
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0], (std::vector<std::uint64_t>{7, 8}));
  EXPECT_EQ(r.gather("abc"), (std::vector<std::string>{"abc"}));
  {
    LocalRanks local;
    EXPECT_EQ(ranks().size(), 1);
  }
}

}  // namespace
}  // namespace sylva
