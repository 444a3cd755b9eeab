// Compressible Neo-Hookean law: stress is the derivative of the energy, tangent the
// derivative of the stress, small-strain limit is Hooke's law, and it is frame indifferent.
#include <deal.II/base/tensor.h>
#include <gtest/gtest.h>

#include <cmath>

#include "madem_fe/neo_hookean.h"

using dealii::Tensor;
using madem::fe::NeoHookean;

namespace {
Tensor<2, 3> sample_F() {
  Tensor<2, 3> F;
  const double v[3][3] = {{1.08, 0.05, -0.02}, {0.03, 0.93, 0.04}, {-0.01, 0.06, 1.12}};
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) F[i][j] = v[i][j];
  return F;
}
}  // namespace

TEST(NeoHookean, StressIsEnergyDerivative) {
  const NeoHookean<3> m(72.0, 0.17);
  const Tensor<2, 3> F = sample_F(), P = m.first_piola_kirchhoff(F);
  const double h = 1e-6;
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) {
      Tensor<2, 3> Fp = F, Fm = F;
      Fp[i][j] += h;
      Fm[i][j] -= h;
      EXPECT_NEAR(P[i][j], (m.energy_density(Fp) - m.energy_density(Fm)) / (2 * h), 1e-6 * 72.0);
    }
}

TEST(NeoHookean, TangentIsStressDerivative) {
  const NeoHookean<3> m(72.0, 0.17);
  const Tensor<2, 3> F = sample_F();
  const Tensor<4, 3> A = m.tangent(F);
  const double h = 1e-6;
  for (unsigned k = 0; k < 3; ++k)
    for (unsigned l = 0; l < 3; ++l) {
      Tensor<2, 3> Fp = F, Fm = F;
      Fp[k][l] += h;
      Fm[k][l] -= h;
      const Tensor<2, 3> dP = (m.first_piola_kirchhoff(Fp) - m.first_piola_kirchhoff(Fm)) / (2 * h);
      for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j) EXPECT_NEAR(A[i][j][k][l], dP[i][j], 1e-6 * 72.0);
    }
}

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
