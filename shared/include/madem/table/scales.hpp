#pragma once
// Normalisation used to interpolate tables across radii.
// Adhesive (w > 0): Maugis' scales, F̄ = F/(πwR*), Δ̄ = δ/(π²w²R*/K²)^{1/3},
// Ā = a/(πwR*²/K)^{1/3} — JKR and DMT curves are then independent of R*, and the
// Maugis–Dugdale/FE curves vary only slowly (through λ ∝ R*^{1/3}).
// Non-adhesive (w = 0): Hertz scales F̄ = F/(E*R*²), Δ̄ = δ/R*, Ā = a/R*.
#include "madem/table/contact_table.hpp"

namespace madem::table {

struct Scales {
  double force_nN, approach_nm, contact_radius_nm;
  double energy_aJ() const { return force_nN * approach_nm; }
};

inline Scales scales_for(double effective_modulus_GPa, double work_of_adhesion, double radius_nm) {
  const contact_theory::AdhesivePair p{radius_nm, effective_modulus_GPa, work_of_adhesion};
  if (work_of_adhesion > 0.0)
    return {contact_theory::maugis_force_scale_nN(p), contact_theory::maugis_length_scale_nm(p),
            contact_theory::maugis_radius_scale_nm(p)};
  return {effective_modulus_GPa * radius_nm * radius_nm, radius_nm, radius_nm};
}
inline Scales scales_for(const PairTable& p, double radius_nm) {
  return scales_for(p.effective_modulus_GPa, p.work_of_adhesion, radius_nm);
}

/// The same scales from s = R*^{1/3} with the pair's constants folded in (one cbrt per
/// radius instead of three; used in the DEM inner loop).
class ScaleFactors {
 public:
  ScaleFactors() = default;
  ScaleFactors(double effective_modulus_GPa, double work_of_adhesion) : adhesive_(work_of_adhesion > 0.0) {
    const Scales unit = scales_for(effective_modulus_GPa, work_of_adhesion, 1.0);  // R* = 1 nm
    force_ = unit.force_nN;
    approach_ = unit.approach_nm;
    radius_ = unit.contact_radius_nm;
  }
  /// cube_root_radius = R*^{1/3}
  Scales at(double radius_nm, double cube_root_radius) const {
    if (adhesive_)  // F ∝ R, ℓ ∝ R^{1/3}, a ∝ R^{2/3}
      return {force_ * radius_nm, approach_ * cube_root_radius, radius_ * cube_root_radius * cube_root_radius};
    return {force_ * radius_nm * radius_nm, approach_ * radius_nm, radius_ * radius_nm};  // Hertz: E*R², R, R
  }

 private:
  bool adhesive_ = false;
  double force_ = 0.0, approach_ = 0.0, radius_ = 0.0;
};

}  // namespace madem::table
