#include "madem_fe/sphere_plane_contact.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "madem_fe/axisymmetric.h"

namespace madem::fe {

using namespace dealii;
namespace {
constexpr double two_pi = 2.0 * 3.141592653589793238462643383279502884;

}  // namespace

SpherePlaneContact::SpherePlaneContact(const ContactProblemParameters& p, MPI_Comm comm)
    : prm_(p),
      comm_(comm),
      n_processes_(Utilities::MPI::n_mpi_processes(comm)),
      this_process_(Utilities::MPI::this_mpi_process(comm)),
      material_(make_elastic_law(p.elastic_law, p.youngs_modulus_GPa, p.poisson_ratio)),
      adhesion_(p.work_of_adhesion, p.equilibrium_gap_nm),
      fe_(FE_Q<2>(p.degree), 2),
      mapping_(p.degree),
      quadrature_(p.degree + 1),
      dof_handler_(triangulation_),
      solver_(make_linear_solver(p.linear_solver, comm)) {
  make_graded_hemisphere(triangulation_, p.mesh);
  setup_system();
}

void SpherePlaneContact::sum_over_processes(double* values, const std::size_t n) const {
  if (n_processes_ == 1) return;
  const int count = static_cast<int>(n);
  if (this_process_ == 0) MPI_Reduce(MPI_IN_PLACE, values, count, MPI_DOUBLE, MPI_SUM, 0, comm_);
  else MPI_Reduce(values, nullptr, count, MPI_DOUBLE, MPI_SUM, 0, comm_);
  MPI_Bcast(values, count, MPI_DOUBLE, 0, comm_);
}

void SpherePlaneContact::setup_system() {
  // several processes: cells split in z-order (the same on every process), dofs numbered by
  // subdomain so that each process owns a contiguous block of rows
  if (n_processes_ > 1) GridTools::partition_triangulation_zorder(n_processes_, triangulation_);
  dof_handler_.distribute_dofs(fe_);
  if (n_processes_ > 1) DoFRenumbering::subdomain_wise(dof_handler_);
  const FEValuesExtractors::Scalar ur(0), uz(1);
  const ComponentMask mask_r = fe_.component_mask(ur), mask_z = fe_.component_mask(uz);

  // hanging nodes and the symmetry axis (u_r = 0): part of every state
  hanging_.clear();
  DoFTools::make_hanging_node_constraints(dof_handler_, hanging_);
  VectorTools::interpolate_boundary_values(mapping_, dof_handler_, axis_boundary, Functions::ZeroFunction<2>(2),
                                           hanging_, mask_r);
  hanging_.close();
  // Newton increments additionally keep the equator fixed (its motion is the bordered unknown Δs)
  newton_constraints_.clear();
  newton_constraints_.merge(hanging_);
  VectorTools::interpolate_boundary_values(mapping_, dof_handler_, equator_boundary, Functions::ZeroFunction<2>(2),
                                           newton_constraints_, mask_z);
  newton_constraints_.close();

  equator_unit_.reinit(dof_handler_.n_dofs());
  for (const auto i : DoFTools::extract_boundary_dofs(dof_handler_, mask_z, {equator_boundary})) equator_unit_[i] = 1.0;
  hanging_.distribute(equator_unit_);

  DynamicSparsityPattern dsp(dof_handler_.n_dofs());
  DoFTools::make_sparsity_pattern(dof_handler_, dsp, newton_constraints_, false);
  sparsity_.copy_from(dsp);
  tangent_.reinit(sparsity_);
  // this process's rows: the owned block, and every row its cells write (with the masters of
  // constrained dofs, where distribute_local_to_global moves their entries)
  rows_ = RowPartition::serial(dof_handler_.n_dofs());
  if (n_processes_ > 1) {
    rows_.first_owned = 0;
    for (unsigned p = 0; p < this_process_; ++p)
      rows_.first_owned += DoFTools::count_dofs_with_subdomain_association(dof_handler_, p);
    rows_.n_owned = DoFTools::count_dofs_with_subdomain_association(dof_handler_, this_process_);
    std::vector<bool> touched(dof_handler_.n_dofs(), false);
    std::vector<types::global_dof_index> local(fe_.n_dofs_per_cell());
    for (const auto& cell : dof_handler_.active_cell_iterators()) {
      if (!owns(cell)) continue;
      cell->get_dof_indices(local);
      for (const auto i : local) {
        touched[i] = true;
        if (const auto* entries = newton_constraints_.get_constraint_entries(i))
          for (const auto& [master, weight] : *entries) touched[master] = true;
      }
    }
    rows_.contributed.clear();
    for (types::global_dof_index i = 0; i < touched.size(); ++i)
      if (touched[i]) rows_.contributed.push_back(i);
  }
  solution_.reinit(dof_handler_.n_dofs());
  residual_.reinit(dof_handler_.n_dofs());
  equator_coupling_.reinit(dof_handler_.n_dofs());
  s_ = 0.0;
  build_quadrature_cache();

  // surface nodes (r-dof, z-dof, reference point), the pole, the finest surface cell
  std::map<types::global_dof_index, Point<2>> support;
  DoFTools::map_dofs_to_support_points(mapping_, dof_handler_, support);
  const double R = prm_.mesh.radius_nm;
  const Point<2> centre(0.0, R + prm_.mesh.initial_gap_nm), pole(0.0, prm_.mesh.initial_gap_nm);
  std::map<types::global_dof_index, types::global_dof_index> z_to_r;
  std::vector<types::global_dof_index> local(fe_.n_dofs_per_cell());
  smallest_surface_cell_ = R;
  for (const auto& cell : dof_handler_.active_cell_iterators()) {
    if (!cell->at_boundary()) continue;
    cell->get_dof_indices(local);
    for (unsigned i = 0; i < fe_.n_dofs_per_cell(); ++i) {
      const auto [comp, base] = fe_.system_to_component_index(i);
      if (comp != 1 || std::abs(support[local[i]].distance(centre) - R) > 1e-7 * R) continue;
      for (unsigned j = 0; j < fe_.n_dofs_per_cell(); ++j)
        if (fe_.system_to_component_index(j) == std::make_pair(0u, base)) z_to_r[local[i]] = local[j];
    }
    for (const auto& face : cell->face_iterators())
      if (face->at_boundary() && face->boundary_id() == surface_boundary)
        smallest_surface_cell_ = std::min(smallest_surface_cell_, cell->diameter() / std::sqrt(2.0));
  }
  std::vector<std::pair<double, types::global_dof_index>> by_radius;
  for (const auto& [z, r] : z_to_r) by_radius.emplace_back(support[z][0], z);
  std::sort(by_radius.begin(), by_radius.end());
  surface_dofs_r_.clear();
  surface_dofs_z_.clear();
  surface_points_.clear();
  for (const auto& [radius, z] : by_radius) {
    surface_dofs_z_.push_back(z);
    surface_dofs_r_.push_back(z_to_r[z]);
    surface_points_.push_back(support[z]);
  }
  AssertThrow(!surface_points_.empty() && surface_points_.front().distance(pole) < 1e-7 * R,
              ExcMessage("sphere mesh: no degree of freedom at the south pole"));
  pole_dof_ = surface_dofs_z_.front();
}

void SpherePlaneContact::build_quadrature_cache() {
  FEValues<2> fev(mapping_, fe_, quadrature_, update_values | update_gradients | update_quadrature_points | update_JxW_values);
  n_dofs_cell_ = fe_.n_dofs_per_cell();
  n_q_ = quadrature_.size();
  component_.resize(n_dofs_cell_);
  for (unsigned i = 0; i < n_dofs_cell_; ++i) component_[i] = fe_.system_to_component_index(i).first;
  std::size_t nc = 0;
  for (const auto& cell : dof_handler_.active_cell_iterators()) nc += owns(cell) ? 1 : 0;
  n_cached_cells_ = static_cast<unsigned>(nc);
  cache_dofs_.resize(nc * n_dofs_cell_);
  cache_X_.resize(nc * n_q_);
  cache_w_.resize(nc * n_q_);
  cache_N_.resize(nc * n_q_ * n_dofs_cell_);
  cache_grad_.resize(nc * n_q_ * n_dofs_cell_);
  std::vector<types::global_dof_index> dofs(n_dofs_cell_);
  unsigned c = 0;
  for (const auto& cell : dof_handler_.active_cell_iterators()) {
    if (!owns(cell)) continue;
    fev.reinit(cell);
    cell->get_dof_indices(dofs);
    std::copy(dofs.begin(), dofs.end(), cache_dofs_.begin() + c * n_dofs_cell_);
    for (unsigned q = 0; q < n_q_; ++q) {
      const Point<2>& X = fev.quadrature_point(q);
      cache_X_[c * n_q_ + q] = X;
      cache_w_[c * n_q_ + q] = fev.JxW(q) * two_pi * X[0];  // dV = 2πR dA
      for (unsigned i = 0; i < n_dofs_cell_; ++i) {
        const std::size_t k = (std::size_t(c) * n_q_ + q) * n_dofs_cell_ + i;
        cache_N_[k] = fev.shape_value_component(i, q, component_[i]);
        cache_grad_[k] = fev.shape_grad_component(i, q, component_[i]);
      }
    }
    ++c;
  }
}

SpherePlaneContact::PointState SpherePlaneContact::point_state(const Vector<double>& u, unsigned c, unsigned q) const {
  const std::size_t base = (std::size_t(c) * n_q_ + q) * n_dofs_cell_;
  const types::global_dof_index* dofs = &cache_dofs_[std::size_t(c) * n_dofs_cell_];
  Tensor<2, 2> H;
  Tensor<1, 2> value;
  for (unsigned i = 0; i < n_dofs_cell_; ++i) {
    const double ui = u[dofs[i]];
    const unsigned k = component_[i];
    value[k] += ui * cache_N_[base + i];
    H[k][0] += ui * cache_grad_[base + i][0];
    H[k][1] += ui * cache_grad_[base + i][1];
  }
  const Point<2>& X = cache_X_[c * n_q_ + q];
  return {&X, X[0], cache_w_[c * n_q_ + q], &cache_N_[base], &cache_grad_[base],
          axisymmetric_deformation_gradient(H, value[0], X[0]), X[1] + value[1]};
}

bool SpherePlaneContact::assemble(const Vector<double>& u, const bool with_matrix) {
  const unsigned n = n_dofs_cell_;
  FullMatrix<double> cell_matrix(n, n);
  Vector<double> cell_residual(n), cell_unit(n), cell_coupling(n);
  std::vector<types::global_dof_index> dofs(n);
  // A : δF_j, only the entries δF_i picks: (c,0), (c,1) for c ∈ {r, z} and (2,2), per dof j
  std::vector<double> AdF(5 * n);
  if (with_matrix) {
    tangent_ = 0.0;
    equator_coupling_ = 0.0;
  }
  residual_ = 0.0;
  bool physical = true;  // every process finishes its loop and learns the others' verdict
  for (unsigned c = 0; c < n_cached_cells_ && physical; ++c) {
    std::copy_n(cache_dofs_.begin() + std::size_t(c) * n, n, dofs.begin());
    cell_residual = 0.0;
    if (with_matrix) cell_matrix = 0.0;
    for (unsigned q = 0; q < n_q_; ++q) {
      const PointState pt = point_state(u, c, q);
      const Tensor<2, 3>& F = pt.F;
      const double R = pt.R, w = pt.weight, gap = pt.gap, J = determinant(F);
      const double* N = pt.N;
      const Tensor<1, 2>* G = pt.grad_N;
      if (!(J > 0.0) || !(gap > 0.05 * prm_.equilibrium_gap_nm)) {
        physical = false;
        break;
      }
      const Tensor<2, 3> P = material_->first_piola_kirchhoff(F);
      const double dphi = adhesion_.energy_density_derivative(gap);  // β1,0 Φ′(g): b0 = −dphi e_z
      // δF of dof i has the entries (c_i,0) = ∂N/∂R, (c_i,1) = ∂N/∂Z and, for c_i = r, (2,2) = N/R
      for (unsigned i = 0; i < n; ++i) {
        const unsigned ci = component_[i];
        double r = P[ci][0] * G[i][0] + P[ci][1] * G[i][1];
        r += ci == 0 ? P[2][2] * N[i] / R : dphi * N[i];
        cell_residual(i) += r * w;
      }
      if (!with_matrix) continue;
      const Tensor<4, 3> A = material_->tangent(F);
      const double d2phi = adhesion_.energy_density_second_derivative(gap);  // LJ stiffness (n = e_z)
      constexpr unsigned used[5][2] = {{0, 0}, {0, 1}, {1, 0}, {1, 1}, {2, 2}};
      for (unsigned j = 0; j < n; ++j) {
        const unsigned cj = component_[j];
        for (unsigned e = 0; e < 5; ++e) {
          const unsigned a = used[e][0], b = used[e][1];
          double v = A[a][b][cj][0] * G[j][0] + A[a][b][cj][1] * G[j][1];
          if (cj == 0) v += A[a][b][2][2] * N[j] / R;
          AdF[5 * j + e] = v;
        }
      }
      for (unsigned i = 0; i < n; ++i) {
        const unsigned ci = component_[i];
        const double Gi0 = G[i][0], Gi1 = G[i][1], Ni = N[i];
        double* row = &cell_matrix(i, 0);
        if (ci == 0) {
          for (unsigned j = 0; j <= i; ++j) {
            const double* adf = &AdF[5 * j];
            double k = adf[0] * Gi0 + adf[1] * Gi1;
            k += adf[4] * Ni / R;
            row[j] += k * w;
          }
        } else {
          for (unsigned j = 0; j <= i; ++j) {
            const double* adf = &AdF[5 * j];
            double k = adf[2] * Gi0 + adf[3] * Gi1;
            if (component_[j] == 1) k += d2phi * Ni * N[j];
            row[j] += k * w;
          }
        }
      }
    }
    if (!physical) break;
    if (with_matrix) {
      for (unsigned i = 0; i < n; ++i)
        for (unsigned j = i + 1; j < n; ++j) cell_matrix(i, j) = cell_matrix(j, i);
      for (unsigned i = 0; i < n; ++i) cell_unit(i) = equator_unit_[dofs[i]];
      cell_matrix.vmult(cell_coupling, cell_unit);
      newton_constraints_.distribute_local_to_global(cell_matrix, cell_residual, dofs, tangent_, residual_);
      newton_constraints_.distribute_local_to_global(cell_coupling, dofs, equator_coupling_);
    } else {
      newton_constraints_.distribute_local_to_global(cell_residual, dofs, residual_);
    }
  }
  if (n_processes_ > 1) {
    int ok = physical ? 1 : 0;
    MPI_Allreduce(MPI_IN_PLACE, &ok, 1, MPI_INT, MPI_MIN, comm_);
    if (!ok) return false;
    sum_over_processes(residual_.begin(), residual_.size());
    if (with_matrix) sum_over_processes(equator_coupling_.begin(), equator_coupling_.size());
  }
  return physical;
}

double SpherePlaneContact::residual_norm() const { return residual_.l2_norm(); }

void SpherePlaneContact::predict_rigid(const double control, const double kappa) {
  // translate the whole body so that ℓ = s + κ u_pole reaches `control`
  const double shift = (control - this->control(kappa)) / (1.0 + kappa);
  Vector<double> ez(dof_handler_.n_dofs());
  std::vector<types::global_dof_index> dofs(fe_.n_dofs_per_cell());
  for (const auto& cell : dof_handler_.active_cell_iterators()) {
    cell->get_dof_indices(dofs);
    for (unsigned i = 0; i < dofs.size(); ++i)
      if (fe_.system_to_component_index(i).first == 1) ez[dofs[i]] = 1.0;
  }
  solution_.add(shift, ez);
  s_ += shift;
}

void SpherePlaneContact::predict_secant(const Vector<double>& previous, const double previous_s, const double t) {
  Vector<double> step(solution_);
  step -= previous;
  solution_.add(t, step);
  s_ += t * (s_ - previous_s);
}

NewtonResult SpherePlaneContact::solve(const double control, const double kappa, const NewtonControls& c) {
  // Newton with a chord option: the factorisation (and b = K⁻¹t) is kept while the residual
  // contracts fast (‖r‖ ratio < 0.25 with full steps), refreshed otherwise.
  Vector<double> u(solution_), a(u.size()), b(u.size()), d(u.size()), trial(u.size());
  double s = s_;
  NewtonResult result;
  double res = 0.0;
  bool refresh = true;
  for (unsigned it = 1; it <= c.max_iterations; ++it) {
    result.iterations = it;
    const double g = control - (s + kappa * u[pole_dof_]);
    if (refresh) {
      if (!assemble(u, true)) return result;
      if (it == 1) res = residual_norm();
      solver_->factorize(tangent_, rows_);
      b = equator_coupling_;
      solver_->solve(b);
      newton_constraints_.distribute(b);
    }
    a = residual_;
    a *= -1.0;
    solver_->solve(a);
    newton_constraints_.distribute(a);
    const double ds = (g - kappa * a[pole_dof_]) / (1.0 - kappa * b[pole_dof_]);
    d = a;
    d.add(-ds, b, ds, equator_unit_);
    // backtracking line search on ‖r_f‖ (the constraint is linear: a partial step keeps (1−α)g)
    double alpha = 1.0, res_trial = 0.0;
    bool accepted = false;
    for (int k = 0; k < 10; ++k, alpha *= 0.5) {
      trial = u;
      trial.add(alpha, d);
      if (assemble(trial, false)) {  // leaves the trial's residual in residual_
        res_trial = residual_norm();
        if (res_trial < res || (res_trial <= c.residual_tolerance_nN && alpha == 1.0)) {
          accepted = true;
          break;
        }
      }
      if (!refresh) break;  // a stale factorisation: refresh before cutting the step
    }
    if (!accepted) {
      if (refresh) return result;
      refresh = true;
      if (!assemble(u, false)) return result;
      continue;
    }
    refresh = alpha < 1.0 || res_trial > 0.25 * res;
    u = trial;
    s += alpha * ds;
    res = res_trial;
    result.residual_nN = res;
    const double update = alpha * d.linfty_norm();
    const double g_after = control - (s + kappa * u[pole_dof_]);
    // converged: residual below tolerance with a small last update, or — for very stiff
    // spheres whose residual floor (round-off of the internal forces) lies above the
    // tolerance — an update at round-off level with a residual within 10³ of the tolerance
    const bool on_constraint = std::abs(g_after) <= 1e-12 * (1.0 + std::abs(control));
    const bool small_residual = res <= c.residual_tolerance_nN &&
        update <= std::max(c.update_tolerance_nm, 1e3 * c.update_tolerance_nm * (res / c.residual_tolerance_nN));
    const bool stagnated = update <= 1e-3 * c.update_tolerance_nm && res <= 1e3 * c.residual_tolerance_nN;
    if (on_constraint && (small_residual || stagnated)) {
      result.converged = true;
      solution_ = u;
      s_ = s;
      return result;
    }
  }
  return result;
}

ContactState SpherePlaneContact::state() const {
  const unsigned n = n_dofs_cell_;
  ContactState st;
  double reaction = 0.0;
  for (unsigned c = 0; c < n_cached_cells_; ++c) {
    const types::global_dof_index* dofs = &cache_dofs_[std::size_t(c) * n];
    for (unsigned q = 0; q < n_q_; ++q) {
      const PointState pt = point_state(solution_, c, q);
      const Tensor<2, 3>& F = pt.F;
      const double w = pt.weight, gap = pt.gap;
      const double* N = pt.N;
      const Tensor<1, 2>* G = pt.grad_N;
      const Tensor<2, 3> P = material_->first_piola_kirchhoff(F);
      const double dphi = adhesion_.energy_density_derivative(gap);
      st.body_force_nN += -dphi * w;
      st.elastic_energy_aJ += material_->energy_density(F) * w;
      st.interaction_energy_aJ += adhesion_.energy_density(gap) * w;
      const Tensor<2, 3> E = 0.5 * (transpose(F) * F - unit_symmetric_tensor<3>());
      st.max_green_strain = std::max(st.max_green_strain, E.norm());
      // unconstrained residual summed over the equator's z-dofs = the support's reaction
      for (unsigned i = 0; i < n; ++i)
        if (component_[i] == 1 && equator_unit_[dofs[i]] != 0.0)
          reaction += equator_unit_[dofs[i]] * (P[1][0] * G[i][0] + P[1][1] * G[i][1] + dphi * N[i]) * w;
    }
  }
  if (n_processes_ > 1) {
    double sums[4] = {st.body_force_nN, st.elastic_energy_aJ, st.interaction_energy_aJ, reaction};
    sum_over_processes(sums, 4);
    st.body_force_nN = sums[0];
    st.elastic_energy_aJ = sums[1];
    st.interaction_energy_aJ = sums[2];
    reaction = sums[3];
    MPI_Allreduce(MPI_IN_PLACE, &st.max_green_strain, 1, MPI_DOUBLE, MPI_MAX, comm_);
  }
  st.reaction_nN = -reaction;
  st.equator_displacement_nm = s_;
  st.pole_displacement_nm = solution_[pole_dof_];
  st.approach_nm = prm_.equilibrium_gap_nm - prm_.mesh.initial_gap_nm - s_;
  // contact radius: first surface node (from the pole outward) whose gap exceeds z0
  const double z0 = prm_.equilibrium_gap_nm;
  st.min_gap_nm = std::numeric_limits<double>::infinity();
  double prev_r = 0.0, prev_gap = 0.0;
  bool found = false;
  for (std::size_t k = 0; k < surface_points_.size(); ++k) {
    const double r = surface_points_[k][0] + solution_[surface_dofs_r_[k]];
    const double gap = surface_points_[k][1] + solution_[surface_dofs_z_[k]];
    st.min_gap_nm = std::min(st.min_gap_nm, gap);
    if (!found && gap > z0) {
      found = true;
      st.contact_radius_nm = k == 0 ? 0.0 : prev_r + (z0 - prev_gap) / (gap - prev_gap) * (r - prev_r);
    }
    prev_r = r;
    prev_gap = gap;
  }
  return st;
}

void SpherePlaneContact::write_vtu(const std::string& path) const {
  DataOut<2> out;
  out.attach_dof_handler(dof_handler_);
  std::vector<DataComponentInterpretation::DataComponentInterpretation> kind(
      2, DataComponentInterpretation::component_is_part_of_vector);
  out.add_data_vector(solution_, std::vector<std::string>(2, "displacement"), DataOut<2>::type_dof_data, kind);
  out.build_patches(mapping_, prm_.degree);
  std::ofstream f(path);
  AssertThrow(f, ExcMessage("cannot write " + path));
  out.write_vtu(f);
}

}  // namespace madem::fe
