#pragma once
// The specification the fe_contact tests share: one pair, an elastic sphere (Young's modulus E,
// Poisson ratio ν, also the FE sphere's ν) on a rigid plane, LJ adhesion (w, z0 = 0.165 nm),
// default mesh and solver controls (each test adjusts what it needs).
#include <limits>
#include <vector>

#include "madem_fe/calibration.h"

namespace madem::fe::testing {

inline FeCalibrationSpec sphere_on_rigid_plane(double work_of_adhesion, double youngs_modulus_GPa, double poisson_ratio,
                                               std::vector<double> radii_nm, double max_approach_over_radius,
                                               double max_force_nN = FePairSpec{}.max_force_nN) {
  FeCalibrationSpec spec;
  spec.work_of_adhesion = work_of_adhesion;
  spec.equilibrium_gap_nm = 0.165;
  FePairSpec p;
  p.name = "sphere-plane";
  p.body1 = {"sphere", youngs_modulus_GPa, poisson_ratio};
  p.body2 = {"rigid", std::numeric_limits<double>::infinity(), 0.0};
  p.fe_poisson_ratio = poisson_ratio;
  p.radii_nm = std::move(radii_nm);
  p.max_force_nN = max_force_nN;
  p.max_approach_over_radius = max_approach_over_radius;
  spec.pairs.push_back(p);
  return spec;
}

}  // namespace madem::fe::testing
