#include "madem/contact_theory/jkr.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>


namespace madem::contact_theory::jkr {
namespace {
using units::pi;
// δ = d1 a² − d2 √a,  P = c1 a³ − c2 a^{3/2}
struct Coefficients {
  double c1, c2, d1, d2;
  explicit Coefficients(const AdhesivePair& p)
      : c1(4.0 * p.effective_modulus_GPa / (3.0 * p.radius_nm)),
        c2(std::sqrt(8.0 * pi * p.work_of_adhesion * p.effective_modulus_GPa)),
        d1(1.0 / p.radius_nm),
        d2(std::sqrt(2.0 * pi * p.work_of_adhesion / p.effective_modulus_GPa)) {}
};
void require_valid(const AdhesivePair& p) {
  if (!(p.radius_nm > 0.0 && p.effective_modulus_GPa > 0.0 && p.work_of_adhesion >= 0.0))
    throw std::invalid_argument("JKR: need R* > 0, E* > 0, w >= 0");
}
}  // namespace

double approach_from_contact_radius_nm(const AdhesivePair& p, double a) {
  const Coefficients k(p);
  return k.d1 * a * a - k.d2 * std::sqrt(a);
}
double force_from_contact_radius_nN(const AdhesivePair& p, double a) {
  const Coefficients k(p);
  return k.c1 * a * a * a - k.c2 * a * std::sqrt(a);
}
double dapproach_dcontact_radius(const AdhesivePair& p, double a) {
  const Coefficients k(p);
  return 2.0 * k.d1 * a - 0.5 * k.d2 / std::sqrt(a);
}
double dforce_dcontact_radius(const AdhesivePair& p, double a) {
  const Coefficients k(p);
  return 3.0 * k.c1 * a * a - 1.5 * k.c2 * std::sqrt(a);
}
double energy_from_contact_radius_aJ(const AdhesivePair& p, double a) {
  // ∫₀^a P (dδ/da) da = (2/5)c1d1 a⁵ − (2/7)(c1d2/2 + 2c2d1) a^{7/2} + (c2d2/4) a²
  const Coefficients k(p);
  const double a2 = a * a;
  return 0.4 * k.c1 * k.d1 * a2 * a2 * a - (2.0 / 7.0) * (0.5 * k.c1 * k.d2 + 2.0 * k.c2 * k.d1) * a2 * a * std::sqrt(a) +
         0.25 * k.c2 * k.d2 * a2;
}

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

// Closed form (Ferrari): with x = √a, δ = d1 x⁴ − d2 x is the quartic x⁴ + p x + q = 0,
// p = −d2/d1 < 0, q = −δ/d1. Its resolvent m³ + δR m − p²/8 = 0 has one positive root m
// (Cardano, or the trigonometric form when it has three real roots); then
// x = [√(2m) + √(−2m − 2p/√(2m))]/2 is the larger positive root: the stable branch a ≥ a_c.
// One Newton step on the quartic polishes the last bits. O(1), no iteration to tolerance.
double contact_radius_from_approach_nm(const AdhesivePair& p, double delta) {
  require_valid(p);
  if (p.work_of_adhesion == 0.0) return delta > 0.0 ? std::sqrt(p.radius_nm * delta) : 0.0;
  const Coefficients k(p);
  const double a_c = pull_off_contact_radius_displacement_control_nm(p);
  const double delta_c = k.d1 * a_c * a_c - k.d2 * std::sqrt(a_c);
  if (delta < delta_c) throw std::domain_error("JKR: approach below the displacement-controlled pull-off δ_c");
  const double pq = -k.d2 / k.d1;            // p of the quartic
  const double P = delta / k.d1, Q = -0.125 * pq * pq;
  const double disc = 0.25 * Q * Q + P * P * P / 27.0;
  double m;
  if (disc >= 0.0) {
    const double u = std::cbrt(-0.5 * Q + std::sqrt(disc));
    m = u - P / (3.0 * u);
  } else {  // P < 0: three real roots, the largest
    const double r = std::sqrt(-P / 3.0);
    m = 2.0 * r * std::cos(std::acos(std::clamp(1.5 * Q / (P * r), -1.0, 1.0)) / 3.0);
  }
  const double s2m = std::sqrt(2.0 * m);
  double x = 0.5 * (s2m + std::sqrt(std::max(0.0, -2.0 * m - 2.0 * pq / s2m)));
  const double x_c = std::sqrt(a_c);
  x = std::max(x, x_c);
  const double f = k.d1 * x * x * x * x - k.d2 * x - delta, df = 4.0 * k.d1 * x * x * x - k.d2;
  if (df > 0.0) x = std::max(x_c, x - f / df);
  return x * x;
}
double force_from_approach_nN(const AdhesivePair& p, double delta) {
  return force_from_contact_radius_nN(p, contact_radius_from_approach_nm(p, delta));
}
double stiffness_from_approach_nN_per_nm(const AdhesivePair& p, double delta) {
  const double a = contact_radius_from_approach_nm(p, delta);
  return dforce_dcontact_radius(p, a) / dapproach_dcontact_radius(p, a);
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
