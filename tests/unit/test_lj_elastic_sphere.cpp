// The small-strain LJ oracle (Greenwood 1997) against closed forms:
//  - the discretised Boussinesq kernel reproduces the Hertz surface displacement;
//  - rigid limit (E* → ∞): pull-off → −2πwR (Derjaguin, parabolic gap);
//  - transition regime: pull-off beside Maugis–Dugdale with σ0 = LJ peak stress (λ = 1.157 μ).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "madem/contact_theory/lj_elastic_sphere.hpp"
#include "madem/contact_theory/maugis_dugdale.hpp"
#include "madem/units.hpp"

using namespace madem::contact_theory;
using madem::units::pi;

namespace {
double min_force(const std::vector<LJElasticSphere::State>& path) {
  double f = 0.0;
  for (const auto& s : path) f = std::min(f, s.force_nN);
  return f;
}
}  // namespace

TEST(LJElasticSphere, KernelReproducesHertzDisplacement) {
  const AdhesivePair pair{10.0, 50.0, 0.1};
  const LJElasticSphere m(pair, 0.165, 4.0, 401);
  const double a = 2.0, p0 = 3.0;  // Hertz pressure p0 √(1 − r²/a²)
  std::vector<double> p;
  for (double r : m.nodes()) p.push_back(r < a ? p0 * std::sqrt(1.0 - r * r / (a * a)) : 0.0);
  const auto u = m.displacement(p);
  // Johnson (1985) eq. 3.41 with the combined modulus: u = π p0 (2a² − r²) / (4 a E*), r ≤ a
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double r = m.nodes()[i];
    if (r > 0.9 * a) break;
    EXPECT_NEAR(u[i], pi * p0 * (2 * a * a - r * r) / (4 * a * pair.effective_modulus_GPa), 5e-3 * u[0]) << "r = " << r;
  }
}

TEST(LJElasticSphere, RigidLimitPullOffIsDerjaguin) {
  const AdhesivePair pair{10.0, 1e6, 0.1};
  const LJElasticSphere m(pair, 0.165, 12.0, 201);
  const auto path = m.equilibrium_path(1.0, 10.0, 0.12, 0.05);
  EXPECT_NEAR(min_force(path) / (2 * pi * pair.work_of_adhesion * pair.radius_nm), -1.0, 5e-3);
}

// Tabor μ from 0.5 to 2 (λ = 0.58 … 2.3): the LJ pull-off lies a few per cent above
// Maugis–Dugdale's (Greenwood 1997; Johnson & Greenwood 1997 §5), never below it.
class LJVersusMaugis : public ::testing::TestWithParam<double> {};
TEST_P(LJVersusMaugis, PullOffWithinAFewPercentAboveMaugisDugdale) {
  const double mu = GetParam(), z0 = 0.165, w = 0.5, E = 20.0;
  const double R = mu * mu * mu * E * E * z0 * z0 * z0 / (w * w);  // μ = (R w²/(E*² z0³))^{1/3}
  const AdhesivePair pair{R, E, w};
  ASSERT_NEAR(tabor_parameter(pair, z0), mu, 1e-12);
  const auto md = MaugisDugdale::from_dugdale_stress(pair, lj_peak_stress_GPa(w, z0));
  const double a_max = 2.5 * md.zero_load_contact_radius_nm();
  const LJElasticSphere m(pair, z0, std::max(6.0 * std::sqrt(2 * R * z0), 2.0 * a_max), 301);
  const auto path = m.equilibrium_path(3.0 * z0, 0.5 * pi * w * R, 0.3 * z0);
  const double ratio = min_force(path) / md.pull_off_force_load_control_nN();
  EXPECT_GT(ratio, 0.995) << "mu " << mu;
  EXPECT_LT(ratio, 1.08) << "mu " << mu;
  std::printf("mu %.2f lambda %.3f: LJ pull-off %.4f piwR, MD %.4f piwR (ratio %.4f)\n", mu, md.lambda(),
              min_force(path) / (pi * w * R), md.pull_off_force_load_control_nN() / (pi * w * R), ratio);
}
INSTANTIATE_TEST_SUITE_P(Tabor, LJVersusMaugis, ::testing::Values(0.5, 1.0, 2.0));
