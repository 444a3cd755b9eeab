#pragma once
// Compressible Neo-Hookean hyperelasticity (the law Sauer & Li use; e.g. Wriggers,
// Nonlinear Finite Element Methods, 2008, eq. 3.118; Bonet & Wood eq. 6.28 with ln J²):
//   Ψ(F) = (Λ/4)(J² − 1 − 2 ln J) + (μ/2)(I1 − 3 − 2 ln J),   I1 = tr(FᵀF), J = det F
//   P = ∂Ψ/∂F = μ (F − F⁻ᵀ) + (Λ/2)(J² − 1) F⁻ᵀ
//   𝔸 = ∂P/∂F:  A_iJkL = μ δ_ik δ_JL + [μ − (Λ/2)(J² − 1)] F⁻¹_Li F⁻¹_Jk + Λ J² F⁻¹_Ji F⁻¹_Lk
// Small strain: Λ and μ are the Lamé constants, Λ = Eν/((1+ν)(1−2ν)), μ = E/(2(1+ν)).
// For a sphere standing in for a pair on a rigid plane choose E, ν with E/(1−ν²) = E*_pair.
#include <deal.II/base/tensor.h>

#include <cmath>
#include <stdexcept>

#include "madem_fe/lame_constants.h"

namespace madem::fe {

template <int dim>
class NeoHookean {
 public:
  NeoHookean(double youngs_modulus_GPa, double poisson_ratio)
      : lambda_(lame_constants(youngs_modulus_GPa, poisson_ratio).lambda),
        mu_(lame_constants(youngs_modulus_GPa, poisson_ratio).mu) {
    if (!(youngs_modulus_GPa > 0.0) || !(poisson_ratio > -1.0 && poisson_ratio < 0.5))
      throw std::invalid_argument("NeoHookean: need E > 0 and -1 < nu < 0.5");
  }
  /// Material with plane-strain modulus E/(1−ν²) = E*.
  static NeoHookean from_plane_strain_modulus(double effective_modulus_GPa, double poisson_ratio) {
    return NeoHookean(effective_modulus_GPa * (1.0 - poisson_ratio * poisson_ratio), poisson_ratio);
  }

  double lame_lambda() const { return lambda_; }
  double shear_modulus() const { return mu_; }

  double energy_density(const dealii::Tensor<2, dim>& F) const {
    const double J = checked_det(F);
    const double I1 = dealii::scalar_product(F, F);
    return 0.25 * lambda_ * (J * J - 1.0 - 2.0 * std::log(J)) + 0.5 * mu_ * (I1 - dim - 2.0 * std::log(J));
  }

  dealii::Tensor<2, dim> first_piola_kirchhoff(const dealii::Tensor<2, dim>& F) const {
    const double J = checked_det(F);
    const dealii::Tensor<2, dim> F_inv_T = dealii::transpose(dealii::invert(F));
    return mu_ * (F - F_inv_T) + 0.5 * lambda_ * (J * J - 1.0) * F_inv_T;
  }

  dealii::Tensor<4, dim> tangent(const dealii::Tensor<2, dim>& F) const {
    const double J = checked_det(F);
    const dealii::Tensor<2, dim> Fi = dealii::invert(F);
    const double c = mu_ - 0.5 * lambda_ * (J * J - 1.0);
    dealii::Tensor<4, dim> A;
    for (unsigned i = 0; i < dim; ++i)
      for (unsigned J_ = 0; J_ < dim; ++J_)
        for (unsigned k = 0; k < dim; ++k)
          for (unsigned L = 0; L < dim; ++L)
            A[i][J_][k][L] = (i == k && J_ == L ? mu_ : 0.0) + c * Fi[L][i] * Fi[J_][k] + lambda_ * J * J * Fi[J_][i] * Fi[L][k];
    return A;
  }

 private:
  static double checked_det(const dealii::Tensor<2, dim>& F) {
    const double J = dealii::determinant(F);
    if (!(J > 0.0)) throw std::domain_error("NeoHookean: det F must be positive");
    return J;
  }
  double lambda_, mu_;
};

}  // namespace madem::fe
