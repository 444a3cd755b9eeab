// Contact sub-models under prescribed motion (displacement control): normal hysteresis from
// the table and from LAMMPS's JKR, Coulomb saturation of sliding, rolling and twisting, and
// the elastic/plastic energy split.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <utility>

#include "madem/contact_theory/jkr.hpp"
#include "madem/table/table_io.hpp"
#include "support/dem_fixtures.hpp"

using namespace madem;
using namespace madem::dem;
namespace ct = madem::contact_theory;
using units::pi;

namespace {
// Two spheres of radius R on the x axis at centre distance d, j at rest, i moving with v.
ContactGeometry pair_geometry(double R, double d, const Vec3& v_i = Vec3::Zero(), const Vec3& w_i = Vec3::Zero(),
                              const Vec3& w_j = Vec3::Zero()) {
  const double m = test::silica_density * 4.0 / 3.0 * pi * R * R * R;
  return make_contact_geometry(Vec3(d, 0, 0), v_i, Vec3::Zero(), w_i, w_j, R, R, m, m);
}

// The Mindlin spring of a JKR contact (R* = 5 nm, two R = 10 nm spheres) at approach δ:
// contact radius a, sliding limit μ|F_ne + 2F_po| (F_po = 1.5πwR*) and stiffness k_t = 8G*a.
struct MindlinLimit {
  double a, f_crit, k_t;
};
MindlinLimit mindlin_limit(const ContactModel& m, double mu, double delta) {
  const ct::AdhesivePair p{5.0, m.spec().normal.effective_modulus_GPa, m.spec().normal.work_of_adhesion};
  const double a = ct::jkr::contact_radius_from_approach_nm(p, delta);
  const double f_ne = ct::jkr::force_from_contact_radius_nN(p, a);
  return {a, mu * std::fabs(f_ne + 2.0 * 1.5 * pi * p.work_of_adhesion * 5.0),
          8.0 * m.spec().friction.shear_modulus_GPa * a};
}

struct Sweep {
  std::vector<double> delta, force;
  double hysteresis = 0.0;
  double last_bonded_delta = 0.0;
  int formed = 0, broken = 0;
};

// δ from −0.6 nm to +0.8 nm and back to −0.6 nm in steps of h (displacement control).
Sweep sweep(const ContactModel& m, double R, double h) {
  Sweep s;
  ContactHistory hist;
  auto visit = [&](double delta) {
    const ContactResult r = m.evaluate(pair_geometry(R, 2 * R - delta), hist, 1e-3);
    s.delta.push_back(delta);
    s.force.push_back(r.normal_force_nN);
    s.hysteresis += r.dissipated_hysteresis;
    if (r.event == BondEvent::formed) ++s.formed;
    if (r.event == BondEvent::broken) ++s.broken;
    if (hist.bonded) s.last_bonded_delta = delta;
  };
  for (double d = -0.6; d <= 0.8; d += h) visit(d);
  for (double d = 0.8; d >= -0.6; d -= h) visit(d);
  return s;
}

double loop_area(const Sweep& s) {
  double a = 0.0;
  for (std::size_t k = 1; k < s.delta.size(); ++k) a += 0.5 * (s.force[k] + s.force[k - 1]) * (s.delta[k] - s.delta[k - 1]);
  return a;
}
}  // namespace

TEST(NormalHysteresis, TabulatedJKRFollowsBothBranches) {
  const ContactModel m(test::silica_spec("tabulated", 0.0));
  const double R = 10.0, R_eff = 5.0;
  const ct::AdhesivePair p{R_eff, m.spec().normal.effective_modulus_GPa, m.spec().normal.work_of_adhesion};
  const double fs = pi * p.work_of_adhesion * R_eff;
  const Sweep s = sweep(m, R, 1e-4);
  EXPECT_EQ(s.formed, 1);
  EXPECT_EQ(s.broken, 1);
  const std::size_t half = s.delta.size() / 2;
  for (std::size_t k = 0; k < s.delta.size(); ++k) {
    const double d = s.delta[k];
    const bool approaching = k < half;
    if (approaching && d < -1e-9) {
      EXPECT_EQ(s.force[k], 0.0) << d;  // free branch: no force before jump-in at δ = 0
    } else if (d > 1e-3 && (approaching || d > ct::jkr::pull_off_approach_nm(p) + 0.02)) {
      const double ref = ct::jkr::force_from_approach_nN(p, d);
      EXPECT_NEAR(s.force[k], ref, 2e-3 * std::fabs(ref) + 2e-4 * fs) << d;
    }
  }
  // load-controlled minimum −1.5πwR* on the way, break at the displacement-controlled δ_c
  const double f_min = *std::min_element(s.force.begin(), s.force.end());
  EXPECT_NEAR(f_min, -1.5 * fs, 5e-3 * fs);
  EXPECT_NEAR(s.last_bonded_delta, ct::jkr::pull_off_approach_nm(p), 2e-3 * ct::maugis_length_scale_nm(p) + 1e-4);
  // the energy lost in the two jumps is the area of the loop
  EXPECT_NEAR(s.hysteresis, loop_area(s), 1e-2 * s.hysteresis);
}

TEST(NormalHysteresis, LammpsJKRBreaksAtItsPullOffDistance) {
  const ContactModel m(test::silica_spec("jkr", 0.0));
  const double R = 10.0, R_eff = 5.0;
  const double E = m.spec().normal.effective_modulus_GPa, w = m.spec().normal.work_of_adhesion;
  const double fs = pi * w * R_eff;
  const Sweep s = sweep(m, R, 1e-4);
  EXPECT_EQ(s.broken, 1);
  // LAMMPS: δ_po = (3π²/16)^{1/3} (R* γ²/E*²)^{1/3}, γ = w/2 — the load-controlled pull-off point
  const double d_po = std::cbrt(3 * pi * pi / 16) * std::cbrt(R_eff * 0.25 * w * w / (E * E));
  EXPECT_NEAR(s.last_bonded_delta, -d_po, 2e-4);
  const double f_min = *std::min_element(s.force.begin(), s.force.end());
  EXPECT_NEAR(f_min, -1.5 * fs, 1e-3 * fs);
}

TEST(Sliding, SaturatesAtCoulombLimitAndDissipatesForceTimesSlip) {
  const double mu = 0.3;
  const ContactModel m(test::silica_spec("jkr", mu));
  const double R = 10.0, d = 2 * R - 0.3, v = 1.0, dt = 1e-4;  // slip at 1 m/s along y
  ContactHistory h;
  ContactResult r;
  const int n = 20000;
  double dissipated = 0.0;
  for (int k = 0; k < n; ++k) {
    r = m.evaluate(pair_geometry(R, d, Vec3(0, v, 0)), h, dt);
    dissipated += r.dissipated_sliding;
  }
  const MindlinLimit spring = mindlin_limit(m, mu, 0.3);
  const double f_crit = spring.f_crit, k_t = spring.k_t;
  EXPECT_NEAR(r.sliding_force_nN, f_crit, 1e-12 * f_crit);
  EXPECT_NEAR(-r.force_on_i_nN.y(), f_crit, 1e-12 * f_crit);  // opposes the slip
  EXPECT_TRUE(h.slipping);
  // dissipated = F_crit × (total slip − elastic spring displacement), within 0.1 %
  const double slip = n * v * dt - f_crit / k_t;
  EXPECT_NEAR(dissipated, f_crit * slip, 1e-3 * f_crit * slip);
  EXPECT_NEAR(r.stored_sliding, 0.5 * f_crit * f_crit / k_t, 1e-12 * r.stored_sliding);
}

// The recorded stick/slip state has a 5 % band: a sliding contact whose slip wobbles (the
// spring unloads by 2 % of its limit and reloads, so the bare state alternates stick and slip
// every step) gives one stick→slip event, not one pair of events per wobble; unloading below
// 95 % of the limit gives slip→stick.
TEST(Sliding, StickSlipEventsAreLimitCrossingsNotWobblesAtTheLimit) {
  const double mu = 0.3;
  const ContactModel m(test::silica_spec("jkr", mu));
  const double R = 10.0, d = 2 * R - 0.3, dt = 1e-4;
  const MindlinLimit spring = mindlin_limit(m, mu, 0.3);
  const double f_crit = spring.f_crit, k_t = spring.k_t;
  // slip velocity (along y) that moves the spring by a fraction x of its limit in one step
  auto velocity_for = [&](double x) { return x * f_crit / k_t / dt; };
  ContactHistory h;
  int to_slip = 0, to_stick = 0, bare_switches = 0;
  bool bare = false;
  auto step = [&](double v) {
    const ContactResult r = m.evaluate(pair_geometry(R, d, Vec3(0, v, 0)), h, dt);
    to_slip += r.slip_switch == SlipSwitch::to_slip ? 1 : 0;
    to_stick += r.slip_switch == SlipSwitch::to_stick ? 1 : 0;
    bare_switches += r.slipping != bare ? 1 : 0;
    bare = r.slipping;
    return r;
  };
  for (int k = 0; k < 200; ++k) step(velocity_for(0.02));  // loads to the limit in 50 steps
  ASSERT_TRUE(h.slipping);
  EXPECT_EQ(to_slip, 1);
  bare_switches = 0;
  for (int k = 0; k < 50; ++k) {  // wobble: back by 2 % of the limit, forward by 4 %
    const ContactResult back = step(-velocity_for(0.02));
    EXPECT_NEAR(back.sliding_load_ratio, 0.98, 1e-9);
    step(velocity_for(0.04));
  }
  EXPECT_EQ(bare_switches, 100) << "the bare state alternates every step";
  EXPECT_EQ(to_slip, 1);
  EXPECT_EQ(to_stick, 0);
  EXPECT_TRUE(h.slipping);
  const ContactResult r = step(-velocity_for(0.10));  // unloads to 90 % of the limit
  EXPECT_NEAR(r.sliding_load_ratio, 0.90, 1e-9);
  EXPECT_EQ(to_stick, 1);
  EXPECT_FALSE(h.slipping);
  step(velocity_for(0.2));  // back to the limit
  EXPECT_EQ(to_slip, 2);
}

TEST(Rolling, SaturatesAtCriticalMomentAndRecoversBelowIt) {
  const double mu_r = 0.05;
  const ContactModel m(test::silica_spec("jkr", 0.3, mu_r));
  const double R = 10.0, d = 2 * R - 0.3, dt = 1e-4, w = 0.05;  // rad/ns about z → rolling along y
  const ct::AdhesivePair p{5.0, m.spec().normal.effective_modulus_GPa, m.spec().normal.work_of_adhesion};
  const double a = ct::jkr::contact_radius_from_approach_nm(p, 0.3);
  const double fn0 = std::fabs(ct::jkr::force_from_contact_radius_nN(p, a) + 3.0 * pi * p.work_of_adhesion * 5.0);
  const double m_crit = mu_r * fn0 * 5.0;  // μr F_n0 R*
  // pure rolling (no slip at the contact point): ω_i = −ω_j about z, v_roll = 2R*ω along y
  const Vec3 wi(0, 0, w), wj(0, 0, -w);
  {  // below the limit: forward then back, stored energy returns to zero with no dissipation
    ContactHistory h;
    double diss = 0.0, peak = 0.0;
    ContactResult r;
    for (int k = 0; k < 200; ++k) {
      r = m.evaluate(pair_geometry(R, d, Vec3::Zero(), wi, wj), h, dt);
      diss += r.dissipated_rolling;
      peak = std::max(peak, r.stored_rolling);
    }
    EXPECT_EQ(r.sliding_force_nN, 0.0);
    EXPECT_LT(r.torque_on_i_aJ.norm(), m_crit);
    for (int k = 0; k < 200; ++k) {
      r = m.evaluate(pair_geometry(R, d, Vec3::Zero(), -wi, -wj), h, dt);
      diss += r.dissipated_rolling;
    }
    EXPECT_GT(peak, 0.0);
    EXPECT_NEAR(r.stored_rolling, 0.0, 1e-12 * peak);
    EXPECT_NEAR(diss, 0.0, 1e-10 * peak);
  }
  // beyond it: the rolling moment saturates at μr F_n0 R*, the excess rolling is dissipated
  ContactHistory h;
  ContactResult r;
  double diss = 0.0;
  const int n = 100000;
  for (int k = 0; k < n; ++k) {
    r = m.evaluate(pair_geometry(R, d, Vec3::Zero(), wi, wj), h, dt);
    diss += r.dissipated_rolling;
  }
  EXPECT_NEAR(r.torque_on_i_aJ.norm(), m_crit, 1e-12 * m_crit);
  const double k_r = m.spec().friction.rolling_stiffness_nN_per_nm;
  const double rolled = n * 2.0 * 5.0 * w * dt;
  EXPECT_NEAR(diss, (m_crit / 5.0) * (rolled - m_crit / 5.0 / k_r), 1e-3 * (m_crit / 5.0) * rolled);
}

TEST(Twisting, SaturatesAtMarshallMomentAndRecoversBelowIt) {
  const double mu = 0.3;
  const ContactModel m(test::silica_spec("jkr", mu));
  const double R = 10.0, d = 2 * R - 0.3, dt = 1e-4, w = 0.5;  // twist about the normal x
  const ct::AdhesivePair p{5.0, m.spec().normal.effective_modulus_GPa, m.spec().normal.work_of_adhesion};
  const double a = ct::jkr::contact_radius_from_approach_nm(p, 0.3);
  const double fn0 = std::fabs(ct::jkr::force_from_contact_radius_nN(p, a) + 3.0 * pi * p.work_of_adhesion * 5.0);
  const double m_crit = 2.0 / 3.0 * a * mu * fn0;
  {
    ContactHistory h;
    ContactResult r;
    double diss = 0.0, peak = 0.0;
    for (int k = 0; k < 10; ++k) {
      r = m.evaluate(pair_geometry(R, d, Vec3::Zero(), Vec3(w, 0, 0)), h, dt);
      diss += r.dissipated_twisting;
      peak = std::max(peak, r.stored_twisting);
    }
    EXPECT_LT(std::fabs(r.torque_on_i_aJ.x()), m_crit);
    for (int k = 0; k < 10; ++k) {
      r = m.evaluate(pair_geometry(R, d, Vec3::Zero(), Vec3(-w, 0, 0)), h, dt);
      diss += r.dissipated_twisting;
    }
    EXPECT_GT(peak, 0.0);
    EXPECT_NEAR(r.stored_twisting, 0.0, 1e-12 * peak);
    EXPECT_NEAR(diss, 0.0, 1e-10 * peak);
  }
  ContactHistory h;
  ContactResult r;
  double diss = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    r = m.evaluate(pair_geometry(R, d, Vec3::Zero(), Vec3(w, 0, 0)), h, dt);
    diss += r.dissipated_twisting;
  }
  EXPECT_NEAR(-r.torque_on_i_aJ.x(), m_crit, 1e-12 * m_crit);
  const double k_tw = 4.0 * m.spec().friction.shear_modulus_GPa * a * a * a;
  EXPECT_NEAR(diss, m_crit * (n * w * dt - m_crit / k_tw), 1e-3 * m_crit * n * w * dt);
}

TEST(Sliding, OnTheSubstrateSaturatesWithWallGeometry) {
  // flat wall (R_j = ∞): R* = R, lever arm R; tabulated JKR table, F_po from the table
  ContactModelSpec spec = test::silica_spec("tabulated", 0.3);
  spec.normal.table_pair = "particle-substrate";
  const ContactModel m(spec);
  const double R = 10.0, dt = 1e-4, v = 2.0, mass = 1.0;
  ContactHistory h;
  ContactResult r;
  const Vec3 d(0, 0, R - 0.3);  // particle above the plane, 0.3 nm approach
  double dissipated = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const ContactGeometry g = make_contact_geometry(d, Vec3(v, 0, 0), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), R,
                                                    std::numeric_limits<double>::infinity(), mass,
                                                    std::numeric_limits<double>::infinity());
    EXPECT_DOUBLE_EQ(g.radius_nm, R);
    r = m.evaluate(g, h, dt);
    dissipated += r.dissipated_sliding;
  }
  const auto& ip = spec.normal.table->pair("particle-substrate");
  const auto t = ip.evaluate(R, 0.3, table::Branch::retraction);
  const double f_crit = 0.3 * std::fabs(t.force_nN + 2.0 * ip.pull_off_force_nN(R));
  EXPECT_NEAR(r.sliding_force_nN, f_crit, 1e-12 * f_crit);
  const double k_t = 8.0 * spec.friction.shear_modulus_GPa * t.contact_radius_nm;
  const double slip = n * v * dt - f_crit / k_t;
  EXPECT_NEAR(dissipated, f_crit * slip, 1e-3 * f_crit * slip);
  // torque of the friction force about the particle centre, lever arm R
  EXPECT_NEAR(r.torque_on_i_aJ.norm(), R * f_crit, 1e-9 * R * f_crit);
}

TEST(Rolling, MarshallAdhesiveStiffnessAndCriticalMoment) {
  ContactModelSpec spec = test::silica_spec("jkr", 0.3, 0.0);
  spec.rolling = "marshall";
  spec.friction.critical_rolling_displacement_nm = 0.2;
  const ContactModel m(spec);
  const double R = 10.0, d = 2 * R - 0.3, dt = 1e-4, w = 0.05;
  const ct::AdhesivePair p{5.0, spec.normal.effective_modulus_GPa, spec.normal.work_of_adhesion};
  const double a = ct::jkr::contact_radius_from_approach_nm(p, 0.3);
  const double k_R = 4.0 * 1.5 * pi * p.work_of_adhesion * 5.0 * std::pow(a / ct::jkr::zero_load_contact_radius_nm(p), 1.5);
  const Vec3 wi(0, 0, w), wj(0, 0, -w);  // pure rolling, v_roll = 2R*ω
  ContactHistory h;
  ContactResult r = m.evaluate(pair_geometry(R, d, Vec3::Zero(), wi, wj), h, dt);
  // elastic: moment = k_R ξ with ξ = 2R*ω dt after one step
  EXPECT_NEAR(r.torque_on_i_aJ.norm(), k_R * 2.0 * 5.0 * w * dt, 1e-9 * k_R * 10.0 * w * dt);
  for (int k = 0; k < 20000; ++k) r = m.evaluate(pair_geometry(R, d, Vec3::Zero(), wi, wj), h, dt);
  EXPECT_NEAR(r.torque_on_i_aJ.norm(), k_R * 0.2, 1e-9 * k_R * 0.2);  // M_crit = k_R ξ_crit
}

// f_n sign switches are load reversals: an adhesive contact held near zero load (where it rests)
// with force wobbles of ±1 % of F_po records none; pushing it to +0.3 F_po and pulling it to
// −0.3 F_po records two. (Without the ±5 % F_po band every wobble through zero was one.)
TEST(NormalHysteresis, SignSwitchesAreLoadReversalsNotWobblesAroundZero) {
  const ContactModel m(test::silica_spec("jkr", 0.3));
  const double R = 10.0, R_eff = 5.0;
  const ct::AdhesivePair p{R_eff, m.spec().normal.effective_modulus_GPa, m.spec().normal.work_of_adhesion};
  const double f_po = 1.5 * pi * p.work_of_adhesion * R_eff;
  auto approach_at = [&](double force) {  // bisection on the stable JKR branch, δ in [0, 1] nm
    double lo = 0.0, hi = 1.0;
    for (int k = 0; k < 100; ++k) {
      const double mid = 0.5 * (lo + hi);
      (ct::jkr::force_from_approach_nN(p, mid) < force ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  ContactHistory hist;
  int switches = 0;
  auto visit = [&](double delta) {
    const ContactResult r = m.evaluate(pair_geometry(R, 2 * R - delta), hist, 1e-3);
    ASSERT_TRUE(r.in_contact) << delta;
    switches += r.sign_switch ? 1 : 0;
  };
  const double d_zero = approach_at(0.0), d_up = approach_at(0.01 * f_po), d_down = approach_at(-0.01 * f_po);
  visit(1e-3);  // jump-in (tensile)
  for (int k = 0; k < 50; ++k) visit(k % 2 ? d_up : d_down);
  EXPECT_EQ(switches, 0) << "wobbles within ±1 % F_po around δ0 = " << d_zero << " nm";
  visit(approach_at(0.3 * f_po));
  EXPECT_EQ(switches, 1);
  for (int k = 0; k < 50; ++k) visit(k % 2 ? d_up : d_down);
  EXPECT_EQ(switches, 1);
  visit(approach_at(-0.3 * f_po));
  EXPECT_EQ(switches, 2);
}

// A contact's first evaluation crosses no jump: a pair already overlapping when it is first seen
// (a packing read without contact histories) is put on its branch — no hysteresis loss booked,
// its stored energy that of the branch — while a later pull-off books what it books after a
// jump-in crossed on the way in.
TEST(NormalHysteresis, FirstEvaluationOfAnOverlappingContactBooksNoJump) {
  for (const char* law : {"tabulated", "jkr"}) {
    const ContactModel m(test::silica_spec(law, 0.0));
    const double R = 10.0;
    ContactHistory h;
    const ContactResult first = m.evaluate(pair_geometry(R, 2 * R - 0.3), h, 1e-3);
    EXPECT_EQ(first.event, BondEvent::formed) << law;
    EXPECT_TRUE(h.bonded) << law;
    EXPECT_EQ(first.dissipated_hysteresis, 0.0) << law;
    // the same state reached smoothly from a bonded contact at 0.31 nm stores the same energy
    ContactHistory g;
    g.bonded = true;
    (void)m.evaluate(pair_geometry(R, 2 * R - 0.31), g, 1e-3);
    const ContactResult smooth = m.evaluate(pair_geometry(R, 2 * R - 0.3), g, 1e-3);
    EXPECT_NEAR(first.stored_normal, smooth.stored_normal, 1e-12 * std::fabs(smooth.stored_normal)) << law;
    // pull-off: from 0.3 nm down in steps of 1e-4 nm, from the first evaluation and after an
    // approach from −0.6 nm that crossed jump-in (same steps)
    auto pull_off_loss = [&](ContactHistory& c) {
      double lost = 0.0;
      for (int k = 0; k <= 13000; ++k) lost += m.evaluate(pair_geometry(R, 2 * R - (0.3 - 1e-4 * k)), c, 1e-3).dissipated_hysteresis;
      return lost;
    };
    ContactHistory crossed;
    double jump_in = 0.0;
    for (int k = 0; k <= 9000; ++k) jump_in += m.evaluate(pair_geometry(R, 2 * R - (-0.6 + 1e-4 * k)), crossed, 1e-3).dissipated_hysteresis;
    ASSERT_TRUE(crossed.bonded) << law;
    EXPECT_NE(jump_in, 0.0) << law << ": crossing jump-in books its loss";
    const double lost = pull_off_loss(h), reference = pull_off_loss(crossed);
    EXPECT_FALSE(h.bonded) << law;
    EXPECT_NE(lost, 0.0) << law << ": the pull-off jump is booked";
    EXPECT_NEAR(lost, reference, 1e-9 * std::fabs(reference)) << law;
  }
}

// The work of the torques a rolling spring applies (trapezoid of the torques returned at the
// start and end of each step, as the integrator applies them) equals its stored plus dissipated
// energy — also for Marshall's stiffness k_R(a), which changes with the approach while the
// history is a displacement. Driven by an oscillating approach and an oscillating rolling rate
// that saturates the spring on and off.
TEST(Rolling, WorkOfTheAppliedTorquesIsStoredPlusDissipated) {
  for (const char* law : {"marshall", "sds"}) {
    ContactModelSpec spec = test::silica_spec("jkr", 0.3, 0.05);
    spec.sliding = "none";
    spec.twisting = "none";
    spec.rolling = law;
    spec.friction.critical_rolling_displacement_nm = 0.05;
    const ContactModel m(spec);
    const double R = 10.0, dt = 1e-4;
    ContactHistory h;
    Vec3 tau_i_prev = Vec3::Zero(), tau_j_prev = Vec3::Zero();
    double work = 0.0, dissipated = 0.0, peak = 0.0;
    const int n = 40000;
    for (int k = 0; k < n; ++k) {
      const double s = static_cast<double>(k) / n;
      const double delta = 0.3 + 0.2 * std::sin(2 * pi * 7 * s);
      const double w = 0.3 * std::sin(2 * pi * 3 * s);
      const Vec3 wi(0, 0, w), wj(0, 0, -0.5 * w);
      const ContactResult r = m.evaluate(pair_geometry(R, 2 * R - delta, Vec3::Zero(), wi, wj), h, dt);
      ASSERT_TRUE(r.in_contact);
      // energy the rotations deliver to the contact over this step
      work -= 0.5 * ((tau_i_prev + r.torque_on_i_aJ).dot(wi) + (tau_j_prev + r.torque_on_j_aJ).dot(wj)) * dt;
      tau_i_prev = r.torque_on_i_aJ;
      tau_j_prev = r.torque_on_j_aJ;
      dissipated += r.dissipated_rolling;
      peak = std::max(peak, r.stored_rolling);
    }
    EXPECT_GT(peak, 0.0) << law;
    EXPECT_GT(dissipated, 10.0 * peak) << law << ": the spring saturates";
    EXPECT_NEAR(work, h.stored_rolling + dissipated, 1e-9 * (std::fabs(work) + dissipated)) << law;
  }
}

// Slip velocity v_t − (ℓi ωi + ℓj ωj) × n: lever arms at the contact point (ℓ = R − δ/2) by
// default, the full radii with lammps_slip (LAMMPS pair granular); at a wall ℓi = R and ℓj = 0
// either way. Two spheres on the x axis spinning the same way about z: the surfaces move
// oppositely at the contact.
TEST(Geometry, SlipVelocityLeverArms) {
  const double R1 = 10.0, R2 = 7.0, delta = 0.4, w = 0.2;
  const Vec3 d(R1 + R2 - delta, 0, 0), wz(0, 0, w), zero = Vec3::Zero();
  // n points from j to i (+x); (ωz) × x̂ = ω ŷ, so the slip is −(ℓi + ℓj) ω ŷ
  const ContactGeometry g = make_contact_geometry(d, zero, zero, wz, wz, R1, R2, 1.0, 1.0);
  EXPECT_NEAR(g.slip_velocity.y(), -((R1 - 0.5 * delta) + (R2 - 0.5 * delta)) * w, 1e-14);
  const ContactGeometry l = make_contact_geometry(d, zero, zero, wz, wz, R1, R2, 1.0, 1.0, true);
  EXPECT_NEAR(l.slip_velocity.y(), -(R1 + R2) * w, 1e-14);
  EXPECT_NEAR(l.lever_i_nm, R1 - 0.5 * delta, 1e-14) << "torque arms stay at the contact point";
  const double inf = std::numeric_limits<double>::infinity();
  const Vec3 up(0, 0, R1 - delta), wx(w, 0, 0);  // on a plane; (ωx) × ẑ = −ω ŷ
  const ContactGeometry p = make_contact_geometry(up, zero, zero, wx, zero, R1, inf, 1.0, inf);
  EXPECT_NEAR(p.slip_velocity.y(), R1 * w, 1e-14);
  EXPECT_NEAR(p.lever_i_nm, R1, 1e-14);
  const ContactGeometry q = make_contact_geometry(up, zero, zero, wx, zero, R1, inf, 1.0, inf, true);
  EXPECT_NEAR(q.slip_velocity.y(), R1 * w, 1e-14);
}

// The engine's two-step evaluation — the normal law, then the lean booking of a van der Waals
// tail pair or the complete result (ContactModel::tail / complete) — against evaluate(), bit for
// bit, over a drive through the tail, jump-in, compression with sliding and rolling, retraction,
// pull-off and back into the tail: every result field and the history after every step. As
// evaluate() books tail pairs through tail() itself, a tail step's history is also checked
// against what it must be: the normal state recorded, springs empty, the flags of a separated pair.
TEST(ContactModel, TailPathGivesEvaluatesBits) {
  auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  auto same3 = [&](const Vec3& a, const Vec3& b) { return same(a.x(), b.x()) && same(a.y(), b.y()) && same(a.z(), b.z()); };
  // the shipped FE table (Sauer–Li: an attractive tail before jump-in) and a JKR table (none)
  const auto fe = std::make_shared<const table::TableInterpolator>(
      table::read_table(std::string(MADEM_SOURCE_DIR) + "/tables/silica_fe_w7.h5"), "silica_fe_w7.h5");
  for (const auto& [law, interpolator] : {std::pair{"FE table", fe}, std::pair{"JKR table", test::silica_interpolator(table::AnalyticLaw::jkr)}}) {
    const char* const name = law;  // (the lambdas below use it: clang 14 captures no structured binding)
    ContactModelSpec spec = test::silica_spec("tabulated", 0.3, 0.05);
    spec.normal.table = interpolator;
    const ContactModel m(spec);
    const double R = 10.0, m_p = test::silica_density * 4.0 / 3.0 * pi * R * R * R;
    ContactHistory h_ref, h_two;
    LawCache k_ref, k_two;
    int tail_steps = 0, tail_forces = 0, steps = 0;
    auto drive = [&](double delta, const Vec3& v_i) {
      const Vec3 d(2 * R - delta, 0, 0);
      const ContactBodies b{v_i, Vec3::Zero(), Vec3(0, 0, 0.01), Vec3::Zero(), R, R, m_p, m_p, false};
      ContactGeometry g_ref = contact_normal_geometry(d, R, R), g_two = g_ref;
      const ContactResult ref = m.evaluate(g_ref, b, k_ref, h_ref, 1e-3);
      const NormalResponse n = m.normal_response(g_two, k_two, h_two);
      ContactResult two;
      const ContactHistory before = h_two;
      if (ContactModel::tail(n, g_two, h_two)) {
        ++tail_steps;
        tail_forces += n.force_nN != 0.0;
        two = ContactModel::tail_result(n, g_two);
        ASSERT_TRUE(h_two.bonded == before.bonded && h_two.has_previous &&
                    same(h_two.previous_approach_nm, g_two.approach_nm) && same(h_two.previous_normal_force_nN, n.force_nN) &&
                    same(h_two.previous_normal_energy_aJ, n.stored_energy_aJ) && h_two.sliding_force == Vec3::Zero() &&
                    h_two.rolling_displacement == Vec3::Zero() && h_two.twist_angle == 0.0 && h_two.stored_sliding == 0.0 &&
                    h_two.stored_rolling == 0.0 && h_two.stored_twisting == 0.0 &&
                    h_two.compressive == (n.force_nN > 0.0) && !h_two.slipping)
            << name << ": tail history wrong at δ = " << delta;
      } else {
        two = m.complete(n, g_two, &b, h_two, 1e-3);
      }
      ++steps;
      ASSERT_TRUE(same3(ref.force_on_i_nN, two.force_on_i_nN) && same3(ref.torque_on_i_aJ, two.torque_on_i_aJ) &&
                  same3(ref.torque_on_j_aJ, two.torque_on_j_aJ) && same(ref.normal_force_nN, two.normal_force_nN) &&
                  same(ref.sliding_force_nN, two.sliding_force_nN) && same(ref.stored_normal, two.stored_normal) &&
                  same(ref.stored_sliding, two.stored_sliding) && same(ref.stored_rolling, two.stored_rolling) &&
                  same(ref.stored_twisting, two.stored_twisting) && same(ref.dissipated_sliding, two.dissipated_sliding) &&
                  same(ref.dissipated_rolling, two.dissipated_rolling) && same(ref.dissipated_twisting, two.dissipated_twisting) &&
                  same(ref.dissipated_hysteresis, two.dissipated_hysteresis) && same(ref.dissipated_damping, two.dissipated_damping) &&
                  ref.event == two.event && ref.in_contact == two.in_contact && ref.has_event() == two.has_event())
          << name << ": result differs at δ = " << delta;
      ASSERT_TRUE(h_ref.bonded == h_two.bonded && h_ref.slipping == h_two.slipping && h_ref.compressive == h_two.compressive &&
                  same3(h_ref.sliding_force, h_two.sliding_force) && same3(h_ref.rolling_displacement, h_two.rolling_displacement) &&
                  same(h_ref.twist_angle, h_two.twist_angle) && same(h_ref.stored_sliding, h_two.stored_sliding) &&
                  same(h_ref.stored_rolling, h_two.stored_rolling) && same(h_ref.stored_twisting, h_two.stored_twisting) &&
                  h_ref.has_previous == h_two.has_previous && same(h_ref.previous_approach_nm, h_two.previous_approach_nm) &&
                  same(h_ref.previous_normal_force_nN, h_two.previous_normal_force_nN) &&
                  same(h_ref.previous_normal_energy_aJ, h_two.previous_normal_energy_aJ))
          << name << ": history differs at δ = " << delta;
    };
    for (double delta = -1.5; delta < 0.6; delta += 2e-3) drive(delta, Vec3(0, 0.02, 0));  // in, sliding
    for (double delta = 0.6; delta > -1.5; delta -= 2e-3) drive(delta, Vec3(0, -0.02, 0.01));  // out, sliding back
    EXPECT_GT(tail_steps, steps / 5) << name;  // both paths exercised
    EXPECT_LT(tail_steps, 4 * steps / 5) << name;
    if (interpolator == fe) {
      EXPECT_GT(tail_forces, tail_steps / 3) << name;  // the tail attracts
    }
  }
}
