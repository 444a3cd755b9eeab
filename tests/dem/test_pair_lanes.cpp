// The pair loop's lane kernel (dem/…/contact/pair_lanes.hpp) against the per-contact path
// (ContactModel::complete, EngineSettings::lane_kernel = false): a polydisperse packing driven
// onto a substrate, bit for bit after hundreds of steps (positions, spins, the pair histories,
// the energy budget, the event log), at 1 and 2 threads, for every law combination the kernel
// implements and each of its switches: SDS and Marshall rolling, normal and tangential
// dashpots, the LAMMPS slip lever arms, a given twisting friction, a non-cohesive normal law.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "support/dem_fixtures.hpp"

using namespace madem;
using namespace madem::dem;

namespace {

struct Variant {
  std::string name, normal, rolling;
  double normal_damping = 0.0, tangential_ratio = 0.0, twisting_friction = -1.0;
  bool full_radius_slip = false;
};

struct Outcome {
  Particles particles;
  std::vector<ContactHistory> histories;
  EnergyBudget energy;
  std::vector<BondEventRecord> events;
  std::size_t contacts = 0;
};

Outcome run(const Variant& v, bool lanes, int threads) {
  omp_set_num_threads(threads);
  ContactModelSpec spec = test::silica_spec(v.normal, 0.3, 0.05);
  spec.rolling = v.rolling;
  spec.friction.critical_rolling_displacement_nm = 0.05;
  spec.normal_damping_coefficient = v.normal_damping;
  spec.friction.tangential_damping_ratio = v.tangential_ratio;
  spec.friction.twisting_friction = v.twisting_friction;
  spec.full_radius_slip = v.full_radius_slip;
  const auto model = std::make_shared<const ContactModel>(spec);
  EXPECT_TRUE(model->lane_laws().has_value()) << v.name << ": not a combination of the lane kernel";
  Particles p = test::random_packing(400, 100.0, 100.0, 60.0, 11, 0.1);
  for (int k = 0; k < static_cast<int>(p.size()); ++k) {
    p.velocity[k] = Vec3(15.0 * std::sin(1.7 * k), 15.0 * std::cos(0.9 * k), 15.0 * std::sin(2.3 * k) - 5.0);
    p.angular_velocity[k] = Vec3(0.05 * std::cos(1.1 * k), 0.05 * std::sin(0.3 * k), 0.05 * std::sin(2.1 * k));
  }
  EngineSettings s;
  s.time_step_ns = 5e-4;
  s.body_acceleration = Vec3(0, 0, -8.0);
  s.lane_kernel = lanes;
  Engine e(p, Box{100.0, 100.0}, model, s);
  e.set_substrate(0.0, model);
  e.run(1000);
  return {e.particles(), e.pair_histories(), e.energy(), e.events(), e.contact_count()};
}

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0; }

void expect_identical(const Outcome& a, const Outcome& b, const std::string& what) {
  ASSERT_EQ(a.particles.size(), b.particles.size()) << what;
  for (std::size_t k = 0; k < a.particles.size(); ++k) {
    ASSERT_TRUE(same_bits(a.particles.position_nm[k], b.particles.position_nm[k])) << what << ", particle " << k;
    ASSERT_TRUE(same_bits(a.particles.angular_velocity[k], b.particles.angular_velocity[k])) << what << ", particle " << k;
  }
  ASSERT_EQ(a.histories.size(), b.histories.size()) << what;
  for (std::size_t q = 0; q < a.histories.size(); ++q) {
    const ContactHistory &x = a.histories[q], &y = b.histories[q];
    ASSERT_TRUE(x.bonded == y.bonded && x.slipping == y.slipping && x.compressive == y.compressive &&
                x.has_previous == y.has_previous && same_bits(x.sliding_force, y.sliding_force) &&
                same_bits(x.rolling_displacement, y.rolling_displacement) &&
                std::memcmp(&x.twist_angle, &y.twist_angle, sizeof(double)) == 0 &&
                std::memcmp(&x.stored_sliding, &y.stored_sliding, 3 * sizeof(double)) == 0 &&
                std::memcmp(&x.previous_approach_nm, &y.previous_approach_nm, 3 * sizeof(double)) == 0)
        << what << ", pair " << q;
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
    std::printf("%s: %zu contacts at the end, %zu formed, %zu stick-to-slip\n", v.name.c_str(), reference.contacts, formed, slip_switches);
    EXPECT_GT(reference.contacts, 10u) << v.name;
    if (v.normal != "hertz") {  // (Hertz reports no bond events)
      EXPECT_GT(formed, 50u) << v.name;
    }
    EXPECT_GT(slip_switches, 50u) << v.name;
    for (int threads : {1, 2}) expect_identical(reference, run(v, true, threads), v.name + ", lanes, " + std::to_string(threads) + " threads");
    expect_identical(reference, run(v, false, 2), v.name + ", per contact, 2 threads");
  }
  omp_set_num_threads(threads_before);
}
