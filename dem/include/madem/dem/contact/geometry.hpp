#pragma once
// Kinematics of one contact, computed once and handed to every sub-model (LAMMPS GRANULAR
// granular_model.cpp conventions): n points from body j to body i, δ = Ri + Rj − d,
// slip velocity at the contact point v_t,rel = v_t − (Ri ωi + Rj ωj) × n, twist rate
// Ω = (ωi − ωj)·n, rolling velocity v_roll = R* (ωi − ωj) × n (Wang et al. 2015 eq. 31).
#include <cmath>
#include <limits>

#include "madem/contact_theory/elastic_pair.hpp"  // effective_radius_nm
#include "madem/dem/contact/spring_kernels.hpp"
#include "madem/dem/types.hpp"

namespace madem::dem {

/// A Vec3 as the kernels' plain triple, and back.
inline kernels::Lane3 to_lane(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
inline Vec3 to_vec3(const kernels::Lane3& v) { return {v.x, v.y, v.z}; }

struct ContactGeometry {
  Vec3 normal = Vec3::UnitZ();   // unit, from j to i
  double approach_nm = 0.0;      // δ (> 0 overlap)
  double radius_nm = 0.0;        // R*
  double effective_mass_fg = 0.0;
  double normal_velocity = 0.0;  // (vi − vj)·n, < 0 approaching
  Vec3 slip_velocity = Vec3::Zero();
  Vec3 rolling_velocity = Vec3::Zero();
  double twist_rate = 0.0;       // rad/ns
  double lever_i_nm = 0.0, lever_j_nm = 0.0;  // centre → contact point (torque arms)
};

/// The motion and size of the two bodies (body j may be a wall: radius_j = ∞ for a plane or
/// a rigid sphere's radius, mass_j = ∞). `lammps_slip`: slip velocity with the full radii,
/// v_t − (Ri ωi + Rj ωj) × n, as LAMMPS does, while torques use the lever arms ℓ = R − δ/2 —
/// not work-consistent (the tangential force's power on the particles is
/// F_t·[v_t − (ℓi ωi + ℓj ωj) × n]). Default: the lever arms in both, so the friction springs'
/// energy bookkeeping matches the work done on the particles.
/// The velocities are held by value: a wall's own motion is built where its bodies are made
/// (Engine::plane_bodies), and references to it outlived it (found by clang's
/// -Wreturn-stack-address, 2026-12-25).
struct ContactBodies {
  Vec3 v_i, v_j, w_i, w_j;
  double radius_i, radius_j, mass_i, mass_j;
  bool lammps_slip = false;
};

/// The normal part of the geometry — n, δ, R* — all a normal law needs. `radius_nm`: R* if
/// known (a pair's never changes: the engine keeps it in the contact's law cache), else 0.
inline ContactGeometry contact_normal_geometry(const Vec3& d_ij, double radius_i, double radius_j,
                                               double radius_nm = 0.0) {
  ContactGeometry g;
  const double dist = d_ij.norm();
  g.normal = d_ij * (1.0 / dist);
  const bool plane = radius_j == std::numeric_limits<double>::infinity();
  g.approach_nm = plane ? radius_i - dist : radius_i + radius_j - dist;
  g.radius_nm = radius_nm != 0.0 ? radius_nm : contact_theory::effective_radius_nm(radius_i, radius_j);
  return g;
}

/// Adds what damping and the tangential laws need (m*, v_n, slip and rolling velocities, twist
/// rate, lever arms) to a normal geometry: computed only for contacts.
inline void add_contact_kinematics(ContactGeometry& g, const ContactBodies& b) {
  const bool plane = b.radius_j == std::numeric_limits<double>::infinity();
  const kernels::Kinematics k = kernels::contact_kinematics(
      to_lane(g.normal), g.approach_nm, g.radius_nm, to_lane(b.v_i), to_lane(b.v_j), to_lane(b.w_i), to_lane(b.w_j),
      b.radius_i, b.radius_j, b.mass_i, b.mass_j, plane, std::isinf(b.mass_j), b.lammps_slip);
  g.effective_mass_fg = k.effective_mass;
  g.normal_velocity = k.normal_velocity;
  g.lever_i_nm = k.lever_i;  // lever arms (LAMMPS): R − δ/2 for pairs, R for walls
  g.lever_j_nm = k.lever_j;
  g.slip_velocity = to_vec3(k.slip_velocity);
  g.rolling_velocity = to_vec3(k.rolling_velocity);
  g.twist_rate = k.twist_rate;
}

/// The complete geometry of a contact (normal part and kinematics); see ContactBodies.
inline ContactGeometry make_contact_geometry(const Vec3& d_ij, const Vec3& v_i, const Vec3& v_j, const Vec3& w_i,
                                             const Vec3& w_j, double radius_i, double radius_j, double mass_i,
                                             double mass_j, bool lammps_slip = false) {
  ContactGeometry g = contact_normal_geometry(d_ij, radius_i, radius_j);
  add_contact_kinematics(g, ContactBodies{v_i, v_j, w_i, w_j, radius_i, radius_j, mass_i, mass_j, lammps_slip});
  return g;
}

/// Per-contact history (lives across steps and neighbour rebuilds, keyed by particle ids).
struct ContactHistory {
  bool bonded = false;          // normal-law contact state (adhesive hysteresis)
  bool slipping = false;        // recorded stick/slip state: set when the sliding spring reaches its
                                // Coulomb limit, cleared once it has unloaded below 95 % of it
  bool compressive = false;     // sign of the normal force last step
  Vec3 sliding_force = Vec3::Zero();     // elastic tangential force (Mindlin, incremental)
  Vec3 rolling_displacement = Vec3::Zero();
  double twist_angle = 0.0;
  double stored_sliding = 0.0, stored_rolling = 0.0, stored_twisting = 0.0;  // aJ
  // last evaluation of the elastic normal force (work across bond events)
  bool has_previous = false;
  double previous_approach_nm = 0.0, previous_normal_force_nN = 0.0, previous_normal_energy_aJ = 0.0;
  /// Every number finite (readers of packings and checkpoints check this).
  bool all_finite() const {
    return sliding_force.allFinite() && rolling_displacement.allFinite() && std::isfinite(twist_angle) &&
           std::isfinite(stored_sliding) && std::isfinite(stored_rolling) && std::isfinite(stored_twisting) &&
           std::isfinite(previous_approach_nm) && std::isfinite(previous_normal_force_nN) &&
           std::isfinite(previous_normal_energy_aJ);
  }
  /// Anything a law must still see (a bond or loaded springs), even beyond the range.
  bool has_state() const {
    return bonded || stored_sliding != 0.0 || stored_rolling != 0.0 || stored_twisting != 0.0;
  }
};

}  // namespace madem::dem
