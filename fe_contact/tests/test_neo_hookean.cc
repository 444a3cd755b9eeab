// Compressible Neo-Hookean law: small-strain limit is Hooke's law, it is frame indifferent, and
// the plane-strain modulus mapping holds (its stress and tangent: test_elastic_laws).
#include <deal.II/base/tensor.h>
#include <gtest/gtest.h>

#include <cmath>

#include "madem_fe/neo_hookean.h"
#include "sample_deformation.h"

using dealii::Tensor;
using madem::fe::NeoHookean;

namespace {
// (stress = dΨ/dF and tangent = dP/dF: test_elastic_laws, for every registered law)
Tensor<2, 3> sample_F() { return madem::fe::testing::sample_deformation_gradient(); }
}  // namespace

TEST(NeoHookean, SmallStrainLimitIsHooke) {
  const double E = 72.0, nu = 0.17;
  const NeoHookean<3> m(E, nu);
  Tensor<2, 3> F;
  const double e = 1e-7;
  for (unsigned i = 0; i < 3; ++i) F[i][i] = 1.0;
  F[0][0] += e;  // uniaxial strain
  const Tensor<2, 3> P = m.first_piola_kirchhoff(F);
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  EXPECT_NEAR(P[0][0], (lambda + 2 * mu) * e, 1e-6 * (lambda + 2 * mu) * e);
  EXPECT_NEAR(P[1][1], lambda * e, 1e-6 * lambda * e);
  Tensor<2, 3> I;
  for (unsigned i = 0; i < 3; ++i) I[i][i] = 1.0;
  EXPECT_NEAR(m.first_piola_kirchhoff(I).norm(), 0.0, 1e-14);
  EXPECT_NEAR(m.energy_density(I), 0.0, 1e-14);
}

TEST(NeoHookean, FrameIndifference) {
  const NeoHookean<3> m(72.0, 0.17);
  const double c = std::cos(0.7), s = std::sin(0.7);
  Tensor<2, 3> Q;
  Q[0][0] = c; Q[0][1] = -s; Q[1][0] = s; Q[1][1] = c; Q[2][2] = 1.0;
  const Tensor<2, 3> F = sample_F();
  EXPECT_NEAR(m.energy_density(Q * F), m.energy_density(F), 1e-12);
  EXPECT_NEAR((m.first_piola_kirchhoff(Q * F) - Q * m.first_piola_kirchhoff(F)).norm(), 0.0, 1e-12);
}

TEST(NeoHookean, PlaneStrainModulusMapping) {
  const auto m = NeoHookean<3>::from_plane_strain_modulus(37.07, 0.17);
  const double E = 2 * m.shear_modulus() * (1 + 0.17);
  EXPECT_NEAR(E / (1 - 0.17 * 0.17), 37.07, 1e-12);
  EXPECT_THROW(NeoHookean<3>(72.0, 0.5), std::invalid_argument);
  Tensor<2, 3> F;
  F[0][0] = 1; F[1][1] = 1; F[2][2] = -1;
  EXPECT_THROW(m.energy_density(F), std::domain_error);
}
