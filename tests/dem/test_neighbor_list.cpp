// Neighbour list against brute force O(N²), periodic and polydisperse, several seeds.
#include <gtest/gtest.h>

#include "madem/dem/neighbor/neighbor_list.hpp"
#include "support/dem_fixtures.hpp"

using namespace madem;
using namespace madem::dem;

TEST(NeighborList, IdenticalToBruteForce) {
  for (unsigned seed : {1u, 2u, 3u, 42u, 1234u}) {
    Particles p = test::random_packing(400, 160.0, 140.0, 120.0, seed, -6.0);  // overlaps allowed
    const Box box{160.0, 140.0};
    NeighborList list(1.3, 0.7);
    list.build(p, box);
    const auto ref = brute_force_pairs(p, box, 1.3, 0.7);
    ASSERT_EQ(list.pairs(), ref) << "seed " << seed;
    EXPECT_GT(ref.size(), 100u);
    // incidence lists: every pair appears once under each of its particles, ascending
    std::size_t total = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      for (const auto* q = list.incident_begin(k); q != list.incident_end(k); ++q) {
        EXPECT_TRUE(list.pairs()[*q].i == k || list.pairs()[*q].j == k);
        if (q + 1 != list.incident_end(k)) {
          EXPECT_LT(*q, *(q + 1));
        }
      }
      total += static_cast<std::size_t>(list.incident_end(k) - list.incident_begin(k));
    }
    EXPECT_EQ(total, 2 * ref.size());
  }
}

TEST(NeighborList, SmallPeriodicBoxFewCells) {
  // two cells along x: every neighbour cell visited once, still equal to brute force
  Particles p = test::random_packing(60, 110.0, 200.0, 60.0, 7, -4.0);
  const Box box{110.0, 200.0};
  NeighborList list(0.5, 0.5);
  list.build(p, box);
  EXPECT_EQ(list.pairs(), brute_force_pairs(p, box, 0.5, 0.5));
}

TEST(NeighborList, RejectsBoxSmallerThanTwoCutoffs) {
  Particles p = test::random_packing(5, 100.0, 100.0, 50.0, 3);
  NeighborList list(0.5, 0.5);
  EXPECT_THROW(list.build(p, Box{40.0, 100.0}), std::runtime_error);
}

TEST(NeighborList, RebuildCriterionIsHalfTheSkin) {
  Particles p = test::random_packing(50, 200.0, 200.0, 60.0, 11);
  const Box box{200.0, 200.0};
  NeighborList list(0.5, 1.0);
  list.build(p, box);
  EXPECT_FALSE(list.needs_rebuild(p, box));
  p.position_nm[7].x() += 0.49;
  EXPECT_FALSE(list.needs_rebuild(p, box));
  p.position_nm[7].x() += 0.02;
  EXPECT_TRUE(list.needs_rebuild(p, box));
}
