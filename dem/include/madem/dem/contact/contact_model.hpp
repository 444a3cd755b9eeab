#pragma once
// One contact model per material pair (particle–particle, particle–substrate,
// particle–indenter), assembled from sub-models as in LAMMPS GRANULAR: a normal law, optional
// viscoelastic normal damping, and sliding, rolling and twisting laws.
#include <memory>
#include <optional>
#include <string>

#include "madem/dem/contact/friction_laws.hpp"
#include "madem/dem/contact/geometry.hpp"
#include "madem/dem/contact/normal_law.hpp"
#include "madem/dem/contact/pair_lanes.hpp"

namespace madem::dem {

struct ContactModelSpec {
  NormalLawSpec normal;
  std::string sliding = "mindlin", rolling = "sds", twisting = "marshall";
  FrictionParams friction;
  /// Viscoelastic normal damping (LAMMPS "viscoelastic"): F_d = −η0 m* a v_n, η0 in
  /// 1/(ns·nm). Default 0: undamped contacts (relaxation uses global damping instead).
  double normal_damping_coefficient = 0.0;
  /// Lever arms of a particle pair's slip velocity (ContactBodies::lammps_slip): false — the
  /// contact point, ℓ = R − δ/2, as the torques (work-consistent, the default); true — the full
  /// radii, as LAMMPS `pair granular`. Walls use R for slip and torque either way.
  bool full_radius_slip = false;
};

class ContactModel {
 public:
  explicit ContactModel(const ContactModelSpec& spec);
  /// `g`: the complete geometry (make_contact_geometry); `k`: the contact's law cache, kept per
  /// contact by the engine (R* is fixed); an empty one (radius 0) is filled with law_cache(R*).
  ContactResult evaluate(const ContactGeometry& g, LawCache& k, ContactHistory& h, double dt_ns) const {
    ContactGeometry complete = g;
    return evaluate(complete, nullptr, k, h, dt_ns);
  }
  /// The engine's form: `g` holds the normal part (contact_normal_geometry); the kinematics are
  /// added from `bodies` only if the normal law reports contact (the same numbers, fewer of them).
  ContactResult evaluate(ContactGeometry& g, const ContactBodies& bodies, LawCache& k, ContactHistory& h,
                         double dt_ns) const {
    return evaluate(g, &bodies, k, h, dt_ns);
  }
  ContactResult evaluate(const ContactGeometry& g, ContactHistory& h, double dt_ns) const {
    LawCache k = law_cache(g.radius_nm);
    return evaluate(g, k, h, dt_ns);
  }
  /// The same evaluation in two steps, for the engine's pair loop: the normal law's response
  /// (filling an empty law cache), then either the lean booking of a pair of the van der Waals
  /// tail (tail(): separated, no bond event this step, no friction energy to release — it
  /// updates the history and returns true; its result, tail_result(), is the normal force along
  /// n and the stored energy only) or, when tail() returned false, the complete result
  /// (complete()). evaluate() is exactly these steps.
  NormalResponse normal_response(const ContactGeometry& g, LawCache& k, ContactHistory& h) const {
    if (k.radius_nm == 0.0) k = normal_->cache(g.radius_nm);  // first evaluation of this contact
    return normal_->evaluate(k, g.approach_nm, h.bonded);
  }
  static bool tail(const NormalResponse& n, const ContactGeometry& g, ContactHistory& h) {
    if (n.in_contact || n.event != BondEvent::none || h.stored_sliding != 0.0 || h.stored_rolling != 0.0 ||
        h.stored_twisting != 0.0)
      return false;
    // the work record (no event: no hysteresis), the springs released (nothing to dissipate), the flags
    record_normal_state(n, g.approach_nm, h);
    h.sliding_force = Vec3::Zero();
    h.rolling_displacement = Vec3::Zero();
    h.twist_angle = 0.0;
    h.compressive = n.force_nN > 0.0;
    h.slipping = false;
    return true;
  }
  static ContactResult tail_result(const NormalResponse& n, const ContactGeometry& g) {
    ContactResult r;
    r.stored_normal = n.stored_energy_aJ;
    r.normal_force_nN = n.force_nN;
    r.force_on_i_nN = n.force_nN * g.normal;
    return r;
  }
  /// `bodies`: the kinematics' source if `g` holds the normal part only, null if `g` is complete.
  ContactResult complete(const NormalResponse& n, ContactGeometry& g, const ContactBodies* bodies, ContactHistory& h,
                         double dt_ns) const;
  /// A bond event's dissipation (the normal force's work over the step minus the change of Π;
  /// 0 for a smooth step or a first evaluation); records the normal state in `h`.
  static double bond_event_work(const NormalResponse& n, double approach_nm, ContactHistory& h);
  /// complete()'s first records, before any tangential law: the event, contact, Π and the bond
  /// event's work (bond_event_work: records the normal state in `h`).
  static ContactResult normal_records(const NormalResponse& n, double approach_nm, ContactHistory& h) {
    ContactResult r;
    r.event = n.event;
    r.in_contact = n.in_contact;
    r.stored_normal = n.stored_energy_aJ;
    r.dissipated_hysteresis = bond_event_work(n, approach_nm, h);
    return r;
  }
  /// complete()'s last records: the f_n sign and stick/slip records of this step into `h`, and
  /// their switches (against `h`'s records of the last step) into `r`.
  static void record_switches(bool compressive, bool slipping, ContactHistory& h, ContactResult& r) {
    r.sign_switch = compressive != h.compressive && r.event == BondEvent::none;
    r.slip_switch = slip_switch(h.slipping, slipping);
    h.compressive = compressive;
    h.slipping = slipping;
  }
  /// The lane kernel's settings (pair_lanes.hpp) if it implements this model's tangential laws
  /// (sliding mindlin, rolling sds or marshall, twisting marshall); none otherwise (the engine
  /// then evaluates contacts one by one through complete()).
  const std::optional<LaneLaws>& lane_laws() const { return lane_laws_; }
  LawCache law_cache(double radius_nm) const { return normal_->cache(radius_nm); }
  const NormalLaw& normal_law() const { return *normal_; }
  const ContactModelSpec& spec() const { return spec_; }
  /// Largest centre-gap beyond Ri + Rj (or R for walls) at which this model can act.
  double interaction_range_nm(double radius_nm) const { return normal_->interaction_range_nm(radius_nm); }

 private:
  ContactResult evaluate(ContactGeometry& g, const ContactBodies* bodies, LawCache& k, ContactHistory& h,
                         double dt_ns) const;
  /// The last evaluation of the elastic normal force, for the work across a later bond event.
  static void record_normal_state(const NormalResponse& n, double approach_nm, ContactHistory& h) {
    h.has_previous = true;
    h.previous_approach_nm = approach_nm;
    h.previous_normal_force_nN = n.force_nN;
    h.previous_normal_energy_aJ = n.stored_energy_aJ;
  }
  static void release_friction(ContactHistory& h, ContactResult& r);
  ContactModelSpec spec_;
  std::unique_ptr<NormalLaw> normal_;
  std::unique_ptr<SlidingLaw> sliding_;
  std::unique_ptr<RollingLaw> rolling_;
  std::unique_ptr<TwistingLaw> twisting_;
  bool cohesive_;  // normal_->cohesive(), asked once
  std::optional<LaneLaws> lane_laws_;
};

}  // namespace madem::dem
