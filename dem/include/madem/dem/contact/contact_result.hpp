#pragma once
// What one contact contributes in one step: forces, torques, its state for output and events,
// and its energy by channel. Filled by ContactModel::evaluate — the normal law's response
// first, then each tangential law adds its force/torques and sets its own channels.
#include "madem/dem/contact/normal_law.hpp"  // BondEvent
#include "madem/dem/types.hpp"

namespace madem::dem {

/// A change of the recorded stick/slip state (ContactHistory::slipping) in this step.
enum class SlipSwitch { none = 0, to_slip = 1, to_stick = -1 };
inline SlipSwitch slip_switch(bool was_slipping, bool slipping) {
  return slipping == was_slipping ? SlipSwitch::none : (slipping ? SlipSwitch::to_slip : SlipSwitch::to_stick);
}
/// Anything for the bond-event log: a bond formed or broken, an f_n sign switch, a stick/slip switch.
inline bool any_event(BondEvent event, bool sign_switch, SlipSwitch slip) {
  return event != BondEvent::none || sign_switch || slip != SlipSwitch::none;
}

struct ContactResult {
  Vec3 force_on_i_nN = Vec3::Zero();
  Vec3 torque_on_i_aJ = Vec3::Zero();
  Vec3 torque_on_j_aJ = Vec3::Zero();
  double normal_force_nN = 0.0;   // total normal force (elastic + damping), > 0 repulsive
  double sliding_force_nN = 0.0;  // |tangential force|
  bool in_contact = false, slipping = false;  // slipping: the sliding spring is at its limit this step
  double sliding_load_ratio = 0.0;  // |elastic tangential force| / its limit (1 while slipping; 0 without a limit)
  BondEvent event = BondEvent::none;
  bool sign_switch = false;
  SlipSwitch slip_switch = SlipSwitch::none;
  // energy (aJ): stored state and this step's dissipation by channel
  double stored_normal = 0.0, stored_sliding = 0.0, stored_rolling = 0.0, stored_twisting = 0.0;
  double dissipated_sliding = 0.0, dissipated_rolling = 0.0, dissipated_twisting = 0.0;
  double dissipated_hysteresis = 0.0, dissipated_damping = 0.0;
  bool has_event() const { return any_event(event, sign_switch, slip_switch); }
};

struct PairForce {  // last evaluation of a listed pair (force chains)
  double normal_force_nN = 0.0, sliding_force_nN = 0.0;
  bool in_contact = false;
};

/// The energy fields of contact results, summable (the engine sums them per block of pairs or particles).
struct ContactEnergy {
  double stored_normal = 0, stored_sliding = 0, stored_rolling = 0, stored_twisting = 0;
  double sliding = 0, rolling = 0, twisting = 0, hysteresis = 0, damping = 0;
  ContactEnergy& operator+=(const ContactEnergy& o) {
    stored_normal += o.stored_normal; stored_sliding += o.stored_sliding; stored_rolling += o.stored_rolling;
    stored_twisting += o.stored_twisting; sliding += o.sliding; rolling += o.rolling; twisting += o.twisting;
    hysteresis += o.hysteresis; damping += o.damping;
    return *this;
  }
  ContactEnergy& operator+=(const ContactResult& r) {
    stored_normal += r.stored_normal; stored_sliding += r.stored_sliding; stored_rolling += r.stored_rolling;
    stored_twisting += r.stored_twisting; sliding += r.dissipated_sliding; rolling += r.dissipated_rolling;
    twisting += r.dissipated_twisting; hysteresis += r.dissipated_hysteresis; damping += r.dissipated_damping;
    return *this;
  }
};

}  // namespace madem::dem
