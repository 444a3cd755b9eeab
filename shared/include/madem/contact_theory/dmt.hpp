#pragma once
// DMT (Derjaguin, Muller, Toporov 1975) in the form used by DEM codes (LAMMPS GRANULAR "dmt"):
// Hertz profile plus a constant adhesive force inside the contact,
//   F = (4/3) E* √R* δ^{3/2} − 2π w R*  (δ ≥ 0),   F = 0 out of contact (δ < 0),
//   a² = R* δ,  pull-off −2π w R* at δ = 0 (under load and displacement control alike).
#include "madem/contact_theory/hertz.hpp"

namespace madem::contact_theory::dmt {

inline double pull_off_force_nN(const AdhesivePair& p) {
  return -2.0 * units::pi * p.work_of_adhesion * p.radius_nm;
}
/// Contact branch (δ ≥ 0).
inline double force_nN(const AdhesivePair& p, double approach_nm) {
  return hertz::force_nN(p.radius_nm, p.effective_modulus_GPa, approach_nm) + pull_off_force_nN(p);
}
/// Stored energy on the contact branch, Π = ∫₀^δ F dδ' (zero when the surfaces just touch).
inline double energy_aJ(const AdhesivePair& p, double approach_nm) {
  return hertz::energy_aJ(p.radius_nm, p.effective_modulus_GPa, approach_nm) +
         pull_off_force_nN(p) * approach_nm;
}
/// Contact radius under load P ≥ −2πwR: Hertz at P + 2πwR.
inline double contact_radius_from_force_nm(const AdhesivePair& p, double force_nN) {
  const double d = hertz::approach_from_force_nm(p.radius_nm, p.effective_modulus_GPa,
                                                 force_nN - pull_off_force_nN(p));
  return hertz::contact_radius_nm(p.radius_nm, d);
}

}  // namespace madem::contact_theory::dmt
