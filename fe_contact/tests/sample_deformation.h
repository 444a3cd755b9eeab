#pragma once
// A general deformation gradient (stretch, shear and rotation, det F ≈ 1.12) for the elastic-law
// tests.
#include <deal.II/base/tensor.h>

namespace madem::fe::testing {

inline dealii::Tensor<2, 3> sample_deformation_gradient() {
  dealii::Tensor<2, 3> F;
  const double v[3][3] = {{1.08, 0.05, -0.02}, {0.03, 0.93, 0.04}, {-0.01, 0.06, 1.12}};
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) F[i][j] = v[i][j];
  return F;
}

}  // namespace madem::fe::testing
