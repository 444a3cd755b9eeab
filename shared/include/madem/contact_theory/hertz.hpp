#pragma once
// Hertz (1882): non-adhesive elastic spheres. Johnson, Contact Mechanics, eqs. 4.22–4.23:
//   F = (4/3) E* √R* δ^{3/2},  a² = R* δ,  U = (8/15) E* √R* δ^{5/2}.
#include <cmath>

#include "madem/contact_theory/elastic_pair.hpp"

namespace madem::contact_theory::hertz {

inline double force_nN(double radius_nm, double modulus_GPa, double approach_nm) {
  if (approach_nm <= 0.0) return 0.0;
  return 4.0 / 3.0 * modulus_GPa * std::sqrt(radius_nm) * approach_nm * std::sqrt(approach_nm);
}
inline double stiffness_nN_per_nm(double radius_nm, double modulus_GPa, double approach_nm) {
  if (approach_nm <= 0.0) return 0.0;
  return 2.0 * modulus_GPa * std::sqrt(radius_nm * approach_nm);
}
inline double energy_aJ(double radius_nm, double modulus_GPa, double approach_nm) {
  if (approach_nm <= 0.0) return 0.0;
  return 8.0 / 15.0 * modulus_GPa * std::sqrt(radius_nm) * std::pow(approach_nm, 2.5);
}
inline double contact_radius_nm(double radius_nm, double approach_nm) {
  return approach_nm > 0.0 ? std::sqrt(radius_nm * approach_nm) : 0.0;
}
inline double approach_from_force_nm(double radius_nm, double modulus_GPa, double force_nN) {
  if (force_nN <= 0.0) return 0.0;
  return std::pow(3.0 * force_nN / (4.0 * modulus_GPa * std::sqrt(radius_nm)), 2.0 / 3.0);
}
/// Head-on collision time of two Hertz spheres (Johnson eq. 11.24):
///   t_c = 2.868 (m*² / (R* E*² v)) ^{1/5}, m* = effective mass, v = approach speed.
inline double collision_time(double effective_mass, double radius_nm, double modulus_GPa, double speed) {
  return 2.8682 * std::pow(effective_mass * effective_mass /
                               (radius_nm * modulus_GPa * modulus_GPa * speed), 0.2);
}

}  // namespace madem::contact_theory::hertz
