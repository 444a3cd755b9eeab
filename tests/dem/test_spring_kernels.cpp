// The tangential laws' stateless cores (dem/…/contact/spring_kernels.hpp): the rotation onto
// the tangent plane against its definition, and the cores run as a lane loop over contacts in
// structure-of-arrays form (`omp simd`: SSE2 lanes, and AVX2 + FMA lanes where the CPU has them)
// against the per-contact laws (Mindlin, SDS rolling, Marshall twisting) bit for bit, on random
// contacts of which about half reach their limit. Built with -ffp-contract=off (tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "madem/dem/contact/friction_laws.hpp"
#include "madem/dem/contact/spring_kernels.hpp"
#include "support/dem_fixtures.hpp"

using namespace madem::dem;
using kernels::Lane3;

namespace {

// Random contacts: unit normal, spring histories partly off the current tangent plane (as
// after the normal turned), slip/rolling/twist increments, stiffnesses and limits that cap
// about half of them.
struct Contacts {
  std::size_t size = 0;
  std::vector<double> nx, ny, nz, hx, hy, hz, stored, dsx, dsy, dsz, k, k_prev, f_crit, angle, d_angle;
  explicit Contacts(std::size_t n) : size(n) {
    std::mt19937_64 rng(2212);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (auto* v : {&nx, &ny, &nz, &hx, &hy, &hz, &stored, &dsx, &dsy, &dsz, &k, &k_prev, &f_crit, &angle, &d_angle})
      v->resize(n);
    for (std::size_t q = 0; q < n; ++q) {
      Vec3 nv = madem::test::random_vec3(u, rng);
      nv.normalize();
      nx[q] = nv.x(); ny[q] = nv.y(); nz[q] = nv.z();
      const bool unloaded = q % 7 == 0;  // some springs start empty
      hx[q] = unloaded ? 0.0 : u(rng); hy[q] = unloaded ? 0.0 : u(rng); hz[q] = unloaded ? 0.0 : u(rng);
      stored[q] = unloaded ? 0.0 : 0.01 * (u(rng) + 1.0);
      dsx[q] = 1e-2 * u(rng); dsy[q] = 1e-2 * u(rng); dsz[q] = 1e-2 * u(rng);
      k[q] = 20.0 * (u(rng) + 1.5);
      k_prev[q] = q % 3 == 0 ? k[q] : 20.0 * (u(rng) + 1.5);
      f_crit[q] = q % 11 == 0 ? 0.0 : 1.2 * (u(rng) + 1.0);  // 0: a vanished limit (F_n0 = 0)
      angle[q] = 0.05 * u(rng); d_angle[q] = 1e-3 * u(rng);
    }
  }
};
struct Outputs {
  std::vector<double> fx, fy, fz, stored, dissipated, ratio, xi_x, xi_y, xi_z, r_stored, r_dissipated, angle,
      t_stored, t_dissipated, moment;
  explicit Outputs(std::size_t n) {
    for (auto* v : {&fx, &fy, &fz, &stored, &dissipated, &ratio, &xi_x, &xi_y, &xi_z, &r_stored, &r_dissipated,
                    &angle, &t_stored, &t_dissipated, &moment})
      v->assign(n, 0.0);
  }
  std::vector<const std::vector<double>*> all() const {
    return {&fx, &fy, &fz, &stored, &dissipated, &ratio, &xi_x, &xi_y, &xi_z, &r_stored, &r_dissipated, &angle,
            &t_stored, &t_dissipated, &moment};
  }
};

// One contact's three springs through the cores (the body of every lane loop below).
__attribute__((always_inline)) inline void step_contact(const Contacts& c, Outputs& o, std::size_t q) {
  const Lane3 n{c.nx[q], c.ny[q], c.nz[q]}, ds{c.dsx[q], c.dsy[q], c.dsz[q]}, h{c.hx[q], c.hy[q], c.hz[q]};
  const kernels::SlidingStep s = kernels::sliding_spring_step(h, c.stored[q], n, ds, c.k[q], c.f_crit[q]);
  o.fx[q] = s.force.x; o.fy[q] = s.force.y; o.fz[q] = s.force.z;
  o.stored[q] = s.stored; o.dissipated[q] = s.dissipated; o.ratio[q] = s.load_ratio;
  const kernels::RollingStep r = kernels::rolling_spring_step(h, c.stored[q], n, ds, c.k[q], c.k_prev[q], c.f_crit[q]);
  o.xi_x[q] = r.displacement.x; o.xi_y[q] = r.displacement.y; o.xi_z[q] = r.displacement.z;
  o.r_stored[q] = r.stored; o.r_dissipated[q] = r.dissipated;
  const double a = std::cbrt(2.0), k_tw = 0.5 * 8.0 * (c.k[q] / 8.0) * a * a * a;  // Marshall: ½ 8G* a³
  const kernels::TwistingStep t = kernels::twisting_spring_step(c.angle[q], c.stored[q], c.d_angle[q], k_tw, c.f_crit[q]);
  o.angle[q] = t.angle; o.t_stored[q] = t.stored; o.t_dissipated[q] = t.dissipated; o.moment[q] = 0.0 + t.moment * c.nx[q];  // M n added onto a zeroed torque, as the law does
}
void lanes_baseline(const Contacts& c, Outputs& o) {
#pragma omp simd
  for (std::size_t q = 0; q < c.size; ++q) step_contact(c, o, q);
}
__attribute__((target("arch=x86-64-v3"))) void lanes_avx2(const Contacts& c, Outputs& o) {
#pragma omp simd
  for (std::size_t q = 0; q < c.size; ++q) step_contact(c, o, q);
}

// The same contacts through the per-contact laws of the registry.
Outputs through_laws(const Contacts& c) {
  Outputs o(c.size);
  const auto mindlin = make_sliding_law("mindlin");
  const auto sds = make_rolling_law("sds");
  const auto marshall = make_twisting_law("marshall");
  for (std::size_t q = 0; q < c.size; ++q) {
    ContactGeometry g;
    g.normal = Vec3(c.nx[q], c.ny[q], c.nz[q]);
    g.slip_velocity = g.rolling_velocity = Vec3(c.dsx[q], c.dsy[q], c.dsz[q]);  // dt = 1: the increment
    g.twist_rate = c.d_angle[q];
    g.radius_nm = 1.0;
    // Mindlin: k = 8G*a with a = 1, G* = k/8; limit μs F_n0 with μs = 1
    FrictionParams p;
    p.shear_modulus_GPa = c.k[q] / 8.0;
    p.sliding_friction = 1.0;
    p.rolling_stiffness_nN_per_nm = c.k[q];
    p.rolling_friction = 1.0;
    ContactHistory h;
    h.sliding_force = h.rolling_displacement = Vec3(c.hx[q], c.hy[q], c.hz[q]);
    h.stored_sliding = h.stored_rolling = c.stored[q];
    const TangentialInput in{g, 1.0, c.f_crit[q], 0.0, 0.0, 0.0, 1.0};
    ContactResult r;
    mindlin->apply(in, p, h, r);
    o.fx[q] = h.sliding_force.x(); o.fy[q] = h.sliding_force.y(); o.fz[q] = h.sliding_force.z();
    o.stored[q] = h.stored_sliding; o.dissipated[q] = r.dissipated_sliding; o.ratio[q] = r.sliding_load_ratio;
    if (c.k_prev[q] == c.k[q]) {  // SDS's stiffness is constant (k_prev = k)
      sds->apply(in, p, h, r);
      o.xi_x[q] = h.rolling_displacement.x(); o.xi_y[q] = h.rolling_displacement.y();
      o.xi_z[q] = h.rolling_displacement.z(); o.r_stored[q] = h.stored_rolling; o.r_dissipated[q] = r.dissipated_rolling;
    }
    // Marshall twisting: k_tw = ½ 8G* a³ (a = ∛2, G* = k/8: about k); limit μt F_n0 with μt = 1
    const double a = std::cbrt(2.0);
    ContactGeometry gt = g;
    FrictionParams pt = p;
    pt.twisting_friction = 1.0;  // M_crit = μt F_n0 = f_crit
    ContactHistory ht;
    ht.twist_angle = c.angle[q];
    ht.stored_twisting = c.stored[q];
    const TangentialInput it{gt, a, c.f_crit[q], 0.0, 0.0, 0.0, 1.0};
    ContactResult rt;
    marshall->apply(it, pt, ht, rt);
    o.angle[q] = ht.twist_angle; o.t_stored[q] = ht.stored_twisting; o.t_dissipated[q] = rt.dissipated_twisting;
    o.moment[q] = rt.torque_on_i_aJ.x();  // M n
  }
  return o;
}

// Number of contacts where any output differs in its bits (rolling only where SDS applies).
std::size_t differing(const Contacts& c, const Outputs& a, const Outputs& b) {
  std::size_t count = 0;
  const auto x = a.all(), y = b.all();
  for (std::size_t q = 0; q < c.size; ++q) {
    bool same = true;
    for (std::size_t f = 0; f < x.size(); ++f) {
      const bool rolling = f >= 6 && f <= 10;
      if (rolling && c.k_prev[q] != c.k[q]) continue;
      same = same && std::memcmp(&(*x[f])[q], &(*y[f])[q], sizeof(double)) == 0;
    }
    count += !same;
  }
  return count;
}

}  // namespace

TEST(SpringKernels, RotationOntoThePlaneKeepsLengthAndLeavesNoNormalPart) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 1000; ++trial) {
    Vec3 nv = madem::test::random_vec3(u, rng);
    nv.normalize();
    const Lane3 n{nv.x(), nv.y(), nv.z()}, v{u(rng), u(rng), u(rng)};
    const Lane3 t = kernels::rotate_onto_plane(v, n);
    const double len = std::sqrt(kernels::dot(v, v));
    EXPECT_NEAR(std::sqrt(kernels::dot(t, t)), len, 1e-15 * 4 * len);
    EXPECT_NEAR(kernels::dot(t, n), 0.0, 1e-15 * 4 * len);
  }
  const Lane3 n{0.0, 0.0, 1.0};
  const Lane3 zero = kernels::rotate_onto_plane({0.0, 0.0, 0.0}, n), along = kernels::rotate_onto_plane({0, 0, 2.5}, n);
  EXPECT_EQ(zero.x, 0.0); EXPECT_EQ(zero.y, 0.0); EXPECT_EQ(zero.z, 0.0);
  EXPECT_EQ(along.x, 0.0); EXPECT_EQ(along.y, 0.0); EXPECT_EQ(along.z, 0.0);
}

TEST(SpringKernels, SlidingCoreStoresTheWorkWhileStickingAndDissipatesAtTheLimit) {
  const Lane3 n{0, 0, 1}, ds{1e-3, 0, 0};
  const double k = 50.0, f_crit = 0.2;
  // sticking (|F| = 0.05 < 0.2): all work in is stored, |F| = k|ds|
  const kernels::SlidingStep stick = kernels::sliding_spring_step({0, 0, 0}, 0.0, n, ds, k, f_crit);
  EXPECT_EQ(stick.slipping, 0.0);
  EXPECT_DOUBLE_EQ(stick.force.x, -k * 1e-3);
  EXPECT_NEAR(stick.dissipated, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(stick.stored, 0.5 * stick.elastic * stick.elastic / k);
  // at the limit: |F| = f_crit, dissipated = work in − Δ stored with the spring full
  const kernels::SlidingStep slip = kernels::sliding_spring_step({-f_crit, 0, 0}, 0.5 * f_crit * f_crit / k, n, ds, k, f_crit);
  EXPECT_EQ(slip.slipping, 1.0);
  EXPECT_DOUBLE_EQ(slip.elastic, f_crit);
  EXPECT_DOUBLE_EQ(slip.load_ratio, 1.0);
  EXPECT_NEAR(slip.dissipated, f_crit * 1e-3, 1e-15);  // −½(F_old + F)·ds = f_crit ds, nothing stored
}

TEST(SpringKernels, LaneLoopsGiveThePerContactLawsBits) {
  const Contacts c(4099);  // not a multiple of any lane width: the loop tails are checked too
  const Outputs laws = through_laws(c);
  std::size_t capped = 0;
  for (std::size_t q = 0; q < c.size; ++q) capped += laws.ratio[q] == 1.0;
  EXPECT_GT(capped, c.size / 5);  // both branches exercised
  EXPECT_LT(capped, 4 * c.size / 5);
  Outputs scalar(c.size);
  for (std::size_t q = 0; q < c.size; ++q) step_contact(c, scalar, q);
  EXPECT_EQ(differing(c, scalar, laws), 0u) << "the cores called one contact at a time";
  Outputs sse2(c.size);
  lanes_baseline(c, sse2);
  EXPECT_EQ(differing(c, sse2, laws), 0u) << "SSE2 lanes";
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
    Outputs avx2(c.size);
    lanes_avx2(c, avx2);
    EXPECT_EQ(differing(c, avx2, laws), 0u) << "AVX2 + FMA lanes";
  } else {
    std::printf("AVX2 lanes not checked: this CPU has no AVX2 with FMA\n");
  }
}

// The twisting spring's work is the trapezoid of the moments the integrator applied: the last
// step's moment −k_old θ_old, not −k θ_old with this step's stiffness. A contact whose radius (so
// k = ½ 8G* a³) grows and shrinks while it twists back and forth, below and at its limit: the
// work each step reports (dissipated + Δ stored) against −½(M_prev + M) dθ from the moments the
// steps returned, and over the whole history Σ dissipated = Σ work − stored at the end.
TEST(SpringKernels, TwistingWorkUsesTheMomentOfTheLastStep) {
  double angle = 0.0, stored = 0.0, m_prev = 0.0, work = 0.0, dissipated = 0.0, largest = 0.0;
  int capped = 0;
  for (int step = 0; step < 4000; ++step) {
    const double a = 2.0 + 0.8 * std::sin(0.013 * step);  // nm
    const double k = 0.5 * 8.0 * 30.0 * a * a * a;        // G* = 30 GPa
    const double d_angle = 2e-4 * std::cos(0.004 * step);
    const double m_crit = 40.0;
    const kernels::TwistingStep t = kernels::twisting_spring_step(angle, stored, d_angle, k, m_crit);
    const double expected = -0.5 * (m_prev + t.moment) * d_angle;
    const double reported = t.dissipated + (t.stored - stored);
    largest = std::max(largest, std::fabs(expected));
    ASSERT_NEAR(reported, expected, 1e-12 * (std::fabs(m_prev) + std::fabs(t.moment)) * std::fabs(d_angle))
        << "step " << step;
    capped += std::fabs(t.moment) == m_crit;
    work += expected;
    dissipated += t.dissipated;
    angle = t.angle, stored = t.stored, m_prev = t.moment;
  }
  EXPECT_GT(capped, 100);    // the limit was reached
  EXPECT_LT(capped, 3900);   // and left
  EXPECT_GT(largest, 0.0);
  EXPECT_NEAR(dissipated, work - stored, 1e-9 * std::fabs(work));
}
