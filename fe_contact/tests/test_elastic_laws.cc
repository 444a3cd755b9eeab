// Every elastic law of the registry (elastic_law.h): stress is the derivative of the energy,
// tangent the derivative of the stress (finite differences, at a finite strain), zero stress
// and energy in the reference state. Hooke's law at small strain exactly: σ = Λ tr(ε) I + 2μ ε
// at a 10 % strain; the registry's neo_hookean is the Neo-Hookean law; unknown names are refused.
#include <deal.II/base/tensor.h>
#include <gtest/gtest.h>

#include <string>

#include "madem/error.hpp"
#include "madem_fe/elastic_law.h"
#include "madem_fe/neo_hookean.h"
#include "sample_deformation.h"

using dealii::Tensor;
namespace fe = madem::fe;

namespace {
constexpr double E = 72.0, nu = 0.17;

Tensor<2, 3> sample_F() { return fe::testing::sample_deformation_gradient(); }

Tensor<2, 3> identity() {
  Tensor<2, 3> I;
  for (unsigned i = 0; i < 3; ++i) I[i][i] = 1.0;
  return I;
}
}  // namespace

TEST(ElasticLaws, EveryLawIsConsistent) {
  ASSERT_GE(fe::elastic_law_names().size(), 2u);
  const double h = 1e-6;
  for (const std::string& name : fe::elastic_law_names()) {
    SCOPED_TRACE(name);
    const auto law = fe::make_elastic_law(name, E, nu);
    const Tensor<2, 3> F = sample_F(), P = law->first_piola_kirchhoff(F);
    const Tensor<4, 3> A = law->tangent(F);
    for (unsigned k = 0; k < 3; ++k)
      for (unsigned l = 0; l < 3; ++l) {
        Tensor<2, 3> Fp = F, Fm = F;
        Fp[k][l] += h;
        Fm[k][l] -= h;
        EXPECT_NEAR(P[k][l], (law->energy_density(Fp) - law->energy_density(Fm)) / (2 * h), 1e-6 * E);
        const Tensor<2, 3> dP = (law->first_piola_kirchhoff(Fp) - law->first_piola_kirchhoff(Fm)) / (2 * h);
        for (unsigned i = 0; i < 3; ++i)
          for (unsigned j = 0; j < 3; ++j) EXPECT_NEAR(A[i][j][k][l], dP[i][j], 1e-6 * E);
      }
    EXPECT_NEAR(law->first_piola_kirchhoff(identity()).norm(), 0.0, 1e-14);
    EXPECT_NEAR(law->energy_density(identity()), 0.0, 1e-14);
  }
}

TEST(ElasticLaws, LinearElasticIsHookeAtFiniteStrain) {
  const auto law = fe::make_elastic_law("linear_elastic", E, nu);
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  Tensor<2, 3> F = identity();
  F[1][1] = 0.9;  // 10 % uniaxial compression ...
  F[0][1] = 0.04;  // ... and a shear: ε01 = 0.02, the rotation part does not count
  const Tensor<2, 3> P = law->first_piola_kirchhoff(F);
  EXPECT_NEAR(P[1][1], (lambda + 2 * mu) * -0.1, 1e-12 * E);
  EXPECT_NEAR(P[0][0], lambda * -0.1, 1e-12 * E);
  EXPECT_NEAR(P[2][2], lambda * -0.1, 1e-12 * E);
  EXPECT_NEAR(P[0][1], 2 * mu * 0.02, 1e-12 * E);
  EXPECT_NEAR(P[1][0], 2 * mu * 0.02, 1e-12 * E);
  EXPECT_NEAR(law->energy_density(F), 0.5 * (lambda + 2 * mu) * 0.01 + 2 * mu * 0.02 * 0.02, 1e-12 * E);
  // the Neo-Hookean law departs from it at this strain (by ~ 10 % in σ_zz), Hooke's is linear
  const auto nh = fe::make_elastic_law("neo_hookean", E, nu);
  EXPECT_GT(std::abs(nh->first_piola_kirchhoff(F)[1][1] / P[1][1] - 1.0), 0.03);
}

TEST(ElasticLaws, RegistryNeoHookeanIsTheNeoHookeanLaw) {
  const auto law = fe::make_elastic_law("neo_hookean", E, nu);
  const fe::NeoHookean<3> direct(E, nu);
  const Tensor<2, 3> F = sample_F();
  EXPECT_EQ(law->energy_density(F), direct.energy_density(F));
  EXPECT_EQ((law->first_piola_kirchhoff(F) - direct.first_piola_kirchhoff(F)).norm(), 0.0);
}

TEST(ElasticLaws, UnknownNameIsRefusedWithTheKnownOnes) {
  try {
    fe::make_elastic_law("mooney_rivlin", E, nu);
    FAIL() << "no error";
  } catch (const madem::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("mooney_rivlin"), std::string::npos) << m;
    EXPECT_NE(m.find("neo_hookean"), std::string::npos) << m;
    EXPECT_NE(m.find("linear_elastic"), std::string::npos) << m;
  }
  EXPECT_THROW(fe::make_elastic_law("linear_elastic", E, 0.5), madem::Error);
}
