#pragma once
// JKR (Johnson, Kendall, Roberts 1971), in the contact-radius parametrisation
// (Maugis 2000, Contact, Adhesion and Rupture of Elastic Solids, ch. 5; Johnson eq. 5.3):
//   δ(a) = a²/R − √(2π w a / E*)
//   P(a) = 4E* a³/(3R) − √(8π w E* a³)
//   a³(P) = (3R/4E*) [P + 3πwR + √(6πwRP + (3πwR)²)]
// Pull-off under load control: P = −(3/2)πwR at a = (9πwR²/8E*)^{1/3}.
// Under displacement control the stable branch ends where dδ/da = 0:
//   a_c = (πwR²/8E*)^{1/3}, δ_c = −(3/4)(π²w²R/E*²)^{1/3}, P_c = −(5/6)πwR.
// Stored energy Π(a) = ∫ P dδ along the curve from a = 0 (no contact, Π = 0), closed form below.
#include <cmath>

#include "madem/contact_theory/elastic_pair.hpp"

namespace madem::contact_theory::jkr {

/// The JKR relations of one pair (R*, E*, w) with their constants computed once: what a DEM
/// contact evaluates every step. The free functions below build one per call (same numbers).
class Curve {
 public:
  Curve() = default;
  explicit Curve(const AdhesivePair& p);
  double approach_from_contact_radius_nm(double a) const { return d1_ * a * a - d2_ * std::sqrt(a); }
  double force_from_contact_radius_nN(double a) const { return c1_ * a * a * a - c2_ * a * std::sqrt(a); }
  double dapproach_dcontact_radius(double a) const { return 2.0 * d1_ * a - 0.5 * d2_ / std::sqrt(a); }
  double dforce_dcontact_radius(double a) const { return 3.0 * c1_ * a * a - 1.5 * c2_ * std::sqrt(a); }
  /// ∫₀^a P (dδ/da) da = (2/5)c1d1 a⁵ − (2/7)(c1d2/2 + 2c2d1) a^{7/2} + (c2d2/4) a²
  double energy_from_contact_radius_aJ(double a) const {
    const double a2 = a * a;
    return e5_ * a2 * a2 * a - e7_ * a2 * a * std::sqrt(a) + e2_ * a2;
  }
  /// Displacement-controlled stable branch a(δ), a ≥ a_c, for δ ≥ δ_c (closed form; jkr.cpp).
  double contact_radius_from_approach_nm(double delta) const;

 private:
  // δ = d1 a² − d2 √a,  P = c1 a³ − c2 a^{3/2}; energy coefficients e5, e7, e2
  double radius_ = 0.0, work_ = 0.0;
  double c1_ = 0.0, c2_ = 0.0, d1_ = 0.0, d2_ = 0.0, e5_ = 0.0, e7_ = 0.0, e2_ = 0.0;
  // the quartic in x = √a (contact_radius_from_approach_nm) and the end of the stable branch
  double a_c_ = 0.0, delta_c_ = 0.0, x_c_ = 0.0, pq_ = 0.0, q_ = 0.0;
};

double approach_from_contact_radius_nm(const AdhesivePair& p, double a_nm);
double force_from_contact_radius_nN(const AdhesivePair& p, double a_nm);
double energy_from_contact_radius_aJ(const AdhesivePair& p, double a_nm);
/// dδ/da and dP/da (for stiffness dP/dδ = (dP/da)/(dδ/da)).
double dapproach_dcontact_radius(const AdhesivePair& p, double a_nm);
double dforce_dcontact_radius(const AdhesivePair& p, double a_nm);

/// Stable (load-controlled) branch: a(P) for P ≥ −(3/2)πwR.
double contact_radius_from_force_nm(const AdhesivePair& p, double force_nN);
/// Displacement-controlled stable branch: a(δ) with a ≥ a_c, for δ ≥ δ_c.
double contact_radius_from_approach_nm(const AdhesivePair& p, double approach_nm);
double force_from_approach_nN(const AdhesivePair& p, double approach_nm);
double stiffness_from_approach_nN_per_nm(const AdhesivePair& p, double approach_nm);

double pull_off_force_load_control_nN(const AdhesivePair& p);
double pull_off_contact_radius_load_control_nm(const AdhesivePair& p);
double pull_off_force_displacement_control_nN(const AdhesivePair& p);
double pull_off_approach_nm(const AdhesivePair& p);             // δ_c < 0
double pull_off_contact_radius_displacement_control_nm(const AdhesivePair& p);  // a_c
double zero_load_contact_radius_nm(const AdhesivePair& p);      // a0 = (9πwR²/2E*)^{1/3}
/// Contact radius reached when the surfaces jump into contact at δ = 0: a³ = 2πwR²/E*.
double jump_in_contact_radius_nm(const AdhesivePair& p);

}  // namespace madem::contact_theory::jkr
