#pragma once
// Continuation of the equilibrium path of one sphere–plane problem, from the separated start
// (ℓ = 0) toward compression, through the unstable parts (see sphere_plane_contact.h for the
// control ℓ = s + κ u_pole). Adaptive steps: each accepted step moves at most
// `step_arclength` in the normalised metric (asinh δ/δ_s, asinh F/F_s) of the table sampler
// and at most `max_pole_step_over_z0`·z0 at the pole, so jumps and the pull-off well are
// resolved; failed Newton solves cut the step, and below the minimum step κ is doubled
// (a steeper pole weight straightens a path that folds back in ℓ).
#include <functional>
#include <vector>

#include "madem_fe/sphere_plane_contact.h"

namespace madem::fe {

struct PathControls {
  double kappa = 4.0;
  double max_kappa = 256.0;
  double step_arclength = 0.04;
  double max_pole_step_over_z0 = 0.1;
  double initial_step_nm = 0.01;
  double min_step_nm = 1e-7;
  unsigned max_steps = 6000;
  NewtonControls newton;
};

struct PathTarget {
  double max_force_nN;     // stop at the first state with F ≥ this ...
  double max_approach_nm;  // ... or δ ≥ this (whichever comes first)
  double force_scale_nN;   // F_s and δ_s of the step metric (Maugis scales)
  double approach_scale_nm;
};

struct PathRecord {
  std::vector<ContactState> states;
  unsigned newton_iterations = 0, rejected_steps = 0, failed_solves = 0;
  double final_kappa = 0.0;
};

using PathProgress = std::function<void(const ContactState&, unsigned step)>;

/// Throws madem::Error naming the approach where the solver could not continue.
PathRecord trace_equilibrium_path(SpherePlaneContact& problem, const PathControls& c, const PathTarget& target,
                                  const PathProgress& progress = {});

}  // namespace madem::fe
