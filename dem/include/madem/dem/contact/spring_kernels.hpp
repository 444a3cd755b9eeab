#pragma once
// Stateless cores of the tangential laws (sliding, rolling, twisting springs with their
// Coulomb-type limits), over plain doubles: one formula each, called by the per-contact laws
// (dem/src/contact/friction_laws.cpp) and usable as the body of a lane loop over contacts held
// as structures of arrays (bench/lane_ceiling.cpp measures such a loop; GCC vectorises these
// inline functions under `omp simd`). Branches are written as selects where a lane loop needs
// it; the per-contact code and every lane build run the same operations in the same order, so
// their results are the same bits. Fused multiply-adds are written out (`std::fma`: one
// rounding, the same bits with FMA hardware or glibc's exact routine on the x86-64 baseline) in
// the dot products, a ± s·b and Horner's rule; no other contraction (builds use
// -ffp-contract=off). Cross products and the lever-arm sum stay unfused so that their exact
// cancellations (a × a = 0, pure rolling without slip) survive. The functions are inlined into
// the lane kernels, where `fma` is one instruction (x86-64-v3, v4). A flag a lane loop carries
// is a double (1/0): GCC 12 does not vectorise a loop whose inlined result struct holds a bool.
// Every function here is always inlined (MADEM_KERNEL): GCC's `flatten` on the lane kernels
// inlines them anyway, clang 14's leaves the larger ones out of line, a scalar call per lane
// (3.3× slower pair loop).
#include <cmath>

#define MADEM_KERNEL [[gnu::always_inline]] inline

namespace madem::dem::kernels {

/// Three components (a contact's normal, a spring, a velocity) as plain values.
struct Lane3 {
  double x, y, z;
};
/// a·b = (a_x b_x + a_y b_y) + a_z b_z, each addition a fused multiply-add (one rounding)
MADEM_KERNEL double dot(Lane3 a, Lane3 b) { return std::fma(a.z, b.z, std::fma(a.y, b.y, a.x * b.x)); }
MADEM_KERNEL Lane3 scaled(Lane3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
MADEM_KERNEL Lane3 plus(Lane3 a, Lane3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
MADEM_KERNEL Lane3 minus(Lane3 a, Lane3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
/// a + s b, fused
MADEM_KERNEL Lane3 plus_scaled(Lane3 a, Lane3 b, double s) {
  return {std::fma(b.x, s, a.x), std::fma(b.y, s, a.y), std::fma(b.z, s, a.z)};
}
/// a − s b, fused
MADEM_KERNEL Lane3 minus_scaled(Lane3 a, Lane3 b, double s) {
  return {std::fma(-b.x, s, a.x), std::fma(-b.y, s, a.y), std::fma(-b.z, s, a.z)};
}
/// a × b, not fused: a fused difference of products keeps one product's rounding error, so
/// a × a would not vanish nor a × b be −(b × a) exactly
MADEM_KERNEL Lane3 cross(Lane3 a, Lane3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
/// c ? a : b, per component (a select of whole values is control flow to GCC's vectoriser).
MADEM_KERNEL Lane3 select(bool c, Lane3 a, Lane3 b) { return {c ? a.x : b.x, c ? a.y : b.y, c ? a.z : b.z}; }

/// A history vector rotated onto the plane normal to n, its length restored (Luding 2008,
/// Granular Matter 10:235, eq. 17): t = v − (v·n) n, scaled by √(|v|²/|t|²); an unloaded spring
/// (v = 0) or one along n stays zero.
MADEM_KERNEL Lane3 rotate_onto_plane(Lane3 v, Lane3 n) {
  const double len2 = dot(v, v);
  const Lane3 t = minus_scaled(v, n, dot(v, n));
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
  double slipping;      // capped this step (1/0)
};
MADEM_KERNEL SlidingStep sliding_spring_step(Lane3 history, double stored_before, Lane3 n, Lane3 ds,
                                             double k, double f_crit) {
  const Lane3 f_old = rotate_onto_plane(history, n);
  Lane3 f = minus_scaled(f_old, ds, k);
  double mag2 = dot(f, f);
  const bool slipping = mag2 > f_crit * f_crit;
  const double cap = slipping ? f_crit / std::sqrt(slipping ? mag2 : 1.0) : 1.0;  // mag2 > 0 when capped
  f = scaled(f, cap);  // (× 1 exactly when not capped)
  mag2 = slipping ? dot(f, f) : mag2;
  SlidingStep r;
  r.force = f;
  r.slipping = slipping ? 1.0 : 0.0;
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
MADEM_KERNEL RollingStep rolling_spring_step(Lane3 history, double stored_before, Lane3 n, Lane3 ds,
                                             double k, double k_prev, double f_crit) {
  const Lane3 xi_old = rotate_onto_plane(history, n);
  Lane3 xi = plus(xi_old, ds);
  Lane3 f = scaled(xi, -k);
  const double f2 = dot(f, f);
  const bool capped = f2 > f_crit * f_crit;
  const double cap = capped ? f_crit / std::sqrt(capped ? f2 : 1.0) : 1.0;
  f = scaled(f, cap);  // (× 1 exactly when not capped)
  xi = select(capped, Lane3{-f.x / k, -f.y / k, -f.z / k}, xi);
  RollingStep r;
  r.displacement = xi;
  r.force = f;
  const double work_in = 0.5 * dot(plus_scaled(scaled(xi_old, k_prev), xi, k), ds);  // −½(F_old + F_new)·ds
  r.stored = 0.5 * k * dot(xi, xi);
  r.dissipated = work_in - (r.stored - stored_before);
  return r;
}

/// One step of a twisting spring on the angle θ (k > 0): θ = θ_old + dθ, moment M = −k θ
/// capped at ±m_crit (θ reset to −M/k); stored ½kθ², dissipated −½(M_old + M)dθ − Δ stored, with
/// M_old the moment the integrator applied over the last step, −k_old θ_old = −2 stored_old/θ_old
/// (k = ½ 8G* a³ follows the contact radius between steps; as the rolling spring's k_prev).
struct TwistingStep {
  double angle, moment, stored, dissipated;
};
MADEM_KERNEL TwistingStep twisting_spring_step(double angle_before, double stored_before, double d_angle, double k,
                                               double m_crit) {
  TwistingStep r;
  double th = angle_before + d_angle;
  double m = -k * th;
  const bool capped = std::fabs(m) > m_crit;
  m = capped ? (m > 0.0 ? m_crit : -m_crit) : m;
  th = capped ? -m / k : th;
  const bool loaded = angle_before != 0.0;
  const double k_old_angle_old = loaded ? 2.0 * stored_before / (loaded ? angle_before : 1.0) : 0.0;  // −M_old
  const double work_in = 0.5 * (k_old_angle_old - m) * d_angle;
  r.angle = th;
  r.moment = m;
  r.stored = 0.5 * k * th * th;
  r.dissipated = work_in - (r.stored - stored_before);
  return r;
}

}  // namespace madem::dem::kernels

// ------------------------------------------------------------- the laws' whole step per contact
// What each tangential law does with its spring step: dashpots in parallel, the force and
// torques on the two bodies, released springs where the law's stiffness vanished. One source
// for the per-contact laws (friction_laws.cpp) and the pair loop's lane kernel (pair_lanes.cpp);
// every operation in the order the laws did it before (same bits). `load`: the contact's force
// on i and torques on i and j, accumulated law after law (passed and returned by value, as
// every argument here: a local whose address is taken inside an `omp simd` loop becomes an
// array in memory, and the loop is not vectorised).
namespace madem::dem::kernels {

struct ContactLoad {
  Lane3 force_on_i, torque_on_i, torque_on_j;
};

/// Mindlin sliding (k = 8 G* a, limit μs F_n0) with a tangential dashpot η_t = ratio × η_n.
struct MindlinStep {
  SlidingStep spring;
  double sliding_force;  // |elastic + viscous tangential force|
  double damping;        // η_t |v_slip|² dt (0 without a dashpot)
  ContactLoad load;      // the load it was given, with this law's part added
};
// (always inlined: left out of line, GCC 12 calls it from the lane kernels, its std::fma calls
// then libm's, and the contact kernels are not vectorised)
MADEM_KERNEL MindlinStep mindlin_step(Lane3 history, double stored_before, Lane3 n, Lane3 slip,
                                      double dt, double lever_i, double lever_j, double shear_modulus, double a,
                                      double mu_s, double fn0, double eta_t, ContactLoad load) {
  const double k = 8.0 * shear_modulus * a;
  MindlinStep r;
  r.spring = sliding_spring_step(history, stored_before, n, scaled(slip, dt), k, mu_s * fn0);
  const bool damped = eta_t != 0.0;
  const Lane3 f = r.spring.force;
  const Lane3 force = select(damped, minus_scaled(f, slip, eta_t), f);  // elastic + viscous
  r.damping = damped ? eta_t * dot(slip, slip) * dt : 0.0;
  r.sliding_force = damped ? std::sqrt(dot(force, force)) : r.spring.elastic;
  load.force_on_i = plus(load.force_on_i, force);
  // torque about each centre: the contact point lies at −ℓ_i n from i and +ℓ_j n from j
  const Lane3 n_cross_f = cross(n, force);
  load.torque_on_i = minus_scaled(load.torque_on_i, n_cross_f, lever_i);
  load.torque_on_j = minus_scaled(load.torque_on_j, n_cross_f, lever_j);
  r.load = load;
  return r;
}

/// A rolling spring of stiffness k (≤ 0: the spring is released — its stored energy is
/// dissipated) with a dashpot γ; the torque R* n × F on i, its opposite on j.
struct RollingLawStep {
  Lane3 displacement;
  double stored, dissipated, damping;
  ContactLoad load;
};
MADEM_KERNEL RollingLawStep rolling_law_step(Lane3 history, double stored_before, Lane3 n,
                                             Lane3 rolling_velocity, double dt, double radius, double k,
                                             double k_prev, double f_crit, double gamma, ContactLoad load) {
  const bool acts = k > 0.0;
  const RollingStep s = rolling_spring_step(history, stored_before, n, scaled(rolling_velocity, dt), k, k_prev, f_crit);
  const bool damped = gamma != 0.0;
  const Lane3 f = select(damped, minus_scaled(s.force, rolling_velocity, gamma), s.force);  // spring + dashpot
  const Lane3 torque = scaled(cross(n, f), radius);
  load.torque_on_i = select(acts, plus(load.torque_on_i, torque), load.torque_on_i);
  load.torque_on_j = select(acts, minus(load.torque_on_j, torque), load.torque_on_j);
  RollingLawStep r;
  r.displacement = select(acts, s.displacement, Lane3{0.0, 0.0, 0.0});
  r.stored = acts ? s.stored : 0.0;
  r.dissipated = acts ? s.dissipated : stored_before;
  r.damping = acts && damped ? gamma * dot(rolling_velocity, rolling_velocity) * dt : 0.0;
  r.load = load;
  return r;
}

/// Marshall twisting (k = ½ 8G* a³, limit μt F_n0, μt = (2/3) a μs unless given ≥ 0) with a
/// dashpot η_tw = ½ ratio η_n a²; the moment M n on i, its opposite on j.
struct TwistingLawStep {
  double angle, stored, dissipated, damping;
  ContactLoad load;
};
MADEM_KERNEL TwistingLawStep twisting_law_step(double angle_before, double stored_before, Lane3 n, double twist_rate,
                                               double dt, double shear_modulus, double a, double mu_s,
                                               double mu_t_given, double fn0, double damping_ratio, double eta_n,
                                               ContactLoad load) {
  const double k = 0.5 * 8.0 * shear_modulus * a * a * a;
  const bool acts = k > 0.0;
  const double mu_t = mu_t_given >= 0.0 ? mu_t_given : 2.0 / 3.0 * a * mu_s;
  const TwistingStep s = twisting_spring_step(angle_before, stored_before, twist_rate * dt, k, mu_t * fn0);
  const double eta_tw = 0.5 * damping_ratio * eta_n * a * a;
  const bool damped = eta_tw != 0.0;
  const double m = damped ? s.moment - eta_tw * twist_rate : s.moment;  // spring + dashpot
  const Lane3 torque = scaled(n, m);
  load.torque_on_i = select(acts, plus(load.torque_on_i, torque), load.torque_on_i);
  load.torque_on_j = select(acts, minus(load.torque_on_j, torque), load.torque_on_j);
  TwistingLawStep r;
  r.angle = acts ? s.angle : 0.0;
  r.stored = acts ? s.stored : 0.0;
  r.dissipated = acts ? s.dissipated : stored_before;
  r.damping = acts && damped ? eta_tw * twist_rate * twist_rate * dt : 0.0;
  r.load = load;
  return r;
}

}  // namespace madem::dem::kernels

namespace madem::dem::kernels {

/// The kinematics of a contact (LAMMPS GRANULAR conventions; geometry.hpp): body j is a plane
/// (`plane`) or rigid (`rigid_j`: infinite mass, lever R_i) or a particle. `lammps_slip`: the
/// slip velocity with the full radii rather than the lever arms ℓ = R − δ/2.
struct Kinematics {
  double effective_mass, normal_velocity, lever_i, lever_j, twist_rate;
  Lane3 slip_velocity, rolling_velocity;
};
MADEM_KERNEL Kinematics contact_kinematics(Lane3 n, double approach, double radius, Lane3 v_i, Lane3 v_j,
                                           Lane3 w_i, Lane3 w_j, double radius_i, double radius_j,
                                           double mass_i, double mass_j, bool plane, bool rigid_j, bool lammps_slip) {
  Kinematics k;
  k.effective_mass = rigid_j ? mass_i : mass_i * mass_j / (mass_i + mass_j);
  const Lane3 v_rel = minus(v_i, v_j);
  k.normal_velocity = dot(v_rel, n);
  const Lane3 v_t = minus_scaled(v_rel, n, k.normal_velocity);
  k.lever_i = plane || rigid_j ? radius_i : radius_i - 0.5 * approach;
  k.lever_j = plane ? 0.0 : radius_j - 0.5 * approach;
  const double arm_i = lammps_slip ? radius_i : k.lever_i;
  const double arm_j = plane ? 0.0 : (lammps_slip ? radius_j : k.lever_j);
  k.slip_velocity = minus(v_t, cross(plus(scaled(w_i, arm_i), scaled(w_j, arm_j)), n));  // (not fused: pure rolling, ℓ_i ω_i = −ℓ_j ω_j, has no slip exactly)
  const Lane3 rel_rot = minus(w_i, w_j);
  k.rolling_velocity = scaled(cross(rel_rot, n), radius);
  k.twist_rate = dot(rel_rot, n);
  return k;
}

/// Marshall's adhesive rolling stiffness k_R = 4 F_C (a/a0)^{3/2} (0 without a zero-load radius).
MADEM_KERNEL double marshall_rolling_stiffness(double pull_off_force, double a, double a0) {
  return a0 > 0.0 ? 4.0 * pull_off_force * std::pow(a / a0, 1.5) : 0.0;
}
/// Marshall rolling as a rolling spring on ξ (MarshallRolling): k = k_R/R*, limit k_R ξ_crit/R*,
/// and the stiffness of the last step from what it stored, ½ k_prev |ξ_old|² (k_R/R* for an
/// unloaded spring).
struct RollingSpring {
  double k, k_prev, f_crit;
};
MADEM_KERNEL RollingSpring marshall_rolling_spring(double k_R, double radius, Lane3 xi_old, double stored_before,
                                                   double critical_displacement) {
  const double xi2 = dot(xi_old, xi_old);
  return {k_R / radius, xi2 > 0.0 ? 2.0 * stored_before / xi2 : k_R / radius, k_R * critical_displacement / radius};
}

}  // namespace madem::dem::kernels

namespace madem::dem::kernels {

/// The records a contact keeps of its state, with hysteresis bands (ContactModel::complete):
/// the f_n sign flips only once the force has passed ±5 % of F_po (an adhesive contact at rest
/// sits at zero load, where the bare sign flips every few steps: 8.8 M of the 9.8 M events of a
/// 5-cycle indent of the default packing were that chatter); a contact is slipping from the
/// step its sliding spring reaches the limit until the spring has unloaded below 95 % of it (at
/// the limit small vibrations alternate capped and uncapped steps: 39 k of the main job's 105.7 k
/// stick/slip events were such wobbles).
constexpr double sign_switch_band = 0.05, slip_band = 0.05;
/// (Flags as bool, or as 1/0 doubles in lanes: GCC 12 vectorises no select yielding a bool.)
template <class Flag>
MADEM_KERNEL Flag compressive_record(double normal_force, double pull_off_force, Flag was_compressive) {
  const double band = sign_switch_band * pull_off_force;
  return normal_force > band ? Flag(1) : (normal_force < -band ? Flag(0) : was_compressive);
}
template <class Flag>
MADEM_KERNEL Flag slipping_record(bool capped, Flag was_slipping, double load_ratio) {
  return capped || (was_slipping != Flag(0) && load_ratio > 1.0 - slip_band) ? Flag(1) : Flag(0);
}

}  // namespace madem::dem::kernels

namespace madem::dem::kernels {

/// Viscoelastic normal damping (LAMMPS "viscoelastic"), in contact: η_n = η0 m* a,
/// F_d = −η_n v_n, dissipating η_n v_n² dt; all zero for η0 = 0.
struct NormalDamping {
  double eta, force, dissipated;
};
MADEM_KERNEL NormalDamping normal_damping(double coefficient, double effective_mass, double a, double normal_velocity,
                                          double dt) {
  const bool on = coefficient != 0.0;
  NormalDamping d;
  d.eta = on ? coefficient * effective_mass * a : 0.0;
  d.force = on ? -d.eta * normal_velocity : 0.0;
  d.dissipated = on ? d.eta * normal_velocity * normal_velocity * dt : 0.0;
  return d;
}

/// The scale of the friction limits: F_n0 = |F_ne + 2F_po| for cohesive laws (Thornton 1991;
/// Marshall 2009 eq. 43), |F_n| otherwise.
MADEM_KERNEL double friction_scale(bool cohesive, double elastic_force, double pull_off_force, double normal_force) {
  return cohesive ? std::fabs(elastic_force + 2.0 * pull_off_force) : std::fabs(normal_force);
}

}  // namespace madem::dem::kernels
