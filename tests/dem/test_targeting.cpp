// Where an indent lands (protocols/targeting.hpp): first touch against an independent descent of
// the tip in small steps, on constructed surfaces where the nearest-centre rule and first touch
// pick different particles, re-centring chains, periodic images, the footprint flag, and random
// spots (seeded, reproducible, at their minimum distance).
#include <gtest/gtest.h>

#include <cmath>

#include "madem/dem/protocols/targeting.hpp"
#include "madem/dem/random.hpp"
#include "madem/error.hpp"
#include "support/dem_fixtures.hpp"

using namespace madem;
using namespace madem::dem;

namespace {
constexpr double density = 2200e-9;  // fg/nm³

Particles particles(const std::vector<std::array<double, 4>>& xyzr) {
  Particles p;
  ParticleId id = 1;
  for (const auto& s : xyzr) p.add(id++, Vec3(s[0], s[1], s[2]), s[3], density);
  return p;
}

// Independent reference: lower the tip from far above in steps of h and report the first
// particle it overlaps (centre distance below R_k + R_i) and the tip height one step before.
FirstTouch descend(const Particles& p, const Box& box, double x, double y, double Ri, double h) {
  double z_top = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) z_top = std::max(z_top, p.position_nm[k].z() + p.radius_nm[k] + Ri + 1.0);
  for (double z = z_top; z > -100.0; z -= h) {
    for (std::size_t k = 0; k < p.size(); ++k)
      if (box.separation(p.position_nm[k], Vec3(x, y, z)).norm() < p.radius_nm[k] + Ri) return {k, z + h};
  }
  return {p.size(), 0.0};
}

LocationSpec at(double x, double y) { return LocationSpec{0, x, y, "test"}; }
}  // namespace

// A small particle A in a valley beside a larger, higher B: the tip above A's centre meets B's
// flank first. Nearest centre picks A; first touch moves the axis onto B and stays there.
TEST(Targeting, FirstTouchLeavesTheValleyTheNearestCentreRulePicks) {
  const Box box{200.0, 200.0};
  const Particles p = particles({{50, 50, 10, 5}, {62, 50, 12, 10}});
  const double Ri = 8.0;
  // touch heights on A's axis: A 10 + 13 = 23; B 12 + √(18² − 12²) = 25.42
  const FirstTouch t = first_touch(p, box, 50, 50, Ri);
  EXPECT_EQ(t.particle, 1u);
  EXPECT_NEAR(t.z_center_nm, 12.0 + std::sqrt(18.0 * 18.0 - 144.0), 1e-12);

  const ResolvedSpot nc = resolve_spot(p, box, at(50, 50), Targeting::nearest_centre, Ri, "");
  EXPECT_EQ(nc.target, 0u);
  EXPECT_EQ(nc.first_touched, 1u) << "on A's axis the tip meets B first";
  const ResolvedSpot ft = resolve_spot(p, box, at(50, 50), Targeting::first_touch, Ri, "");
  EXPECT_EQ(ft.target, 1u);
  EXPECT_EQ(ft.first_touched, 1u);
  EXPECT_EQ(ft.moves, 0) << "the first touch from (50, 50) is B already; centred on B it stays";
  EXPECT_DOUBLE_EQ(ft.axis_x_nm, 62.0);
  EXPECT_NEAR(ft.z_touch_nm, 12.0 + 18.0, 1e-12);
  // a particle id is a starting axis too: A's id under first touch resolves to B
  EXPECT_EQ(resolve_spot(p, box, LocationSpec{1, -1, -1, "test"}, Targeting::first_touch, Ri, "").target, 1u);
  EXPECT_EQ(resolve_spot(p, box, LocationSpec{1, -1, -1, "test"}, Targeting::nearest_centre, Ri, "").target, 0u);

  // footprint on B's axis: A (distance² = 12² + (10 − (30 − d))²) enters the tip for d > 15 nm
  EXPECT_TRUE(footprint_particles(p, box, ft, Ri, 14.9).empty());
  EXPECT_EQ(footprint_particles(p, box, ft, Ri, 15.1), std::vector<ParticleId>{1});
}

// Three particles rising to the right: lowered above the first, the tip touches the second, then
// centred there the third; two re-centrings, and the touch height rises at each.
TEST(Targeting, RecentringEndsOnTheParticleThatStays) {
  const Box box{300.0, 300.0};
  const Particles p = particles({{100, 100, 10, 6}, {112, 100, 20, 6}, {124, 100, 30, 6}});
  // on the first's axis: itself 10 + 14 = 24, the second 20 + √(14² − 12²) = 27.2
  const ResolvedSpot s = resolve_spot(p, box, at(100, 100), Targeting::first_touch, 8.0, "");
  EXPECT_EQ(s.target, 2u);
  EXPECT_EQ(s.moves, 1) << "from (100, 100) the tip meets the second; on its axis, the third";
  EXPECT_NEAR(s.z_touch_nm, 30.0 + 14.0, 1e-12);
}

// Across the periodic boundary: a particle just beyond x = L is the nearest image.
TEST(Targeting, PeriodicImages) {
  const Box box{100.0, 100.0};
  const Particles p = particles({{2, 50, 10, 8}, {60, 50, 5, 8}});
  const FirstTouch t = first_touch(p, box, 97.0, 50.0, 8.0);  // 5 nm from particle 1 through the boundary
  EXPECT_EQ(t.particle, 0u);
  EXPECT_NEAR(t.z_center_nm, 10.0 + std::sqrt(256.0 - 25.0), 1e-12);
}

// Against the descent on a random polydisperse film: same particle and height within the step.
TEST(Targeting, FirstTouchMatchesADescentInSmallSteps) {
  const Box box{120.0, 120.0};
  const Particles p = test::random_packing(300, 120.0, 120.0, 60.0, 7);
  dem::Uniform u(3);
  for (int k = 0; k < 40; ++k) {
    const double x = 120.0 * u(), y = 120.0 * u(), Ri = 4.0 + 12.0 * u(), h = 1e-3;
    const FirstTouch a = first_touch(p, box, x, y, Ri), b = descend(p, box, x, y, Ri, h);
    ASSERT_EQ(a.particle, b.particle) << "at (" << x << ", " << y << "), R_i = " << Ri;
    EXPECT_NEAR(a.z_center_nm, b.z_center_nm, h) << "at (" << x << ", " << y << ")";
  }
}

TEST(Targeting, RandomSpotsAreSeededApartAndDistinct) {
  const Box box{120.0, 120.0};
  const Particles p = test::random_packing(300, 120.0, 120.0, 60.0, 7);
  const RandomLocations r{6, 11, 25.0, "run.yaml:3:14"};
  const auto a = draw_random_spots(p, box, r, Targeting::first_touch, 8.0);
  const auto b = draw_random_spots(p, box, r, Targeting::first_touch, 8.0);
  ASSERT_EQ(a.size(), 6u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].target, b[k].target) << "the same seed gives the same spots";
    EXPECT_EQ(a[k].first_touched, a[k].target) << "each a first-touch spot";
    for (std::size_t j = 0; j < k; ++j) {
      EXPECT_NE(a[k].target, a[j].target);
      Vec3 d = box.separation(Vec3(a[k].axis_x_nm, a[k].axis_y_nm, 0), Vec3(a[j].axis_x_nm, a[j].axis_y_nm, 0));
      EXPECT_GE(d.norm(), 25.0);
    }
  }
  const auto c = draw_random_spots(p, box, RandomLocations{6, 12, 25.0, "x"}, Targeting::first_touch, 8.0);
  bool differs = false;
  for (std::size_t k = 0; k < c.size(); ++k) differs |= c[k].target != a[k].target;
  EXPECT_TRUE(differs) << "another seed, other spots";
  // 6 spots 80 nm apart do not fit in a 120 nm periodic box: an error naming the definition
  try {
    (void)draw_random_spots(p, box, RandomLocations{6, 11, 80.0, "run.yaml:3:14"}, Targeting::first_touch, 8.0);
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("run.yaml:3:14"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("min_distance_nm"), std::string::npos) << e.what();
  }
}

TEST(Targeting, UnknownParticleIsReportedWithItsDefinition) {
  const Box box{100.0, 100.0};
  const Particles p = particles({{50, 50, 10, 8}});
  try {
    (void)resolve_spot(p, box, LocationSpec{7, -1, -1, "run.yaml:9:18"}, Targeting::first_touch, 8.0, "pack.h5");
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("run.yaml:9:18: particle_id 7 is not in the packing pack.h5"), std::string::npos)
        << e.what();
  }
}
