#pragma once
// Stateless cores of the tangential laws (sliding, rolling, twisting springs with their
// Coulomb-type limits), over plain doubles: one formula each, called by the per-contact laws
// (dem/src/contact/friction_laws.cpp) and usable as the body of a lane loop over contacts held
// as structures of arrays (bench/lane_ceiling.cpp measures such a loop; GCC vectorises these
// inline functions under `omp simd`). Branches are written as selects where a lane loop needs
// it; every operation is the one the laws did before, in the same order, so results are bit for
// bit those of the per-contact code (no FMA contraction: the x86-64 baseline has none, and lane
// builds must be compiled with -ffp-contract=off).
#include <cmath>

namespace madem::dem::kernels {

/// Three components (a contact's normal, a spring, a velocity) as plain values.
struct Lane3 {
  double x, y, z;
};
inline double dot(const Lane3& a, const Lane3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Lane3 scaled(const Lane3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline Lane3 plus(const Lane3& a, const Lane3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Lane3 minus(const Lane3& a, const Lane3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
/// a × b
inline Lane3 cross(const Lane3& a, const Lane3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// A history vector rotated onto the plane normal to n, its length restored (Luding 2008,
/// Granular Matter 10:235, eq. 17): t = v − (v·n) n, scaled by √(|v|²/|t|²); an unloaded spring
/// (v = 0) or one along n stays zero.
inline Lane3 rotate_onto_plane(const Lane3& v, const Lane3& n) {
  const double len2 = dot(v, v);
  const Lane3 t = minus(v, scaled(n, dot(v, n)));
  const double lt2 = dot(t, t);
  const bool keep = len2 != 0.0 && lt2 > 0.0;
  const double s = std::sqrt(len2 / (keep ? lt2 : 1.0));
  return {keep ? t.x * s : 0.0, keep ? t.y * s : 0.0, keep ? t.z * s : 0.0};
}

/// One step of an incremental tangential spring force (Mindlin, LAMMPS "mindlin/force"):
/// F = rot(F_old) − k ds, capped at f_crit (the spring reset to the capped force, Luding 2008
/// eqs. 20–21). Stored ½|F|²/k; dissipated = work put in by the motion ds with the forces at
/// both ends of the step, −½(F_old + F)·ds, minus the change of stored energy.
struct SlidingStep {
  Lane3 force;          // elastic spring force after the step (the new history)
  double stored;        // ½|F|²/k (0 if k = 0)
  double dissipated;    // work in − Δ stored
  double elastic;       // |F|
  double load_ratio;    // |F| / f_crit (1 while slipping; 0 without a limit)
  bool slipping;        // capped this step
};
inline SlidingStep sliding_spring_step(const Lane3& history, double stored_before, const Lane3& n, const Lane3& ds,
                                       double k, double f_crit) {
  const Lane3 f_old = rotate_onto_plane(history, n);
  Lane3 f = minus(f_old, scaled(ds, k));
  double mag2 = dot(f, f);
  const bool slipping = mag2 > f_crit * f_crit;
  const double cap = slipping ? f_crit / std::sqrt(slipping ? mag2 : 1.0) : 1.0;  // mag2 > 0 when capped
  if (slipping) f = scaled(f, cap);
  mag2 = slipping ? dot(f, f) : mag2;
  SlidingStep r;
  r.force = f;
  r.slipping = slipping;
  r.elastic = std::sqrt(mag2);
  r.load_ratio = f_crit > 0.0 ? r.elastic / (f_crit > 0.0 ? f_crit : 1.0) : (slipping ? 1.0 : 0.0);
  const double work_in = -0.5 * dot(plus(f_old, f), ds);
  r.stored = k > 0.0 ? 0.5 * mag2 / (k > 0.0 ? k : 1.0) : 0.0;
  r.dissipated = work_in - (r.stored - stored_before);
  return r;
}

/// One step of a rolling spring on the displacement ξ (k > 0): ξ = rot(ξ_old) + ds, force
/// F = −k ξ capped at f_crit (ξ reset to −F/k). The work over the step is the trapezoid of the
/// forces the integrator applied, the previous one −k_prev ξ_old (a stiffness that follows the
/// contact changes between steps); stored ½k|ξ|².
struct RollingStep {
  Lane3 displacement;  // ξ after the step (the new history)
  Lane3 force;         // elastic rolling force −k ξ (capped)
  double stored, dissipated;
};
inline RollingStep rolling_spring_step(const Lane3& history, double stored_before, const Lane3& n, const Lane3& ds,
                                       double k, double k_prev, double f_crit) {
  const Lane3 xi_old = rotate_onto_plane(history, n);
  Lane3 xi = plus(xi_old, ds);
  Lane3 f = scaled(xi, -k);
  const double f2 = dot(f, f);
  const bool capped = f2 > f_crit * f_crit;
  const double cap = capped ? f_crit / std::sqrt(capped ? f2 : 1.0) : 1.0;
  if (capped) {
    f = scaled(f, cap);
    xi = {-f.x / k, -f.y / k, -f.z / k};
  }
  RollingStep r;
  r.displacement = xi;
  r.force = f;
  const double work_in = 0.5 * dot(plus(scaled(xi_old, k_prev), scaled(xi, k)), ds);  // −½(F_old + F_new)·ds
  r.stored = 0.5 * k * dot(xi, xi);
  r.dissipated = work_in - (r.stored - stored_before);
  return r;
}

/// One step of a twisting spring on the angle θ (k > 0): θ = θ_old + dθ, moment M = −k θ
/// capped at ±m_crit (θ reset to −M/k); stored ½kθ², dissipated −½(M_old + M)dθ − Δ stored.
struct TwistingStep {
  double angle, moment, stored, dissipated;
};
inline TwistingStep twisting_spring_step(double angle_before, double stored_before, double d_angle, double k,
                                         double m_crit) {
  TwistingStep r;
  double th = angle_before + d_angle;
  double m = -k * th;
  const bool capped = std::fabs(m) > m_crit;
  m = capped ? (m > 0.0 ? m_crit : -m_crit) : m;
  th = capped ? -m / k : th;
  const double work_in = 0.5 * k * (angle_before + th) * d_angle;
  r.angle = th;
  r.moment = m;
  r.stored = 0.5 * k * th * th;
  r.dissipated = work_in - (r.stored - stored_before);
  return r;
}

}  // namespace madem::dem::kernels
