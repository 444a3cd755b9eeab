#pragma once
// Axisymmetric finite-strain kinematics on the meridian plane (r, z) = (x[0], x[1]).
// deal.II has no axisymmetric mode: the 3D deformation gradient is assembled from the 2D
// displacement gradient plus the hoop stretch, and every volume integral is weighted by 2πR
// (e.g. felupe, docs/explanation/axi.rst; Bonet & Wood 2008 §9.7):
//   F = [[1 + ∂u_r/∂R, ∂u_r/∂Z, 0], [∂u_z/∂R, 1 + ∂u_z/∂Z, 0], [0, 0, 1 + u_r/R]],
//   dV = 2πR dA.
// The variation of F for a vector shape function N e_c is the same formula with u = N e_c.
#include <deal.II/base/tensor.h>

namespace madem::fe {

/// F from the meridian displacement gradient H = ∇u (2×2), radial displacement u_r at R > 0.
inline dealii::Tensor<2, 3> axisymmetric_deformation_gradient(const dealii::Tensor<2, 2>& H, double u_r, double R) {
  dealii::Tensor<2, 3> F;
  F[0][0] = 1.0 + H[0][0];
  F[0][1] = H[0][1];
  F[1][0] = H[1][0];
  F[1][1] = 1.0 + H[1][1];
  F[2][2] = 1.0 + u_r / R;
  return F;
}

/// δF for the shape function N e_component with gradient ∇N (2D).
inline dealii::Tensor<2, 3> axisymmetric_variation(unsigned component, const dealii::Tensor<1, 2>& grad_N, double N,
                                                   double R) {
  dealii::Tensor<2, 3> dF;
  dF[component][0] = grad_N[0];
  dF[component][1] = grad_N[1];
  if (component == 0) dF[2][2] = N / R;
  return dF;
}

}  // namespace madem::fe
