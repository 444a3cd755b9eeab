// The direct solvers of linear_solver.h give the same equilibrium path: one radius (reduced
// mesh, silica sphere on a rigid plane at w = w0, through contact to δ = 0.05 R) solved with
// UMFPACK and with MUMPS through PETSc agrees to 1e-8 of the force scale πwR at every path point
// (both factorise exactly; only round-off differs).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "madem/error.hpp"
#include "madem/units.hpp"
#include "madem_fe/calibration.h"
#include "madem_fe/linear_solver.h"
#include "sphere_on_rigid_plane.h"

using namespace madem;

namespace {
fe::RadiusResult run_with(const std::string& solver) {
  fe::FeCalibrationSpec s = fe::testing::sphere_on_rigid_plane(0.10962, 72.0, 0.17, {3.0, 3.3}, 0.05);
  s.mesh.surface_element_over_z0 = 0.6;
  s.path.step_arclength = 0.08;
  s.linear_solver = solver;
  return fe::compute_radius(s, s.pairs[0], 3.0);
}
}  // namespace

TEST(LinearSolvers, UmfpackAndPetscMumpsGiveTheSamePath) {
  const fe::RadiusResult a = run_with("umfpack"), b = run_with("petsc_mumps");
  ASSERT_EQ(a.path.states.size(), b.path.states.size());
  const double scale = units::pi * 0.10962 * 3.0;
  double worst = 0.0;
  for (std::size_t k = 0; k < a.path.states.size(); ++k) {
    worst = std::max(worst, std::abs(a.path.states[k].body_force_nN - b.path.states[k].body_force_nN) / scale);
    EXPECT_NEAR(a.path.states[k].approach_nm, b.path.states[k].approach_nm, 1e-8 * 0.165);
  }
  std::printf("%zu path points; largest force difference %.2e pi w R; %.2f s (UMFPACK) vs %.2f s (MUMPS)\n",
              a.path.states.size(), worst, a.wall_seconds, b.wall_seconds);
  EXPECT_LT(worst, 1e-8);
}

TEST(LinearSolvers, UnknownNameIsRefused) {
  EXPECT_THROW(fe::make_linear_solver("superlu"), Error);
  for (const auto& name : fe::linear_solver_names()) EXPECT_NO_THROW(fe::make_linear_solver(name));
}
