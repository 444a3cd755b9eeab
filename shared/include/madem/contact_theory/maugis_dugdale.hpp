#pragma once
// Maugis–Dugdale (Maugis 1992, J. Colloid Interface Sci. 150:243), normalised with
//   Ā = a/(πwR²/K)^{1/3},  P̄ = P/(πwR),  Δ̄ = δ/(π²w²R/K²)^{1/3},  K = 4E*/3,
//   λ = 2σ0 (R/(πwK²))^{1/3},  m = c/a,  μ_m = √(m²−1).
// Contact regime (a > 0), Maugis eqs. 6.17, 6.18, 6.21:
//   (i)   ½λĀ²[μ_m + (m²−2) atan μ_m] + (4/3)λ²Ā[μ_m atan μ_m − m + 1] = 1
//   (ii)  P̄ = Ā³ − λĀ²[μ_m + m² atan μ_m]
//   (iii) Δ̄ = Ā² − (4/3) Ā λ μ_m
// Non-contact regime (a = 0, Dugdale zone radius c; derived here from the uniform-pressure
// half-space displacements u(0) = 2σ0c/E*, u(c) = 4σ0c/(πE*), Johnson §3.4, and the Dugdale
// condition gap(c) = δt = w/σ0):
//   P̄ = −(πλ/2) c̄²,  Δ̄ = c̄²/2 − (8λ/3π) c̄ − 2/(πλ),  valid until the gap at r = 0 closes,
//   Δ̄ = −(4/3)λc̄. Both regimes meet there continuously (tested).
#include <vector>

#include "madem/contact_theory/elastic_pair.hpp"

namespace madem::contact_theory {

class MaugisDugdale {
 public:
  struct State {
    double contact_radius_nm;  // a (0 in the non-contact regime)
    double zone_radius_nm;     // c, outer radius of the Dugdale zone
    double force_nN;
    double approach_nm;
  };
  /// Normalised state (Ā, c̄, P̄, Δ̄).
  struct NormalisedState {
    double a, c, force, approach;
  };

  MaugisDugdale(const AdhesivePair& pair, double maugis_lambda);
  static MaugisDugdale from_dugdale_stress(const AdhesivePair& pair, double dugdale_stress_GPa);

  double lambda() const { return lambda_; }
  const AdhesivePair& pair() const { return pair_; }
  double dugdale_stress_GPa() const;
  double dugdale_range_nm() const;  // δt = w/σ0

  NormalisedState contact_normalised(double a_bar) const;       // contact regime
  NormalisedState noncontact_normalised(double c_bar) const;    // a = 0, c̄ ∈ [0, c̄_junction]
  double junction_zone_radius_normalised() const;

  State contact_state(double contact_radius_nm) const;
  State noncontact_state(double zone_radius_nm) const;

  /// Minimum of P over the equilibrium path (pull-off under load control).
  double pull_off_force_load_control_nN() const;
  /// End of the contact regime on retraction under displacement control: the state with
  /// dΔ̄/dĀ = 0 (largest such Ā), or the junction a → 0 when Δ̄(Ā) is monotone there
  /// (small λ: the force then decays continuously through the non-contact regime).
  State pull_off_displacement_control() const;
  /// Contact radius at P = 0 on the stable branch.
  double zero_load_contact_radius_nm() const;

  /// Dense equilibrium path from just outside the Dugdale range (δ = −δt) through the
  /// non-contact regime and the contact regime up to a = a_max (δ increasing overall).
  std::vector<State> equilibrium_path(double max_contact_radius_nm, int n_noncontact, int n_contact) const;

 private:
  AdhesivePair pair_;
  double lambda_;
  double a_scale_, p_scale_, d_scale_;
  State to_physical(const NormalisedState& s) const;
};

}  // namespace madem::contact_theory
