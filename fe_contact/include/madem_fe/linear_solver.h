#pragma once
// Direct solvers for the Newton systems of one sphere–plane problem: factorise the tangent
// once, then solve for several right-hand sides (the bordered system needs two per
// factorisation, sphere_plane_contact.h). Each radius is solved on one process; MPI
// parallelism is over radii (parallel_radii.h).
//   petsc_mumps  PETSc 3.18 (Balay et al.) KSPPREONLY + PCLU with MUMPS (Amestoy et al. 2001)
//                on PETSC_COMM_SELF; needs PETSc initialised (deal.II's MPI_InitFinalize).
//                Default: 1.6–1.8× faster than UMFPACK on production meshes (2 radii of
//                14 000 dofs: 78 s against 124–139 s), paths equal to 5e-12 πwR
//   umfpack      SuiteSparse UMFPACK through deal.II
// A new solver is a class in linear_solver.cc plus a line in its registry().
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <memory>
#include <string>
#include <vector>

namespace madem::fe {

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  virtual void factorize(const dealii::SparseMatrix<double>& matrix) = 0;
  /// x ← A⁻¹ x with the last factorisation
  virtual void solve(dealii::Vector<double>& x) = 0;
};

const std::vector<std::string>& linear_solver_names();
/// Throws madem::Error for an unknown name.
std::unique_ptr<LinearSolver> make_linear_solver(const std::string& name);

}  // namespace madem::fe
