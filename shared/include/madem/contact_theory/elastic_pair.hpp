#pragma once
// Effective properties of a contact pair and the dimensionless adhesion parameters.
// Units: see madem/units.hpp (nm, nN, GPa, J/m² = nN/nm).
#include <cmath>
#include <string>

#include "madem/units.hpp"

namespace madem::contact_theory {

struct ElasticMaterial {
  std::string name;
  double youngs_modulus_GPa = 0.0;
  double poisson_ratio = 0.0;
};

/// E* = [(1−ν1²)/E1 + (1−ν2²)/E2]⁻¹ (Johnson, Contact Mechanics, eq. 4.22). E = ∞ ↔ rigid.
inline double effective_modulus_GPa(const ElasticMaterial& a, const ElasticMaterial& b) {
  auto compliance = [](const ElasticMaterial& m) {
    return std::isinf(m.youngs_modulus_GPa) ? 0.0
                                            : (1.0 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus_GPa;
  };
  return 1.0 / (compliance(a) + compliance(b));
}

/// Effective shear modulus for Mindlin tangential stiffness,
/// G* = [(2−ν1)/G1 + (2−ν2)/G2]⁻¹ with G = E/(2(1+ν)) (Johnson eq. 7.32; LAMMPS GRANULAR "mindlin").
inline double effective_shear_modulus_GPa(const ElasticMaterial& a, const ElasticMaterial& b) {
  auto compliance = [](const ElasticMaterial& m) {
    if (std::isinf(m.youngs_modulus_GPa)) return 0.0;
    const double g = m.youngs_modulus_GPa / (2.0 * (1.0 + m.poisson_ratio));
    return (2.0 - m.poisson_ratio) / g;
  };
  return 1.0 / (compliance(a) + compliance(b));
}

/// R* = R1R2/(R1+R2); a plane (R = ∞) gives R* = R of the sphere.
inline double effective_radius_nm(double r1_nm, double r2_nm) {
  if (std::isinf(r1_nm)) return r2_nm;
  if (std::isinf(r2_nm)) return r1_nm;
  return r1_nm * r2_nm / (r1_nm + r2_nm);
}

/// The three quantities every analytic adhesive law needs.
struct AdhesivePair {
  double radius_nm = 0.0;             // R*
  double effective_modulus_GPa = 0.0; // E*
  double work_of_adhesion = 0.0;      // w [J/m² = nN/nm]
};

/// Maugis' K = 4E*/3 (Maugis 1992, J. Colloid Interface Sci. 150:243).
inline double maugis_K(const AdhesivePair& p) { return 4.0 * p.effective_modulus_GPa / 3.0; }

/// Tabor parameter μ = (R* w² / (E*² z0³))^{1/3} (Tabor 1977; Greenwood 1997 eq. 1).
inline double tabor_parameter(const AdhesivePair& p, double equilibrium_gap_nm) {
  return std::cbrt(p.radius_nm * p.work_of_adhesion * p.work_of_adhesion /
                   (p.effective_modulus_GPa * p.effective_modulus_GPa * equilibrium_gap_nm *
                    equilibrium_gap_nm * equilibrium_gap_nm));
}

/// Maugis parameter λ = 2σ0 (R/(π w K²))^{1/3} (Maugis 1992 eq. 6.17).
inline double maugis_parameter(const AdhesivePair& p, double dugdale_stress_GPa) {
  const double K = maugis_K(p);
  return 2.0 * dugdale_stress_GPa * std::cbrt(p.radius_nm / (units::pi * p.work_of_adhesion * K * K));
}

/// Peak tensile stress of the LJ 9-3 surface law, σ_max = (16√3/27) w/z0 (Greenwood 1997).
/// Used as the Dugdale stress σ0 when an LJ interface is mapped to Maugis–Dugdale; then λ = 1.157 μ.
inline double lj_peak_stress_GPa(double work_of_adhesion, double equilibrium_gap_nm) {
  return 16.0 * std::sqrt(3.0) / 27.0 * work_of_adhesion / equilibrium_gap_nm;
}

/// Maugis' length and force scales: Δ̄ = δ/ℓ, ℓ = (π²w²R/K²)^{1/3}; P̄ = P/(πwR); Ā = a/(πwR²/K)^{1/3}.
inline double maugis_length_scale_nm(const AdhesivePair& p) {
  const double K = maugis_K(p);
  return std::cbrt(units::pi * units::pi * p.work_of_adhesion * p.work_of_adhesion * p.radius_nm / (K * K));
}
inline double maugis_force_scale_nN(const AdhesivePair& p) {
  return units::pi * p.work_of_adhesion * p.radius_nm;
}
inline double maugis_radius_scale_nm(const AdhesivePair& p) {
  return std::cbrt(units::pi * p.work_of_adhesion * p.radius_nm * p.radius_nm / maugis_K(p));
}

}  // namespace madem::contact_theory
