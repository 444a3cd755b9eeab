#pragma once
// Elastic laws of the FE sphere, seen by the assembly through one interface: energy density
// Ψ(F), first Piola–Kirchhoff stress P = ∂Ψ/∂F and its tangent 𝔸 = ∂P/∂F (3D F of the
// axisymmetric kinematics, axisymmetric.h). A new law is a class and a line in the registry
// (elastic_law.cc); the YAML pair key `fe_material` chooses one by name.
//
//   neo_hookean     compressible Neo-Hookean, finite strain (neo_hookean.h): the production law.
//   linear_elastic  Hooke's law at small strain, geometrically linear: ε = sym(F − I),
//                   P = σ = Λ tr(ε) I + 2μ ε, Ψ = ½Λ tr(ε)² + μ ε:ε, 𝔸_iJkL = Λ δ_iJ δ_kL +
//                   μ (δ_ik δ_JL + δ_iL δ_Jk) (e.g. Hughes, The Finite Element Method, 1987, §2.7).
//                   The adhesion acts as before at the displaced height Z + u_z of each
//                   point, per reference volume — as in small-displacement theory — so this
//                   is small-strain elasticity in the same mesh: the control that tells
//                   finite-strain effects from others (the finite sphere, the LJ body force
//                   acting through a layer rather than on a surface; VALIDATION.md).
#include <deal.II/base/tensor.h>

#include <memory>
#include <string>
#include <vector>

namespace madem::fe {

class ElasticLaw {
 public:
  virtual ~ElasticLaw() = default;
  virtual double energy_density(const dealii::Tensor<2, 3>& F) const = 0;
  virtual dealii::Tensor<2, 3> first_piola_kirchhoff(const dealii::Tensor<2, 3>& F) const = 0;
  virtual dealii::Tensor<4, 3> tangent(const dealii::Tensor<2, 3>& F) const = 0;
};

/// Hooke's law at small strain (see above); Λ, μ from E and ν as for the Neo-Hookean law.
class LinearElasticSmallStrain {
 public:
  LinearElasticSmallStrain(double youngs_modulus_GPa, double poisson_ratio);
  double energy_density(const dealii::Tensor<2, 3>& F) const;
  dealii::Tensor<2, 3> first_piola_kirchhoff(const dealii::Tensor<2, 3>& F) const;
  dealii::Tensor<4, 3> tangent(const dealii::Tensor<2, 3>& F) const;

 private:
  double lambda_, mu_;
};

/// The law named `name` (one of elastic_law_names()) with Young's modulus E [GPa] and ν;
/// throws madem::Error naming the known laws otherwise.
std::unique_ptr<ElasticLaw> make_elastic_law(const std::string& name, double youngs_modulus_GPa, double poisson_ratio);
const std::vector<std::string>& elastic_law_names();

}  // namespace madem::fe
