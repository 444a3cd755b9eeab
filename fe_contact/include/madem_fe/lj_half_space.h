#pragma once
// Sauer–Li coarse-grained Lennard-Jones adhesion between a deformable body and a rigid
// half-space (Sauer & Li 2007, Finite Elem. Anal. Des. 43:384; IJNME 71:931).
//
// Pair potential φ(r) = ε[(r0/r)^12 − 2(r0/r)^6]. Integrated over the rigid half-space (molecule
// density β2) it gives, per molecule of the body at distance g from the plane,
//   Φ(g) = β2 π ε r0³ [ (1/45)(r0/g)^9 − (1/3)(r0/g)^3 ].
// Total-Lagrangian body force per reference volume (β1 dv = β1,0 dV: no J appears):
//   b0 = −β1,0 Φ′(g) n,        n = unit normal of the plane pointing into the body,
// with tangent ∂b0/∂x = −β1,0 Φ″(g) n⊗n (negative definite where Φ″ < 0, g > 2^{-1/6} r0:
// the origin of jump-in and pull-off). Only the product ε β1,0 β2 enters.
// From (w, z0): z0 = 15^{-1/6} r0 is the equilibrium gap of two half-spaces and
//   w = (15^{1/3}/8) π ε β1 β2 r0⁴ (re-derived in ../shared/reference/fe_contact_notes.md).
// Units: nm, aJ, nN (madem/units.hpp).
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <cmath>

namespace madem::fe {

class LJHalfSpace {
 public:
  /// `plane_height_nm`: the plane is {x · n = plane_height_nm}; the body lies at x · n > height.
  LJHalfSpace(double work_of_adhesion, double equilibrium_gap_nm)
      : r0_(std::pow(15.0, 1.0 / 6.0) * equilibrium_gap_nm),
        rho_(work_of_adhesion / (std::cbrt(15.0) / 8.0 * pi * std::pow(r0_, 4))) {}

  double r0_nm() const { return r0_; }
  double equilibrium_gap_nm() const { return r0_ * std::pow(15.0, -1.0 / 6.0); }
  /// ε β1,0 β2 [aJ nm⁻⁶]
  double energy_density_product() const { return rho_; }

  /// β1,0 Φ(g): interaction energy per reference volume of the body [aJ nm⁻³].
  double energy_density(double g) const {
    const double s3 = cube(r0_ / g);
    return pi * rho_ * cube(r0_) * (s3 * s3 * s3 / 45.0 - s3 / 3.0);
  }
  /// β1,0 Φ′(g) [nN nm⁻³]
  double energy_density_derivative(double g) const {
    const double s = r0_ / g, s3 = cube(s);
    return pi * rho_ * r0_ * r0_ * (-s3 * s3 * s3 * s / 5.0 + s3 * s);  // −(1/5)s^10 + s^4
  }
  /// β1,0 Φ″(g) [nN nm⁻⁴] = π ε β1β2 r0 [2 s^11 − 4 s^5]
  double energy_density_second_derivative(double g) const {
    const double s = r0_ / g, s5 = s * s * s * s * s;
    return pi * rho_ * r0_ * (2.0 * s5 * s5 * s - 4.0 * s5);
  }

  /// b0 = −β1,0 Φ′(g) n at gap g [nN nm⁻³].
  template <int dim>
  dealii::Tensor<1, dim> body_force(double g, const dealii::Tensor<1, dim>& n) const {
    return -energy_density_derivative(g) * n;
  }
  /// ∂b0/∂x = −β1,0 Φ″(g) n⊗n.
  template <int dim>
  dealii::Tensor<2, dim> body_force_gradient(double g, const dealii::Tensor<1, dim>& n) const {
    return -energy_density_second_derivative(g) * dealii::outer_product(n, n);
  }

  /// Surface energy per area of a flat half-space body at gap D (integral of the energy
  /// density through the body): γ(D) = π εβ1β2 r0⁴ [(1/360)(r0/D)^8 − (1/6)(r0/D)^2], γ(z0) = −w.
  double flat_surface_energy(double D) const {
    const double s2 = (r0_ / D) * (r0_ / D), s8 = s2 * s2 * s2 * s2;
    return pi * rho_ * std::pow(r0_, 4) * (s8 / 360.0 - s2 / 6.0);
  }

 private:
  static constexpr double pi = 3.141592653589793238462643383279502884;
  static double cube(double x) { return x * x * x; }
  double r0_, rho_;
};

}  // namespace madem::fe
