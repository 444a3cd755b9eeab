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
#include <cstdint>
#include <cstring>

#include "madem/contact_theory/elastic_pair.hpp"

namespace madem::contact_theory::jkr {

/// A curve's constants as plain values (what a lane loop over contacts reads; Curve::constants).
struct CurveConstants {
  double c1, c2, d1, d2, e5, e7, e2, x_c, pq, q;
};

/// The curve's arithmetic over plain doubles, with selects where it branches: Curve calls these,
/// and so can a vectorised loop (the same operations: the same bits).
namespace kernels {
/// ⌊x / 3⌋ for x < 2⁶³, exactly, from 32-bit halves (widening 32 × 32 → 64-bit products only:
/// GCC vectorises it, which it does not for a 64-bit division).
inline std::uint64_t divide_by_3(std::uint64_t x) {
  const std::uint64_t hi = x >> 32, lo = x & 0xFFFFFFFFull;
  const std::uint64_t q_hi = (hi * 0xAAAAAAABull) >> 33, r_hi = hi - 3 * q_hi;  // exact for < 2³²
  const std::uint64_t q_lo = (lo * 0xAAAAAAABull) >> 33, r_lo = lo - 3 * q_lo;
  // (r_hi·2³² + lo)/3 = r_hi·(2³² − 1)/3 + (r_hi + lo)/3; the carry is whether r_lo + r_hi (0..4) ≥ 3
  return (q_hi << 32) + r_hi * 1431655765ull + q_lo + ((r_lo + r_hi + 1) >> 2);
}
/// Whether cube_root_halley serves v (else std::cbrt: zero, subnormal, huge, infinite, NaN).
inline bool cube_root_in_range(double v) {
  const double m = std::fabs(v);
  return (m >= 1e-300) & (m <= 1e300);  // (&: no branch in a lane loop)
}
/// Cube root for 1e-300 ≤ |v| ≤ 1e300: an exponent-third first guess (bits / 3 + a bias, the
/// 64-bit form of fdlibm's B1 = 0x2A9F7893 after Kahan; ≈ 3 % error) and two Halley steps
/// y ← y(y³ + 2v)/(2y³ + v), cubic convergence: relative error ≤ 7e-15 (the Newton step on the
/// quartic then polishes anyway). glibc's cbrt (frexp, scalbn and a division chain) was 15 % of
/// a JKR-mode DEM step.
inline double cube_root_halley(double v) {
  const double m = std::fabs(v);
  std::uint64_t bits;
  std::memcpy(&bits, &m, sizeof bits);
  bits = divide_by_3(bits) + 0x2A9F7893782DA1CEull;
  double y;
  std::memcpy(&y, &bits, sizeof y);
  const double y3 = y * y * y;  // (the two steps written out: an inner loop is control flow to the vectoriser)
  y *= (y3 + 2.0 * m) / (2.0 * y3 + m);
  const double z3 = y * y * y;
  y *= (z3 + 2.0 * m) / (2.0 * z3 + m);
  return std::copysign(y, v);
}
/// The resolvent's discriminant at δ: ≥ 0 is Cardano's case (one real root).
inline double resolvent_discriminant(const CurveConstants& k, double delta) {
  const double P = delta / k.d1, Q = k.q;
  return 0.25 * Q * Q + P * P * P / 27.0;
}
/// Cardano's root of the resolvent from its discriminant (disc ≥ 0, cube root in range).
inline double resolvent_root_cardano(const CurveConstants& k, double delta, double disc) {
  const double P = delta / k.d1, Q = k.q;
  const double u = cube_root_halley(-0.5 * Q + std::sqrt(disc));
  return u - P / (3.0 * u);
}
/// The cube root Cardano's case takes (for cube_root_in_range).
inline double resolvent_cube_argument(const CurveConstants& k, double disc) { return -0.5 * k.q + std::sqrt(disc); }
/// a from the resolvent's root m: x = [√(2m) + √(−2m − 2p/√(2m))]/2, at least x_c, one Newton
/// step on the quartic; a = x².
inline double contact_radius_from_resolvent(const CurveConstants& k, double m, double delta) {
  const double s2m = std::sqrt(2.0 * m);
  const double under = -2.0 * m - 2.0 * k.pq / s2m;
  double x = 0.5 * (s2m + std::sqrt(0.0 < under ? under : 0.0));  // std::max(0.0, under)
  x = x < k.x_c ? k.x_c : x;                                        // std::max(x, x_c)
  const double f = k.d1 * x * x * x * x - k.d2 * x - delta, df = 4.0 * k.d1 * x * x * x - k.d2;
  const double newton = x - f / df;
  x = df > 0.0 ? (k.x_c < newton ? newton : k.x_c) : x;  // std::max(x_c, newton) where df > 0
  return x * x;
}
inline double force(const CurveConstants& k, double a) { return k.c1 * a * a * a - k.c2 * a * std::sqrt(a); }
inline double dapproach_da(const CurveConstants& k, double a) { return 2.0 * k.d1 * a - 0.5 * k.d2 / std::sqrt(a); }
inline double dforce_da(const CurveConstants& k, double a) { return 3.0 * k.c1 * a * a - 1.5 * k.c2 * std::sqrt(a); }
inline double energy(const CurveConstants& k, double a) {
  const double a2 = a * a;
  return k.e5 * a2 * a2 * a - k.e7 * a2 * a * std::sqrt(a) + k.e2 * a2;
}
}  // namespace kernels

/// The JKR relations of one pair (R*, E*, w) with their constants computed once: what a DEM
/// contact evaluates every step. The free functions below build one per call (same numbers).
class Curve {
 public:
  Curve() = default;
  explicit Curve(const AdhesivePair& p);
  double approach_from_contact_radius_nm(double a) const { return d1_ * a * a - d2_ * std::sqrt(a); }
  double force_from_contact_radius_nN(double a) const { return kernels::force(constants(), a); }
  double dapproach_dcontact_radius(double a) const { return kernels::dapproach_da(constants(), a); }
  double dforce_dcontact_radius(double a) const { return kernels::dforce_da(constants(), a); }
  /// ∫₀^a P (dδ/da) da = (2/5)c1d1 a⁵ − (2/7)(c1d2/2 + 2c2d1) a^{7/2} + (c2d2/4) a²
  double energy_from_contact_radius_aJ(double a) const { return kernels::energy(constants(), a); }
  CurveConstants constants() const { return {c1_, c2_, d1_, d2_, e5_, e7_, e2_, x_c_, pq_, q_}; }
  bool adhesive() const { return work_ != 0.0; }
  double pull_off_approach_nm() const { return delta_c_; }  // δ_c: the stable branch's end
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
