#pragma once
// Direct solvers for the Newton systems of one sphere–plane problem: factorise the tangent
// once, then solve for several right-hand sides (the bordered system needs two per
// factorisation, sphere_plane_contact.h). One radius is solved on one process or, with its
// cells split over the processes of a communicator, on several (parallel_radii.h): each process
// then passes the matrix of its own cells and the rows those cells contribute to (RowPartition).
//   petsc_mumps  PETSc 3.18 (Balay et al.) KSPPREONLY + PCCHOLESKY (L D Lᵀ) with MUMPS (Amestoy et al. 2001):
//                sequential AIJ on one process; on several an MPIAIJ matrix assembled in
//                parallel and factorised by sequential MUMPS on every process (PCREDUNDANT:
//                the same bits every run); needs PETSc initialised (deal.II's MPI_InitFinalize).
//                Default: 1.6–1.8× faster than UMFPACK on production meshes (2 radii of
//                14 000 dofs: 78 s against 124–139 s), paths equal to 5e-12 πwR
//   umfpack      SuiteSparse UMFPACK through deal.II (one process only)
// A new solver is a class in linear_solver.cc plus a line in its registry().
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>
#include <mpi.h>

#include <memory>
#include <string>
#include <vector>

namespace madem::fe {

/// How the rows of a system are shared by the processes of the solver's communicator: this
/// process owns the contiguous rows [first_owned, first_owned + n_owned) and its cells
/// contribute to the rows `contributed` (sorted). The global matrix is the sum of every
/// process's partial matrix. One process: everything.
struct RowPartition {
  dealii::types::global_dof_index first_owned = 0, n_owned = 0;
  std::vector<dealii::types::global_dof_index> contributed;
  static RowPartition serial(dealii::types::global_dof_index n);
};

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  /// Factorises the sum over the partition's processes of their `partial` matrices (each
  /// process adds its `contributed` rows; one process: the matrix itself). Collective.
  virtual void factorize(const dealii::SparseMatrix<double>& partial, const RowPartition& rows) = 0;
  /// x ← A⁻¹ x with the last factorisation; x is the whole vector, the same on every process
  /// before and after. Collective.
  virtual void solve(dealii::Vector<double>& x) = 0;
};

const std::vector<std::string>& linear_solver_names();
/// The BLAS library MUMPS runs on (resolved path of the loaded libblas / libopenblas), for a
/// table's provenance: with Debian's reference BLAS a radius gives the same bits every run;
/// OpenBLAS (which takes over libblas.so.3 when installed) is 18 % faster but differs from run
/// to run by ~1e-11 (bench/RESULTS.md).
std::string loaded_blas_library();
/// Throws madem::Error for an unknown name, or for a serial solver on several processes.
std::unique_ptr<LinearSolver> make_linear_solver(const std::string& name, MPI_Comm comm = MPI_COMM_SELF);

}  // namespace madem::fe
