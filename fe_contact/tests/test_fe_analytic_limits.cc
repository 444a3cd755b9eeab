// The FE calibrator in the three analytic limits of adhesive elastic contact (issue 3):
//  - DMT side (Maugis λ ≤ 0.1): pull-off within 2 % of Maugis–Dugdale's load-control value
//    (Maugis 1992), after the finite-size factor 1 − 1.27 z0/R of integrating the body force
//    over a real sphere (fe_contact_notes §2; 1.3 % at R/z0 = 100);
//  - Hertz (slow): weak adhesion, loads ≫ 2πwR — F(δ) tends to (4/3)E*√R δ^{3/2} (Johnson
//    1985, eq. 4.22) as δ/R → 0, δ measured from where the undeformed surfaces would sit at
//    the equilibrium gap z0 (the table's approach); the departure beyond (the finite sphere
//    between two plates, not finite strain: the small-strain law is the control) is measured;
//  - JKR side (slow, λ ≈ 5.2): a hysteresis loop (jump-in and pull-off under displacement
//    control, each dissipating energy) and the pull-off against −1.5πwR (Johnson, Kendall &
//    Roberts 1971): within 4 % where the cohesive strain σ0/E* is small (0.06), 9.1 % beyond
//    it at σ0/E* = 0.29 (the excess explained below).
// All at a/R ≤ 0.15. Each test prints what it measured (VALIDATION.md). The Hertz and JKR-side
// cases run with the small-strain law too (elastic_law.h), to tell finite-strain effects apart.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "madem/contact_theory/hertz.hpp"
#include "madem/contact_theory/maugis_dugdale.hpp"
#include "madem/units.hpp"
#include "madem_fe/calibration.h"
#include "sphere_on_rigid_plane.h"

using namespace madem;
using madem::units::pi;
namespace ct = madem::contact_theory;

namespace {

constexpr double z0 = 0.165, nu = 0.3;

// A sphere of effective modulus E* (ν = 0.3) on a rigid plane, traced up to `max_force_nN`.
fe::FeCalibrationSpec sphere_on_rigid_plane(double w, double E_star, double R, double max_force_nN,
                                            double max_approach_over_R) {
  return fe::testing::sphere_on_rigid_plane(w, E_star * (1.0 - nu * nu), nu, {R, 1.01 * R}, max_approach_over_R,
                                            max_force_nN);
}

double min_force(const fe::PathRecord& r) {
  double f = 0.0;
  for (const auto& s : r.states) f = std::min(f, s.body_force_nN);
  return f;
}

// E* giving Tabor μ = (R w² / (E*² z0³))^{1/3} (Tabor 1977) at radius R.
double modulus_for_tabor(double mu, double w, double R) { return w * std::sqrt(R / (z0 * z0 * z0 * mu * mu * mu)); }

}  // namespace

TEST(FeAnalyticLimits, DmtSidePullOffMatchesMaugisDugdale) {
  const double w = 0.1, R = 100.0 * z0, mu = 0.08;  // λ = 1.157 μ = 0.093
  const double E_star = modulus_for_tabor(mu, w, R);
  const ct::AdhesivePair pair{R, E_star, w};
  const double lambda = ct::maugis_parameter(pair, ct::lj_peak_stress_GPa(w, z0));
  ASSERT_LE(lambda, 0.1);
  auto spec = sphere_on_rigid_plane(w, E_star, R, 2.0 * pi * w * R, 0.1);
  spec.mesh.surface_element_over_z0 = 0.5;  // converged to 0.03 % (VALIDATION.md, mesh study)
  const fe::RadiusResult r = fe::compute_radius(spec, spec.pairs[0], R);
  const double md = ct::MaugisDugdale(pair, lambda).pull_off_force_load_control_nN();
  const double corrected = md * (1.0 - 1.27 * z0 / R);
  const double fe = min_force(r.path);
  std::printf("DMT side: lambda %.3f, R/z0 %.0f, %u dofs: FE pull-off %.4f piwR, Maugis-Dugdale %.4f piwR "
              "(x finite-size factor: %.4f), DMT -2\n",
              lambda, R / z0, r.n_dofs, fe / (pi * w * R), md / (pi * w * R), corrected / (pi * w * R));
  EXPECT_NEAR(fe / corrected, 1.0, 0.02);
  EXPECT_FALSE(r.curves.pull_off.present);  // no instability on the DMT side
}

// Weak adhesion on a large sphere (R/z0 = 3000, w = 0.005 E* z0). Two small-δ effects are
// part of the reference, both first order and analytic:
//  - the adhesive load outside the contact, −2πwR (DMT, Derjaguin, Muller & Toporov 1975):
//    0.3–3 % of the Hertz load at δ/R = 2–0.25 %;
//  - the LJ wall's compliance: under the Hertz pressure p(r) = p0 √(1 − r²/a²) the surface
//    sits at the gap h(p) < z0 with (z0/h)^9 − (z0/h)^3 = 3 z0 p/(8w) (the 9-3 traction), which
//    adds to the approach the mean of z0 − h(p) weighted by the flat-punch pressure
//    1/√(1 − r²/a²) (Betti reciprocity), i.e. s = ∫₀¹ [z0 − h(p0 t)] dt (0.015–0.025 nm here).
// F_ref(δ) = (4/3)E*√R (δ + s)^{3/2} − 2πwR. Beyond these the finite sphere stiffens: F/F_ref − 1
// grows with δ/R, measured 2.87 δ/R (Neo-Hookean, ν = 0.3: +5.5 % at δ/R = 2 %) and 3.64 δ/R with
// the small-strain law (linear_elastic, elastic_law.h: +7.7 % at 2 %) — so it is not finite
// strain (the Neo-Hookean sphere is the softer one) but the sphere between two plates: δ is
// measured at the equator, not at infinity. First-order estimate: superposing the two poles'
// Boussinesq fields, the pole approaches the equator by δ_H − u(2R), u(z) = F(1+ν)(3−2ν)/(2πEz)
// the point-load displacement on the axis (Boussinesq; Johnson 1985, §3.2), i.e. F/F_H − 1 ≈ 0.45 √(δ/R)
// at ν = 0.3 (+4.5 % at 1 %, +6.4 % at 2 %; the sphere's free surface is left out). The tests
// assert the Hertz *limit*: the linear fit of F/F_ref over 0.25 % ≤ δ/R ≤ 2 % extrapolates to
// 1 within 1 % at δ → 0, and the fit is good to 0.5 %; and F(δ) within 2 % of F_ref with that
// offset (F_sphere, below) over the whole range. Surface cells of z0 suffice: the wall
// position they resolve is a fraction of z0 off, i.e. ≲ 0.1 % of δ here.
namespace {
struct HertzFit {
  double intercept, slope, misfit;   // F_FE/F_ref ≈ intercept + slope δ/R within misfit
  double finite_sphere_deviation;   // largest |F_FE/F_sphere − 1| over 0.25 % ≤ δ/R ≤ 2 %
};

// The pole of a sphere between two plates approaches the equatorial plane by less than Hertz's
// δ (which is measured against points at infinity): superposing the two poles' point-load
// fields (Boussinesq; Johnson 1985, §3.2: on the axis u(z) = F(1+ν)(3−2ν)/(2πEz)) the
// equator lies δ_H − u(2R) from the plate, i.e. δ = δ_H − k F/(E*R), k = (1+ν)(3−2ν)(1−ν²)/(4π)
// (0.226 at ν = 0.3). An estimate: the correction of the superposed fields for the sphere's
// free surface is left out.
double finite_sphere_offset_coefficient(double poisson_ratio) {
  const double v = poisson_ratio;
  return (1.0 + v) * (3.0 - 2.0 * v) * (1.0 - v * v) / (4.0 * pi);
}

HertzFit hertz_fit(const std::string& elastic_law, double R_over_z0 = 3000.0) {
  const double E_star = 74.0, R = R_over_z0 * z0, w = 0.005 * E_star * z0;  // w in J/m² = GPa·nm
  auto spec = sphere_on_rigid_plane(w, E_star, R, 1e9, 0.02);
  spec.pairs[0].fe_material = elastic_law;
  spec.mesh.surface_element_over_z0 = 1.0;
  spec.mesh.fine_zone_factor = 1.2;  // fine zone 1.2 √(R δ_max) = 1.2 a_max
  spec.path.step_arclength = 0.2;
  spec.path.max_pole_step_over_z0 = 3.0;
  const fe::RadiusResult r = fe::compute_radius(spec, spec.pairs[0], R);

  const double f_adh = 2.0 * pi * w * R;
  auto wall_gap = [&](double p) {  // h with (z0/h)^9 − (z0/h)^3 = 3 z0 p/(8w), p ≥ 0
    const double q = 3.0 * z0 * p / (8.0 * w);
    double lo = 1.0, hi = 10.0;  // x = z0/h
    for (int k = 0; k < 100; ++k) {
      const double x = 0.5 * (lo + hi);
      (std::pow(x, 9) - std::pow(x, 3) > q ? hi : lo) = x;
    }
    return z0 / (0.5 * (lo + hi));
  };
  auto wall_shift = [&](double delta) {  // s = ∫₀¹ [z0 − h(p0 t)] dt, midpoint rule
    const double p0 = 2.0 * E_star / pi * std::sqrt(delta / R);
    const int n = 200;
    double sum = 0.0;
    for (int k = 0; k < n; ++k) sum += z0 - wall_gap(p0 * (k + 0.5) / n);
    return sum / n;
  };
  std::printf("Hertz, %s: R = %.0f nm (R/z0 = %.0f), E* = %.0f GPa, nu = %.1f, w = %.4f J/m^2 (2 pi w R = %.0f nN), %u dofs, %.0f s\n",
              elastic_law.c_str(), R, R_over_z0, E_star, nu, w, f_adh, r.n_dofs, r.wall_seconds);
  // F_sphere: F_ref with the finite sphere's approach offset driven by the net force F (the
  // equator's reaction), F = F_H(δ + s + k F/(E*R)) − 2πwR
  const double k = finite_sphere_offset_coefficient(nu);
  auto f_sphere = [&](double delta, double shift) {
    double f_h = ct::hertz::force_nN(R, E_star, delta + shift);
    for (int it = 0; it < 100; ++it) f_h = ct::hertz::force_nN(R, E_star, delta + shift + k * (f_h - f_adh) / (E_star * R));
    return f_h - f_adh;
  };
  std::printf("  delta/R   F_FE [nN]   F_Hertz [nN]   wall shift [nm]   F_ref [nN]   F_FE/F_Hertz   F_FE/F_ref   F_FE/F_sphere   "
              "a_FE/a_Hertz\n");
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, next_report = 0.0025, sphere_deviation = 0.0;
  std::vector<std::pair<double, double>> points;
  for (const auto& s : r.path.states) {
    const double d = s.approach_nm / R;
    if (d < 0.0025) continue;
    const double fh = ct::hertz::force_nN(R, E_star, s.approach_nm), shift = wall_shift(s.approach_nm);
    const double f_ref = ct::hertz::force_nN(R, E_star, s.approach_nm + shift) - f_adh, ratio = s.body_force_nN / f_ref;
    const double sphere_ratio = s.body_force_nN / f_sphere(s.approach_nm, shift);
    sphere_deviation = std::max(sphere_deviation, std::abs(sphere_ratio - 1.0));
    if (d >= next_report) {
      std::printf("  %.4f   %10.1f   %10.1f   %.4f   %10.1f   %.4f   %.4f   %.4f   %.4f\n", d, s.body_force_nN, fh, shift, f_ref,
                  s.body_force_nN / fh, ratio, sphere_ratio, s.contact_radius_nm / ct::hertz::contact_radius_nm(R, s.approach_nm));
      next_report += 0.0025;
    }
    points.emplace_back(d, ratio);
    n += 1;
    sx += d;
    sy += ratio;
    sxx += d * d;
    sxy += d * ratio;
  }
  EXPECT_GT(n, 5);
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx), intercept = (sy - slope * sx) / n;
  double misfit = 0.0;
  for (const auto& [d, ratio] : points) misfit = std::max(misfit, std::abs(ratio - intercept - slope * d));
  std::printf("  fit over 0.25-2 %%: F_FE/F_ref = %.4f + %.3f delta/R (largest misfit %.4f, %d points)\n", intercept,
              slope, misfit, static_cast<int>(n));
  std::printf("  with the finite sphere's offset (k = %.3f): largest |F_FE/F_sphere - 1| = %.4f\n", k, sphere_deviation);
  return {intercept, slope, misfit, sphere_deviation};
}
}  // namespace

TEST(FeAnalyticLimits, HertzLimitAtWeakAdhesion) {
  const HertzFit nh = hertz_fit("neo_hookean");
  EXPECT_NEAR(nh.intercept, 1.0, 0.01);
  EXPECT_LT(nh.misfit, 0.005);
  EXPECT_LT(nh.finite_sphere_deviation, 0.02);  // measured 0.0184
}

TEST(FeAnalyticLimits, HertzLimitSmallStrainLaw) {
  const HertzFit le = hertz_fit("linear_elastic");
  EXPECT_NEAR(le.intercept, 1.0, 0.01);
  EXPECT_LT(le.misfit, 0.005);
  EXPECT_LT(le.finite_sphere_deviation, 0.02);  // measured 0.0100
  // measured, not asserted: at R/z0 = 1000 the adhesive layer is a larger part of δ
  const HertzFit le_small = hertz_fit("linear_elastic", 1000.0);
  std::printf("slopes: R/z0 = 3000: %.3f, 1000: %.3f\n", le.slope, le_small.slope);
}

// Strong adhesion on a soft sphere: Tabor μ = 4.5 (λ = 5.2), a0/R ≈ 0.15 (E*R/w = 1/2.4e-4, as in
// the earlier oracle comparison), R/z0 = 1170, so the finite-size factor is 0.1 %. Small-strain
// theory: JKR −1.5 πwR, Maugis–Dugdale −1.506, the LJ oracle −1.530 (1201 nodes; Greenwood 1997:
// LJ a few per cent more adhesive). Measured: FE −1.636, i.e. 9.1 % beyond JKR — not the 4 %
// aimed at — and 7.0 % beyond the oracle. That excess grows with the cohesive strain σ0/E*
// (σ0 = 1.026 w/z0): ≈ 22 σ0/E* per cent over the oracle comparisons with μ ≥ 0.5 (σ0/E* =
// 0.013–0.051: +0.27 to +1.12 %, test_fe_vs_lj_oracle) and this case (σ0/E* = 0.29). It is not
// the material law (the small-strain law gives the same, below) nor the mesh (z0/4 cells:
// −1.6370); VALIDATION.md discusses what is left. Asserted here: the hysteresis loop (both
// jumps dissipate) and the pull-off within 10 % of JKR — a guard on the measured 9.1 %, not
// the JKR limit itself (JkrLimitAtSmallCohesiveStrain is).
namespace {
struct JkrSide {
  double pull_off_over_piwR;  // most negative force on the path / πwR
  fe::RadiusResult result;
};

// Tabor μ = 4.5 at w = 0.1 J/m² and the given σ0/E* (σ0 = LJ peak stress): R = μ³ E*² z0³/w².
struct JkrCase {
  double R, E_star;
};
JkrCase jkr_case_at(double sigma0_over_E_star) {
  const double w = 0.1, mu = 4.5, E_star = ct::lj_peak_stress_GPa(w, z0) / sigma0_over_E_star;
  return {mu * mu * mu * E_star * E_star * z0 * z0 * z0 / (w * w), E_star};
}
// The case of the tests below: a0/R ≈ 0.15 (E*R/w = 1/2.4e-4), σ0/E* = 0.29.
JkrCase jkr_default_case() {
  const double w = 0.1, mu = 4.5, R = 42.8 * mu;
  return {R, w / (2.4e-4 * R)};
}

JkrSide jkr_side(const std::string& elastic_law, const JkrCase& jc = jkr_default_case(),
                 double surface_element_over_z0 = 0.5) {
  const double w = 0.1, mu = 4.5, R = jc.R, E_star = jc.E_star;
  const ct::AdhesivePair pair{R, E_star, w};
  EXPECT_NEAR(ct::tabor_parameter(pair, z0), mu, 0.02 * mu);
  const double lambda = ct::maugis_parameter(pair, ct::lj_peak_stress_GPa(w, z0));
  EXPECT_GE(lambda, 5.0);
  auto spec = sphere_on_rigid_plane(w, E_star, R, 0.3 * pi * w * R, 0.1);
  spec.pairs[0].fe_material = elastic_law;
  spec.mesh.surface_element_over_z0 = surface_element_over_z0;
  spec.mesh.fine_zone_factor = 2.0;  // fine zone 2 √(R δ_max): beyond the contact radius (≈ a0)
  JkrSide out{0.0, fe::compute_radius(spec, spec.pairs[0], R)};
  const fe::RadiusResult& r = out.result;
  const auto& c = r.curves;
  out.pull_off_over_piwR = min_force(r.path) / (pi * w * R);
  const double md = ct::MaugisDugdale(pair, lambda).pull_off_force_load_control_nN() / (pi * w * R);
  std::printf("JKR side, %s, surface cells %.2f z0: lambda %.2f, sigma0/E* %.3f, R = %.0f nm (R/z0 = %.0f), E* = %.3f GPa, "
              "%u dofs, %.0f s: FE pull-off %.4f piwR, JKR -1.5, Maugis-Dugdale %.4f\n",
              elastic_law.c_str(), surface_element_over_z0, lambda, ct::lj_peak_stress_GPa(w, z0) / E_star, R, R / z0, E_star, r.n_dofs, r.wall_seconds, out.pull_off_over_piwR, md);
  if (c.jump_in.present && c.pull_off.present)
    std::printf("  jump-in at delta %.4f nm (F %.3f -> %.3f piwR), pull-off at %.4f nm (F %.3f -> %.3f piwR)\n",
                c.jump_in.approach_nm, c.jump_in.force_before_nN / (pi * w * R), c.jump_in.force_after_nN / (pi * w * R),
                c.pull_off.approach_nm, c.pull_off.force_before_nN / (pi * w * R), c.pull_off.force_after_nN / (pi * w * R));
  // under displacement control JKR pulls off at −(5/6)πwR (Maugis 2000, Contact, Adhesion and
  // Rupture of Elastic Solids): the LJ sphere leaves the stable branch near there
  std::printf("  displacement-control pull-off force %.3f piwR (JKR -0.833)\n", c.pull_off.force_before_nN / (pi * w * R));
  return out;
}

// The hysteresis loop: jump-in and pull-off under displacement control, both dissipating.
void expect_hysteresis_loop(const table::RadiusCurves& c) {
  ASSERT_TRUE(c.jump_in.present);
  ASSERT_TRUE(c.pull_off.present);
  EXPECT_LT(c.pull_off.approach_nm, c.jump_in.approach_nm);
  EXPECT_GT(c.jump_in.energy_before_aJ - c.jump_in.energy_after_aJ, 0.0);
  EXPECT_GT(c.pull_off.energy_before_aJ - c.pull_off.energy_after_aJ, 0.0);
}
}  // namespace

TEST(FeAnalyticLimits, JkrSidePullOffAndHysteresis) {
  const JkrSide nh = jkr_side("neo_hookean");
  EXPECT_NEAR(nh.pull_off_over_piwR / -1.5, 1.0, 0.10);
  EXPECT_LT(nh.pull_off_over_piwR, -1.5);  // more adhesive than JKR, as the LJ law at finite λ and finite strain are
  expect_hysteresis_loop(nh.result.curves);
}

// The same with Hooke's law at small strain (elastic_law.h): measured −1.6376 πwR, the
// Neo-Hookean value to 0.1 % — the excess over JKR is not the material law. Asserted as above.
TEST(FeAnalyticLimits, JkrSideSmallStrainLaw) {
  const JkrSide le = jkr_side("linear_elastic");
  EXPECT_NEAR(le.pull_off_over_piwR / -1.5, 1.0, 0.10);
  EXPECT_LT(le.pull_off_over_piwR, -1.5);
  expect_hysteresis_loop(le.result.curves);
}

// The JKR limit where the FE can reach it: the same μ = 4.5 (λ = 5.2) at a cohesive strain
// σ0/E* = 0.06 — R/z0 = 26 700, a0/R = 0.031, surface cells z0 (the cohesive zone, ~0.4 z0 E*/σ0
// ≈ 6 z0 wide, is resolved as finely as at σ0/E* = 0.29 with z0/2, where z0/4 changed the
// pull-off by 0.06 %; here 2 z0 cells give −1.5551, i.e. refinement moves it towards JKR).
// Measured 2026-12-15: −1.5497 πwR, 3.3 % beyond JKR (the LJ oracle:
// −1.530 at 901 nodes; the excess over it, 1.3 %, is 22 σ0/E* per cent as predicted), 124 k
// dofs, 38 min on one core. Asserted: within 4 % of −1.5 πwR, more adhesive than JKR, the loop.
TEST(FeAnalyticLimits, JkrLimitAtSmallCohesiveStrain) {
  const JkrSide nh = jkr_side("neo_hookean", jkr_case_at(0.06), 1.0);
  EXPECT_NEAR(nh.pull_off_over_piwR / -1.5, 1.0, 0.04);
  EXPECT_LT(nh.pull_off_over_piwR, -1.5);
  expect_hysteresis_loop(nh.result.curves);
}
