#include "madem/contact_theory/jkr.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>


namespace madem::contact_theory::jkr {
namespace {
using units::pi;
void require_valid(const AdhesivePair& p) {
  if (!(p.radius_nm > 0.0 && p.effective_modulus_GPa > 0.0 && p.work_of_adhesion >= 0.0))
    throw std::invalid_argument("JKR: need R* > 0, E* > 0, w >= 0");
}

}  // namespace

Curve::Curve(const AdhesivePair& p) : radius_(p.radius_nm), work_(p.work_of_adhesion) {
  require_valid(p);
  c1_ = 4.0 * p.effective_modulus_GPa / (3.0 * p.radius_nm);
  c2_ = std::sqrt(8.0 * pi * p.work_of_adhesion * p.effective_modulus_GPa);
  d1_ = 1.0 / p.radius_nm;
  d2_ = std::sqrt(2.0 * pi * p.work_of_adhesion / p.effective_modulus_GPa);
  e5_ = 0.4 * c1_ * d1_;
  e7_ = (2.0 / 7.0) * (0.5 * c1_ * d2_ + 2.0 * c2_ * d1_);
  e2_ = 0.25 * c2_ * d2_;
  a_c_ = pull_off_contact_radius_displacement_control_nm(p);
  delta_c_ = d1_ * a_c_ * a_c_ - d2_ * std::sqrt(a_c_);
  x_c_ = std::sqrt(a_c_);
  pq_ = -d2_ / d1_;
  q_ = -0.125 * pq_ * pq_;
}

// Closed form (Ferrari): with x = √a, δ = d1 x⁴ − d2 x is the quartic x⁴ + p x + q = 0,
// p = −d2/d1 < 0, q = −δ/d1. Its resolvent m³ + δR m − p²/8 = 0 has one positive root m
// (Cardano, or the trigonometric form when it has three real roots); then
// x = [√(2m) + √(−2m − 2p/√(2m))]/2 is the larger positive root: the stable branch a ≥ a_c.
// One Newton step on the quartic polishes the last bits. O(1), no iteration to tolerance.
double Curve::contact_radius_from_approach_nm(double delta) const {
  if (work_ == 0.0) return delta > 0.0 ? std::sqrt(radius_ * delta) : 0.0;
  if (delta < delta_c_) throw std::domain_error("JKR: approach below the displacement-controlled pull-off δ_c");
  const CurveConstants k = constants();
  const double disc = kernels::resolvent_discriminant(k, delta);
  double m;
  if (disc >= 0.0) {
    const double v = kernels::resolvent_cube_argument(k, disc);
    if (kernels::cube_root_in_range(v)) {
      m = kernels::resolvent_root_cardano(k, delta, disc);
    } else {  // (zero, subnormal, huge: glibc's cbrt)
      const double P = delta / d1_, u = std::cbrt(v);
      m = u - P / (3.0 * u);
    }
  } else {  // P < 0: three real roots, the largest
    const double P = delta / d1_, Q = q_;
    const double r = std::sqrt(-P / 3.0);
    m = 2.0 * r * std::cos(std::acos(std::clamp(1.5 * Q / (P * r), -1.0, 1.0)) / 3.0);
  }
  return kernels::contact_radius_from_resolvent(k, m, delta);
}

double approach_from_contact_radius_nm(const AdhesivePair& p, double a) { return Curve(p).approach_from_contact_radius_nm(a); }
double force_from_contact_radius_nN(const AdhesivePair& p, double a) { return Curve(p).force_from_contact_radius_nN(a); }
double dapproach_dcontact_radius(const AdhesivePair& p, double a) { return Curve(p).dapproach_dcontact_radius(a); }
double dforce_dcontact_radius(const AdhesivePair& p, double a) { return Curve(p).dforce_dcontact_radius(a); }
double energy_from_contact_radius_aJ(const AdhesivePair& p, double a) { return Curve(p).energy_from_contact_radius_aJ(a); }

double contact_radius_from_force_nm(const AdhesivePair& p, double P) {
  require_valid(p);
  const double s = 3.0 * pi * p.work_of_adhesion * p.radius_nm;
  const double disc = 2.0 * s * P + s * s;  // 6πwRP + (3πwR)²
  if (disc < -1e-12 * s * s)
    throw std::domain_error("JKR: load below the load-controlled pull-off −1.5πwR");
  const double a3 = 3.0 * p.radius_nm / (4.0 * p.effective_modulus_GPa) * (P + s + std::sqrt(std::max(disc, 0.0)));
  return std::cbrt(a3);
}

double pull_off_contact_radius_displacement_control_nm(const AdhesivePair& p) {
  return std::cbrt(pi * p.work_of_adhesion * p.radius_nm * p.radius_nm / (8.0 * p.effective_modulus_GPa));
}

double contact_radius_from_approach_nm(const AdhesivePair& p, double delta) {
  return Curve(p).contact_radius_from_approach_nm(delta);
}
double force_from_approach_nN(const AdhesivePair& p, double delta) {
  const Curve c(p);
  return c.force_from_contact_radius_nN(c.contact_radius_from_approach_nm(delta));
}
double stiffness_from_approach_nN_per_nm(const AdhesivePair& p, double delta) {
  const Curve c(p);
  const double a = c.contact_radius_from_approach_nm(delta);
  return c.dforce_dcontact_radius(a) / c.dapproach_dcontact_radius(a);
}

double pull_off_force_load_control_nN(const AdhesivePair& p) {
  return -1.5 * pi * p.work_of_adhesion * p.radius_nm;
}
double pull_off_contact_radius_load_control_nm(const AdhesivePair& p) {
  return std::cbrt(9.0 * pi * p.work_of_adhesion * p.radius_nm * p.radius_nm / (8.0 * p.effective_modulus_GPa));
}
double pull_off_force_displacement_control_nN(const AdhesivePair& p) {
  return -5.0 / 6.0 * pi * p.work_of_adhesion * p.radius_nm;
}
double pull_off_approach_nm(const AdhesivePair& p) {
  const double E = p.effective_modulus_GPa, w = p.work_of_adhesion;
  return -0.75 * std::cbrt(pi * pi * w * w * p.radius_nm / (E * E));
}
double zero_load_contact_radius_nm(const AdhesivePair& p) {
  return std::cbrt(4.5 * pi * p.work_of_adhesion * p.radius_nm * p.radius_nm / p.effective_modulus_GPa);
}
double jump_in_contact_radius_nm(const AdhesivePair& p) {
  return std::cbrt(2.0 * pi * p.work_of_adhesion * p.radius_nm * p.radius_nm / p.effective_modulus_GPa);
}

}  // namespace madem::contact_theory::jkr
