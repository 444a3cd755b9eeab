#pragma once
// Lamé constants of an isotropic elastic material from Young's modulus E and Poisson ratio ν:
//   Λ = Eν/((1+ν)(1−2ν)),   μ = E/(2(1+ν))   (isotropic linear elasticity, e.g. Bonet & Wood 2008, ch. 4).

namespace madem::fe {

struct LameConstants {
  double lambda, mu;
};

inline LameConstants lame_constants(double youngs_modulus_GPa, double poisson_ratio) {
  return {youngs_modulus_GPa * poisson_ratio / ((1.0 + poisson_ratio) * (1.0 - 2.0 * poisson_ratio)),
          youngs_modulus_GPa / (2.0 * (1.0 + poisson_ratio))};
}

}  // namespace madem::fe
