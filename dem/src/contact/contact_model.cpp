#include "madem/dem/contact/contact_model.hpp"

#include <cmath>

namespace madem::dem {
namespace {
// Width of the f_n sign-switch hysteresis, as a fraction of the contact's pull-off force.
constexpr double sign_switch_band = 0.05;
// Width of the stick/slip hysteresis, as a fraction of the sliding limit.
constexpr double slip_band = 0.05;
}  // namespace

ContactModel::ContactModel(const ContactModelSpec& spec)
    : spec_(spec),
      normal_(make_normal_law(spec.normal)),
      sliding_(make_sliding_law(spec.sliding)),
      rolling_(make_rolling_law(spec.rolling)),
      twisting_(make_twisting_law(spec.twisting)),
      cohesive_(normal_->cohesive()) {}

ContactResult ContactModel::evaluate(ContactGeometry& g, const ContactBodies* bodies, LawCache& k, ContactHistory& h,
                                     double dt) const {
  const NormalResponse n = normal_response(g, k, h);
  if (tail(n, g, h)) return tail_result(n, g);  // separated, no event, nothing to release
  return complete(n, g, bodies, h, dt);
}

ContactResult ContactModel::complete(const NormalResponse& n, ContactGeometry& g, const ContactBodies* bodies,
                                     ContactHistory& h, double dt) const {
  ContactResult r;
  r.event = n.event;
  r.in_contact = n.in_contact;
  r.stored_normal = n.stored_energy_aJ;
  book_normal_work(n, g.approach_nm, h, r);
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
  double eta_n = 0.0, f_damp = 0.0;
  if (spec_.normal_damping_coefficient != 0.0) {
    eta_n = spec_.normal_damping_coefficient * g.effective_mass_fg * n.contact_radius_nm;
    f_damp = -eta_n * g.normal_velocity;
    r.dissipated_damping += eta_n * g.normal_velocity * g.normal_velocity * dt;
  }
  r.normal_force_nN = n.force_nN + f_damp;
  r.force_on_i_nN = r.normal_force_nN * g.normal;

  const double fn0 = cohesive_ ? std::fabs(n.force_nN + 2.0 * n.pull_off_force_nN) : std::fabs(r.normal_force_nN);
  const TangentialInput in{g, n.contact_radius_nm, fn0, n.pull_off_force_nN, n.zero_load_contact_radius_nm, eta_n, dt};
  sliding_->apply(in, spec_.friction, h, r);
  rolling_->apply(in, spec_.friction, h, r);
  twisting_->apply(in, spec_.friction, h, r);
  r.stored_sliding = h.stored_sliding;
  r.stored_rolling = h.stored_rolling;
  r.stored_twisting = h.stored_twisting;
  // f_n sign switch with hysteresis: the recorded sign flips only once the force has passed
  // ±sign_switch_band × F_po. An adhesive contact at rest sits at zero load, where the bare
  // sign flips every few steps: 8.8 M of the 9.8 M events of a 5-cycle indent of the default
  // packing were that chatter, not load reversals.
  const double band = sign_switch_band * n.pull_off_force_nN;
  const bool compressive = r.normal_force_nN > band ? true : (r.normal_force_nN < -band ? false : h.compressive);
  r.sign_switch = compressive != h.compressive && r.event == BondEvent::none;
  // Stick/slip with hysteresis: a contact is recorded as slipping from the step its sliding
  // spring reaches the limit until the spring has unloaded below (1 − slip_band) of it. At the
  // limit, small vibrations alternate capped and uncapped steps: of the main job's
  // (silica_fe_w7_indent_quick) 105.7 k stick/slip events, 39 k were such wobbles.
  const bool slipping = r.slipping || (h.slipping && r.sliding_load_ratio > 1.0 - slip_band);
  r.slip_switch = slipping == h.slipping ? SlipSwitch::none : (slipping ? SlipSwitch::to_slip : SlipSwitch::to_stick);
  h.compressive = compressive;
  h.slipping = slipping;
  return r;
}

// A bond event is a force discontinuity crossed within one step: book as dissipated the work
// the elastic normal force did over that step (trapezoidal, as the integrator applies it)
// minus the change of stored energy, rather than the law's nominal Π_before − Π_after, which
// differs from it by ~ΔF·Δδ/2. Smooth steps book nothing. A contact's first evaluation crosses
// nothing: a pair that already overlaps then (a packing read without contact histories) is put
// on its branch, and its Π belongs to the initial content of the budget, not to a jump.
void ContactModel::book_normal_work(const NormalResponse& n, double approach_nm, ContactHistory& h, ContactResult& r) {
  if (n.event != BondEvent::none && h.has_previous) {
    const double work = 0.5 * (h.previous_normal_force_nN + n.force_nN) * (approach_nm - h.previous_approach_nm);
    r.dissipated_hysteresis = work - (n.stored_energy_aJ - h.previous_normal_energy_aJ);
  } else {
    r.dissipated_hysteresis = 0.0;  // a smooth step, or the first evaluation
  }
  record_normal_state(n, approach_nm, h);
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
