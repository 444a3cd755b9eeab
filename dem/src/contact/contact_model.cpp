#include "madem/dem/contact/contact_model.hpp"

#include <cmath>

#include "madem/dem/contact/spring_kernels.hpp"

namespace madem::dem {

ContactModel::ContactModel(const ContactModelSpec& spec)
    : spec_(spec),
      normal_(make_normal_law(spec.normal)),
      sliding_(make_sliding_law(spec.sliding)),
      rolling_(make_rolling_law(spec.rolling)),
      twisting_(make_twisting_law(spec.twisting)),
      cohesive_(normal_->cohesive()) {
  // the laws the pair loop's lane kernel implements (pair_lanes.cpp); other combinations go contact by contact
  if (spec.sliding == "mindlin" && (spec.rolling == "sds" || spec.rolling == "marshall") && spec.twisting == "marshall") {
    const FrictionParams& f = spec.friction;
    LaneLaws l;
    l.marshall_rolling = spec.rolling == "marshall";
    l.cohesive = cohesive_;
    l.full_radius_slip = spec.full_radius_slip;
    l.normal_damping = spec.normal_damping_coefficient;
    l.shear_modulus = f.shear_modulus_GPa;
    l.sliding_friction = f.sliding_friction;
    l.twisting_friction = f.twisting_friction;
    l.rolling_friction = f.rolling_friction;
    l.rolling_stiffness = f.rolling_stiffness_nN_per_nm;
    l.rolling_damping = f.rolling_damping;
    l.critical_rolling_displacement = f.critical_rolling_displacement_nm;
    l.tangential_damping_ratio = f.tangential_damping_ratio;
    lane_laws_ = l;
  }
}

ContactResult ContactModel::evaluate(ContactGeometry& g, const ContactBodies* bodies, LawCache& k, ContactHistory& h,
                                     double dt) const {
  const NormalResponse n = normal_response(g, k, h);
  if (tail(n, g, h)) return tail_result(n, g);  // separated, no event, nothing to release
  return complete(n, g, bodies, h, dt);
}

ContactResult ContactModel::complete(const NormalResponse& n, ContactGeometry& g, const ContactBodies* bodies,
                                     ContactHistory& h, double dt) const {
  ContactResult r = normal_records(n, g.approach_nm, h);
  if (!n.in_contact) {  // separated after a break or with springs to release: the normal force only
    r.normal_force_nN = n.force_nN;
    r.force_on_i_nN = n.force_nN * g.normal;
    release_friction(h, r);
    h.compressive = r.normal_force_nN > 0.0;
    h.slipping = false;
    return r;
  }
  if (bodies) add_contact_kinematics(g, *bodies);

  // Viscoelastic normal damping, only in contact.
  const kernels::NormalDamping damping = kernels::normal_damping(
      spec_.normal_damping_coefficient, g.effective_mass_fg, n.contact_radius_nm, g.normal_velocity, dt);
  const double eta_n = damping.eta;
  r.dissipated_damping += damping.dissipated;
  r.normal_force_nN = n.force_nN + damping.force;
  r.force_on_i_nN = r.normal_force_nN * g.normal;

  const double fn0 = kernels::friction_scale(cohesive_, n.force_nN, n.pull_off_force_nN, r.normal_force_nN);
  const TangentialInput in{g, n.contact_radius_nm, fn0, n.pull_off_force_nN, n.zero_load_contact_radius_nm, eta_n, dt};
  sliding_->apply(in, spec_.friction, h, r);
  rolling_->apply(in, spec_.friction, h, r);
  twisting_->apply(in, spec_.friction, h, r);
  r.stored_sliding = h.stored_sliding;
  r.stored_rolling = h.stored_rolling;
  r.stored_twisting = h.stored_twisting;
  // the f_n sign and stick/slip records, each with its hysteresis band (spring_kernels.hpp)
  const bool compressive = kernels::compressive_record(r.normal_force_nN, n.pull_off_force_nN, h.compressive);
  const bool slipping = kernels::slipping_record(r.slipping, h.slipping, r.sliding_load_ratio);
  record_switches(compressive, slipping, h, r);
  return r;
}

// A bond event is a force discontinuity crossed within one step: book as dissipated the work
// the elastic normal force did over that step (trapezoidal, as the integrator applies it)
// minus the change of stored energy, rather than the law's nominal Π_before − Π_after, which
// differs from it by ~ΔF·Δδ/2. Smooth steps book nothing. A contact's first evaluation crosses
// nothing: a pair that already overlaps then (a packing read without contact histories) is put
// on its branch, and its Π belongs to the initial content of the budget, not to a jump.
double ContactModel::bond_event_work(const NormalResponse& n, double approach_nm, ContactHistory& h) {
  double dissipated = 0.0;  // a smooth step, or the first evaluation
  if (n.event != BondEvent::none && h.has_previous) {
    const double work = 0.5 * (h.previous_normal_force_nN + n.force_nN) * (approach_nm - h.previous_approach_nm);
    dissipated = work - (n.stored_energy_aJ - h.previous_normal_energy_aJ);
  }
  record_normal_state(n, approach_nm, h);
  return dissipated;
}

// Out of contact the friction springs are released: their stored energy counts as dissipated.
void ContactModel::release_friction(ContactHistory& h, ContactResult& r) {
  r.dissipated_sliding = h.stored_sliding;
  r.dissipated_rolling = h.stored_rolling;
  r.dissipated_twisting = h.stored_twisting;
  h.sliding_force = Vec3::Zero();
  h.rolling_displacement = Vec3::Zero();
  h.twist_angle = 0.0;
  h.stored_sliding = h.stored_rolling = h.stored_twisting = 0.0;
}

}  // namespace madem::dem
