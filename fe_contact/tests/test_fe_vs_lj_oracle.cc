// Slow (label `slow`): the FE calibrator against the small-strain LJ oracle (Greenwood 1997,
// shared/contact_theory/lj_elastic_sphere) where small strain holds: zero-load contact radius
// a0/R = 0.06 (a/R ≤ 0.075 up to F = 2πwR) and R/z0 = 160–3250, for Tabor μ = 0.1 … 2.
// Why a0/R = 0.06: the finite sphere departs from the half-space by terms that grow with a/R
// (the bulk compliance between contact and equator, finite strain), 0.06 in the normalised
// force–approach distance at a0/R = 0.15 (an earlier version of this test), ≈ 0.02 here.
// Asserted, per μ:
//  - pull-off: FE = oracle × (1 − 1.27 z0/R) within 2 %, the factor being the finite-size effect
//    of integrating the body force over the real sphere instead of the Derjaguin surface law
//    (fe_contact_notes §2: exact rigid-sphere pull-off / 2πwR = 0.938, 0.979, 0.987 at R/z0 =
//    20, 60, 100);
//  - curves from pull-off to F = 2πwR: every oracle point, its attraction reduced by the same
//    factor, lies within 0.02 of the FE path in the variables (h(0)/z0, F/πwR), h(0) the central
//    gap; against the approach (δ/δ_s, F/πwR) the distance is measured and printed (see below);
//  - hysteresis: the FE path folds back in δ (jump-in and pull-off under displacement control)
//    exactly when the oracle's does — the oracle's onset lies between μ = 0.6 and 0.7 at this
//    a0/R, so μ = 0.6 (none) and 0.8 (jumps) bracket it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <vector>

#include "madem/contact_theory/lj_elastic_sphere.hpp"
#include "madem/units.hpp"
#include "madem_fe/calibration.h"
#include "sphere_on_rigid_plane.h"

using namespace madem;
using madem::units::pi;

class FeVersusOracle : public ::testing::TestWithParam<double> {};

TEST_P(FeVersusOracle, PullOffCurveAndHysteresisAgreeAtSmallStrain) {
  const double mu = GetParam(), z0 = 0.165, w = 0.1, a0_over_R = 0.06;
  // JKR zero-load radius a0³ = 9πwR²/(2E*) fixes w/(E*R); Tabor μ = (R w²/(E*² z0³))^{1/3} then R
  const double w_over_ER = 2.0 * std::pow(a0_over_R, 3) / (9.0 * pi);
  const double R = mu / std::pow(w_over_ER, 2.0 / 3.0) * z0, E_star = w / (w_over_ER * R);
  const contact_theory::AdhesivePair pair{R, E_star, w};
  ASSERT_NEAR(contact_theory::tabor_parameter(pair, z0), mu, 1e-9 * mu);

  fe::FeCalibrationSpec spec =
      fe::testing::sphere_on_rigid_plane(w, E_star * (1 - 0.09), 0.3, {R, 1.01 * R}, 0.1, 2.0 * pi * w * R);
  spec.mesh.surface_element_over_z0 = 0.5;  // converged to 0.03 % (VALIDATION.md, mesh study)
  const fe::FePairSpec& p = spec.pairs[0];
  const fe::RadiusResult fe_run = fe::compute_radius(spec, p, R);

  // oracle: nodes over the attractive range of the rigid gap (r²/2R ≤ 18 z0) plus 2 a0; 301
  // nodes change its pull-off by < 0.02 % against 601 at μ = 2
  const contact_theory::LJElasticSphere oracle(pair, z0, 6.0 * std::sqrt(2.0 * R * z0) + 2.0 * a0_over_R * R, 301);
  const auto ref = oracle.equilibrium_path(3.0 * z0, 2.0 * pi * w * R, 0.3 * z0);
  double fe_min = 0.0, ref_min = 0.0;
  for (const auto& s : fe_run.path.states) fe_min = std::min(fe_min, s.body_force_nN);
  for (const auto& s : ref) ref_min = std::min(ref_min, s.force_nN);
  const double corrected = ref_min * (1.0 - 1.27 * z0 / R);
  std::printf("mu %.2f R %.1f nm (R/z0 %.0f) E* %.2f GPa, %u dofs, %.0f s: FE pull-off %.4f piwR, oracle %.4f piwR, "
              "corrected %.4f piwR\n",
              mu, R, R / z0, E_star, fe_run.n_dofs, fe_run.wall_seconds, fe_min / (pi * w * R), ref_min / (pi * w * R),
              corrected / (pi * w * R));
  EXPECT_NEAR(fe_min / corrected, 1.0, 0.02);

  // Curves, from the oracle's force minimum on up to F = 2πwR: each oracle point, its
  // attraction reduced by the finite-size factor (a uniform shift by 1.27 (z0/R) |F_min|: there
  // the attraction outside the contact is nearly constant), against the FE path — a distance in
  // normalised variables, not a difference at fixed abscissa, because the curves are steep:
  //  (b) force vs central gap h(0), (h(0)/z0, F/πwR): local to the contact zone, so it compares
  //      the contact mechanics alone — asserted within 0.02;
  //  (a) force vs approach, (δ/δ_s, F/πwR): besides, the FE approach contains the compliance of
  //      the finite sphere between contact and equator, which the half-space lacks (an offset
  //      of order F/(E*R), i.e. ∝ ε^{1/3} ∝ a0/R in these units: 0.06 at a0/R = 0.15, 0.02 at
  //      0.06) — measured, with that offset δ_FE − δ_oracle at equal force.
  const double ds = contact_theory::maugis_length_scale_nm(pair), fs = pi * w * R;
  const double h_start = fe::problem_parameters(spec, p, R).mesh.initial_gap_nm;  // pole height at u = 0
  const auto min_it = std::min_element(ref.begin(), ref.end(), [](auto& a, auto& b) { return a.force_nN < b.force_nN; });
  const auto& S = fe_run.path.states;
  std::vector<double> fe_d, fe_h, fe_f;
  double fe_max = -1e300;
  for (const auto& st : S) {
    fe_d.push_back(st.approach_nm / ds);
    fe_h.push_back((h_start + st.pole_displacement_nm) / z0);
    fe_f.push_back(st.body_force_nN / fs);
    fe_max = std::max(fe_max, st.body_force_nN);
  }
  auto distance = [&](const std::vector<double>& xs, double x, double y) {  // to the polyline (xs, fe_f)
    double best = 1e300;
    for (std::size_t k = 1; k < xs.size(); ++k) {
      const double ax = xs[k - 1], ay = fe_f[k - 1], bx = xs[k] - ax, by = fe_f[k] - ay;
      const double t = std::clamp(((x - ax) * bx + (y - ay) * by) / (bx * bx + by * by + 1e-300), 0.0, 1.0);
      best = std::min(best, std::hypot(ax + t * bx - x, ay + t * by - y));
    }
    return best;
  };
  int compared = 0;
  double worst_gap = 0.0, worst_gap_at = 0.0, worst_approach = 0.0, worst_approach_at = 0.0;
  for (auto it = min_it; it != ref.end() && it->force_nN <= fe_max; ++it) {
    const double y = (it->force_nN + 1.27 * z0 / R * std::abs(ref_min)) / fs;
    const double dg = distance(fe_h, it->central_gap_nm / z0, y), da = distance(fe_d, it->approach_nm / ds, y);
    if (dg > worst_gap) {
      worst_gap = dg;
      worst_gap_at = y;
    }
    if (da > worst_approach) {
      worst_approach = da;
      worst_approach_at = y;
    }
    ++compared;
  }
  // approach offset at equal force, on the FE path after its force minimum (F rises there)
  auto fe_approach_at = [&](double f) {
    const std::size_t k_min = static_cast<std::size_t>(std::min_element(fe_f.begin(), fe_f.end()) - fe_f.begin());
    for (std::size_t k = k_min + 1; k < S.size(); ++k)
      if (fe_f[k] >= f) return fe_d[k - 1] + (f - fe_f[k - 1]) / (fe_f[k] - fe_f[k - 1]) * (fe_d[k] - fe_d[k - 1]);
    return std::numeric_limits<double>::quiet_NaN();
  };
  std::printf("  curves: %d oracle points; largest normalised distance to the FE path: force vs central gap %.4f "
              "(at F = %.2f piwR), force vs approach %.4f (at F = %.2f piwR)\n",
              compared, worst_gap, worst_gap_at, worst_approach, worst_approach_at);
  std::printf("  approach offset delta_FE - delta_oracle at equal force [delta_s]:");
  for (auto it = min_it; it != ref.end() && it->force_nN <= fe_max; it += std::min<std::ptrdiff_t>(25, ref.end() - it))
    std::printf(" %.4f at F = %.2f,", fe_approach_at((it->force_nN + 1.27 * z0 / R * std::abs(ref_min)) / fs) - it->approach_nm / ds,
                it->force_nN / fs);
  std::printf(" (delta_s = %.4f nm)\n", ds);
  EXPECT_GT(compared, 10);  // the FE path covers the oracle's stable branch
  EXPECT_LT(worst_gap, 0.02);

  // hysteresis under displacement control: the oracle's path folds back in δ
  bool oracle_folds = false;
  for (std::size_t k = 1; k < ref.size(); ++k) oracle_folds = oracle_folds || ref[k].approach_nm < ref[k - 1].approach_nm - 1e-6 * ds;
  std::printf("  hysteresis: oracle %s, FE %s\n", oracle_folds ? "yes" : "no", fe_run.curves.jump_in.present ? "yes" : "no");
  EXPECT_EQ(fe_run.curves.jump_in.present, oracle_folds);
  EXPECT_EQ(fe_run.curves.pull_off.present, oracle_folds);
}
INSTANTIATE_TEST_SUITE_P(Tabor, FeVersusOracle, ::testing::Values(0.1, 0.5, 0.6, 0.8, 1.0, 2.0));
