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

}  // namespace madem::table
