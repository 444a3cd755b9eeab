// Affine von Mises strain against the analytic value for imposed affine deformations.
#include <gtest/gtest.h>

#include <cmath>

#include "madem/dem/analysis/atomic_strain.hpp"
#include "support/dem_fixtures.hpp"

using namespace madem;
using namespace madem::dem;

namespace {
// Imposes x → F x about the box centre (no particle crosses the periodic boundary in the
// interior region checked) and returns the strain of particles at least 2 cutoffs from the
// lateral boundaries.
std::vector<double> strain_for(const Mat3& F, double cutoff) {
  const Particles p = test::random_packing(600, 200.0, 200.0, 100.0, 3, -2.0);
  const Vec3 centre(100.0, 100.0, 60.0);
  std::vector<Vec3> u(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) u[k] = (F - Mat3::Identity()) * (p.position_nm[k] - centre);
  const auto s = atomic_strain(p.position_nm, u, Box{200.0, 200.0}, cutoff);
  std::vector<double> eta;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec3& x = p.position_nm[k];
    if (x.x() < 2 * cutoff || x.x() > 200 - 2 * cutoff || x.y() < 2 * cutoff || x.y() > 200 - 2 * cutoff) continue;
    if (s[k].valid) eta.push_back(s[k].von_mises);
  }
  return eta;
}
}  // namespace

TEST(AtomicStrain, PureShear) {
  const double g = 0.05;
  Mat3 F = Mat3::Identity();
  F(0, 1) = g;
  const double expected = std::sqrt(g * g / 4.0 + g * g * g * g / 12.0);  // E_xy = γ/2, E_yy = γ²/2
  const auto eta = strain_for(F, 30.0);
  ASSERT_GT(eta.size(), 50u);
  for (double e : eta) EXPECT_NEAR(e, expected, 1e-12);
}

TEST(AtomicStrain, Uniaxial) {
  const double eps = -0.03;
  Mat3 F = Mat3::Identity();
  F(2, 2) = 1.0 + eps;
  const double exx = 0.5 * ((1 + eps) * (1 + eps) - 1.0);
  const auto eta = strain_for(F, 30.0);
  ASSERT_GT(eta.size(), 50u);
  for (double e : eta) EXPECT_NEAR(e, std::fabs(exx) / std::sqrt(3.0), 1e-12);
}

TEST(AtomicStrain, RigidRotationIsStrainFree) {
  const double c = std::cos(0.3), s = std::sin(0.3);
  Mat3 F = Mat3::Identity();
  F(0, 0) = c; F(0, 1) = -s; F(1, 0) = s; F(1, 1) = c;
  for (double e : strain_for(F, 30.0)) EXPECT_NEAR(e, 0.0, 1e-12);
}
