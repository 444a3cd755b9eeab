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
#include "madem/contact_theory/elastic_pair.hpp"

namespace madem::contact_theory::jkr {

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
