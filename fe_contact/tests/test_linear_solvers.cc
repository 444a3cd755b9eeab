// The direct solvers of linear_solver.h give the same equilibrium path: one radius (reduced
// mesh, silica sphere on a rigid plane at w = w0, through contact to δ = 0.05 R) solved with
// UMFPACK and with MUMPS through PETSc agrees to 1e-8 of the force scale πwR at every path point
// (both factorise exactly; only round-off differs). Under `mpirun -np 2` (ctest
// fe.test_linear_solvers.two_ranks): the same radius with its cells split over the two ranks
// (matrix assembled over ranks, factorised whole on each; sums reduced over ranks) gives the
// serial path to round-off.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <limits>

#include "madem/error.hpp"
#include "madem/units.hpp"
#include "madem_fe/calibration.h"
#include "madem_fe/linear_solver.h"
#include "sphere_on_rigid_plane.h"

using namespace madem;

namespace {
fe::RadiusResult run_with(const std::string& solver, MPI_Comm comm = MPI_COMM_SELF) {
  fe::FeCalibrationSpec s = fe::testing::sphere_on_rigid_plane(0.10962, 72.0, 0.17, {3.0, 3.3}, 0.05);
  s.mesh.surface_element_over_z0 = 0.6;
  s.path.step_arclength = 0.08;
  s.linear_solver = solver;
  return fe::compute_radius(s, s.pairs[0], 3.0, {}, comm);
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

TEST(LinearSolvers, OneRadiusOnTwoRanksGivesTheSerialPath) {
  int size = 0, rank = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  ASSERT_EQ(size, 2) << "run under mpirun -np 2";
  EXPECT_THROW(fe::make_linear_solver("umfpack", MPI_COMM_WORLD), Error);  // serial only
  const fe::RadiusResult serial = run_with("petsc_mumps"), split = run_with("petsc_mumps", MPI_COMM_WORLD);
  EXPECT_EQ(split.n_processes, 2u);
  ASSERT_EQ(serial.path.states.size(), split.path.states.size());
  const double scale = units::pi * 0.10962 * 3.0;
  double worst = 0.0;
  for (std::size_t k = 0; k < serial.path.states.size(); ++k) {
    const fe::ContactState &a = serial.path.states[k], &b = split.path.states[k];
    worst = std::max(worst, std::abs(a.body_force_nN - b.body_force_nN) / scale);
    EXPECT_NEAR(a.approach_nm, b.approach_nm, 1e-9 * 0.165);
    EXPECT_NEAR(a.reaction_nN, b.reaction_nN, 1e-9 * scale);
    EXPECT_NEAR(a.elastic_energy_aJ, b.elastic_energy_aJ, 1e-9 * scale * 0.165);
  }
  EXPECT_LT(worst, 1e-9);
  // both ranks hold the same bits of the shared result
  double mine[2] = {split.path.states.back().body_force_nN, split.path.states.back().contact_radius_nm}, other[2];
  MPI_Allreduce(mine, other, 2, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  EXPECT_EQ(mine[0], other[0]);
  EXPECT_EQ(mine[1], other[1]);
  if (rank == 0)
    std::printf("%zu path points; cells split over 2 ranks: largest force difference %.2e pi w R; %.2f s vs %.2f s serial\n",
                serial.path.states.size(), worst, split.wall_seconds, serial.wall_seconds);
}
