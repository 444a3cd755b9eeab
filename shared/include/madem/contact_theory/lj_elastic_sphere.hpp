#pragma once
// Self-consistent small-strain solution of an elastic sphere against a flat with the LJ 9-3
// surface law (Greenwood 1997, Proc. R. Soc. A 453:1277; Feng 2000): the numerical oracle for
// the FE calibrator where small strain holds (a ≪ R). Half-space elasticity with the pair's E*:
//   gap       h(r) = D + r²/(2R) + u(r),   D = rigid separation (approach δ = z0 − D),
//   traction  p(h) = (8w/3z0)[(z0/h)⁹ − (z0/h)³]   (> 0 repulsive),
//   Boussinesq, axisymmetric ring kernel (Johnson 1985 §3.4):
//             u(r) = (4/(πE*)) ∫₀^∞ p(s) s/(r+s) K(2√(rs)/(r+s)) ds,   K = complete elliptic integral.
// Discretisation: p piecewise linear on nodes 0 … r_max (uniform), influence coefficients by
// Gauss–Legendre quadrature with a u² substitution at the logarithmic singularity s = r.
// Path following: the central gap h(0) is prescribed and D is an unknown, so the whole S-shaped
// equilibrium path (stable and unstable parts) is traced; under rigid displacement control the
// branches and jumps follow from it (table/branch_builder.hpp).
#include <vector>

#include "madem/contact_theory/elastic_pair.hpp"

namespace madem::contact_theory {

class LJElasticSphere {
 public:
  struct State {
    double approach_nm;      // δ = z0 − D
    double force_nN;         // F = 2π ∫ p r dr (+ analytic tail beyond r_max)
    double central_gap_nm;   // h(0)
    double contact_radius_nm;  // where h crosses z0 (0 if h(0) > z0)
  };

  LJElasticSphere(const AdhesivePair& pair, double equilibrium_gap_nm, double r_max_nm, int n_nodes = 301);

  /// Surface traction of the 9-3 law [GPa] and its derivative dp/dh [GPa/nm].
  double traction(double gap_nm) const;
  double traction_derivative(double gap_nm) const;
  /// Combined surface displacement u at the nodes for nodal pressures p (piecewise linear).
  std::vector<double> displacement(const std::vector<double>& nodal_pressure) const;
  const std::vector<double>& nodes() const { return r_; }

  /// Equilibrium path for central gaps from `start_gap_nm` down until F ≥ max_force_nN (or the
  /// central gap reaches `min_gap_nm`). Steps adapt so that consecutive states lie about
  /// `resolution` apart in (asinh δ/δ_s, asinh F/F_s), δ_s and F_s Maugis' scales.
  std::vector<State> equilibrium_path(double start_gap_nm, double max_force_nN, double min_gap_nm,
                                      double resolution = 0.02) const;

 private:
  bool solve(double central_gap, std::vector<double>& h, double& D) const;
  State state_of(const std::vector<double>& h, double D) const;

  AdhesivePair pair_;
  double z0_;
  std::vector<double> r_;
  std::vector<double> G_;  // n×n influence matrix, row-major: u_i = Σ_j G_ij p_j
};

}  // namespace madem::contact_theory
