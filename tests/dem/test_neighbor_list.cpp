// Neighbour list against brute force O(N²), periodic and polydisperse, several seeds; the
// spatial order of particles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "madem/dem/neighbor/neighbor_list.hpp"
#include "madem/dem/neighbor/spatial_order.hpp"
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

// Above 1024 particles the search runs in parallel (one range of i per thread, joined in
// order): the same list as the O(N²) reference (this test runs at 1 and 2 threads).
TEST(NeighborList, IdenticalToBruteForceWhenBuiltInParallel) {
  Particles p = test::random_packing(3000, 300.0, 300.0, 150.0, 7, -4.0);
  const Box box{300.0, 300.0};
  NeighborList list(1.3, 0.7);
  list.build(p, box);
  const auto ref = brute_force_pairs(p, box, 1.3, 0.7);
  EXPECT_GT(ref.size(), 3000u);
  ASSERT_EQ(list.pairs(), ref);
}

// With a near gap (contacts first): the same pairs as the O(N²) reference, in segments of
// NeighborList::segment_particles consecutive i, each holding first its pairs with a gap below
// the near gap (computed here from the positions), then the others, each run sorted by (i, j);
// key_order() sorts the list; every particle's incident pairs in key order with the j-role ones
// before the split; find() locates every pair and nothing else. 3000 particles: six segments,
// the search in parallel (this test runs at 1 and 2 threads).
TEST(NeighborList, NearPairsFirstInEachSegment) {
  Particles p = test::random_packing(3000, 300.0, 300.0, 150.0, 7, -4.0);
  const Box box{300.0, 300.0};
  const double near_gap = 0.4;
  NeighborList list(1.3, 0.7);
  list.set_near_gap(near_gap);
  list.build(p, box);
  auto ref = brute_force_pairs(p, box, 1.3, 0.7);
  const auto& pairs = list.pairs();
  ASSERT_EQ(pairs.size(), ref.size());
  EXPECT_FALSE(list.in_key_order());
  auto near = [&](const PairIndex& q) {
    const double gap = box.separation(p.position_nm[q.i], p.position_nm[q.j]).norm() - p.radius_nm[q.i] - p.radius_nm[q.j];
    return gap < near_gap;
  };
  std::size_t n_near = 0, q = 0;
  for (std::size_t i0 = 0; i0 < p.size(); i0 += NeighborList::segment_particles) {
    const std::size_t i_end = i0 + NeighborList::segment_particles;
    const std::size_t first = q;
    for (; q < pairs.size() && pairs[q].i < i_end && near(pairs[q]); ++q) {
      EXPECT_GE(pairs[q].i, i0);
      if (q > first) {
        EXPECT_LT(pairs[q - 1], pairs[q]) << q;
      }
      ++n_near;
    }
    const std::size_t mid = q;
    for (; q < pairs.size() && pairs[q].i < i_end; ++q) {
      ASSERT_FALSE(near(pairs[q])) << "a near pair after the segment's far ones, at " << q;
      if (q > mid) {
        EXPECT_LT(pairs[q - 1], pairs[q]) << q;
      }
    }
  }
  EXPECT_EQ(q, pairs.size());
  EXPECT_GT(n_near, pairs.size() / 10);
  EXPECT_LT(n_near, pairs.size() * 9 / 10);
  // the key order: a permutation that sorts the list (the reference's order)
  const auto& order = list.key_order();
  ASSERT_EQ(order.size(), pairs.size());
  std::vector<PairIndex> by_key;
  for (const std::uint32_t k : order) by_key.push_back(pairs[k]);
  EXPECT_EQ(by_key, ref);
  std::vector<std::size_t> position(pairs.size());
  for (std::size_t u = 0; u < order.size(); ++u) position[order[u]] = u;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::uint32_t* split = list.incident_split(k);
    for (const auto* e = list.incident_begin(k); e != list.incident_end(k); ++e) {
      EXPECT_EQ(pairs[*e].j == k, e < split) << "particle " << k;
      if (e + 1 != list.incident_end(k)) {
        EXPECT_LT(position[*e], position[*(e + 1)]) << "particle " << k;
      }
    }
  }
  for (std::size_t k = 0; k < pairs.size(); k += 7) EXPECT_EQ(list.find(pairs[k]), static_cast<std::ptrdiff_t>(k));
  EXPECT_EQ(list.find(PairIndex{0, 0}), -1);
  EXPECT_EQ(list.find(PairIndex{2998, 2999}) >= 0,
            std::binary_search(ref.begin(), ref.end(), PairIndex{2998, 2999}));
}

// restore() takes a list in any order (a checkpoint keeps the list's own), each pair once:
// the same key order, incident lists and find() as the build it came from; a pair listed twice
// or out of range is refused.
TEST(NeighborList, RestoresAListInItsOwnOrder) {
  Particles p = test::random_packing(1500, 300.0, 300.0, 150.0, 11, -4.0);
  const Box box{300.0, 300.0};
  NeighborList built(1.3, 0.7);
  built.set_near_gap(0.4);
  built.build(p, box);
  NeighborList restored(1.3, 0.7);
  restored.restore(p.size(), built.pairs(), built.position_at_build(), built.n_builds());
  EXPECT_EQ(restored.pairs(), built.pairs());
  EXPECT_EQ(restored.key_order(), built.key_order());
  EXPECT_EQ(restored.in_key_order(), built.in_key_order());
  for (std::size_t k = 0; k < p.size(); ++k) {
    ASSERT_EQ(restored.incident_end(k) - restored.incident_begin(k), built.incident_end(k) - built.incident_begin(k));
    EXPECT_TRUE(std::equal(built.incident_begin(k), built.incident_end(k), restored.incident_begin(k))) << k;
    EXPECT_EQ(restored.incident_split(k) - restored.incident_begin(k), built.incident_split(k) - built.incident_begin(k));
  }
  std::vector<PairIndex> twice = built.pairs();
  twice.push_back(twice[twice.size() / 2]);
  EXPECT_THROW(restored.restore(p.size(), twice, built.position_at_build(), 1), std::invalid_argument);
  std::vector<PairIndex> outside = built.pairs();
  outside.push_back({0, static_cast<std::uint32_t>(p.size())});
  EXPECT_THROW(restored.restore(p.size(), outside, built.position_at_build(), 1), std::invalid_argument);
}

// One list rebuilt over packings of different sizes (its working arrays are kept between
// builds): each build equal to the O(N²) reference, in parallel (3000) and not (400, 60).
TEST(NeighborList, RebuiltOverDifferentPackingsIdenticalToBruteForce) {
  NeighborList list(1.3, 0.7);
  struct Case {
    std::size_t n;
    double lx, ly, lz;
    unsigned seed;
  };
  for (const Case& c : {Case{3000, 300.0, 300.0, 150.0, 5}, Case{400, 160.0, 140.0, 120.0, 6},
                        Case{3000, 300.0, 300.0, 150.0, 8}, Case{60, 110.0, 200.0, 60.0, 9}}) {
    const Particles p = test::random_packing(c.n, c.lx, c.ly, c.lz, c.seed, -4.0);
    const Box box{c.lx, c.ly};
    list.build(p, box);
    ASSERT_EQ(list.pairs(), brute_force_pairs(p, box, 1.3, 0.7)) << c.n << " particles, seed " << c.seed;
  }
}

TEST(NeighborList, SmallPeriodicBoxFewCells) {
  // two cells along x (55 nm, cutoff ≈ 25.8 nm: a row's cells are each a neighbour once), still
  // equal to brute force
  Particles p = test::random_packing(12, 55.0, 200.0, 60.0, 3, -4.0);
  const Box box{55.0, 200.0};
  NeighborList list(0.5, 0.5);
  list.build(p, box);
  EXPECT_EQ(list.pairs(), brute_force_pairs(p, box, 0.5, 0.5));
}

// Positions not wrapped into the box (whole periods away, as a library user may pass them):
// the same list as the O(N²) reference, whose minimum image takes any displacement.
TEST(NeighborList, UnwrappedPositions) {
  Particles q = test::random_packing(400, 160.0, 140.0, 120.0, 6, -4.0);
  const Box box{160.0, 140.0};
  const auto wrapped = brute_force_pairs(q, box, 1.3, 0.7);
  for (std::size_t k = 0; k < q.size(); ++k) {
    if (k % 3 == 0) q.position_nm[k].x() += 160.0 * double(k % 7) - 480.0;
    if (k % 5 == 0) q.position_nm[k].y() -= 140.0;
    if (k % 11 == 0) q.position_nm[k].x() -= 1e-3;  // (slightly outside: the branch-free path)
  }
  NeighborList unwrapped(1.3, 0.7);
  unwrapped.build(q, box);
  const auto ref = brute_force_pairs(q, box, 1.3, 0.7);
  EXPECT_EQ(unwrapped.pairs(), ref);
  EXPECT_GT(ref.size(), 0.9 * double(wrapped.size()));  // (the same packing: the −1e-3 shifts move a few)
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

// The criterion through the periodic boundary (the displacement is the minimum image), for
// positions not wrapped (a whole number of periods away: no displacement), and in parallel
// (above 1024 particles): the same decisions as Box::separation's displacement against skin/2.
TEST(NeighborList, RebuildCriterionThroughThePeriodicBoundary) {
  const double L = 300.0;
  for (std::size_t n : {50u, 2000u}) {
    Particles p = test::random_packing(n, L, L, 150.0, 11, -4.0);
    ASSERT_EQ(p.size(), n);
    const Box box{L, L};
    NeighborList list(0.5, 1.0);
    p.position_nm[7].x() = 0.1;
    p.position_nm[7].y() = L - 0.1;
    list.build(p, box);
    const Vec3 at_build = p.position_nm[7];
    p.position_nm[7].x() = L - 0.2;  // 0.3 nm through the boundary at x = 0
    p.position_nm[7].y() = 0.2;      // 0.3 nm through the one at y = L
    EXPECT_FALSE(list.needs_rebuild(p, box)) << n;  // |d| = 0.42 < 0.5
    p.position_nm[7].x() = L - 0.35;
    EXPECT_TRUE(list.needs_rebuild(p, box)) << n;  // |d| = 0.54 (0.45, 0.3)
    p.position_nm[7] = at_build + Vec3(2.0 * L, -3.0 * L, 0.0);  // not wrapped, periods away
    EXPECT_FALSE(list.needs_rebuild(p, box)) << n;
    p.position_nm[7] = at_build + Vec3(2.0 * L + 0.51, -3.0 * L, 0.0);
    EXPECT_TRUE(list.needs_rebuild(p, box)) << n;
    p.position_nm[7] = at_build;
    EXPECT_FALSE(list.needs_rebuild(p, box)) << n;
    p.position_nm[n - 1].z() += 0.51;  // the last particle (the lanes' tail), along z
    EXPECT_TRUE(list.needs_rebuild(p, box)) << n;
  }
}

// Box::wrap_axis skips the division for 0 ≤ x < L: the same x and image as
// x −= L·floor(x/L) everywhere — random values over ±3 periods, both ends of the box and the
// doubles next to them, signed zeros, subnormals, huge values, NaN.
TEST(Box, WrapAxisIsTheFloorFormula) {
  auto reference = [](double x, int image, double L) {
    const double f = std::floor(x / L);
    if (f != 0.0) {
      x -= f * L;
      image += static_cast<int>(f);
    }
    return std::make_pair(x, image);
  };
  std::vector<double> xs;
  std::mt19937_64 rng(17);
  for (const double L : {370.0, 0.3, 1e-3, 123456.789}) {
    xs.clear();
    std::uniform_real_distribution<double> u(-3.0 * L, 3.0 * L);
    for (int k = 0; k < 200000; ++k) xs.push_back(u(rng));
    for (const double edge : {0.0, L, L * (1.0 - 0x1p-52), -L, 2.0 * L})
      for (double x = edge, k = 0; k < 40; ++k) {
        xs.push_back(x);
        xs.push_back(std::nextafter(edge, 2.0 * edge + 1.0 + k));
        x = std::nextafter(x, -1e300);
      }
    for (const double x : {-0.0, 0x1p-1074, -0x1p-1074, 1e6 * L, -1e6 * L}) xs.push_back(x);
    for (const double x0 : xs) {
      double x = x0;
      int image = 3;
      Box::wrap_axis(x, image, L);
      const auto [x_ref, image_ref] = reference(x0, 3, L);
      ASSERT_EQ(std::signbit(x), std::signbit(x_ref)) << x0;
      ASSERT_EQ(x, x_ref) << std::hexfloat << x0 << " L " << L;
      {
        ASSERT_EQ(image, image_ref) << x0;
      }
    }
    double nan = std::nan("");
    int image = 0;
    Box::wrap_axis(nan, image, L);
    EXPECT_TRUE(std::isnan(nan));
  }
}

// Spatial order (neighbor/spatial_order.hpp): a permutation that keeps every particle's fields
// together and puts the two particles of a pair close in memory.
TEST(SpatialOrder, IsAPermutationThatKeepsEachParticleWhole) {
  Particles p = test::random_packing(500, 150.0, 150.0, 80.0, 5);
  for (std::size_t k = 0; k < p.size(); ++k) p.velocity[k] = Vec3(double(k), 0.5 * double(k), 0.0);
  const std::vector<std::size_t> order = spatial_order(p);
  std::vector<std::size_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], k);
  const Particles q = permuted(p, order);
  ASSERT_EQ(q.size(), p.size());
  for (std::size_t k = 0; k < q.size(); ++k) {
    const std::size_t s = order[k];
    EXPECT_EQ(q.id[k], p.id[s]);
    EXPECT_EQ(q.position_nm[k], p.position_nm[s]);
    EXPECT_EQ(q.velocity[k], p.velocity[s]);
    EXPECT_EQ(q.radius_nm[k], p.radius_nm[s]);
    EXPECT_EQ(q.mass_fg[k], p.mass_fg[s]);
    EXPECT_EQ(q.inertia[k], p.inertia[s]);
  }
  EXPECT_NE(order, sorted);  // the random packing was not already in that order
  EXPECT_EQ(spatial_order(q), sorted);  // sorting a sorted packing changes nothing
}

TEST(SpatialOrder, PairsSitCloseInMemory) {
  // In a random order a pair's partner is anywhere (mean |i − j| ≈ N/3; half of the pairs
  // join the two halves of the array, which the pair loop gives to two threads); in Morton
  // order neighbours sit near each other. Counted on the brute-force pair list.
  const Particles p = test::random_packing(1500, 300.0, 300.0, 150.0, 9);
  const std::size_t n = p.size();
  ASSERT_GT(n, 1000u);
  const Box box{300.0, 300.0};
  auto stats = [&](const Particles& q) {
    const auto pairs = brute_force_pairs(q, box, 1.0, 0.5);
    double mean_gap = 0.0, across = 0.0;
    for (const auto& pr : pairs) {
      mean_gap += std::fabs(double(pr.i) - double(pr.j));
      across += (pr.i < n / 2) != (pr.j < n / 2) ? 1.0 : 0.0;
    }
    return std::make_pair(mean_gap / double(pairs.size()), across / double(pairs.size()));
  };
  const auto [gap_random, across_random] = stats(p);
  const auto [gap_sorted, across_sorted] = stats(permuted(p, spatial_order(p)));
  std::printf("mean |i - j|: %.0f random, %.0f sorted; pairs across the halves: %.1f %% random, %.1f %% sorted\n",
              gap_random, gap_sorted, 100 * across_random, 100 * across_sorted);
  EXPECT_GT(gap_random, 0.25 * double(n));
  EXPECT_LT(gap_sorted, 0.2 * gap_random);
  EXPECT_GT(across_random, 0.4);
  EXPECT_LT(across_sorted, 0.15);  // a plane cuts ~ diameter / box length of the pairs: 7 % here
}
