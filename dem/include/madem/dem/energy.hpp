#pragma once
// The energy budget, term by term (aJ). Input work = stored + dissipated + kinetic:
//   W_indenter + W_walls + W_body = KE_t + KE_r + Π_n + E_s + E_r + E_t
//                                  + D_s + D_r + D_t + D_hyst + D_damp + D_global
// Stored energies are the current state summed over contacts; dissipated terms and input
// work are accumulated over the run.
namespace madem::dem {

struct EnergyBudget {
  // state
  double kinetic_translational = 0.0, kinetic_rotational = 0.0;
  double normal_stored = 0.0, sliding_stored = 0.0, rolling_stored = 0.0, twisting_stored = 0.0;
  // accumulated dissipation
  double sliding_dissipated = 0.0, rolling_dissipated = 0.0, twisting_dissipated = 0.0;
  double hysteresis_dissipated = 0.0;     // adhesive jump-in / pull-off
  double contact_damping_dissipated = 0.0;
  double global_damping_dissipated = 0.0; // viscous + Cundall relaxation damping
  // accumulated input work
  double indenter_work = 0.0, wall_work = 0.0, body_force_work = 0.0;  // wall_work: moving walls and driven particles
  // value of the budget at the start (energy already stored in the initial state)
  double initial_content = 0.0;

  double kinetic() const { return kinetic_translational + kinetic_rotational; }
  double stored() const { return normal_stored + sliding_stored + rolling_stored + twisting_stored; }
  double dissipated() const {
    return sliding_dissipated + rolling_dissipated + twisting_dissipated + hysteresis_dissipated +
           contact_damping_dissipated + global_damping_dissipated;
  }
  double input() const { return indenter_work + wall_work + body_force_work; }
  /// Content − initial content − input: zero for an exact budget.
  double imbalance() const { return kinetic() + stored() + dissipated() - initial_content - input(); }
};

/// The budget's terms by name, in output order (CSV columns, HDF5 datasets, checkpoints).
struct EnergyTerm {
  const char* name;
  double EnergyBudget::*field;
};
inline constexpr EnergyTerm energy_terms[] = {
    {"kinetic_translational", &EnergyBudget::kinetic_translational},
    {"kinetic_rotational", &EnergyBudget::kinetic_rotational},
    {"normal_stored", &EnergyBudget::normal_stored},
    {"sliding_stored", &EnergyBudget::sliding_stored},
    {"rolling_stored", &EnergyBudget::rolling_stored},
    {"twisting_stored", &EnergyBudget::twisting_stored},
    {"sliding_dissipated", &EnergyBudget::sliding_dissipated},
    {"rolling_dissipated", &EnergyBudget::rolling_dissipated},
    {"twisting_dissipated", &EnergyBudget::twisting_dissipated},
    {"hysteresis_dissipated", &EnergyBudget::hysteresis_dissipated},
    {"contact_damping_dissipated", &EnergyBudget::contact_damping_dissipated},
    {"global_damping_dissipated", &EnergyBudget::global_damping_dissipated},
    {"indenter_work", &EnergyBudget::indenter_work},
    {"wall_work", &EnergyBudget::wall_work},
    {"body_force_work", &EnergyBudget::body_force_work},
    {"initial_content", &EnergyBudget::initial_content}};

}  // namespace madem::dem
