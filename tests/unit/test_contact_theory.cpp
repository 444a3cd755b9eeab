// Analytic contact laws against textbook values and independent computations.
#include <gtest/gtest.h>

#include <cmath>

#include "madem/contact_theory/dmt.hpp"
#include "madem/contact_theory/hertz.hpp"
#include "madem/contact_theory/jkr.hpp"
#include "madem/contact_theory/maugis_dugdale.hpp"

using namespace madem::contact_theory;
using madem::units::pi;

namespace {
// Silica pair at w = 7 w0: R* = 5 nm, E* = 37.07 GPa.
const AdhesivePair silica{5.0, 37.07, 7 * 0.10962};

double md_pull_off_bar(double lambda) {
  const MaugisDugdale md(silica, lambda);
  return md.pull_off_force_load_control_nN() / maugis_force_scale_nN(silica);
}
}  // namespace

TEST(MaugisDugdale, PullOffLimitsDMTandJKR) {
  // λ → 0: 2πwR (DMT); λ → ∞: 1.5πwR (JKR). Tolerance 0.3 %.
  EXPECT_NEAR(md_pull_off_bar(0.005), -2.0, 0.006);
  EXPECT_NEAR(md_pull_off_bar(50.0), -1.5, 0.0045);
}

TEST(MaugisDugdale, PullOffMonotoneBetweenLimits) {
  double prev = -2.0 - 1e-9;
  for (double lambda : {0.01, 0.03, 0.1, 0.3, 0.5, 1.0, 2.0, 5.0, 10.0, 30.0}) {
    const double p = md_pull_off_bar(lambda);
    EXPECT_GT(p, prev) << "lambda = " << lambda;
    EXPECT_GT(p, -2.0);
    EXPECT_LT(p, -1.5);
    prev = p;
  }
}

TEST(MaugisDugdale, PullOffMatchesIndependentTable) {
  // Independently computed values (shared reference notes, Maugis–Dugdale table; 3 decimals).
  const double lambda[] = {0.01, 0.1, 0.3, 0.5, 1, 2, 5, 10};
  const double load_control[] = {-1.998, -1.951, -1.816, -1.718, -1.601, -1.535, -1.506, -1.502};
  const double displacement_control[] = {-1.998, -1.946, -1.737, -1.478, -0.892, -0.840, -0.835, -0.834};
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(md_pull_off_bar(lambda[i]), load_control[i], 1.5e-3) << "lambda " << lambda[i];
    const MaugisDugdale md(silica, lambda[i]);
    EXPECT_NEAR(md.pull_off_displacement_control().force_nN / maugis_force_scale_nN(silica), displacement_control[i],
                1.5e-3)
        << "lambda " << lambda[i];
  }
}

TEST(MaugisDugdale, RegimesMeetContinuously) {
  for (double lambda : {0.05, 0.5, 3.0}) {
    const MaugisDugdale md(silica, lambda);
    const auto nc = md.noncontact_normalised(md.junction_zone_radius_normalised());
    const auto c = md.contact_normalised(1e-7);
    EXPECT_NEAR(nc.force, c.force, 1e-5) << lambda;
    EXPECT_NEAR(nc.approach, c.approach, 1e-5) << lambda;
    EXPECT_NEAR(nc.c, c.c, 1e-5) << lambda;
  }
}

TEST(MaugisDugdale, LargeLambdaApproachesJKR) {
  const MaugisDugdale md(silica, 30.0);
  for (double a_bar : {0.8, 1.2, 2.0, 3.0}) {
    const auto s = md.contact_normalised(a_bar);
    const double jkr_p = a_bar * a_bar * a_bar - std::sqrt(6.0 * a_bar * a_bar * a_bar);
    EXPECT_NEAR(s.force, jkr_p, 0.02 * (1.0 + std::fabs(jkr_p))) << a_bar;
    const double a_nm = a_bar * maugis_radius_scale_nm(silica);
    EXPECT_NEAR(s.approach * maugis_length_scale_nm(silica), jkr::approach_from_contact_radius_nm(silica, a_nm),
                0.02 * maugis_length_scale_nm(silica));
  }
}

TEST(MaugisDugdale, LambdaFromLennardJonesIsTaborTimes1157) {
  const double z0 = 0.165;
  const double mu = tabor_parameter(silica, z0);
  const double lambda = maugis_parameter(silica, lj_peak_stress_GPa(silica.work_of_adhesion, z0));
  EXPECT_NEAR(lambda / mu, 1.1570, 5e-4);
}

TEST(JKR, ZeroLoadContactRadius) {
  const double a0 = jkr::zero_load_contact_radius_nm(silica);
  EXPECT_NEAR(jkr::force_from_contact_radius_nN(silica, a0), 0.0, 1e-12 * maugis_force_scale_nN(silica));
  EXPECT_NEAR(jkr::contact_radius_from_force_nm(silica, 0.0), a0, 1e-12 * a0);
}

TEST(JKR, PullOffUnderLoadAndDisplacementControl) {
  const double fs = pi * silica.work_of_adhesion * silica.radius_nm;
  const double a_lc = jkr::pull_off_contact_radius_load_control_nm(silica);
  EXPECT_NEAR(jkr::force_from_contact_radius_nN(silica, a_lc), -1.5 * fs, 1e-12 * fs);
  EXPECT_NEAR(jkr::dforce_dcontact_radius(silica, a_lc), 0.0, 1e-9 * fs);  // minimum of P(a)
  const double a_dc = jkr::pull_off_contact_radius_displacement_control_nm(silica);
  EXPECT_NEAR(jkr::dapproach_dcontact_radius(silica, a_dc), 0.0, 1e-12);  // minimum of δ(a)
  EXPECT_NEAR(jkr::force_from_contact_radius_nN(silica, a_dc), -5.0 / 6.0 * fs, 1e-12 * fs);
  EXPECT_NEAR(jkr::approach_from_contact_radius_nm(silica, a_dc), jkr::pull_off_approach_nm(silica), 1e-12);
}

TEST(JKR, ForceApproachInverseAndStiffness) {
  for (double d : {-0.05, 0.0, 0.1, 0.5, 1.5}) {
    const double a = jkr::contact_radius_from_approach_nm(silica, d);
    EXPECT_NEAR(jkr::approach_from_contact_radius_nm(silica, a), d, 1e-12);
    const double h = 1e-6;
    const double k_fd = (jkr::force_from_approach_nN(silica, d + h) - jkr::force_from_approach_nN(silica, d - h)) / (2 * h);
    EXPECT_NEAR(jkr::stiffness_from_approach_nN_per_nm(silica, d), k_fd, 1e-5 * std::fabs(k_fd));
  }
}

// The closed-form inverse δ → a on the stable branch, from the displacement-controlled pull-off
// δ_c (where the two branches meet) to deep compression: δ(a(δ)) = δ to 1e-12 nm and a ≥ a_c.
TEST(JKR, ClosedFormInverseFromPullOffToCompression) {
  const double a_c = jkr::pull_off_contact_radius_displacement_control_nm(silica);
  const double d_c = jkr::approach_from_contact_radius_nm(silica, a_c);
  EXPECT_NEAR(jkr::contact_radius_from_approach_nm(silica, d_c), a_c, 1e-6 * a_c);  // √ε-sensitive at the fold
  for (int k = 0; k <= 2000; ++k) {
    const double d = d_c + (3.0 - d_c) * std::pow(k / 2000.0, 2);
    const double a = jkr::contact_radius_from_approach_nm(silica, d);
    ASSERT_GE(a, a_c) << d;
    EXPECT_NEAR(jkr::approach_from_contact_radius_nm(silica, a), d, 1e-12 * std::max(1.0, std::fabs(d))) << d;
  }
  EXPECT_THROW((void)jkr::contact_radius_from_approach_nm(silica, d_c - 1e-3), std::domain_error);
}

TEST(JKR, EnergyClosedFormMatchesQuadrature) {
  // Π(a) = ∫₀^a P dδ/da da, by 20000-point Simpson quadrature in s = √a (smooth integrand).
  const double a_end = 3.0;
  const int n = 20000;
  const double s_end = std::sqrt(a_end), h = s_end / n;
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double s = k * h, a = s * s;
    const double integrand = k == 0 ? 0.0
                                    : jkr::force_from_contact_radius_nN(silica, a) *
                                          jkr::dapproach_dcontact_radius(silica, a) * 2.0 * s;
    sum += integrand * (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0));
  }
  const double quad = sum * h / 3.0;
  EXPECT_NEAR(jkr::energy_from_contact_radius_aJ(silica, a_end), quad, 1e-8 * std::fabs(quad));
}

TEST(HertzLimit, JKRandDMTTendToHertzAsAdhesionVanishes) {
  AdhesivePair weak = silica;
  weak.work_of_adhesion = 1e-9;
  for (double d : {0.2, 1.0}) {
    const double fh = hertz::force_nN(weak.radius_nm, weak.effective_modulus_GPa, d);
    EXPECT_NEAR(jkr::force_from_approach_nN(weak, d), fh, 1e-4 * fh);
    EXPECT_NEAR(dmt::force_nN(weak, d), fh, 1e-6 * fh);
  }
}

TEST(Hertz, ContactRadiusAndEnergy) {
  const double R = 10.0, E = 74.14, d = 0.8;
  EXPECT_DOUBLE_EQ(hertz::contact_radius_nm(R, d), std::sqrt(R * d));
  const double h = 1e-6;
  EXPECT_NEAR((hertz::energy_aJ(R, E, d + h) - hertz::energy_aJ(R, E, d - h)) / (2 * h), hertz::force_nN(R, E, d),
              1e-6 * hertz::force_nN(R, E, d));
  EXPECT_NEAR(hertz::approach_from_force_nm(R, E, hertz::force_nN(R, E, d)), d, 1e-12);
}

TEST(ElasticPair, EffectiveModulusOfSilicaPairs) {
  const ElasticMaterial silica_m{"silica", 72.0, 0.17};
  const ElasticMaterial rigid{"rigid", INFINITY, 0.0};
  EXPECT_NEAR(effective_modulus_GPa(silica_m, rigid), 74.14, 0.01);
  EXPECT_NEAR(effective_modulus_GPa(silica_m, silica_m), 37.07, 0.01);
  EXPECT_DOUBLE_EQ(effective_radius_nm(10.0, INFINITY), 10.0);
  EXPECT_DOUBLE_EQ(effective_radius_nm(10.0, 10.0), 5.0);
}
