#pragma once
// Finite-strain adhesive contact of an elastic sphere with a rigid plane (Sauer & Li 2007):
// total-Lagrangian, axisymmetric, compressible Neo-Hookean (or another law of elastic_law.h),
// LJ body force on every material point (lj_half_space.h), Q2 elements on the graded
// hemisphere of sphere_mesh.h.
//
// Loading: the equatorial plane moves rigidly by s (u_z = s, u_r free) — exact by symmetry for
// a sphere pressed between two identical plates, whose half is our problem. The rigid-sphere
// gap would be g_rigid = initial_gap + s, hence the table's approach δ = z0 − initial_gap − s.
//
// Path following through the jumps (local displacement control): the controlled quantity is
//   ℓ = s + κ u_pole,
// a combination of the equator displacement and the displacement of the south pole. u_pole
// decreases monotonically along the whole equilibrium path (the pole approaches the plane,
// Greenwood 1997 controls the central gap for the same reason) while s folds back at jump-in
// and pull-off, so for κ large enough ℓ is monotone and the path — stable and unstable parts —
// is a function of ℓ. Each Newton step solves the bordered system
//   [K_ff  K_f·e ] [Δu]   [−r_f]
//   [κ e_pᵀ   1  ] [Δs] = [ g  ]
// by block elimination (two solves with one factorisation of K_ff, Keller's bordering).
//
// On several MPI processes (the communicator of the constructor) the cells are split between
// them (z-order partition, dofs numbered by subdomain): each process assembles its own cells,
// residuals and state integrals are summed (reduced on process 0 and broadcast, so every
// process holds the same bits), the tangent is assembled over them and factorised whole by
// sequential MUMPS on each
// (linear_solver.h), and every process keeps the whole displacement vector (a 2D mesh: a few
// 10⁴ dofs) and takes the same Newton and path decisions.
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <mpi.h>

#include <memory>
#include <string>

#include "madem_fe/linear_solver.h"
#include "madem_fe/lj_half_space.h"
#include "madem_fe/elastic_law.h"
#include "madem_fe/sphere_mesh.h"

namespace madem::fe {

struct ContactProblemParameters {
  SphereMeshParameters mesh;
  double youngs_modulus_GPa = 70.0;  // of the FE sphere (E/(1−ν²) = E*_pair)
  double poisson_ratio = 0.17;
  std::string elastic_law = "neo_hookean";  // elastic_law.h
  double work_of_adhesion = 0.1;     // J/m² = aJ/nm²
  double equilibrium_gap_nm = 0.165;
  unsigned degree = 2;
  std::string linear_solver = "petsc_mumps";  // linear_solver.h
};

/// What one equilibrium state yields.
struct ContactState {
  double approach_nm = 0.0;           // δ = z0 − initial_gap − s
  double equator_displacement_nm = 0.0;   // s
  double pole_displacement_nm = 0.0;  // u_z at the south pole
  double body_force_nN = 0.0;         // ∫ b0·e_z dV (> 0 repulsive): the contact force
  double reaction_nN = 0.0;           // −(equator reaction): equals body_force_nN at equilibrium
  double contact_radius_nm = 0.0;     // deformed radius where the surface gap crosses z0
  double min_gap_nm = 0.0;            // smallest surface gap
  double elastic_energy_aJ = 0.0;     // ∫ Ψ dV
  double interaction_energy_aJ = 0.0; // ∫ β1,0 Φ(g) dV
  double max_green_strain = 0.0;      // largest Frobenius norm of E = ½(FᵀF − I) over quadrature points
};

struct NewtonControls {
  double residual_tolerance_nN = 1e-9;
  double update_tolerance_nm = 1e-10;
  unsigned max_iterations = 14;
};

struct NewtonResult {
  bool converged = false;
  unsigned iterations = 0;
  double residual_nN = 0.0;
};

class SpherePlaneContact {
 public:
  explicit SpherePlaneContact(const ContactProblemParameters& p, MPI_Comm comm = MPI_COMM_SELF);

  unsigned n_dofs() const { return static_cast<unsigned>(dof_handler_.n_dofs()); }
  unsigned n_cells() const { return triangulation_.n_active_cells(); }
  unsigned n_processes() const { return n_processes_; }
  double smallest_surface_cell_nm() const { return smallest_surface_cell_; }
  const ContactProblemParameters& parameters() const { return prm_; }

  /// Solves for equilibrium with ℓ = s + κ u_pole = `control`, starting from the current state
  /// (which should satisfy the constraint; see predict()). Leaves the state unchanged on failure.
  NewtonResult solve(double control, double kappa, const NewtonControls& c);
  /// Moves the state to a predicted one on the constraint ℓ = control: secant extrapolation
  /// from the previous accepted state if given (factor t = Δℓ_new/Δℓ_old), else rigid translation.
  void predict_rigid(double control, double kappa);
  void predict_secant(const dealii::Vector<double>& previous, double previous_s, double t);

  double control(double kappa) const { return s_ + kappa * solution_[pole_dof_]; }
  const dealii::Vector<double>& solution() const { return solution_; }
  double equator_displacement() const { return s_; }
  void set_state(const dealii::Vector<double>& u, double s) { solution_ = u; s_ = s; }

  ContactState state() const;
  /// deformed mesh as VTU (for inspection)
  void write_vtu(const std::string& path) const;

 private:
  void setup_system();
  void build_quadrature_cache();
  /// Quadrature point q of cell c under the nodal displacements u: cached reference data and
  /// the current deformation gradient and gap.
  struct PointState {
    const dealii::Point<2>* X;              // reference position
    double R, weight;                        // reference radius, JxW·2πR
    const double* N;                         // shape values of the cell's dofs
    const dealii::Tensor<1, 2>* grad_N;      // their gradients (of each dof's component)
    dealii::Tensor<2, 3> F;
    double gap;                              // current height above the plane
  };
  PointState point_state(const dealii::Vector<double>& u, unsigned c, unsigned q) const;
  /// Assembles the condensed residual r_f (and, if `with_matrix`, K_ff and t_f = K_f·e).
  /// Returns false if some quadrature point is in a non-physical state (J ≤ 0, gap ≤ 0).
  bool assemble(const dealii::Vector<double>& u, bool with_matrix);
  double residual_norm() const;
  /// Whether this process assembles `cell` (all cells on one process).
  template <typename Cell>
  bool owns(const Cell& cell) const { return cell->subdomain_id() == this_process_; }
  /// Sums `n` doubles over the processes; afterwards every process holds the same bits.
  void sum_over_processes(double* values, std::size_t n) const;

  ContactProblemParameters prm_;
  MPI_Comm comm_;
  unsigned n_processes_ = 1, this_process_ = 0;
  RowPartition rows_;  // this process's rows of the Newton system
  std::unique_ptr<ElasticLaw> material_;
  LJHalfSpace adhesion_;
  dealii::Triangulation<2> triangulation_;
  dealii::FESystem<2> fe_;
  dealii::MappingQ<2> mapping_;
  dealii::QGauss<2> quadrature_;
  dealii::DoFHandler<2> dof_handler_;
  dealii::AffineConstraints<double> hanging_, newton_constraints_;
  dealii::SparsityPattern sparsity_;
  dealii::SparseMatrix<double> tangent_;
  std::unique_ptr<LinearSolver> solver_;
  dealii::Vector<double> solution_, residual_, equator_coupling_, equator_unit_;
  std::vector<dealii::types::global_dof_index> surface_dofs_r_, surface_dofs_z_;  // paired by node
  std::vector<dealii::Point<2>> surface_points_;
  // Per cell of this process and quadrature point, computed once (the reference configuration
  // never changes): dofs, reference point X, weight JxW·2πR, shape values and gradients of each
  // dof's component.
  unsigned n_dofs_cell_ = 0, n_q_ = 0, n_cached_cells_ = 0;
  std::vector<unsigned> component_;  // component of each local dof
  std::vector<dealii::types::global_dof_index> cache_dofs_;
  std::vector<dealii::Point<2>> cache_X_;
  std::vector<double> cache_w_, cache_N_;
  std::vector<dealii::Tensor<1, 2>> cache_grad_;
  dealii::types::global_dof_index pole_dof_ = 0;
  double s_ = 0.0;
  double smallest_surface_cell_ = 0.0;
};

}  // namespace madem::fe
