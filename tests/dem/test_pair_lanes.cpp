// The pair loop's lane kernel (dem/…/contact/pair_lanes.hpp) against the per-contact path
// (ContactModel::complete, EngineSettings::lane_kernel = false): a polydisperse packing driven
// onto a substrate, bit for bit after hundreds of steps (positions, spins, the pair histories,
// the energy budget, the event log), at 1 and 2 threads, for every law combination the kernel
// implements and each of its switches: SDS and Marshall rolling, normal and tangential
// dashpots, the LAMMPS slip lever arms, a given twisting friction, a non-cohesive normal law.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "madem/table/table_io.hpp"
#include "support/dem_fixtures.hpp"

using namespace madem;
using namespace madem::dem;

namespace {

struct Variant {
  std::string name, normal, rolling;
  double normal_damping = 0.0, tangential_ratio = 0.0, twisting_friction = -1.0;
  bool full_radius_slip = false;
  bool fe_table = false;  // the tabulated law on the shipped FE table (a tail), else a JKR table
};

std::shared_ptr<const table::TableInterpolator> fe_table() {
  static const auto t = std::make_shared<const table::TableInterpolator>(
      table::read_table(std::string(MADEM_SOURCE_DIR) + "/tables/silica_fe_w7.h5"), "silica_fe_w7.h5");
  return t;
}

struct Outcome {
  Particles particles;
  std::vector<ContactHistory> histories, substrate_histories;
  EnergyBudget energy;
  std::vector<BondEventRecord> events;
  std::size_t contacts = 0;
};

// `layer`: a monolayer thrown onto the substrate (its contacts: Engine::plane_contact_lanes or,
// without lanes, plane_contact), else a 3D packing that falls onto it.
Outcome run(const Variant& v, bool lanes, int threads, bool layer = false) {
  omp_set_num_threads(threads);
  ContactModelSpec spec = test::silica_spec(v.normal, 0.3, 0.05);
  spec.rolling = v.rolling;
  spec.friction.critical_rolling_displacement_nm = 0.05;
  spec.normal_damping_coefficient = v.normal_damping;
  spec.friction.tangential_damping_ratio = v.tangential_ratio;
  spec.friction.twisting_friction = v.twisting_friction;
  spec.full_radius_slip = v.full_radius_slip;
  if (v.fe_table) spec.normal.table = fe_table();
  const auto model = std::make_shared<const ContactModel>(spec);
  EXPECT_EQ(model->lane_laws().has_value(), v.rolling != "none") << v.name << ": the lane kernel's combinations";
  const double L = layer ? 240.0 : 100.0;  // (the box's sides)
  Particles p = layer ? test::random_packing(120, L, L, 0.0, 13, 0.5) : test::random_packing(400, L, L, 60.0, 11, 0.1);
  for (int k = 0; k < static_cast<int>(p.size()); ++k) {
    p.velocity[k] = Vec3(15.0 * std::sin(1.7 * k), 15.0 * std::cos(0.9 * k), 15.0 * std::sin(2.3 * k) - 5.0);
    p.angular_velocity[k] = Vec3(0.05 * std::cos(1.1 * k), 0.05 * std::sin(0.3 * k), 0.05 * std::sin(2.1 * k));
    if (layer) p.velocity[k].z() = -12.0 - 4.0 * std::sin(2.3 * k);  // (all land within the run)
  }
  // the layer's substrate just below its lowest particle: the largest land first, all within the run
  double substrate_height = 0.0;
  if (layer) {
    double bottom = std::numeric_limits<double>::infinity();
    for (int k = 0; k < static_cast<int>(p.size()); ++k) bottom = std::min(bottom, p.position_nm[k].z() - p.radius_nm[k]);
    substrate_height = bottom - 0.2;
  }
  EngineSettings s;
  s.time_step_ns = 5e-4;
  s.body_acceleration = Vec3(0, 0, -8.0);
  s.lane_kernel = lanes;
  Engine e(p, Box{L, L}, model, s);
  ContactModelSpec wall = spec;  // (the FE table's own substrate pair: the particle-particle R* range is [3.5, 6.5] nm)
  if (v.fe_table) wall.normal.table_pair = "particle-substrate";
  e.set_substrate(substrate_height, v.fe_table ? std::make_shared<const ContactModel>(wall) : model);
  e.run(1000);
  return {e.particles(), e.pair_histories(), e.substrate()->history, e.energy(), e.events(), e.contact_count()};
}

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0; }

void expect_identical(const Outcome& a, const Outcome& b, const std::string& what) {
  ASSERT_EQ(a.particles.size(), b.particles.size()) << what;
  for (std::size_t k = 0; k < a.particles.size(); ++k) {
    ASSERT_TRUE(same_bits(a.particles.position_nm[k], b.particles.position_nm[k])) << what << ", particle " << k;
    ASSERT_TRUE(same_bits(a.particles.angular_velocity[k], b.particles.angular_velocity[k]))
        << what << ", particle " << k;
  }
  ASSERT_EQ(a.histories.size(), b.histories.size()) << what;
  ASSERT_EQ(a.substrate_histories.size(), b.substrate_histories.size()) << what;
  for (std::size_t q = 0; q < a.histories.size() + a.substrate_histories.size(); ++q) {
    const bool wall = q >= a.histories.size();  // (the substrate's, per particle, after the pairs')
    const std::size_t at = wall ? q - a.histories.size() : q;
    const ContactHistory &x = (wall ? a.substrate_histories : a.histories)[at];
    const ContactHistory &y = (wall ? b.substrate_histories : b.histories)[at];
    ASSERT_TRUE(x.bonded == y.bonded && x.slipping == y.slipping && x.compressive == y.compressive &&
                x.has_previous == y.has_previous && same_bits(x.sliding_force, y.sliding_force) &&
                same_bits(x.rolling_displacement, y.rolling_displacement) &&
                std::memcmp(&x.twist_angle, &y.twist_angle, sizeof(double)) == 0 &&
                std::memcmp(&x.stored_sliding, &y.stored_sliding, 3 * sizeof(double)) == 0 &&
                std::memcmp(&x.previous_approach_nm, &y.previous_approach_nm, 3 * sizeof(double)) == 0)
        << what << (wall ? ", substrate contact of particle " : ", pair ") << at;
  }
  EXPECT_EQ(std::memcmp(&a.energy, &b.energy, sizeof(EnergyBudget)), 0) << what;
  ASSERT_EQ(a.events.size(), b.events.size()) << what;
  for (std::size_t k = 0; k < a.events.size(); ++k) {
    const BondEventRecord &x = a.events[k], &y = b.events[k];
    ASSERT_TRUE(x.step == y.step && x.kind == y.kind && x.id_i == y.id_i && x.id_j == y.id_j &&
                std::memcmp(&x.normal_force_nN, &y.normal_force_nN, 2 * sizeof(double)) == 0)
        << what << ", event " << k;
  }
}

}  // namespace

TEST(PairLanes, SameBitsAsPerContactEvaluation) {
  const Variant variants[] = {
      {"tabulated, SDS rolling", "tabulated", "sds"},
      {"tabulated, Marshall rolling", "tabulated", "marshall"},
      {"tabulated, dashpots", "tabulated", "sds", 2.0, 0.5},
      {"tabulated, LAMMPS slip arms, given twisting friction", "tabulated", "marshall", 0.0, 0.0, 0.02, true},
      {"jkr, Marshall rolling, dashpots", "jkr", "marshall", 1.0, 0.3},
      {"hertz (not cohesive), SDS rolling", "hertz", "sds"},
      {"FE table (a tail), SDS rolling", "tabulated", "sds", 0.0, 0.0, -1.0, false, true},
      {"FE table, no rolling friction (contacts through complete())", "tabulated", "none", 0.0, 0.0, -1.0, false, true},
  };
  const int threads_before = omp_get_max_threads();
  for (const Variant& v : variants) {
    const Outcome reference = run(v, false, 1);
    // the drive must exercise the kernel: contacts formed, in contact at the end, stick/slip switches
    std::size_t formed = 0, slip_switches = 0;
    for (const auto& ev : reference.events) {
      formed += ev.kind == BondEventRecord::Kind::formed;
      slip_switches += ev.kind == BondEventRecord::Kind::stick_to_slip;
    }
    std::printf("%s: %zu contacts at the end, %zu formed, %zu stick-to-slip\n", v.name.c_str(), reference.contacts,
                formed, slip_switches);
    EXPECT_GT(reference.contacts, 10u) << v.name;
    if (v.normal != "hertz") {  // (Hertz reports no bond events)
      EXPECT_GT(formed, 50u) << v.name;
    }
    EXPECT_GT(slip_switches, 50u) << v.name;
    for (int threads : {1, 2})
      expect_identical(reference, run(v, true, threads), v.name + ", lanes, " + std::to_string(threads) + " threads");
    expect_identical(reference, run(v, false, 2), v.name + ", per contact, 2 threads");
  }
  omp_set_num_threads(threads_before);
}

// The substrate's contacts as lanes (Engine::plane_contact_lanes) against plane_contact, on a
// monolayer thrown onto the substrate: the same bits (the substrate's histories too), for every
// law combination of the kernel.
TEST(PairLanes, SubstrateLanesGiveThePerContactBits) {
  const Variant variants[] = {
      {"tabulated, SDS rolling", "tabulated", "sds"},
      {"tabulated, Marshall rolling", "tabulated", "marshall"},
      {"tabulated, dashpots", "tabulated", "sds", 2.0, 0.5},
      {"jkr, Marshall rolling, dashpots, given twisting friction", "jkr", "marshall", 1.0, 0.3, 0.02},
      {"hertz (not cohesive), SDS rolling", "hertz", "sds"},
      {"FE table, SDS rolling", "tabulated", "sds", 0.0, 0.0, -1.0, false, true},
  };
  const int threads_before = omp_get_max_threads();
  for (const Variant& v : variants) {
    const Outcome reference = run(v, false, 1, true);
    std::size_t formed = 0, slips = 0, contacts = 0;
    for (const auto& ev : reference.events) {
      formed += ev.id_j == -1 && ev.kind == BondEventRecord::Kind::formed;  // (the substrate: id −1)
      slips += ev.id_j == -1 && ev.kind == BondEventRecord::Kind::stick_to_slip;
    }
    for (const ContactHistory& h : reference.substrate_histories) contacts += h.stored_sliding != 0.0;
    std::printf("%s: %zu of %zu particles on the substrate at the end, %zu formed, %zu stick-to-slip\n",
                v.name.c_str(), contacts, reference.particles.size(), formed, slips);
    EXPECT_GT(slips, 20u) << v.name;
    if (v.normal != "hertz") {  // (without adhesion the layer bounces off: slips only)
      EXPECT_GT(contacts, 40u) << v.name;
      EXPECT_GT(formed, 80u) << v.name;
    }
    for (int threads : {1, 2})
      expect_identical(reference, run(v, true, threads, true), v.name + ", lanes, " + std::to_string(threads) + " threads");
  }
  omp_set_num_threads(threads_before);
}

// Every instruction set the kernels are compiled for that this CPU runs gives the bits of the
// x86-64 baseline variant (the engine test above runs the best one only): the contact lanes on
// random contacts (about half at their sliding limit, some beyond the twisting limit, springs
// off the tangent plane, Marshall stiffnesses that vanish for some), the geometry lanes on
// random pairs including separations of several periods (the rounding branch of the minimum
// image) — and the geometry lanes against Box::separation and contact_normal_geometry.
namespace {
PairBlock random_block(std::mt19937_64& rng, int lanes, int particles) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PairBlock b;
  b.lanes = lanes;
  for (int k = 0; k < lanes; ++k) {
    b.i[k] = static_cast<std::int32_t>(rng() % static_cast<unsigned>(particles));
    b.j[k] = static_cast<std::int32_t>((b.i[k] + 1 + rng() % 7) % particles);
    Vec3 n = test::random_vec3(u, rng);
    n.normalize();
    b.nx[k] = n.x();
    b.ny[k] = n.y();
    b.nz[k] = n.z();
    b.approach[k] = 0.5 * (u(rng) + 1.0);
    b.radius[k] = 4.5 + u(rng);
    b.force[k] = 10.0 * u(rng);
    b.contact_radius[k] = k % 9 == 0 ? 0.0 : 1.5 * (u(rng) + 1.0);  // some with a = 0: springs released
    b.pull_off_force[k] = 2.0 * (u(rng) + 1.0);
    b.rolling_stiffness[k] = k % 5 == 0 ? 0.0 : 30.0 * (u(rng) + 1.2);
    b.was_compressive[k] = k % 2;
    b.was_slipping[k] = k % 3 == 0;
    b.sliding_x[k] = 0.5 * u(rng);
    b.sliding_y[k] = 0.5 * u(rng);
    b.sliding_z[k] = 0.5 * u(rng);
    b.stored_sliding[k] = 0.01 * (u(rng) + 1.0);
    b.rolling_x[k] = 0.02 * u(rng);
    b.rolling_y[k] = 0.02 * u(rng);
    b.rolling_z[k] = 0.02 * u(rng);
    b.stored_rolling[k] = k % 4 == 0 ? 0.0 : 0.003 * (u(rng) + 1.0);
    b.twist[k] = (k % 6 == 0 ? 0.5 : 0.01) * u(rng);  // (some beyond the twisting limit)
    b.stored_twisting[k] = 0.001 * (u(rng) + 1.0);
  }
  return b;
}
// the state and outputs of the lanes (everything the kernel writes)
std::vector<double> lane_outputs(const PairBlock& b) {
  std::vector<double> out;
  for (const double* a : {b.sliding_x,
                          b.sliding_y,
                          b.sliding_z,
                          b.stored_sliding,
                          b.rolling_x,
                          b.rolling_y,
                          b.rolling_z,
                          b.stored_rolling,
                          b.twist,
                          b.stored_twisting,
                          b.normal_force,
                          b.sliding_force,
                          b.fx,
                          b.fy,
                          b.fz,
                          b.tix,
                          b.tiy,
                          b.tiz,
                          b.tjx,
                          b.tjy,
                          b.tjz,
                          b.dissipated_sliding,
                          b.dissipated_rolling,
                          b.dissipated_twisting,
                          b.dissipated_damping,
                          b.compressive,
                          b.slipping})
    out.insert(out.end(), a, a + b.lanes);
  return out;
}
// Field f of every slot of a pair state, as one vector.
std::vector<double> field_values(const PairState& s, PairState::Field f) {
  std::vector<double> v(s.size());
  for (std::size_t q = 0; q < v.size(); ++q) v[q] = s(f, q);
  return v;
}
}  // namespace

TEST(PairLanes, EveryInstructionSetGivesTheBaselineBits) {
  std::mt19937_64 rng(2312);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int particles = 64;
  std::vector<double> v(3 * particles), w(3 * particles), radius(particles), mass(particles);
  for (int k = 0; k < 3 * particles; ++k) {
    v[static_cast<std::size_t>(k)] = 20.0 * u(rng);
    w[static_cast<std::size_t>(k)] = 0.5 * u(rng);
  }
  for (int k = 0; k < particles; ++k) {
    radius[static_cast<std::size_t>(k)] = 10.0 + 2.4 * u(rng);
    mass[static_cast<std::size_t>(k)] = 9.0 + 3.0 * u(rng);
  }
  // the bodies as motion records (pack_motion), 64-byte aligned as the engine keeps them: each
  // record the particle's own numbers in PairBlock::BodyField's order
  std::vector<double> record_storage(8 * particles + 8);
  double* records = reinterpret_cast<double*>((reinterpret_cast<std::uintptr_t>(record_storage.data()) + 63) &
                                              ~std::uintptr_t{63});
  pack_motion(v.data(), w.data(), radius.data(), mass.data(), 0, particles, records);
  using Field = PairBlock::BodyField;
  for (std::size_t k = 0; k < static_cast<std::size_t>(particles); ++k) {
    const double* r = records + PairBlock::body_fields * k;
    for (std::size_t c = 0; c < 3; ++c) {
      ASSERT_EQ(r[Field::velocity_x + c], v[3 * k + c]) << k;
      ASSERT_EQ(r[Field::spin_x + c], w[3 * k + c]) << k;
    }
    ASSERT_EQ(r[Field::body_radius], radius[k]) << k;
    ASSERT_EQ(r[Field::body_mass], mass[k]) << k;
  }
  std::size_t compared = 0, capped = 0;
  for (int variant = 0; variant < 8; ++variant) {  // (4 to 7: body j a plane wall moving along z)
    LaneBodies bodies{records};
    bodies.plane = variant >= 4;
    bodies.plane_velocity_z = variant == 5 ? -0.7 : 0.0;
    LaneLaws laws;
    laws.marshall_rolling = variant % 2 == 1;
    laws.cohesive = variant % 4 != 2;
    laws.full_radius_slip = variant == 3;
    laws.normal_damping = variant % 4 >= 2 ? 1.5 : 0.0;
    laws.tangential_damping_ratio = variant % 4 >= 2 ? 0.5 : 0.0;
    laws.twisting_friction = variant % 4 == 3 ? 0.02 : -1.0;
    laws.shear_modulus = 31.0;
    laws.sliding_friction = 0.3;
    laws.rolling_friction = 0.05;
    laws.rolling_stiffness = 20.0;
    laws.rolling_damping = variant == 1 ? 0.2 : 0.0;
    laws.critical_rolling_displacement = 0.01;
    const PairBlock input = random_block(rng, PairBlock::capacity - 3, particles);  // a remainder for the vector loops
    PairBlock reference = input;
    set_uniform_lanes(laws, reference);
    run_contact_lanes(laws, 1e-3, bodies, reference, LaneIsa::baseline);
    const std::vector<double> expected = lane_outputs(reference);
    for (int k = 0; k < reference.lanes; ++k) capped += reference.slipping[k] != 0.0;
    for (LaneIsa isa : {LaneIsa::avx2, LaneIsa::avx512}) {
      if (!lane_isa_available(isa)) continue;
      PairBlock b = input;
      set_uniform_lanes(laws, b);
      run_contact_lanes(laws, 1e-3, bodies, b, isa);
      const std::vector<double> got = lane_outputs(b);
      ASSERT_EQ(std::memcmp(got.data(), expected.data(), got.size() * sizeof(double)), 0)
          << lane_isa_name(isa) << ", law variant " << variant;
      ++compared;
    }
  }
  std::printf(
      "contact lanes: %zu instruction-set comparisons against the baseline (best here: %s), %zu lanes slipping\n",
      compared, lane_isa_name(best_lane_isa()), capped);
  EXPECT_GT(capped, 50u);  // the limits were reached

  // geometry: pairs of a 100 × 80 nm periodic box, some positions far outside it
  const Box box{100.0, 80.0};
  std::vector<Vec3> x(particles);
  for (int k = 0; k < particles; ++k) {  // (the draws in a stated order: z, y, x)
    const double z = 30.0 * u(rng);
    const double y = k % 7 == 0 ? 250.0 * u(rng) : 40.0 * (u(rng) + 1.0);
    x[static_cast<std::size_t>(k)] = Vec3(k % 5 == 0 ? 350.0 * u(rng) : 50.0 * (u(rng) + 1.0), y, z);
  }
  std::vector<PairIndex> pairs;
  for (std::uint32_t a = 0; a < static_cast<std::uint32_t>(particles) && pairs.size() < PairBlock::capacity; ++a)
    pairs.push_back({a, (a * 13 + 5) % static_cast<std::uint32_t>(particles) == a
                            ? (a + 1) % particles
                            : (a * 13 + 5) % static_cast<std::uint32_t>(particles)});
  const int n = static_cast<int>(pairs.size()) - 3;  // (a remainder for the vector loops)
  const double range = 1.3;
  std::vector<double> bodies(4 * particles);
  pack_bodies(x.data()->data(), radius.data(), 0, particles, bodies.data());
  for (LaneIsa isa : {LaneIsa::baseline, LaneIsa::avx2, LaneIsa::avx512}) {
    if (!lane_isa_available(isa)) continue;
    PairGeometry g;
    std::fill(std::begin(g.nx), std::end(g.nx), -7.0);  // (the slots past n must stay as they were)
    run_geometry_lanes(pairs.data(), n, bodies.data(), box.length_x_nm, box.length_y_nm, range, g, nullptr, isa);
    for (int s = n; s < PairBlock::capacity; ++s) ASSERT_EQ(g.nx[s], -7.0) << lane_isa_name(isa) << ", slot " << s;
    {  // with columns to prefetch (a hint: the same geometry, nothing else written)
      std::vector<double> column(PairBlock::capacity, 3.0);
      BlockPrefetch prefetch;
      for (; prefetch.n < BlockPrefetch::max_columns; ++prefetch.n) prefetch.column[prefetch.n] = column.data();
      PairGeometry h;
      std::fill(std::begin(h.nx), std::end(h.nx), -7.0);
      run_geometry_lanes(pairs.data(), n, bodies.data(), box.length_x_nm, box.length_y_nm, range, h, &prefetch, isa);
      prefetch_columns(prefetch, n);
      for (const auto field : {&PairGeometry::nx, &PairGeometry::ny, &PairGeometry::nz, &PairGeometry::approach,
                               &PairGeometry::distance2, &PairGeometry::reach2})
        ASSERT_EQ(std::memcmp(g.*field, h.*field, static_cast<std::size_t>(n) * sizeof(double)), 0)
            << lane_isa_name(isa) << ": the geometry with prefetches";
      for (int s = n; s < PairBlock::capacity; ++s) ASSERT_EQ(h.nx[s], -7.0) << lane_isa_name(isa) << ", slot " << s;
      ASSERT_TRUE(std::all_of(column.begin(), column.end(), [](double entry) { return entry == 3.0; }));
    }
    for (int s = 0; s < n; ++s) {
      const std::uint32_t i = pairs[static_cast<std::size_t>(s)].i, j = pairs[static_cast<std::size_t>(s)].j;
      const Vec3 d = box.separation(x[i], x[j]);
      const ContactGeometry ref = contact_normal_geometry(d, radius[i], radius[j]);
      const double reach = radius[i] + radius[j] + range;
      const double got[6] = {g.nx[s], g.ny[s], g.nz[s], g.approach[s], g.distance2[s], g.reach2[s]};
      const double want[6] = {ref.normal.x(),  ref.normal.y(),  ref.normal.z(),
                              ref.approach_nm, d.squaredNorm(), reach * reach};
      ASSERT_EQ(std::memcmp(got, want, sizeof(got)), 0) << lane_isa_name(isa) << ", pair " << s;
    }
  }
}

namespace {
// A normal-law lane kernel run(isa, out) on the baseline and on every other instruction set the
// CPU has: the same bits in every output (gtest failure otherwise); returns the baseline's.
template <class Run>
NormalLanes on_every_isa(int n, Run&& run) {
  NormalLanes reference;
  run(LaneIsa::baseline, reference);
  for (LaneIsa isa : {LaneIsa::avx2, LaneIsa::avx512}) {
    if (!lane_isa_available(isa)) continue;
    NormalLanes got;
    run(isa, got);
    for (const auto member : {&NormalLanes::force, &NormalLanes::stiffness, &NormalLanes::energy,
                              &NormalLanes::contact_radius, &NormalLanes::pull_off_force,
                              &NormalLanes::zero_load_radius, &NormalLanes::loss, &NormalLanes::event,
                              &NormalLanes::bonded, &NormalLanes::in_contact, &NormalLanes::fixup})
      EXPECT_EQ(std::memcmp(got.*member, reference.*member, static_cast<std::size_t>(n) * sizeof(double)), 0)
          << lane_isa_name(isa);
  }
  return reference;
}
// Whether slot s of the lanes holds the law's response and bonded flag, bit for bit.
bool same_response(const NormalLanes& l, int s, const NormalResponse& want, bool bonded) {
  const double want_values[] = {want.force_nN,
                                want.stiffness_nN_per_nm,
                                want.stored_energy_aJ,
                                want.contact_radius_nm,
                                want.pull_off_force_nN,
                                want.zero_load_contact_radius_nm,
                                want.hysteresis_loss_aJ,
                                static_cast<double>(static_cast<int>(want.event)),
                                bonded ? 1.0 : 0.0,
                                want.in_contact ? 1.0 : 0.0};
  const double got_values[] = {l.force[s],          l.stiffness[s],        l.energy[s], l.contact_radius[s],
                               l.pull_off_force[s], l.zero_load_radius[s], l.loss[s],   l.event[s],
                               l.bonded[s],         l.in_contact[s]};
  return std::memcmp(got_values, want_values, sizeof(got_values)) == 0;
}
}  // namespace

// The tabulated law's lanes (run_table_lanes) on every instruction set against the law itself
// (TabulatedNormal::evaluate, the per-contact path): random pairs of a Maugis–Dugdale table (a van
// der Waals tail before jump-in, jumps on both branches) whose columns hold the piece of a
// previous step, now moved by up to ±0.3 nm — so that slots stay in their piece, leave it, cross
// a jump, form and break bonds, lie beyond the cutoff, go beyond the table's compression, or
// have no columns yet. A slot the lanes answer must carry the law's response bit for bit, and
// the law must not have needed to rebuild its piece there; every other slot must be marked.
// Every third and fourth round no pair is bonded (a tail block: the unbonded lanes), in the
// fourth none reaches jump-in either (the unbonded lanes' outputs are the answer).
TEST(PairLanes, TableLanesGiveTheLawsBits) {
  const auto fe = std::make_shared<const table::TableInterpolator>(
      table::read_table(std::string(MADEM_SOURCE_DIR) + "/tables/silica_fe_w7.h5"), "silica_fe_w7.h5");
  std::mt19937_64 rng(2323);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = NormalLanes::capacity - 5;  // a remainder for the vector loops
  std::size_t answered = 0, marked = 0, events = 0, tail = 0, separated = 0, beyond = 0;
  std::size_t unbonded_answered = 0, unbonded_formed = 0;
  for (int round = 0; round < 60; ++round) {
  const bool none_bonded = round % 4 >= 2, none_bonds = round % 4 == 3;
  NormalLawSpec spec;  // the shipped FE table (Sauer–Li: a tail) and a Maugis–Dugdale table, by turns
  spec.name = "tabulated";
  spec.table = round % 2 == 0 ? fe : test::silica_interpolator(table::AnalyticLaw::maugis_dugdale);
  spec.table_pair = "particle-particle";
  const auto law = make_normal_law(spec);
  const table::PairInterpolator& t = *law->table();
  {
    TableColumns c;
    c.resize(static_cast<std::size_t>(n));
    std::vector<double> was(static_cast<std::size_t>(n));  // the bonded flags (1/0)
    std::vector<double> approach(static_cast<std::size_t>(n)), radius(static_cast<std::size_t>(n));
    std::vector<LawCache> caches(static_cast<std::size_t>(n));
    std::vector<bool> was_bonded(static_cast<std::size_t>(n));
    for (int s = 0; s < n; ++s) {
      const std::size_t q = static_cast<std::size_t>(s);
      const double R = t.min_radius_nm() + (t.max_radius_nm() - t.min_radius_nm()) * u(rng);
      radius[q] = R;
      LawCache k = law->cache(R);
      const double lo = t.cutoff_approach_nm(R) - 0.3, hi = t.max_approach_nm(R);
      bool bonded = !none_bonded && u(rng) < 0.5;
      double before = s % 11 == 0 ? hi - 0.05 * u(rng) : lo + (hi - lo) * u(rng) * u(rng);
      if (s % 7 == 1) {  // just before a jump: unbonded below jump-in, bonded above pull-off
        bonded = !none_bonded && s % 2 == 0;
        before = bonded ? t.pull_off_approach_nm(R) + 0.01 * u(rng) : t.jump_in_approach_nm(R) - 0.01 * u(rng);
      }
      if (none_bonded) before = std::min(before, std::nextafter(t.jump_in_approach_nm(R), -1.0));  // (stays unbonded)
      if (s % 13 == 0) {
        c.clear(q);  // not yet filled
      } else {
        (void)law->evaluate(k, std::min(before, hi), bonded);  // the previous step's piece
        c.store(q, k);
      }
      caches[q] = k;
      was_bonded[q] = bonded;
      was[q] = bonded ? 1.0 : 0.0;
      approach[q] = s % 7 == 1 ? before + (bonded ? -0.02 : 0.02) * u(rng)
                               : before + 0.3 * (2.0 * u(rng) - 1.0) * (s % 3 == 0 ? 1.0 : 0.01);
      if (none_bonds) approach[q] = std::min(approach[q], std::nextafter(t.jump_in_approach_nm(R), -1.0));
    }
    const NormalLanes reference = on_every_isa(n, [&](LaneIsa isa, NormalLanes& out) {
      run_table_lanes(c, 0, n, was.data(), approach.data(), out, isa);
    });
    for (int s = 0; s < n; ++s) {
      const std::size_t q = static_cast<std::size_t>(s);
      LawCache k = caches[q];
      const table::BlendedPiece piece = std::get<TabulatedCache>(k.law).hint.piece;
      bool bonded = was_bonded[q];
      NormalResponse want;
      bool threw = false;
      try {
        want = law->evaluate(k, approach[q], bonded);
      } catch (const OutOfTableRange&) {
        threw = true;
      }
      const table::BlendedPiece& after = std::get<TabulatedCache>(k.law).hint.piece;
      const bool rebuilt = !c.filled(q) || after.key != piece.key || std::memcmp(&after.lo, &piece.lo, 2 * sizeof(double)) != 0;
      beyond += threw;
      events += !threw && want.event != BondEvent::none;  // (through the law: the branch, so the piece, changes)
      unbonded_formed += none_bonded && !threw && want.event == BondEvent::formed;
      if (reference.fixup[s] != 0.0) {
        ++marked;
        continue;
      }
      ASSERT_FALSE(threw || rebuilt) << "slot " << s << ": answered by the lanes, but the law " << (threw ? "threw" : "rebuilt its piece");
      ASSERT_TRUE(same_response(reference, s, want, bonded)) << "slot " << s;
      ++answered;
      unbonded_answered += none_bonded;
      tail += !bonded && want.force_nN != 0.0;
      separated += !bonded && want.force_nN == 0.0 && want.stored_energy_aJ == 0.0;
    }
  }
  }
  std::printf("table lanes: %zu slots answered (%zu in the tail, %zu separated), %zu marked (%zu beyond the "
              "compression), %zu bond events\n",
              answered, tail, separated, marked, beyond, events);
  EXPECT_GT(answered, 2000u);
  EXPECT_GT(events, 50u);
  EXPECT_GT(tail, 200u);
  EXPECT_GT(separated, 50u);
  EXPECT_GT(marked, 200u);
  EXPECT_GT(beyond, 20u);
  std::printf("blocks without bonds: %zu slots answered, %zu bonds formed (marked)\n", unbonded_answered,
              unbonded_formed);
  EXPECT_GT(unbonded_answered, 1000u);
  EXPECT_GT(unbonded_formed, 10u);
}

// The pair loop's slot lanes (run_live_lanes, run_booking_lanes) on every instruction set give
// the baseline's bits: random histories (bonded or not, springs stored or released, with and
// without a normal record), random reach and normal responses (in contact or not, events).
TEST(PairLanes, SlotLanesGiveTheBaselineBitsOnEveryInstructionSet) {
  std::mt19937_64 rng(2324);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = PairBlock::capacity - 3;
  const std::size_t first = PairBlock::capacity;  // the block's first pair: not the columns' first
  PairState state;
  state.resize(first + static_cast<std::size_t>(n));
  for (std::size_t q = 0; q < state.size(); ++q) {
    ContactHistory h;
    h.bonded = u(rng) < 0.4;
    h.has_previous = u(rng) < 0.8;
    h.compressive = u(rng) < 0.5;
    h.slipping = u(rng) < 0.3;
    const bool springs = u(rng) < 0.5;
    h.sliding_force = test::random_vec3(u, rng);
    h.rolling_displacement = test::random_vec3(u, rng);
    h.twist_angle = u(rng);
    if (u(rng) < 0.15) {  // springs of zeros, one −0.0 (a tail's springs become +0.0 even so)
      h.sliding_force = h.rolling_displacement = Vec3::Zero();
      h.twist_angle = -0.0;
    }
    h.stored_sliding = springs ? u(rng) : 0.0;
    h.stored_rolling = springs && u(rng) < 0.5 ? u(rng) : 0.0;
    h.stored_twisting = springs && u(rng) < 0.5 ? u(rng) : 0.0;
    h.previous_approach_nm = u(rng) - 0.5;
    h.previous_normal_force_nN = 10.0 * (u(rng) - 0.5);
    h.previous_normal_energy_aJ = u(rng);
    const bool clear = u(rng) < 0.1;  // (springs of +0.0, flagged so: what finish_slots leaves on a tail)
    if (clear) {
      h.sliding_force = h.rolling_displacement = Vec3::Zero();
      h.twist_angle = h.stored_sliding = h.stored_rolling = h.stored_twisting = 0.0;
    }
    state.set(q, h);
    if (clear) state.flags[q] |= PairState::springs_clear;
  }
  PairGeometry g;
  NormalLanes nl;
  for (int s = 0; s < n; ++s) {
    g.distance2[s] = 400.0 * u(rng);
    g.reach2[s] = 400.0 * u(rng);
    g.approach[s] = u(rng) - 0.5;
    nl.force[s] = 10.0 * (u(rng) - 0.5);
    nl.energy[s] = u(rng);
    nl.in_contact[s] = nl.bonded[s] = u(rng) < 0.5 ? 1.0 : 0.0;
    nl.event[s] = u(rng) < 0.2 ? (nl.bonded[s] != 0.0 ? 1.0 : -1.0) : 0.0;
  }
  auto run = [&](LaneIsa isa, bool contact_lanes) {
    PairState st = state;
    SlotLanes sl;
    run_live_lanes(st, first, n, g, sl, isa);
    run_booking_lanes(contact_lanes, st, first, n, g, nl, sl, isa);
    std::vector<double> out;
    for (const auto member : {&SlotLanes::live, &SlotLanes::was_bonded, &SlotLanes::had_previous,
                              &SlotLanes::was_compressive, &SlotLanes::was_slipping, &SlotLanes::kind,
                              &SlotLanes::hysteresis, &SlotLanes::springs_clear})
      out.insert(out.end(), sl.*member, sl.*member + n);
    for (int f = 0; f < PairState::fields; ++f) {
      const std::vector<double> c = field_values(st, static_cast<PairState::Field>(f));
      out.insert(out.end(), c.begin(), c.end());
    }
    return out;
  };
  std::size_t compared = 0;
  for (bool contact_lanes : {true, false}) {
    const std::vector<double> reference = run(LaneIsa::baseline, contact_lanes);
    std::size_t kinds[4] = {0, 0, 0, 0};
    for (int s = 0; s < n; ++s) ++kinds[static_cast<int>(reference[static_cast<std::size_t>(5 * n + s)])];
    for (int k = 0; k < 4; ++k) {  // every kind of slot (none for the lanes without them)
      if (k == SlotLanes::lane && !contact_lanes) EXPECT_EQ(kinds[k], 0u);
      else EXPECT_GT(kinds[k], 5u) << "kind " << k;
    }
    // against the definition (ContactModel::tail): a tail slot's seven springs are released to
    // +0.0, every other slot's springs are as they were
    const std::size_t spring_fields[] = {PairState::sliding_x, PairState::sliding_y, PairState::sliding_z,
                                         PairState::rolling_x, PairState::rolling_y, PairState::rolling_z,
                                         PairState::twist};
    std::size_t released = 0, negative_zeros = 0;
    for (int s = 0; s < n; ++s) {
      const bool tail = reference[static_cast<std::size_t>(5 * n + s)] == SlotLanes::tail;
      for (const std::size_t f : spring_fields) {
        const std::size_t q = first + static_cast<std::size_t>(s);  // (the run's fields: every slot of the state)
        const double got = reference[8 * static_cast<std::size_t>(n) + f * state.size() + q];
        const double before = state(static_cast<PairState::Field>(f), q);
        const double want = tail ? 0.0 : before;
        ASSERT_EQ(std::memcmp(&got, &want, sizeof got), 0) << "slot " << s << ", field " << f;
        released += tail && !(before == 0.0 && !std::signbit(before)) ? 1 : 0;
        negative_zeros += tail && before == 0.0 && std::signbit(before) ? 1 : 0;
      }
    }
    std::size_t flagged = 0;  // the flag's lane value, and tails among the flagged slots
    for (int s = 0; s < n; ++s) {
      const std::size_t q = first + static_cast<std::size_t>(s);
      const double clear = (state.flags[q] & PairState::springs_clear) != 0 ? 1.0 : 0.0;
      ASSERT_EQ(reference[7 * static_cast<std::size_t>(n) + static_cast<std::size_t>(s)], clear) << "slot " << s;
      flagged += clear != 0.0 && reference[static_cast<std::size_t>(5 * n + s)] == SlotLanes::tail ? 1 : 0;
    }
    EXPECT_GT(flagged, 0u);
    EXPECT_GT(released, 20u);       // (tails' springs that were not +0.0)
    EXPECT_GT(negative_zeros, 0u);  // (of them −0.0)
    for (LaneIsa isa : {LaneIsa::avx2, LaneIsa::avx512}) {
      if (!lane_isa_available(isa)) continue;
      const std::vector<double> got = run(isa, contact_lanes);
      ASSERT_EQ(got.size(), reference.size());
      ASSERT_EQ(std::memcmp(got.data(), reference.data(), got.size() * sizeof(double)), 0) << lane_isa_name(isa);
      ++compared;
    }
  }
  std::printf("slot lanes: %zu instruction-set comparisons against the baseline\n", compared);
}

// The counts of live slots the normal lanes left (count_left_by_lanes) and of complete() slots
// (count_complete_slots), on every instruction set against plain counts, for every block length
// up to a full block (kinds as the booking lanes give them: a slot out of range is not live).
TEST(PairLanes, SlotCountsAreThePlainCounts) {
  std::mt19937_64 rng(2326);
  SlotLanes sl;
  NormalLanes nl;
  for (int s = 0; s < PairBlock::capacity; ++s) {
    sl.live[s] = rng() % 4u != 0 ? 1.0 : 0.0;
    nl.fixup[s] = rng() % 5u == 0 ? 1.0 : 0.0;
    sl.kind[s] = sl.live[s] == 0.0 ? SlotLanes::out : static_cast<double>(1u + rng() % 3u);
  }
  for (int n = 0; n <= PairBlock::capacity; ++n) {
    int left = 0, complete = 0;
    for (int s = 0; s < n; ++s) {
      left += sl.live[s] != 0.0 && nl.fixup[s] != 0.0 ? 1 : 0;
      complete += sl.kind[s] == SlotLanes::complete ? 1 : 0;
    }
    for (LaneIsa isa : {LaneIsa::baseline, LaneIsa::avx2, LaneIsa::avx512}) {
      if (!lane_isa_available(isa)) continue;
      ASSERT_EQ(count_left_by_lanes(sl, nl, n, isa), left) << lane_isa_name(isa) << ", n " << n;
      ASSERT_EQ(count_complete_slots(sl, n, isa), complete) << lane_isa_name(isa) << ", n " << n;
    }
  }
}

// Packing a block's contact slots into lanes and their springs back (pack_contact_lanes,
// unpack_contact_springs) on every instruction set against the definition: lane k is the k-th
// slot of kind `lane`, with that slot's inputs and its pair's columns; the way back writes the
// lanes' springs into exactly those slots' columns. Blocks of every length class (a partial
// group of eight, one, a full block), none to all slots in contact, and the block at the
// columns' very end (AVX-512's masked loads must not read past it).
TEST(PairLanes, PackAndUnpackMoveExactlyTheContactSlots) {
  using P = PairState;
  std::mt19937_64 rng(2325);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::size_t compared = 0;
  for (int n : {1, 7, 8, 9, 61, PairBlock::capacity - 3, PairBlock::capacity})
    for (double share : {0.0, 0.3, 0.8, 1.0}) {
      const std::size_t first = PairBlock::capacity;  // (the second block)
      PairState state;
      state.resize(first + static_cast<std::size_t>(n));  // (the block ends where the columns end)
      for (int f = 0; f < PairState::fields; ++f)
        for (std::size_t q = 0; q < state.size(); ++q) state(static_cast<PairState::Field>(f), q) = u(rng) - 0.5;
      std::vector<double> radius(state.size());
      for (double& r : radius) r = 3.0 + u(rng);
      std::vector<PairIndex> pairs(static_cast<std::size_t>(n));
      PairGeometry g;
      NormalLanes nl;
      SlotLanes sl;
      for (int s = 0; s < n; ++s) {
        pairs[static_cast<std::size_t>(s)] = {static_cast<std::uint32_t>(rng() % 100000u), static_cast<std::uint32_t>(rng() % 100000u)};
        g.nx[s] = u(rng), g.ny[s] = u(rng), g.nz[s] = u(rng), g.approach[s] = u(rng);
        nl.force[s] = u(rng), nl.contact_radius[s] = u(rng), nl.pull_off_force[s] = u(rng);
        sl.was_compressive[s] = u(rng) < 0.5 ? 1.0 : 0.0, sl.was_slipping[s] = u(rng) < 0.5 ? 1.0 : 0.0;
        const double other = rng() % 3u == 0 ? SlotLanes::out : (rng() % 2u ? SlotLanes::tail : SlotLanes::complete);
        sl.kind[s] = u(rng) < share ? SlotLanes::lane : other;
      }
      std::vector<int> want_slot;
      for (int s = 0; s < n; ++s)
        if (sl.kind[s] == SlotLanes::lane) want_slot.push_back(s);
      for (LaneIsa isa : {LaneIsa::baseline, LaneIsa::avx2, LaneIsa::avx512}) {
        if (!lane_isa_available(isa)) continue;
        for (bool with_radius : {true, false}) {
          PairBlock b;
          for (double& r : b.radius) r = -1.0;
          int lane_slot[PairBlock::capacity];
          pack_contact_lanes(pairs.data(), with_radius ? radius.data() + first : nullptr, state, first, n, g, nl, sl, b, lane_slot,
                             isa);
          const std::string where = std::string(lane_isa_name(isa)) + ", n " + std::to_string(n) + ", share " + std::to_string(share);
          ASSERT_EQ(b.lanes, static_cast<int>(want_slot.size())) << where;
          for (int k = 0; k < b.lanes; ++k) {
            const int s = want_slot[static_cast<std::size_t>(k)];
            const std::size_t q = first + static_cast<std::size_t>(s);
            ASSERT_EQ(lane_slot[k], s) << where;
            ASSERT_EQ(b.i[k], static_cast<std::int32_t>(pairs[static_cast<std::size_t>(s)].i)) << where;
            ASSERT_EQ(b.j[k], static_cast<std::int32_t>(pairs[static_cast<std::size_t>(s)].j)) << where;
            const double got[] = {b.nx[k], b.ny[k], b.nz[k], b.approach[k], b.force[k], b.contact_radius[k],
                                  b.pull_off_force[k], b.was_compressive[k], b.was_slipping[k], b.radius[k],
                                  b.sliding_x[k], b.sliding_y[k], b.sliding_z[k], b.stored_sliding[k],
                                  b.rolling_x[k], b.rolling_y[k], b.rolling_z[k], b.stored_rolling[k],
                                  b.twist[k], b.stored_twisting[k]};
            const double want[] = {g.nx[s], g.ny[s], g.nz[s], g.approach[s], nl.force[s], nl.contact_radius[s],
                                   nl.pull_off_force[s], sl.was_compressive[s], sl.was_slipping[s],
                                   with_radius ? radius[q] : -1.0, state(P::sliding_x, q), state(P::sliding_y, q),
                                   state(P::sliding_z, q), state(P::stored_sliding, q), state(P::rolling_x, q),
                                   state(P::rolling_y, q), state(P::rolling_z, q), state(P::stored_rolling, q),
                                   state(P::twist, q), state(P::stored_twisting, q)};
            ASSERT_EQ(std::memcmp(got, want, sizeof(got)), 0) << where << ", lane " << k;
          }
          // the way back: new springs in the lanes, only their slots' columns change
          double* spring[] = {b.sliding_x, b.sliding_y, b.sliding_z, b.stored_sliding, b.rolling_x,
                              b.rolling_y, b.rolling_z, b.stored_rolling, b.twist,     b.stored_twisting};
          for (int f = 0; f < 10; ++f)
            for (int k = 0; k < b.lanes; ++k) spring[f][k] = 100.0 * f + k + 0.25;
          PairState back = state;
          unpack_contact_springs(b, sl, first, n, back, isa);
          const P::Field spring_field[] = {P::sliding_x, P::sliding_y,      P::sliding_z, P::stored_sliding,
                                           P::rolling_x, P::rolling_y,      P::rolling_z, P::stored_rolling,
                                           P::twist,     P::stored_twisting};
          for (int f = 0; f < 10; ++f) {
            std::vector<double> want = field_values(state, spring_field[f]);
            for (std::size_t k = 0; k < want_slot.size(); ++k)
              want[first + static_cast<std::size_t>(want_slot[k])] = 100.0 * f + static_cast<double>(k) + 0.25;
            ASSERT_EQ(field_values(back, spring_field[f]), want) << where << ", spring column " << f;
          }
          ASSERT_EQ(field_values(back, P::previous_approach), field_values(state, P::previous_approach)) << where;
          ++compared;
        }
      }
    }
  std::printf("pack/unpack: %zu blocks compared with the definition\n", compared);
}

// Pass (c) (finish_slots) on every instruction set against its definition, written out here
// slot by slot: random blocks of every kind mix, the lanes' outputs random, with and without
// complete() slots (the direct sum and the per-slot energies). Every slot's load, force-chain
// record, flags and energy bit for bit, the sum in slot order, the lists, nothing past the block.
TEST(PairLanes, FinishSlotsWritesWhatEachSlotKindDefines) {
  std::mt19937_64 rng(4711);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto bit = [&] { return rng() % 2u ? 1.0 : 0.0; };
  std::size_t compared = 0;
  for (int n : {1, 7, 8, 9, 61, PairBlock::capacity - 3, PairBlock::capacity})
    for (double share : {0.0, 0.3, 0.8, 1.0})
      for (bool with_complete : {false, true}) {
        PairBlock b;
        PairGeometry g;
        NormalLanes nl;
        SlotLanes sl;
        std::vector<int> lane_of(static_cast<std::size_t>(n), -1);
        int lanes = 0;
        for (int s = 0; s < n; ++s) {
          g.nx[s] = u(rng), g.ny[s] = u(rng), g.nz[s] = u(rng);
          nl.force[s] = u(rng), nl.energy[s] = u(rng), nl.bonded[s] = bit();
          nl.event[s] = static_cast<double>(static_cast<int>(rng() % 3u) - 1);
          sl.was_compressive[s] = bit(), sl.was_slipping[s] = bit(), sl.hysteresis[s] = u(rng);
          double kind = rng() % 2u ? SlotLanes::out : SlotLanes::tail;
          if (with_complete && rng() % 4u == 0) kind = SlotLanes::complete;
          if (u(rng) * 0.5 + 0.5 < share) kind = SlotLanes::lane;
          sl.kind[s] = kind;
          if (kind == SlotLanes::lane) lane_of[static_cast<std::size_t>(s)] = lanes++;
        }
        double* out[] = {b.fx, b.fy, b.fz, b.tix, b.tiy, b.tiz, b.tjx, b.tjy, b.tjz, b.normal_force, b.sliding_force,
                         b.stored_sliding, b.stored_rolling, b.stored_twisting, b.dissipated_sliding,
                         b.dissipated_rolling, b.dissipated_twisting, b.dissipated_damping};
        for (double* column : out)
          for (int k = 0; k < PairBlock::capacity; ++k) column[k] = u(rng);
        for (int k = 0; k < PairBlock::capacity; ++k) b.compressive[k] = bit(), b.slipping[k] = bit();
        b.lanes = lanes;
        const bool any_complete = std::any_of(sl.kind, sl.kind + n, [](double k) { return k == SlotLanes::complete; });
        std::vector<std::uint8_t> flags_before(static_cast<std::size_t>(n) + 8);
        for (auto& f : flags_before) f = static_cast<std::uint8_t>(rng() % 16u);
        // the definition
        std::vector<double> want_load(9 * static_cast<std::size_t>(n));
        std::vector<PairForce> want_chain(static_cast<std::size_t>(n));
        std::vector<ContactEnergy> want_energy(static_cast<std::size_t>(n));
        std::vector<std::uint8_t> want_flags = flags_before;
        std::vector<int> want_events, want_complete;
        ContactEnergy start;
        start.stored_normal = 0.5, start.sliding = 2.0, start.damping = 0.125;
        ContactEnergy want_sum = start;
        for (int s = 0; s < n; ++s) {
          const std::size_t us = static_cast<std::size_t>(s);
          const bool tail = sl.kind[s] == SlotLanes::tail, lane = sl.kind[s] == SlotLanes::lane;
          const int k = lane_of[us];
          const double F = nl.force[s];
          double* l = want_load.data() + 9 * us;
          if (lane)
            for (int c = 0; c < 9; ++c) l[c] = out[c][k];
          else if (tail)
            l[0] = F * g.nx[s], l[1] = F * g.ny[s], l[2] = F * g.nz[s];
          if (lane) want_chain[us] = {b.normal_force[k], b.sliding_force[k], true};
          else if (tail) want_chain[us] = {F, 0.0, false};
          ContactEnergy& e = want_energy[us];
          e.hysteresis = sl.hysteresis[s];
          if (tail || lane) e.stored_normal = nl.energy[s];
          if (lane) {
            e.stored_sliding = b.stored_sliding[k], e.stored_rolling = b.stored_rolling[k];
            e.stored_twisting = b.stored_twisting[k], e.sliding = b.dissipated_sliding[k];
            e.rolling = b.dissipated_rolling[k], e.twisting = b.dissipated_twisting[k], e.damping = b.dissipated_damping[k];
          }
          want_sum += e;
          if (tail)
            want_flags[us] = PairState::has_previous | PairState::springs_clear | (F > 0.0 ? PairState::compressive : 0);
          if (lane) {
            const bool compressive = b.compressive[k] != 0.0, slipping = b.slipping[k] != 0.0;
            want_flags[us] = PairState::has_previous | (nl.bonded[s] != 0.0 ? PairState::bonded : 0) |
                             (compressive ? PairState::compressive : 0) | (slipping ? PairState::slipping : 0);
            if (nl.event[s] != 0.0 || compressive != (sl.was_compressive[s] != 0.0) ||
                slipping != (sl.was_slipping[s] != 0.0))
              want_events.push_back(s);
          }
          if (sl.kind[s] == SlotLanes::complete) want_complete.push_back(s);
        }
        for (LaneIsa isa : {LaneIsa::baseline, LaneIsa::avx2, LaneIsa::avx512}) {
          if (!lane_isa_available(isa)) continue;
          for (const auto& [direct, stream] :  // (stream: stores past the caches, the same records)
               {std::pair{true, false}, std::pair{true, true}, std::pair{false, false}, std::pair{false, true}}) {
            if (direct && any_complete) continue;  // (finish_slots' precondition)
            const std::string where = std::string(lane_isa_name(isa)) + ", n " + std::to_string(n) + ", share " +
                                      std::to_string(share) + (direct ? ", direct sum" : ", per slot") +
                                      (stream ? ", streamed" : "");
            // (one slot past the block; aligned as the engine's loads, which streaming stores need)
            std::vector<double, CacheLineAllocator<double>> load(9 * static_cast<std::size_t>(n) + 9, -7.0);
            std::vector<PairForce, CacheLineAllocator<PairForce>> chain(static_cast<std::size_t>(n) + 1,
                                                                        PairForce{-7.0, -7.0, true});
            std::vector<std::uint8_t> flags = flags_before;
            std::vector<ContactEnergy> energy(PairBlock::capacity);
            int event_slot[PairBlock::capacity], complete_slot[PairBlock::capacity];
            SlotResults r{load.data(), chain.data(), flags.data(), event_slot, complete_slot};
            r.stream_loads = stream;
            ContactEnergy sum = start;
            finish_slots(b, g, nl, sl, n, direct ? &sum : nullptr, energy.data(), r, isa);
            ASSERT_EQ(std::memcmp(load.data(), want_load.data(), want_load.size() * sizeof(double)), 0) << where;
            for (std::size_t c = want_load.size(); c < load.size(); ++c) ASSERT_EQ(load[c], -7.0) << where;
            for (int s = 0; s <= n; ++s) {
              const PairForce& want = s < n ? want_chain[static_cast<std::size_t>(s)] : PairForce{-7.0, -7.0, true};
              const PairForce& got = chain[static_cast<std::size_t>(s)];
              ASSERT_TRUE(std::memcmp(&got.normal_force_nN, &want.normal_force_nN, 2 * sizeof(double)) == 0 &&
                          got.in_contact == want.in_contact)
                  << where << ", slot " << s;
            }
            ASSERT_EQ(flags, want_flags) << where;
            ASSERT_EQ(std::vector<int>(event_slot, event_slot + r.n_events), want_events) << where;
            ASSERT_EQ(std::vector<int>(complete_slot, complete_slot + r.n_complete), want_complete) << where;
            if (direct) {
              ASSERT_EQ(std::memcmp(&sum, &want_sum, sizeof sum), 0) << where;
            } else {
              ASSERT_EQ(std::memcmp(&sum, &start, sizeof sum), 0) << where;
              ASSERT_EQ(std::memcmp(energy.data(), want_energy.data(), want_energy.size() * sizeof(ContactEnergy)), 0)
                  << where;
            }
            ++compared;
          }
        }
      }
  std::printf("finish_slots: %zu blocks compared with the definition\n", compared);
}

// The JKR law's lanes (run_jkr_lanes) on every instruction set against the law itself
// (JKRNormal::evaluate): random pairs (R* 3.5–6.5 nm, silica, w = 7 w0), bonded or not, δ from
// below the pull-off distance to deep compression, about a tenth of the columns not yet filled.
// A slot the lanes answer must carry the law's response bit for bit (and have its columns).
TEST(PairLanes, JkrLanesGiveTheLawsBits) {
  NormalLawSpec spec;
  spec.name = "jkr";
  spec.effective_modulus_GPa = contact_theory::effective_modulus_GPa(test::silica_material, test::silica_material);
  spec.work_of_adhesion = 7 * 0.10962;
  const auto law = make_normal_law(spec);
  ASSERT_TRUE(law->jkr_lanes());
  std::mt19937_64 rng(2325);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = NormalLanes::capacity - 7;
  std::size_t answered = 0, marked = 0, events = 0, in_contact = 0, filled_marked = 0;
  for (int round = 0; round < 60; ++round) {
    JkrColumns c;
    c.resize(static_cast<std::size_t>(n));
    std::vector<double> was(static_cast<std::size_t>(n)), approach(static_cast<std::size_t>(n));
    std::vector<LawCache> caches(static_cast<std::size_t>(n));
    for (int s = 0; s < n; ++s) {
      const std::size_t q = static_cast<std::size_t>(s);
      const double R = 3.5 + 3.0 * u(rng);
      caches[q] = law->cache(R);
      if (s % 10 != 3) c.store(q, caches[q]);  // (else not yet filled)
      was[q] = u(rng) < 0.6 ? 1.0 : 0.0;
      const double pod = law->interaction_range_nm(R);
      approach[q] = -1.2 * pod + (1.2 * pod + 1.5) * u(rng) * u(rng);
    }
    const NormalLanes reference = on_every_isa(n, [&](LaneIsa isa, NormalLanes& out) {
      run_jkr_lanes(c, 0, n, was.data(), approach.data(), out, isa);
    });
    for (int s = 0; s < n; ++s) {
      const std::size_t q = static_cast<std::size_t>(s);
      bool bonded = was[q] != 0.0;
      const NormalResponse want = law->evaluate(caches[q], approach[q], bonded);
      events += want.event != BondEvent::none;
      if (reference.fixup[s] != 0.0) {
        ++marked;
        filled_marked += c.filled(q);
        continue;
      }
      ASSERT_TRUE(c.filled(q)) << "slot " << s << ": answered without its columns";
      ASSERT_TRUE(same_response(reference, s, want, bonded)) << "slot " << s;
      ++answered;
      in_contact += bonded;
    }
  }
  // (the resolvent's trigonometric case is not reached from the law's states — a bond breaks at
  // δ = −δ_po first — so the marked slots are those without columns)
  std::printf("jkr lanes: %zu slots answered (%zu in contact), %zu marked (%zu of them with columns), %zu bond "
              "events\n",
              answered, in_contact, marked, filled_marked, events);
  EXPECT_GT(answered, 4000u);
  EXPECT_GT(in_contact, 2000u);
  EXPECT_GT(events, 200u);
  EXPECT_GT(marked, 500u);
}

// The pair fields' block layout (BlockColumns, the table columns' storage): runs copied across
// block boundaries and slots left by a shrink give what one vector per field would.
TEST(PairLanes, BlockColumnsActAsOneVectorPerField) {
  constexpr int fields = 3;
  using Store = BlockColumns<fields>;
  std::mt19937_64 rng(77);
  auto filled = [&](std::size_t n, std::vector<std::vector<double>>& plain) {
    Store s;
    s.resize(n);
    plain.assign(fields, std::vector<double>(n));
    for (int f = 0; f < fields; ++f)
      for (std::size_t q = 0; q < n; ++q) s.at(f, q) = plain[static_cast<std::size_t>(f)][q] = static_cast<double>(rng() % 1000u) + 1.0;
    return s;
  };
  auto same = [&](const Store& s, const std::vector<std::vector<double>>& plain) {
    ASSERT_EQ(s.size(), plain[0].size());
    for (int f = 0; f < fields; ++f)
      for (std::size_t q = 0; q < s.size(); ++q) ASSERT_EQ(s.at(f, q), plain[static_cast<std::size_t>(f)][q]) << f << " " << q;
  };
  for (int round = 0; round < 200; ++round) {
    const std::size_t n_from = 1 + rng() % 700u, n_to = 1 + rng() % 700u;
    std::vector<std::vector<double>> from_plain, to_plain;
    const Store from = filled(n_from, from_plain);
    Store to = filled(n_to, to_plain);
    const std::size_t at = rng() % n_from, dst = rng() % n_to;
    const std::size_t n = rng() % (std::min(n_from - at, n_to - dst) + 1);
    to.copy_run(dst, from, at, n);
    for (int f = 0; f < fields; ++f)
      std::copy_n(from_plain[static_cast<std::size_t>(f)].begin() + static_cast<std::ptrdiff_t>(at), n,
                  to_plain[static_cast<std::size_t>(f)].begin() + static_cast<std::ptrdiff_t>(dst));
    same(to, to_plain);
    // a shrink and a regrowth: the slots back are zeros, the others kept
    const std::size_t smaller = rng() % (n_to + 1), larger = smaller + rng() % 400u;
    to.resize(smaller);
    to.resize(larger);
    for (auto& c : to_plain) {
      c.resize(smaller);
      c.resize(larger, 0.0);
    }
    same(to, to_plain);
    // a field's slots of one block are contiguous, the blocks 64-byte aligned
    if (larger > 0) {
      const std::size_t q = rng() % larger, first = q - q % Store::block;
      EXPECT_EQ(to.field(1, q), to.field(1, first) + (q - first));
      EXPECT_EQ(reinterpret_cast<std::uintptr_t>(to.field(0, first)) % 64, 0u);
    }
  }
  // the lane passes take one whole block's slots only (a range across two would read the
  // second block's slots from the first's fields)
  PairState state;
  state.resize(3 * PairBlock::capacity);
  PairGeometry g{};
  SlotLanes sl;
  EXPECT_NO_THROW(run_live_lanes(state, PairBlock::capacity, PairBlock::capacity, g, sl));
  EXPECT_THROW(run_live_lanes(state, 5, 8, g, sl), std::logic_error);
  EXPECT_THROW(run_live_lanes(state, PairBlock::capacity, PairBlock::capacity + 1, g, sl), std::logic_error);
}
