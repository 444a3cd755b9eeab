// Sauer–Li LJ half-space law against its closed-form integrals (independent of the code path).
#include <deal.II/base/quadrature_lib.h>
#include <gtest/gtest.h>

#include <cmath>

#include "madem_fe/lj_half_space.h"

using madem::fe::LJHalfSpace;

namespace {
const double w0 = 0.10962, z0 = 0.165;

// ∫_D^{D+L} f(z) dz with Gauss–Legendre on a geometrically graded 1-D mesh (elements ~ z0/3
// at the surface, the resolution the FE mesh needs).
template <class F>
double integrate_through_body(F&& f, double D, double L) {
  const dealii::QGauss<1> q(4);
  double sum = 0.0, z = D, h = z0 / 3.0;
  while (z < D + L) {
    const double h_ = std::min(h, D + L - z);
    for (unsigned k = 0; k < q.size(); ++k) sum += f(z + q.point(k)[0] * h_) * q.weight(k) * h_;
    z += h_;
    h *= 1.15;
  }
  return sum;
}
}  // namespace

TEST(LJHalfSpace, FlatBodiesAtEquilibriumGapGiveWorkOfAdhesion) {
  for (double scale : {1.0, 7.0, 11.0}) {
    const LJHalfSpace lj(scale * w0, z0);
    EXPECT_NEAR(lj.equilibrium_gap_nm(), z0, 1e-15);
    const double gamma = integrate_through_body([&](double z) { return lj.energy_density(z); }, z0, 5000.0);
    EXPECT_NEAR(gamma, -scale * w0, 1e-5 * scale * w0);  // quadrature of Φ at FE resolution
    EXPECT_NEAR(lj.flat_surface_energy(z0), -scale * w0, 1e-12 * scale * w0);  // closed form
  }
}

TEST(LJHalfSpace, TractionVanishesAtZ0AndPeaksAtGreenwoodValue) {
  const LJHalfSpace lj(7 * w0, z0);
  auto traction = [&](double D) {  // force per area on a flat body at gap D, + = repulsive
    return integrate_through_body([&](double z) { return -lj.energy_density_derivative(z); }, D, 5000.0);
  };
  // Tolerances: quadrature error of surface elements z0/3 with 4 Gauss points (the FE mesh target).
  EXPECT_NEAR(traction(z0), 0.0, 1e-4 * 7 * w0 / z0);
  // σ_max = (16√3/27) w/z0 at h = 3^{1/6} z0 (Greenwood 1997)
  const double h_peak = std::pow(3.0, 1.0 / 6.0) * z0;
  EXPECT_NEAR(traction(h_peak), -16.0 * std::sqrt(3.0) / 27.0 * 7 * w0 / z0, 1e-4 * 7 * w0 / z0);
}

TEST(LJHalfSpace, DerivativesAreConsistent) {
  const LJHalfSpace lj(w0, z0);
  for (double g : {0.12, 0.165, 0.2, 0.4, 1.0}) {
    const double h = 1e-6 * g;
    EXPECT_NEAR(lj.energy_density_derivative(g), (lj.energy_density(g + h) - lj.energy_density(g - h)) / (2 * h),
                1e-6 * std::fabs(lj.energy_density_derivative(g)) + 1e-9);
    EXPECT_NEAR(lj.energy_density_second_derivative(g),
                (lj.energy_density_derivative(g + h) - lj.energy_density_derivative(g - h)) / (2 * h),
                1e-6 * std::fabs(lj.energy_density_second_derivative(g)) + 1e-9);
  }
  // Body force zero at g = 5^{-1/6} r0, tangent changes sign at g = 2^{-1/6} r0.
  EXPECT_NEAR(lj.energy_density_derivative(std::pow(5.0, -1.0 / 6.0) * lj.r0_nm()), 0.0, 1e-9);
  EXPECT_NEAR(lj.energy_density_second_derivative(std::pow(2.0, -1.0 / 6.0) * lj.r0_nm()), 0.0, 1e-9);
  const dealii::Tensor<1, 2> n({0.0, 1.0});
  const auto K = lj.body_force_gradient(0.3, n);
  EXPECT_DOUBLE_EQ(K[1][1], -lj.energy_density_second_derivative(0.3));
  EXPECT_DOUBLE_EQ(K[0][0], 0.0);
  EXPECT_DOUBLE_EQ(lj.body_force(0.3, n)[1], -lj.energy_density_derivative(0.3));
}
