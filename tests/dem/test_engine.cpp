// Engine-level invariants: Hertz collision (restitution, contact time), energy conservation
// and time reversibility without dissipation, momentum conservation, periodic images, the
// energy budget with dissipation, the time-step guard, the non-finite-force stop, and
// thread-count independence.
#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "madem/contact_theory/hertz.hpp"
#include "madem/contact_theory/jkr.hpp"
#include "madem/dem/io/checkpoint_io.hpp"
#include "madem/dem/neighbor/spatial_order.hpp"
#include "madem/error.hpp"
#include "support/dem_fixtures.hpp"

using namespace madem;
using namespace madem::dem;
using units::pi;

namespace {
std::shared_ptr<const ContactModel> model(const std::string& normal, double mu_s = 0.3, double mu_r = 0.0,
                                          const std::string& sliding = "mindlin", const std::string& twisting = "marshall") {
  ContactModelSpec s = test::silica_spec(normal, mu_s, mu_r);
  s.sliding = sliding;
  s.twisting = twisting;
  return std::make_shared<const ContactModel>(s);
}
EngineSettings settings(double dt_ns) {
  EngineSettings s;
  s.time_step_ns = dt_ns;
  s.skin_nm = 0.5;
  return s;
}
double total_energy(const Engine& e) { return e.energy().kinetic() + e.energy().stored(); }
// Whether the engine logged the breaking of particle 7's bond with `wall` (−1 substrate, −3 indenter).
bool broken_with(const Engine& e, ParticleId wall) {
  for (const BondEventRecord& r : e.events())
    if (r.kind == BondEventRecord::Kind::broken && r.id_i == 7 && r.id_j == wall) return true;
  return false;
}
// 1500 particles (above the sizes from which the list build and the rebuild criterion run in
// parallel, 1024) with scattered velocities of about `speed` nm/ns, falling (−5 nm/ns²): the
// list is rebuilt and contacts form and break.
Particles falling_packing(double speed) {
  Particles p = test::random_packing(1500, 300.0, 300.0, 120.0, 77, 0.1);
  for (int k = 0; k < static_cast<int>(p.size()); ++k)
    p.velocity[k] = Vec3(speed * std::sin(1.7 * k), speed * std::cos(0.9 * k), -speed);
  return p;
}
EngineSettings falling_settings() {
  EngineSettings s = settings(5e-4);
  s.body_acceleration = Vec3(0, 0, -5.0);
  return s;
}
}  // namespace

TEST(Engine, HertzHeadOnCollision) {
  Particles p;
  const double R = 10.0, v0 = 5.0;  // m/s each, towards each other
  p.add(1, Vec3(100.0, 100.0, 50.0), R, test::silica_density);
  p.add(2, Vec3(100.0 + 2 * R + 0.2, 100.0, 50.0), R, test::silica_density);
  p.velocity[0] = Vec3(v0, 0, 0);
  p.velocity[1] = Vec3(-v0, 0, 0);
  const double m = p.mass_fg[0];
  const auto hertz = model("hertz", 0.0, 0.0, "none", "none");
  Engine e(p, Box{400.0, 400.0}, hertz, settings(2e-5));
  double t_start = -1, t_end = -1;
  for (int k = 0; k < 200000 && t_end < 0; ++k) {
    e.step();
    const double d = (e.particles().position_nm[1] - e.particles().position_nm[0]).norm();
    if (t_start < 0 && d < 2 * R) t_start = e.time_ns();
    if (t_start >= 0 && d >= 2 * R) t_end = e.time_ns();
  }
  ASSERT_GT(t_end, 0.0);
  e.run(100);
  const double v_after = e.particles().velocity[1].x() - e.particles().velocity[0].x();
  EXPECT_NEAR(v_after / (2 * v0), 1.0, 1e-6);  // restitution 1
  const double E = hertz->spec().normal.effective_modulus_GPa;
  const double t_hertz = contact_theory::hertz::collision_time(0.5 * m, 0.5 * R, E, 2 * v0);
  EXPECT_NEAR(t_end - t_start, t_hertz, 1e-2 * t_hertz);
}

TEST(Engine, EnergyConservedAndTimeReversibleWithoutDissipation) {
  // Hertz contacts only: a conservative system (friction springs that break on separation
  // release their energy, so they are not).
  Particles p = test::random_packing(40, 90.0, 90.0, 40.0, 5, -0.6);
  for (int k = 0; k < static_cast<int>(p.size()); ++k) {
    p.velocity[k] = Vec3(std::sin(1.3 * k), std::cos(0.7 * k), std::sin(2.1 * k + 1));
    p.angular_velocity[k] = 0.05 * Vec3(std::cos(k), std::sin(3.0 * k), 0.5);
  }
  const auto conservative = model("hertz", 0.0, 0.0, "none", "none");
  Engine e(p, Box{90.0, 90.0}, conservative, settings(2e-4));
  e.run(1);
  const double e_start = total_energy(e);
  double window_first = 0, window_last = 0, max_stored = 0;
  const int n = 100000, w = 5000;
  for (int k = 0; k < n; ++k) {
    e.step();
    if (k < w) window_first += total_energy(e) / w;
    if (k >= n - w) window_last += total_energy(e) / w;
    max_stored = std::max(max_stored, e.energy().normal_stored);
  }
  EXPECT_GT(max_stored, 1e-3 * e_start);  // contacts did happen
  // drift: mean energy of the last 5000 steps against the first 5000 (VV oscillation averages out)
  EXPECT_NEAR(window_last, window_first, 1e-6 * e_start) << "secular drift over 1e5 steps";
  EXPECT_NEAR(e.energy().imbalance(), 0.0, 1e-4 * e_start);
}

TEST(Engine, TimeReversible) {
  Particles p = test::random_packing(30, 80.0, 80.0, 30.0, 9, -0.8);
  for (int k = 0; k < static_cast<int>(p.size()); ++k) p.velocity[k] = Vec3(std::sin(1.1 * k), std::cos(0.3 * k), -0.5);
  const std::vector<Vec3> x0 = p.position_nm;
  Engine e(p, Box{80.0, 80.0}, model("hertz", 0.0, 0.0, "none", "none"), settings(2e-4));
  e.run(5000);
  Engine back(e.particles(), e.box(), model("hertz", 0.0, 0.0, "none", "none"), settings(2e-4));
  for (auto& v : back.particles_for_setup().velocity) v = -v;
  back.run(5000);
  double max_err = 0.0;
  for (std::size_t k = 0; k < x0.size(); ++k)
    max_err = std::max(max_err, e.box().separation(back.particles().position_nm[k], x0[k]).norm());
  EXPECT_LT(max_err, 1e-8);  // nm, after 5000 steps forward and back
}

TEST(Engine, MomentumConservedWithoutWalls) {
  Particles p = test::random_packing(60, 100.0, 100.0, 40.0, 13, -1.0);
  for (int k = 0; k < static_cast<int>(p.size()); ++k) {
    p.velocity[k] = Vec3(std::sin(2.0 * k), std::cos(k), std::sin(0.5 * k));
    p.angular_velocity[k] = Vec3(0.1 * std::cos(k), 0.0, 0.1);
  }
  auto momentum = [](const Particles& q) {
    Vec3 s = Vec3::Zero();
    double scale = 0;
    for (std::size_t k = 0; k < q.size(); ++k) {
      s += q.mass_fg[k] * q.velocity[k];
      scale += q.mass_fg[k] * q.velocity[k].norm();
    }
    return std::make_pair(s, scale);
  };
  Engine e(p, Box{100.0, 100.0}, model("tabulated", 0.3, 0.05), settings(5e-4));
  const auto [p0, scale] = momentum(e.particles());
  e.run(4000);
  EXPECT_GT(e.energy().sliding_dissipated + e.energy().hysteresis_dissipated, 0.0);
  EXPECT_LT((momentum(e.particles()).first - p0).norm(), 1e-12 * scale);
}

TEST(Engine, ParticleOrderIsOnlyAPermutation) {
  // The same packing in its given order and in spatial order (what the indent protocol runs):
  // each particle (by id) follows the same trajectory and the energy budget is the same, up to
  // the round-off of summing in another order.
  Particles p = test::random_packing(150, 110.0, 110.0, 60.0, 31, -0.3);  // overlaps: contacts from the start
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.velocity[k] = Vec3(std::sin(1.0 * static_cast<double>(k)), std::cos(2.0 * static_cast<double>(k)), -0.5);
    p.angular_velocity[k] = Vec3(0.01 * std::cos(3.0 * static_cast<double>(k)), 0.0, 0.01);
  }
  const auto m = model("tabulated", 0.3, 0.05);
  auto run = [&](const Particles& q) {
    auto e = std::make_unique<Engine>(q, Box{110.0, 110.0}, m, settings(5e-4));
    e->set_substrate(0.0, m);
    e->run(400);
    return e;
  };
  const auto a = run(p), b = run(permuted(p, spatial_order(p)));
  ASSERT_GT(a->contact_count(), 20u);
  std::map<ParticleId, std::size_t> index_b;
  for (std::size_t k = 0; k < b->particles().size(); ++k) index_b[b->particles().id[k]] = k;
  double moved = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::size_t kb = index_b.at(a->particles().id[k]);
    moved = std::max(moved, (a->particles().position_nm[k] - p.position_nm[k]).norm());
    EXPECT_NEAR((a->particles().position_nm[k] - b->particles().position_nm[kb]).norm(), 0.0, 1e-9) << "id " << p.id[k];
    EXPECT_NEAR((a->particles().velocity[k] - b->particles().velocity[kb]).norm(), 0.0, 1e-9) << "id " << p.id[k];
  }
  EXPECT_GT(moved, 0.1);  // the run did something
  const double scale = std::fabs(a->energy().sliding_dissipated) + std::fabs(total_energy(*a));
  EXPECT_NEAR(a->energy().sliding_dissipated, b->energy().sliding_dissipated, 1e-9 * scale);
  EXPECT_NEAR(total_energy(*a), total_energy(*b), 1e-9 * scale);
}

TEST(Engine, PairAcrossPeriodicBoundaryMatchesBulk) {
  auto force_for = [](double x1) {
    Particles p;
    p.add(1, Vec3(x1, 50.0, 30.0), 10.0, test::silica_density);
    const double x2 = std::fmod(x1 + 18.8 + 200.0, 200.0);
    p.add(2, Vec3(x2, 50.4, 30.3), 9.0, test::silica_density);
    p.velocity[0] = Vec3(0.3, 0.1, 0);
    p.angular_velocity[1] = Vec3(0, 0.02, 0.01);
    Engine e(p, Box{200.0, 200.0}, model("tabulated", 0.3, 0.05), settings(5e-4));
    e.run(50);
    return std::make_pair(e.particles().force_nN[0], e.particles().torque_aJ[1]);
  };
  const auto bulk = force_for(90.0), wrapped = force_for(190.0);  // partner lies across x = 200
  EXPECT_GT(bulk.first.norm(), 0.0);
  EXPECT_NEAR((bulk.first - wrapped.first).norm(), 0.0, 1e-9 * bulk.first.norm());
  EXPECT_NEAR((bulk.second - wrapped.second).norm(), 0.0, 1e-9 * bulk.second.norm() + 1e-15);
}

class Budget : public ::testing::TestWithParam<bool> {};

TEST_P(Budget, ClosesWithDissipation) {
  // Adhesive frictional particles dropped on the substrate and pushed by the indenter, with
  // viscous (false) or Cundall non-viscous (true) global damping.
  Particles p = test::random_packing(80, 110.0, 110.0, 50.0, 21, 0.2);
  ContactModelSpec spec = test::silica_spec("tabulated", 0.3, 0.05);
  spec.normal_damping_coefficient = 0.5;
  const auto pair_model = std::make_shared<const ContactModel>(spec);
  EngineSettings s = settings(5e-4);
  s.body_acceleration = Vec3(0, 0, -2.0);  // nm/ns², compaction
  if (GetParam()) s.cundall_damping = 0.3;
  else s.viscous_damping_per_ns = 0.5;
  Engine e(p, Box{110.0, 110.0}, pair_model, s);
  e.set_substrate(0.0, pair_model);
  e.set_indenter(Vec3(55.0, 55.0, 80.0), 8.0, Vec3(0, 0, -10.0), pair_model);
  e.run(6000);
  const EnergyBudget& b = e.energy();
  EXPECT_GT(b.sliding_dissipated, 0.0);
  EXPECT_GT(b.hysteresis_dissipated, 0.0);
  EXPECT_GT(b.global_damping_dissipated, 0.0);
  EXPECT_GT(std::fabs(b.body_force_work), 0.0);
  const double scale = b.dissipated() + std::fabs(b.input());
  std::printf("budget: input %.6g aJ (indenter %.6g, body %.6g), dissipated %.6g (sliding %.4g, rolling %.4g, "
              "twisting %.4g, hysteresis %.4g, contact damping %.4g, global %.4g), stored %.6g, kinetic %.6g, "
              "initial %.6g, imbalance %.3g (%.2g of scale)\n",
              b.input(), b.indenter_work, b.body_force_work, b.dissipated(), b.sliding_dissipated, b.rolling_dissipated,
              b.twisting_dissipated, b.hysteresis_dissipated, b.contact_damping_dissipated, b.global_damping_dissipated,
              b.stored(), b.kinetic(), b.initial_content, b.imbalance(), b.imbalance() / scale);
  EXPECT_GT(b.indenter_work, 0.0);
  EXPECT_LT(std::fabs(b.imbalance()), 5e-3 * scale)
      << "imbalance " << b.imbalance() << " aJ of " << scale << " aJ; dissipated " << b.dissipated() << ", input " << b.input();
}

INSTANTIATE_TEST_SUITE_P(GlobalDamping, Budget, ::testing::Values(false, true));

TEST(Engine, CompactionByTopWallBudgetCloses) {
  Particles p = test::random_packing(80, 110.0, 110.0, 50.0, 31, 0.2);
  const auto m = model("tabulated", 0.3, 0.05);
  EngineSettings s = settings(5e-4);
  s.viscous_damping_per_ns = 1.0;
  Engine e(p, Box{110.0, 110.0}, m, s);
  e.set_substrate(0.0, m);
  e.set_top_wall(80.0, -10.0, m);  // lid descends at 10 m/s
  e.run(6000);
  const EnergyBudget& b = e.energy();
  EXPECT_GT(b.wall_work, 0.0);
  EXPECT_GT(e.top_wall()->force_on_wall_z_nN, 0.0);  // particles push the lid up
  const double scale = b.dissipated() + std::fabs(b.input());
  EXPECT_LT(std::fabs(b.imbalance()), 5e-3 * scale) << "imbalance " << b.imbalance() << " of " << scale;
}

TEST(Engine, RefusesTooLargeTimeStep) {
  Particles p = test::random_packing(10, 100.0, 100.0, 30.0, 3);
  Engine e(p, Box{100.0, 100.0}, model("hertz"), settings(0.5));  // 500 ps
  try {
    e.step();
    FAIL() << "accepted a 500 ps step";
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("exceeds a tenth of the shortest contact time scale"), std::string::npos);
  }
}

// Two particles at the same centre have no contact normal (0/0): the step must stop with the
// first such particle (lowest index), at any thread count — with more particles than the
// threaded force sums (where the check runs) start from.
TEST(Engine, NonFiniteForceStopsTheStepNamingTheFirstParticle) {
  const int threads_before = omp_get_max_threads();
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Particles p = test::random_packing(1500, 300.0, 300.0, 120.0, 77, 0.1);
    ASSERT_GT(p.size(), 600u);
    const std::size_t k = p.size() - 100;  // gets the next particle's centre
    p.position_nm[k] = p.position_nm[k + 1];
    Engine e(p, Box{300.0, 300.0}, model("hertz", 0.0, 0.0, "none", "none"), settings(5e-4));
    try {
      e.step();
      ADD_FAILURE() << "no error at " << threads << " threads";
    } catch (const Error& err) {
      const std::string expected = "non-finite force on particle id " + std::to_string(p.id[k]) + " at step 0";
      EXPECT_NE(std::string(err.what()).find(expected), std::string::npos) << err.what();
    }
  }
  omp_set_num_threads(threads_before);
}

TEST(Engine, BitwiseIdenticalAtOneAndTwoThreads) {
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    // (the list build and rebuild criterion in parallel: their threaded paths compared too)
    const Particles p = falling_packing(1.0);
    const auto m = model("tabulated", 0.3, 0.05);
    Engine e(p, Box{300.0, 300.0}, m, falling_settings());
    e.set_substrate(0.0, m);
    e.run(600);
    EXPECT_GT(e.neighbors().n_builds(), 2u);  // rebuilds (and their carry-over) happened
    return std::make_pair(e.particles(), e.energy());
  };
  const int threads_before = omp_get_max_threads();
  const auto [a, ea] = run(1);
  const auto [b, eb] = run(2);
  omp_set_num_threads(threads_before);  // the later tests keep this variant's thread count
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(std::memcmp(a.position_nm[k].data(), b.position_nm[k].data(), sizeof(double) * 3), 0) << k;
    ASSERT_EQ(std::memcmp(a.angular_velocity[k].data(), b.angular_velocity[k].data(), sizeof(double) * 3), 0) << k;
  }
  EXPECT_EQ(std::memcmp(&ea, &eb, sizeof(EnergyBudget)), 0);
}

// PairState::springs_clear is set only where a pair's seven spring fields are all +0.0 (the
// booking pass skips reading those): checked after every step of a falling packing whose contacts
// form, slip and break and whose list is rebuilt, on the lanes' path. The flag must be set on
// tail pairs (not a test of nothing) and there must be contacts with springs it must not claim.
TEST(Engine, SpringsClearFlagOnlyWhereTheSpringsAreZero) {
  const Particles p = falling_packing(4.0);
  const auto m = model("tabulated", 0.3, 0.05);
  Engine e(p, Box{300.0, 300.0}, m, falling_settings());
  e.set_substrate(0.0, m);
  const PairState::Field spring[] = {PairState::sliding_x, PairState::sliding_y, PairState::sliding_z,
                                     PairState::rolling_x, PairState::rolling_y, PairState::rolling_z,
                                     PairState::twist};
  std::size_t flagged = 0, with_springs = 0;
  for (int step = 0; step < 600; ++step) {
    e.run(1);
    const PairState& st = e.pair_state();
    for (std::size_t q = 0; q < st.size(); ++q) {
      bool zero = true;
      for (const PairState::Field f : spring) {
        const double v = st(f, q);
        zero = zero && v == 0.0 && !std::signbit(v);
      }
      with_springs += zero ? 0 : 1;
      if ((st.flags[q] & PairState::springs_clear) == 0) continue;
      ++flagged;
      ASSERT_TRUE(zero) << "pair " << q << " at step " << e.step_count() << ": flagged springs_clear, springs not +0.0";
    }
  }
  EXPECT_GT(e.neighbors().n_builds(), 2u);
  EXPECT_GT(flagged, 10000u);
  EXPECT_GT(with_springs, 10000u);
}

// The neighbour list with the contacts first (EngineSettings::contacts_first, the default) and
// as one sorted list: the same trajectory bit for bit — each particle sums its pairs in (i, j)
// order either way — the same events in the same order and the same pair histories (by pair);
// only the energies' sums run in another order: equal within round-off (1e-12 relative).
TEST(Engine, ContactsFirstChangesNeitherTrajectoryNorEvents) {
  struct Run {
    Particles p;
    EnergyBudget energy;
    std::vector<BondEventRecord> events;
    std::vector<PairHistoryRecord> histories;
    bool reordered;
  };
  auto run = [](bool contacts_first) {
    const Particles p = falling_packing(4.0);
    const auto m = model("tabulated", 0.3, 0.05);
    EngineSettings s = falling_settings();
    s.contacts_first = contacts_first;
    Engine e(p, Box{300.0, 300.0}, m, s);
    e.set_substrate(0.0, m);
    bool reordered = false;
    for (int k = 0; k < 6; ++k) {
      e.run(100);
      reordered = reordered || !e.neighbors().in_key_order();
    }
    EXPECT_GT(e.neighbors().n_builds(), 2u);  // rebuilds (and their carry-over) happened
    return Run{e.particles(), e.energy(), e.events(), e.pair_history_records(), reordered};
  };
  const Run a = run(true), b = run(false);
  EXPECT_TRUE(a.reordered);   // the near pairs were put first
  EXPECT_FALSE(b.reordered);  // one sorted list
  ASSERT_EQ(a.p.size(), b.p.size());
  for (std::size_t k = 0; k < a.p.size(); ++k) {
    ASSERT_EQ(std::memcmp(a.p.position_nm[k].data(), b.p.position_nm[k].data(), sizeof(double) * 3), 0) << k;
    ASSERT_EQ(std::memcmp(a.p.velocity[k].data(), b.p.velocity[k].data(), sizeof(double) * 3), 0) << k;
    ASSERT_EQ(std::memcmp(a.p.angular_velocity[k].data(), b.p.angular_velocity[k].data(), sizeof(double) * 3), 0) << k;
  }
  ASSERT_GT(a.events.size(), 10u);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t k = 0; k < a.events.size(); ++k) {
    const BondEventRecord &x = a.events[k], &y = b.events[k];
    ASSERT_TRUE(x.step == y.step && x.kind == y.kind && x.id_i == y.id_i && x.id_j == y.id_j &&
                x.normal_force_nN == y.normal_force_nN && x.sliding_force_nN == y.sliding_force_nN)
        << "event " << k;
  }
  ASSERT_GT(a.histories.size(), 20u);
  ASSERT_EQ(a.histories.size(), b.histories.size());
  for (std::size_t k = 0; k < a.histories.size(); ++k) {
    const PairHistoryRecord &x = a.histories[k], &y = b.histories[k];
    ASSERT_TRUE(x.id_i == y.id_i && x.id_j == y.id_j && x.history.bonded == y.history.bonded &&
                x.history.sliding_force == y.history.sliding_force &&
                x.history.rolling_displacement == y.history.rolling_displacement &&
                x.history.twist_angle == y.history.twist_angle &&
                x.history.previous_normal_force_nN == y.history.previous_normal_force_nN)
        << "history " << k;
  }
  const double fa[] = {a.energy.normal_stored,       a.energy.sliding_stored,        a.energy.rolling_stored,
                       a.energy.twisting_stored,     a.energy.sliding_dissipated,    a.energy.rolling_dissipated,
                       a.energy.twisting_dissipated, a.energy.hysteresis_dissipated, a.energy.contact_damping_dissipated};
  const double fb[] = {b.energy.normal_stored,       b.energy.sliding_stored,        b.energy.rolling_stored,
                       b.energy.twisting_stored,     b.energy.sliding_dissipated,    b.energy.rolling_dissipated,
                       b.energy.twisting_dissipated, b.energy.hysteresis_dissipated, b.energy.contact_damping_dissipated};
  for (int k = 0; k < 9; ++k) {
    if (k < 8) {  // (this model has no contact damping)
      EXPECT_NE(fa[k], 0.0) << "energy " << k;
    }
    EXPECT_NEAR(fa[k], fb[k], 1e-12 * std::abs(fb[k])) << "energy " << k;
  }
  EXPECT_EQ(a.energy.kinetic(), b.energy.kinetic());
}

// A list restored in another order (a checkpoint keeps the list's own; here reversed, so that
// every step with two or more pair events gives them in the opposite order of the pairs):
// the same trajectory bit for bit and the same events in the same order — (i, j) order, not
// the list's — as the list restored as it was, up to the next rebuild (a wide skin: rebuilds
// rare) and across it.
TEST(Engine, ListInAnyOrderGivesTheSameRun) {
  const Particles p = falling_packing(4.0);
  const auto m = model("tabulated", 0.3, 0.05);
  EngineSettings s = falling_settings();
  s.skin_nm = 2.0;
  auto build = [&]() {
    auto e = std::make_unique<Engine>(p, Box{300.0, 300.0}, m, s);
    e->set_substrate(0.0, m);
    return e;
  };
  auto first = build();
  first->run(200);
  EngineState as_is = first->state(), reversed = first->state();
  std::reverse(reversed.pairs.begin(), reversed.pairs.end());
  std::reverse(reversed.pair_history.begin(), reversed.pair_history.end());
  std::reverse(reversed.pair_forces.begin(), reversed.pair_forces.end());
  auto a = build(), b = build();
  a->restore_state(std::move(as_is));
  b->restore_state(std::move(reversed));
  EXPECT_FALSE(b->neighbors().in_key_order());
  const std::size_t events_before = a->events().size(), builds_before = a->neighbors().n_builds();
  int steps_reversed = 0;
  for (; steps_reversed < 400 && b->neighbors().n_builds() == builds_before; ++steps_reversed) {
    a->step();
    b->step();
  }
  // the steps in the reversed list: events of several pairs at once, as in the list as it was
  std::map<std::int64_t, std::set<std::pair<ParticleId, ParticleId>>> pairs_per_step;
  for (std::size_t k = events_before; k < a->events().size(); ++k)
    if (a->events()[k].id_j >= 0) pairs_per_step[a->events()[k].step].insert({a->events()[k].id_i, a->events()[k].id_j});
  int several = 0;
  for (const auto& [step, pairs] : pairs_per_step) several += pairs.size() > 1 ? 1 : 0;
  EXPECT_GT(several, 10) << "over " << steps_reversed << " steps";
  a->run(200);  // and across rebuilds
  b->run(200);
  EXPECT_GT(a->neighbors().n_builds(), builds_before);
  ASSERT_EQ(a->events().size(), b->events().size());
  for (std::size_t k = events_before; k < a->events().size(); ++k) {
    const BondEventRecord &x = a->events()[k], &y = b->events()[k];
    ASSERT_TRUE(x.step == y.step && x.kind == y.kind && x.id_i == y.id_i && x.id_j == y.id_j &&
                x.normal_force_nN == y.normal_force_nN && x.sliding_force_nN == y.sliding_force_nN)
        << "event " << k << " at step " << x.step;
  }
  for (std::size_t k = 0; k < p.size(); ++k) {
    ASSERT_EQ(std::memcmp(a->particles().position_nm[k].data(), b->particles().position_nm[k].data(), sizeof(double) * 3), 0) << k;
    ASSERT_EQ(std::memcmp(a->particles().velocity[k].data(), b->particles().velocity[k].data(), sizeof(double) * 3), 0) << k;
  }
  const double ea = a->energy().stored() + a->energy().dissipated(), eb = b->energy().stored() + b->energy().dissipated();
  EXPECT_NEAR(ea, eb, 1e-12 * std::abs(ea));
}

// Checkpoint: the state written to HDF5 after 300 steps and restored into an engine built
// alike, which had run 40 steps of its own (nothing of them may survive the restore), continues
// bit-identically to the uninterrupted 700-step run (adhesive, frictional, substrate and moving
// indenter; neighbour rebuilds happen on both sides of the cut).
TEST(Engine, CheckpointRestoredRunIsBitIdentical) {
  Particles p = test::random_packing(300, 120.0, 120.0, 60.0, 5, 0.1);
  for (int k = 0; k < static_cast<int>(p.size()); ++k) p.velocity[k] = Vec3(std::sin(1.3 * k), std::cos(0.7 * k), -2.0);
  const auto m = model("tabulated", 0.3, 0.05);
  EngineSettings s = settings(5e-4);
  s.body_acceleration = Vec3(0, 0, -5.0);
  auto build = [&]() {
    auto e = std::make_unique<Engine>(p, Box{120.0, 120.0}, m, s);
    e->set_substrate(0.0, m);
    e->set_indenter(Vec3(60.0, 60.0, 90.0), 8.0, Vec3(0, 0, -20.0), m);
    return e;
  };
  auto reference = build();
  reference->run(700);

  auto first = build();
  first->run(300);
  // (a file of this process's own: ctest runs the 1- and 2-thread registrations of this test at
  // once, which shared one name in the working directory)
  const std::string path =
      (std::filesystem::temp_directory_path() / ("madem_engine_checkpoint_" + std::to_string(::getpid()) + ".h5"))
          .string();
  {
    h5::File f = h5::File::create(path);
    write_engine_state(f.root().create_group("engine"), first->state());
    f.commit();
  }
  auto resumed = build();
  resumed->run(40);
  {
    const h5::File f = h5::File::open_read_only(path);
    resumed->restore_state(read_engine_state(f.root().open_group("engine")));
  }
  std::filesystem::remove(path);
  resumed->run(400);
  EXPECT_GT(resumed->neighbors().n_builds(), 1u);
  const Particles& a = reference->particles();
  const Particles& b = resumed->particles();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(std::memcmp(a.position_nm[k].data(), b.position_nm[k].data(), sizeof(double) * 3), 0) << k;
    ASSERT_EQ(std::memcmp(a.velocity[k].data(), b.velocity[k].data(), sizeof(double) * 3), 0) << k;
    ASSERT_EQ(std::memcmp(a.angular_velocity[k].data(), b.angular_velocity[k].data(), sizeof(double) * 3), 0) << k;
  }
  const EnergyBudget ea = reference->energy(), eb = resumed->energy();
  EXPECT_EQ(std::memcmp(&ea, &eb, sizeof(EnergyBudget)), 0);
  EXPECT_EQ(reference->indenter()->force_on_indenter_nN, resumed->indenter()->force_on_indenter_nN);
  EXPECT_GT(reference->contact_count(), 0u);
  EXPECT_EQ(reference->events().size(), resumed->events().size());

  // a state without forces (they are evaluated from it at the next step) restored into an
  // engine that has run gives what it gives in a fresh one: that evaluation sees the restored
  // positions, not the engine's own last ones
  EngineState no_forces = first->state();
  no_forces.forces_valid = false;
  auto fresh = build(), used = build();
  used->run(40);
  fresh->restore_state(EngineState(no_forces));
  used->restore_state(EngineState(no_forces));
  fresh->run(100);
  used->run(100);
  EXPECT_GT(fresh->contact_count(), 0u);
  for (std::size_t k = 0; k < a.size(); ++k)
    ASSERT_EQ(std::memcmp(fresh->particles().position_nm[k].data(), used->particles().position_nm[k].data(),
                          sizeof(double) * 3), 0)
        << k;

  // a checkpoint of another run is refused with a reason
  Particles other = p;
  other.radius_nm[0] *= 1.01;
  Engine wrong(other, Box{120.0, 120.0}, m, s);
  EXPECT_THROW(wrong.restore_state(first->state()), Error);
}

// `slip_lever_arms` reaches the pair loop: two bonded spheres spinning the same way slide at
// their contact. With the contact-point arms (the default) the slip is what the torques act
// through, and the budget closes; with the full radii (LAMMPS) the springs see the spin's part
// of the slip larger by δ ω, and the budget misses a share of order δ/(2R − δ) of the sliding
// work (the translation the friction force drives is part of the slip too: an order, not a value).
TEST(Engine, SlipLeverArmsReachThePairLoop) {
  auto run = [](bool full_radius) {
    Particles p;
    ContactModelSpec s = test::silica_spec("jkr", 0.05, 0.0);
    const double R = 10.0, w = 2.0;  // rad/ns
    // at rest at zero load (JKR): δ0 = δ(a0)
    const contact_theory::AdhesivePair pair{5.0, s.normal.effective_modulus_GPa, s.normal.work_of_adhesion};
    const double delta = contact_theory::jkr::approach_from_contact_radius_nm(pair, contact_theory::jkr::contact_radius_from_force_nm(pair, 0.0));
    p.add(1, Vec3(100.0, 100.0, 50.0), R, test::silica_density);
    p.add(2, Vec3(100.0 + 2 * R - delta, 100.0, 50.0), R, test::silica_density);
    p.angular_velocity[0] = p.angular_velocity[1] = Vec3(0, 0, w);
    s.twisting = "none";
    s.full_radius_slip = full_radius;
    Engine e(p, Box{400.0, 400.0}, std::make_shared<const ContactModel>(s), settings(2e-5));
    e.run(20000);
    return std::make_pair(e.energy(), delta);
  };
  const auto [a, delta] = run(false);
  const EnergyBudget b = run(true).first;
  ASSERT_GT(a.sliding_dissipated, 0.0);
  const double share = delta / (20.0 - delta);
  std::printf("contact point: imbalance %.3g of sliding %.4g aJ; full radius: %.3g of %.4g aJ (expected ~%.3g)\n",
              a.imbalance(), a.sliding_dissipated, b.imbalance(), b.sliding_dissipated, share * b.sliding_dissipated);
  EXPECT_LT(std::fabs(a.imbalance()), 1e-4 * a.sliding_dissipated);
  EXPECT_GT(std::fabs(b.imbalance()), 0.5 * share * b.sliding_dissipated);
  EXPECT_LT(std::fabs(b.imbalance()), 2.0 * share * b.sliding_dissipated);
}

// A wall meets a particle beyond its range while the history still has state (a bond): the
// law must see it once, break the bond and clear the history — for histories given by
// restore_substrate_histories (one per particle) and by restore_state, and for the indenter,
// whose test skips the root for particles far beyond its reach.
TEST(Engine, WallsSeeRestoredStateBeyondTheirRange) {
  Particles p;
  p.add(7, Vec3(50.0, 50.0, 40.0), 10.0, test::silica_density);  // 30 nm above the substrate, 20 nm below the tip
  const auto m = model("jkr", 0.3, 0.05);
  ContactHistory bonded;
  bonded.bonded = true;
  {
    Engine e(p, Box{100.0, 100.0}, m, settings(1e-4));
    e.set_substrate(0.0, m);
    EXPECT_THROW(e.restore_substrate_histories(std::vector<ContactHistory>(2)), Error);  // one per particle
    e.restore_substrate_histories({bonded});
    e.step();
    EXPECT_FALSE(e.substrate()->history[0].has_state());
    EXPECT_TRUE(broken_with(e, -1));
  }
  {
    auto indented = [&] {
      auto e = std::make_unique<Engine>(p, Box{100.0, 100.0}, m, settings(1e-4));
      e->set_indenter(Vec3(50.0, 50.0, 78.0), 8.0, Vec3::Zero(), m);
      return e;
    };
    EngineState s = indented()->state();
    s.indenter.history[0] = bonded;
    auto e = indented();
    e->restore_state(std::move(s));
    e->step();
    EXPECT_FALSE(e->indenter()->history[0].has_state());
    EXPECT_TRUE(broken_with(*e, -3));
  }
  {  // restored into an engine that has already run (its walls' record of state is from before)
    Engine e(p, Box{100.0, 100.0}, m, settings(1e-4));
    e.set_substrate(0.0, m);
    EngineState s = e.state();
    s.substrate.history[0] = bonded;
    e.step();
    e.restore_state(std::move(s));
    e.step();
    EXPECT_FALSE(e.substrate()->history[0].has_state());
    EXPECT_TRUE(broken_with(e, -1));
  }
}

// A particle bonded to a wall and carried out of the wall's range within one step (a driven
// velocity of range + 5 nm per step) still has state with it: the wall must see it once more,
// break the bond and clear the history (the walls list such particles from their own record of
// which histories have state, kept as each particle is evaluated) — for the substrate and the
// indenter.
TEST(Engine, WallsSeeAParticleCarriedOutOfTheirRangeInOneStep) {
  const auto m = model("jkr", 0.3, 0.05);
  const double dt = 1e-4;
  {
    Particles p;
    p.add(7, Vec3(50.0, 50.0, 9.9), 10.0, test::silica_density);  // 0.1 nm into the substrate
    Engine e(p, Box{100.0, 100.0}, m, settings(dt));
    e.set_substrate(0.0, m);
    e.step();
    ASSERT_TRUE(e.substrate()->history[0].bonded);
    const double range = e.substrate()->range_nm[0];
    e.set_driven_velocity(0, Vec3(0.0, 0.0, (range + 5.0) / dt));
    e.step();
    EXPECT_GT(e.particles().position_nm[0].z() - 10.0, range);  // out of the range after the step
    EXPECT_TRUE(broken_with(e, -1));
    EXPECT_FALSE(e.substrate()->history[0].has_state());
  }
  {
    Particles p;
    p.add(7, Vec3(50.0, 50.0, 50.0), 10.0, test::silica_density);
    Engine e(p, Box{100.0, 100.0}, m, settings(dt));
    e.set_indenter(Vec3(50.0, 50.0, 67.9), 8.0, Vec3::Zero(), m);  // 0.1 nm into the tip
    e.step();
    ASSERT_TRUE(e.indenter()->history[0].bonded);
    const double range = e.indenter()->range_nm[0];
    e.set_driven_velocity(0, Vec3(0.0, 0.0, -(range + 5.0) / dt));
    e.step();
    EXPECT_GT(67.9 - e.particles().position_nm[0].z() - 18.0, range);
    EXPECT_TRUE(broken_with(e, -3));
    EXPECT_FALSE(e.indenter()->history[0].has_state());
  }
}

// The indenter meets exactly the particles whose gap |d| − R − R_tip is below its range (or
// that carry state): its test skips the root for particles far beyond the reach, with a margin
// that must never drop one within it. Particles on a sphere about the tip at R + R_tip + range
// times (1 ± ε), ε from 1e-16 to 1e-4: a particle is met (its law cache filled on first use) if
// and only if the gap, computed here as the engine's contact geometry does, is below the range.
TEST(Engine, IndenterMeetsExactlyTheParticlesWithinItsRange) {
  const double R = 2.0, R_tip = 8.0;
  const Vec3 tip(60.0, 60.0, 60.0);
  const auto m = model("jkr", 0.3, 0.05);
  Particles probe;  // (the range at this R*)
  probe.add(1, Vec3(60.0, 60.0, 20.0), R, test::silica_density);
  Engine e0(probe, Box{120.0, 120.0}, m, settings(1e-4));
  e0.set_indenter(tip, R_tip, Vec3::Zero(), m);
  const double range = e0.indenter()->range_nm[0];
  Particles p;
  const int n = 120;
  for (int k = 0; k < n; ++k) {  // a Fibonacci sphere (spacing ≈ 4 R)
    const double z = 1.0 - (2.0 * k + 1.0) / n, r = std::sqrt(1.0 - z * z), phi = 2.399963229728653 * k;
    const double eps = std::pow(10.0, -16.0 + 12.0 * (k / 2) / (n / 2 - 1)) * (k % 2 == 0 ? 1.0 : -1.0);
    const double dist = (R + R_tip + range) * (1.0 + eps);
    p.add(100 + k, tip + dist * Vec3(r * std::cos(phi), r * std::sin(phi), z), R, test::silica_density);
  }
  Engine e(p, Box{120.0, 120.0}, m, settings(1e-4));
  e.set_indenter(tip, R_tip, Vec3::Zero(), m);
  e.step();
  int met = 0, within = 0;
  for (int k = 0; k < n; ++k) {
    const Vec3 d = p.position_nm[k] - tip;
    const bool inside = d.norm() - R - R_tip < range;
    within += inside ? 1 : 0;
    const bool was_met = e.indenter()->law_cache[k].radius_nm != 0.0;
    met += was_met ? 1 : 0;
    EXPECT_EQ(was_met, inside) << "particle " << k << " at " << (d.norm() / (R + R_tip + range) - 1.0);
  }
  EXPECT_EQ(met, within);
  EXPECT_GT(within, 20);  // both sides are sampled
  EXPECT_LT(within, n - 20);
  // Straight above and below the tip, where the test decides by the height alone (its first
  // step): one particle per engine, at the same distances.
  for (const double z_sign : {1.0, -1.0})
    for (int k = 0; k < 14; ++k) {
      const double eps = std::pow(10.0, -16.0 + 12.0 * (k / 2) / 6.0) * (k % 2 == 0 ? 1.0 : -1.0);
      Particles one;
      one.add(1, tip + Vec3(0.0, 0.0, z_sign * (R + R_tip + range) * (1.0 + eps)), R, test::silica_density);
      Engine e1(one, Box{120.0, 120.0}, m, settings(1e-4));
      e1.set_indenter(tip, R_tip, Vec3::Zero(), m);
      e1.step();
      const bool inside = (one.position_nm[0] - tip).norm() - R - R_tip < range;
      EXPECT_EQ(e1.indenter()->law_cache[0].radius_nm != 0.0, inside) << "on the axis, " << z_sign << " at " << eps;
    }
}
