// Slow (label `slow`): the FE calibrator against the small-strain LJ oracle (Greenwood 1997,
// shared/contact_theory/lj_elastic_sphere) where small strain holds — a0/R ≈ 0.15 and R/z0 of
// 25–260 — for Tabor μ = 0.1, 0.5 and 1 (production mesh, h = z0/3).
// Pull-off: FE = oracle × (1 − 1.27 z0/R) within 2 %, the factor being the finite-size effect
// of integrating the body force over the real sphere instead of the Derjaguin surface law
// (fe_contact_notes §2: exact rigid-sphere pull-off / 2πwR = 0.938, 0.979, 0.987 at R/z0 = 20,
// 60, 100). Curves on the retraction branch from pull-off to 2πwR: the oracle's attraction
// corrected likewise, |F_FE − F_ref| ≤ 3 % πwR + 1.27 (z0/R) |F_ref|.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "madem/contact_theory/lj_elastic_sphere.hpp"
#include "madem/units.hpp"
#include "madem_fe/calibration.h"

using namespace madem;
using madem::units::pi;

class FeVersusOracle : public ::testing::TestWithParam<double> {};

TEST_P(FeVersusOracle, PullOffAndCurveAgreeAtSmallStrain) {
  const double mu = GetParam(), z0 = 0.165, w = 0.1;
  const double R = 42.8 * mu, E_star = w / (2.4e-4 * R);  // a0/R ≈ 0.15, μ as requested
  const contact_theory::AdhesivePair pair{R, E_star, w};
  ASSERT_NEAR(contact_theory::tabor_parameter(pair, z0), mu, 0.02 * mu);

  fe::FeCalibrationSpec spec;
  spec.work_of_adhesion = w;
  spec.equilibrium_gap_nm = z0;
  fe::FePairSpec p;
  p.name = "sphere-plane";
  p.fe_poisson_ratio = 0.3;
  p.body1 = {"sphere", E_star * (1 - 0.09), 0.3};
  p.body2 = {"rigid", std::numeric_limits<double>::infinity(), 0.0};
  p.radii_nm = {R, 1.01 * R};
  p.max_force_nN = 2.0 * pi * w * R;
  p.max_approach_over_radius = 0.1;
  spec.pairs.push_back(p);
  const fe::RadiusResult fe_run = fe::compute_radius(spec, p, R);

  const contact_theory::LJElasticSphere oracle(pair, z0, 6.0 * std::sqrt(2.0 * R * z0) + 0.5 * R, 301);
  const auto ref = oracle.equilibrium_path(3.0 * z0, 2.0 * pi * w * R, 0.3 * z0);
  double fe_min = 0.0, ref_min = 0.0;
  for (const auto& s : fe_run.path.states) fe_min = std::min(fe_min, s.body_force_nN);
  for (const auto& s : ref) ref_min = std::min(ref_min, s.force_nN);
  const double corrected = ref_min * (1.0 - 1.27 * z0 / R);
  std::printf("mu %.2f R %.1f nm E* %.2f GPa: FE pull-off %.4f piwR, oracle %.4f piwR, corrected %.4f piwR\n", mu, R,
              E_star, fe_min / (pi * w * R), ref_min / (pi * w * R), corrected / (pi * w * R));
  EXPECT_NEAR(fe_min / corrected, 1.0, 0.02);

  // curves on the stable part of the oracle path beyond its force minimum
  const auto min_it = std::min_element(ref.begin(), ref.end(), [](auto& a, auto& b) { return a.force_nN < b.force_nN; });
  int compared = 0;
  for (auto it = min_it; it != ref.end(); ++it) {
    const auto& S = fe_run.path.states;
    for (std::size_t k = 1; k < S.size(); ++k)
      if ((S[k - 1].approach_nm - it->approach_nm) * (S[k].approach_nm - it->approach_nm) <= 0.0 && S[k].approach_nm > S[k - 1].approach_nm &&
          S[k].body_force_nN > fe_min * 1.001) {
        const double t = (it->approach_nm - S[k - 1].approach_nm) / (S[k].approach_nm - S[k - 1].approach_nm);
        const double f = S[k - 1].body_force_nN + t * (S[k].body_force_nN - S[k - 1].body_force_nN);
        // attraction carries the finite-size factor, repulsion (short range) does not: compare
        // against the corrected attraction, within 3 % of πwR plus that factor on |F|
        const double reference = it->force_nN < 0.0 ? it->force_nN * (1.0 - 1.27 * z0 / R) : it->force_nN;
        EXPECT_NEAR(f, reference, 0.03 * pi * w * R + 1.27 * z0 / R * std::abs(it->force_nN)) << "delta " << it->approach_nm;
        ++compared;
        break;
      }
  }
  EXPECT_GT(compared, 10);
}
INSTANTIATE_TEST_SUITE_P(Tabor, FeVersusOracle, ::testing::Values(0.1, 0.5, 1.0));
