#include "madem_fe/calibration.h"

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "madem/contact_theory/hertz.hpp"
#include "madem/error.hpp"
#include "madem/table/branch_builder.hpp"
#include "madem/table/error_estimates.hpp"
#include "madem/table/pair_spec.hpp"
#include "madem/table/scales.hpp"
#include "madem/table/table_io.hpp"
#include "madem/units.hpp"
#include "madem_fe/elastic_law.h"
#include "madem_fe/linear_solver.h"

namespace madem::fe {
namespace ct = madem::contact_theory;
using units::pi;

const config::Schema& fe_calibration_schema() {
  using namespace config;
  static const Schema adhesion{"adhesion",
                               {required_real("work_of_adhesion_mJ_per_m2", 0.0, 1e4, "reference work of adhesion w_ref", true),
                                optional_real("work_of_adhesion_scale", 1.0, 0.0, 100.0, "w = scale × w_ref", true),
                                optional_real("equilibrium_gap_nm", constants::default_equilibrium_gap_nm, 0.0, 10.0,
                                              "LJ equilibrium gap z0 (r0 = 15^{1/6} z0)", true)}};
  static const Schema pair{"pair",
                           table::with_keys(table::pair_body_keys(), {
                            optional_real("max_force_nN", 2000.0, 0.0, 1e7, "trace compression up to this load ...", true),
                            optional_real("max_approach_over_radius", 0.3, 0.0, 0.8, "... or this approach/R*", true),
                            optional_real("fe_poisson_ratio", -2.0, -2.0, 0.499,
                                          "ν of the FE sphere in (−1, 0.499] (default: body1's); E_FE = E*(1−ν²)"),
                            optional_choice("fe_material", "neo_hookean", elastic_law_names(),
                                            "elastic law of the FE sphere: finite-strain neo_hookean (production) or "
                                            "small-strain linear_elastic (the control for finite-strain effects)")})};
  static const Schema mesh{"mesh",
                           {optional_real("surface_element_over_z0", 0.33, 0.01, 5.0, "surface cell size / z0 in the contact zone", true),
                            optional_real("fine_zone_factor", 1.5, 0.1, 10.0, "fine zone = factor × √(R δ_max) along the surface", true),
                            optional_real("grading", 0.35, 0.05, 2.0, "cell size growth per unit distance from the fine zone", true),
                            optional_integer("degree", 2, 1, 4, "polynomial degree of the elements")}};
  static const Schema solver{"solver",
                             {optional_real("path_control_kappa", 4.0, 0.0, 1e4, "κ in ℓ = s + κ u_pole"),
                              optional_real("max_kappa", 256.0, 0.0, 1e6, "κ is doubled up to this when steps fail"),
                              optional_real("step_arclength", 0.04, 1e-4, 1.0, "path step in (asinh δ/δ_s, asinh F/F_s)", true),
                              optional_real("max_pole_step_over_z0", 0.1, 1e-3, 10.0, "path step at the pole / z0", true),
                              optional_real("residual_tolerance", 1e-9, 1e-14, 1e-3, "Newton tolerance on ‖r‖ / πwR*", true),
                              optional_integer("max_newton_iterations", 14, 2, 100, "Newton iterations per step"),
                              optional_choice("linear_solver", "petsc_mumps", linear_solver_names(),
                                              "direct solver of the Newton systems (MUMPS through PETSc, or UMFPACK)"),
                              optional_integer("max_steps", 6000, 10, 1000000, "path steps per radius"),
                              optional_real("cutoff_force_fraction", 5e-4, 1e-8, 1e-3,
                                            "start where the force is this fraction of πwR* (table cutoff ≤ 1e-3)", true)}};
  static const Schema sampling{"sampling",
                               {optional_integer("samples_per_branch", 400, 16, 100000, "samples stored per branch")}};
  static const Schema error_bars{"error_bars",
                                {optional_real("cell_factor", 2.0, 1.2, 8.0, "coarse run: surface cells this many times larger"),
                                 optional_real("order", 2.0, 0.5, 8.0, "convergence order p in Richardson's |X_h - X_kh| / (k^p - 1)")}};
  static const Schema node_check{"node_check",
                                 {optional_real("force_tolerance", 0.01, 1e-6, 1.0, "largest interpolation error of the force / max(πwR*, |F|)"),
                                  optional_real("jump_tolerance_over_z0", 0.1, 1e-6, 10.0, "largest interpolation error of the jump-in and pull-off approach / z0"),
                                  optional_integer("max_refinements", 2, 0, 6, "times a failing interval may be split at its midpoint")}};
  static const Schema root{"fe_contact specification",
                           {required_integer("version", 1, 1, "input format version"),
                            optional_string("description", "", "free text stored in the table"),
                            required_section("adhesion", adhesion, "Sauer–Li LJ adhesion, given as (w, z0)"),
                            required_section_map("materials", table::material_schema(), "elastic materials by name ('rigid' is predefined)"),
                            required_section_list("pairs", pair, "material pairs to tabulate"),
                            optional_section("mesh", mesh, "graded hemisphere mesh"),
                            optional_section("solver", solver, "path following and Newton controls"),
                            optional_section("sampling", sampling, "table resolution"),
                            optional_section("error_bars", error_bars, "mesh error bars per radius (a coarse run of each; format 1.1)"),
                            optional_section("node_check", node_check, "check (and refine) the radius spacing against direct midpoint runs"),
                            optional_string("output", "", "output HDF5 file (the command line may override)")}};
  return root;
}

FeCalibrationSpec fe_calibration_spec_from(config::Document& doc) {
  const YAML::Node& r = doc.root();
  FeCalibrationSpec s;
  s.description = config::string(r, "description");
  s.output = config::string(r, "output");
  const YAML::Node& a = r["adhesion"];
  s.work_of_adhesion = config::real(a, "work_of_adhesion_mJ_per_m2") * units::mJ_per_m2 * config::real(a, "work_of_adhesion_scale");
  s.equilibrium_gap_nm = config::real(a, "equilibrium_gap_nm");
  const YAML::Node& m = r["mesh"];
  s.mesh.surface_element_over_z0 = config::real(m, "surface_element_over_z0");
  s.mesh.fine_zone_factor = config::real(m, "fine_zone_factor");
  s.mesh.grading = config::real(m, "grading");
  s.mesh.degree = static_cast<unsigned>(config::integer(m, "degree"));
  const YAML::Node& so = r["solver"];
  s.path.kappa = config::real(so, "path_control_kappa");
  s.path.max_kappa = std::max(s.path.kappa, config::real(so, "max_kappa"));
  s.path.step_arclength = config::real(so, "step_arclength");
  s.path.max_pole_step_over_z0 = config::real(so, "max_pole_step_over_z0");
  s.residual_tolerance_over_force_scale = config::real(so, "residual_tolerance");
  s.linear_solver = config::string(so, "linear_solver");
  s.path.newton.max_iterations = static_cast<unsigned>(config::integer(so, "max_newton_iterations"));
  s.path.max_steps = static_cast<unsigned>(config::integer(so, "max_steps"));
  s.cutoff_force_fraction = config::real(so, "cutoff_force_fraction");
  s.samples_per_branch = static_cast<std::size_t>(config::integer(r["sampling"], "samples_per_branch"));
  if (const YAML::Node& e = r["error_bars"]; e.IsDefined()) {
    s.error_bars.enabled = true;
    s.error_bars.cell_factor = config::real(e, "cell_factor");
    s.error_bars.order = config::real(e, "order");
  }
  if (const YAML::Node& n = r["node_check"]; n.IsDefined()) {
    s.node_check.enabled = true;
    s.node_check.force_tolerance = config::real(n, "force_tolerance");
    s.node_check.jump_tolerance_over_z0 = config::real(n, "jump_tolerance_over_z0");
    s.node_check.max_refinements = static_cast<unsigned>(config::integer(n, "max_refinements"));
  }

  const table::MaterialMap materials = table::read_materials(doc, r["materials"]);
  table::check_unique_pair_names(doc, r["pairs"]);
  for (const YAML::Node& p : r["pairs"]) {
    FePairSpec ps;
    table::PairBodies b = table::read_pair_bodies(doc, p, materials);
    ps.name = std::move(b.name);
    ps.body1 = b.body1;
    ps.body2 = b.body2;
    ps.radii_nm = std::move(b.radii_nm);
    ps.max_force_nN = config::real(p, "max_force_nN");
    ps.max_approach_over_radius = config::real(p, "max_approach_over_radius");
    const double nu = config::real(p, "fe_poisson_ratio");
    ps.fe_poisson_ratio = nu < -1.0 ? (std::isinf(ps.body1.youngs_modulus_GPa) ? ps.body2.poisson_ratio : ps.body1.poisson_ratio) : nu;
    ps.fe_material = config::string(p, "fe_material");
    if (!(ps.fe_poisson_ratio > -1.0 && ps.fe_poisson_ratio <= 0.499)) {
      // at the key if given, else at the Poisson ratio of the material it was taken from
      const bool given = nu >= -1.0;
      const std::string body = config::string(p, std::isinf(ps.body1.youngs_modulus_GPa) ? "body2" : "body1");
      const YAML::Node mats = r["materials"];
      const auto at = [&]() -> YAML::Node {
        if (given) return p["fe_poisson_ratio"];
        if (mats[body].IsDefined() && mats[body]["poisson_ratio"].IsDefined()) return mats[body]["poisson_ratio"];
        return p;
      };
      doc.add_error(at(), config::ErrorCode::out_of_range,
                    given ? "FE Poisson ratio must lie in (-1, 0.499]"
                          : "FE Poisson ratio (taken from material '" + body + "', as fe_poisson_ratio is not given) must lie "
                            "in (-1, 0.499]: set pairs[].fe_poisson_ratio");
    }
    s.pairs.push_back(std::move(ps));
  }
  doc.throw_if_any();
  return s;
}

double separated_start_gap_nm(double R, double w, double z0, double fraction) {
  const double A = 16.0 * pi * w * z0 * z0;  // Hamaker constant [aJ]
  auto f_over_scale = [&](double D) { return 2.0 * A * R * R * R / (3.0 * D * D * (D + 2.0 * R) * (D + 2.0 * R)) / (pi * w * R); };
  double lo = z0, hi = z0;
  while (f_over_scale(hi) > fraction) hi *= 2.0;
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    (f_over_scale(mid) > fraction ? lo : hi) = mid;
  }
  return hi;
}

namespace {
/// How mesh_info names the FE sphere's law (tables made before the registry say Neo-Hookean).
std::string elastic_law_label(const std::string& name) {
  return name == "neo_hookean" ? "Neo-Hookean" : "elastic law " + name + ",";
}

double max_approach_nm(const FePairSpec& pair, double E_star, double w, double R) {
  // Hertz at F + 2πwR bounds the adhesive curves from above in δ for a given load
  const double d_load = ct::hertz::approach_from_force_nm(R, E_star, pair.max_force_nN + 2.0 * pi * w * R);
  return std::min(d_load, pair.max_approach_over_radius * R);
}
}  // namespace

ContactProblemParameters problem_parameters(const FeCalibrationSpec& spec, const FePairSpec& pair, double R, double cell_factor) {
  const double E_star = ct::effective_modulus_GPa(pair.body1, pair.body2);
  ContactProblemParameters p;
  p.youngs_modulus_GPa = E_star * (1.0 - pair.fe_poisson_ratio * pair.fe_poisson_ratio);
  p.poisson_ratio = pair.fe_poisson_ratio;
  p.elastic_law = pair.fe_material;
  p.work_of_adhesion = spec.work_of_adhesion;
  p.equilibrium_gap_nm = spec.equilibrium_gap_nm;
  p.degree = spec.mesh.degree;
  p.linear_solver = spec.linear_solver;
  p.mesh.radius_nm = R;
  p.mesh.initial_gap_nm = separated_start_gap_nm(R, spec.work_of_adhesion, spec.equilibrium_gap_nm, spec.cutoff_force_fraction);
  p.mesh.surface_element_nm = cell_factor * spec.mesh.surface_element_over_z0 * spec.equilibrium_gap_nm;
  const double d_max = max_approach_nm(pair, E_star, spec.work_of_adhesion, R);
  p.mesh.fine_zone_radius_nm = std::min(0.95 * 0.5 * pi * R, spec.mesh.fine_zone_factor * std::sqrt(R * std::max(d_max, spec.equilibrium_gap_nm)));
  p.mesh.grading = spec.mesh.grading;
  return p;
}

RadiusResult compute_radius(const FeCalibrationSpec& spec, const FePairSpec& pair, double R, const RadiusProgress& progress,
                            MPI_Comm comm, double cell_factor) {
  const auto t0 = std::chrono::steady_clock::now();
  const ContactProblemParameters prm = problem_parameters(spec, pair, R, cell_factor);
  SpherePlaneContact problem(prm, comm);
  const double E_star = ct::effective_modulus_GPa(pair.body1, pair.body2);
  const table::Scales sc = table::scales_for(E_star, spec.work_of_adhesion, R);
  PathControls controls = spec.path;
  controls.newton.residual_tolerance_nN = spec.residual_tolerance_over_force_scale * sc.force_nN;
  controls.newton.update_tolerance_nm = 1e-9 * spec.equilibrium_gap_nm;
  controls.initial_step_nm = 0.05 * sc.approach_nm;
  controls.min_step_nm = 1e-7 * sc.approach_nm;
  PathTarget target{pair.max_force_nN, max_approach_nm(pair, E_star, spec.work_of_adhesion, R), sc.force_nN, sc.approach_nm};

  RadiusResult out;
  out.n_cells = problem.n_cells();
  out.n_dofs = problem.n_dofs();
  out.smallest_surface_cell_nm = problem.smallest_surface_cell_nm();
  out.n_processes = problem.n_processes();
  out.path = trace_equilibrium_path(problem, controls, target, [&](const ContactState& st, unsigned step) {
    if (progress) progress(pair.name, R, st, step);
  });

  // diagnostics: force = reaction, and the FE energy against ∫F dδ along the path
  std::vector<table::PathPoint> path;
  std::size_t onset = 0;
  double integral = 0.0, energy_range = sc.energy_aJ();
  const auto& S = out.path.states;
  const double pi0 = S.front().elastic_energy_aJ + S.front().interaction_energy_aJ;
  for (std::size_t k = 0; k < S.size(); ++k) {
    if (k > 0) integral += 0.5 * (S[k].body_force_nN + S[k - 1].body_force_nN) * (S[k].approach_nm - S[k - 1].approach_nm);
    const double pi_fe = S[k].elastic_energy_aJ + S[k].interaction_energy_aJ - pi0;
    energy_range = std::max(energy_range, std::abs(integral));
    out.max_energy_mismatch = std::max(out.max_energy_mismatch, std::abs(pi_fe - integral));
    out.max_reaction_mismatch = std::max(out.max_reaction_mismatch, std::abs(S[k].body_force_nN - S[k].reaction_nN) / sc.force_nN);
    if (onset == 0 && S[k].contact_radius_nm > 0.0) onset = k;
    path.push_back({S[k].approach_nm, S[k].body_force_nN, S[k].contact_radius_nm});
  }
  out.max_energy_mismatch /= energy_range;
  out.curves.radius_nm = R;
  const ct::AdhesivePair ap{R, E_star, spec.work_of_adhesion};
  out.curves.tabor_parameter = ct::tabor_parameter(ap, spec.equilibrium_gap_nm);
  out.curves.maugis_parameter = ct::maugis_parameter(ap, ct::lj_peak_stress_GPa(spec.work_of_adhesion, spec.equilibrium_gap_nm));
  table::BranchBuildOptions opt;
  opt.separated_start_nm = path.front().approach_nm;
  opt.samples_per_branch = spec.samples_per_branch;
  opt.contact_onset_index = onset;
  table::build_branches_from_path(path, sc, opt, out.curves);
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ostringstream info;
  info << "fe_sauer_li: " << S.size() << " path points, " << out.path.newton_iterations << " Newton iterations, "
       << out.path.failed_solves << " failed solves, " << out.path.rejected_steps << " rejected steps, final kappa "
       << out.path.final_kappa << "; " << out.n_cells << " cells, " << out.n_dofs << " dofs, smallest surface cell "
       << out.smallest_surface_cell_nm << " nm; max |F_body - F_reaction|/(pi w R) = " << out.max_reaction_mismatch
       << ", max |Pi_FE - int F d delta| / max(F_s delta_s, |int F d delta|) = " << out.max_energy_mismatch << "; " << out.wall_seconds << " s";
  if (out.n_processes > 1) info << " on " << out.n_processes << " MPI processes";
  out.curves.convergence_info = info.str();
  return out;
}

namespace {

table::PairTable pair_header(const FeCalibrationSpec& spec, const FePairSpec& ps) {
  table::PairTable p;
  p.name = ps.name;
  p.body1 = ps.body1;
  p.body2 = ps.body2;
  p.effective_modulus_GPa = ct::effective_modulus_GPa(ps.body1, ps.body2);
  p.work_of_adhesion = spec.work_of_adhesion;
  p.equilibrium_gap_nm = spec.equilibrium_gap_nm;
  p.lj_r0_nm = std::pow(15.0, 1.0 / 6.0) * spec.equilibrium_gap_nm;
  p.lj_energy_density = spec.work_of_adhesion / (std::cbrt(15.0) / 8.0 * pi * std::pow(p.lj_r0_nm, 4));
  p.normal_model = "fe_sauer_li";
  std::ostringstream mi;
  mi << "axisymmetric Q" << spec.mesh.degree << " hemisphere, surface cells " << spec.mesh.surface_element_over_z0
     << " z0 over " << spec.mesh.fine_zone_factor << " sqrt(R delta_max), grading " << spec.mesh.grading
     << ", Gauss " << spec.mesh.degree + 1 << "x" << spec.mesh.degree + 1 << "; " << elastic_law_label(ps.fe_material) << " nu = " << ps.fe_poisson_ratio
     << ", E_FE = E*(1-nu^2); path control l = s + kappa u_pole, kappa0 = " << spec.path.kappa
     << "; linear solver " << spec.linear_solver << " (BLAS " << loaded_blas_library() << ")"
     << "; traced to F = " << ps.max_force_nN << " nN or delta = " << ps.max_approach_over_radius
     << " R*; large strain: the R*/E* mapping of a pair onto one sphere is exact at small strain only, beyond "
        "delta ~ 0.2 R* this sphere is strained more than a pair's two spheres (fe_contact/VALIDATION.md, "
        "'Large deformation')";
  if (spec.node_check.enabled)
    mi << "; radii: " << ps.radii_nm.size() << " log-spaced, then the midpoint of every interval failing the node check "
       << "added (up to " << spec.node_check.max_refinements << " times)";
  p.mesh_info = mi.str();
  if (spec.error_bars.enabled) {
    std::ostringstream m;
    m << "Richardson: every radius again with surface cells " << spec.error_bars.cell_factor << " x "
      << spec.mesh.surface_element_over_z0 << " z0, error = |X_h - X_kh| / (k^p - 1), k = " << spec.error_bars.cell_factor
      << ", p = " << spec.error_bars.order << "; forces at equal delta on the same side of a jump, the jump zone (jump points +- "
      << table::jump_zone_nm << " nm) left out of mesh_error_force_relative";
    p.mesh_error_method = m.str();
  }
  return p;
}

}  // namespace

RadiusRunner serial_runner(const FeCalibrationSpec& spec, const RadiusProgress& progress, const RadiusDone& done) {
  return [&spec, progress, done](const std::vector<RadiusJob>& jobs) {
    std::vector<table::RadiusCurves> out;
    for (const RadiusJob& j : jobs) {
      RadiusResult r = compute_radius(spec, spec.pairs.at(j.pair), j.radius_nm, progress, MPI_COMM_SELF, j.cell_factor);
      if (done) done(j, r);
      out.push_back(std::move(r.curves));
    }
    return out;
  };
}

table::ContactTable make_fe_table(const FeCalibrationSpec& spec, const std::string& resolved_config,
                                  const RadiusProgress& progress, const RadiusDone& done) {
  return make_fe_table(spec, resolved_config, serial_runner(spec, progress, done));
}

table::ContactTable make_fe_table(const FeCalibrationSpec& spec, const std::string& resolved_config, const RadiusRunner& run) {
  table::ContactTable t;
  t.provenance.creator = "fe_contact";
  t.provenance.creator_version = table::madem_version();
  t.provenance.git_commit = table::madem_git_commit();
  t.provenance.created_utc = table::current_utc_iso8601();
  t.provenance.source = "fe";
  t.provenance.input_config = resolved_config;
  t.provenance.description = spec.description;
  const std::size_t n_pairs = spec.pairs.size();
  const double k = spec.error_bars.cell_factor;
  // per pair: the radii so far (R* → curves on the production mesh, and on the coarse one)
  std::vector<std::map<double, table::RadiusCurves>> fine(n_pairs), coarse(n_pairs);
  std::vector<std::map<double, table::NodeCheck>> checks(n_pairs);  // by the interval's low end
  std::vector<table::PairTable> headers;
  for (const auto& ps : spec.pairs) headers.push_back(pair_header(spec, ps));

  // a batch: the jobs, and where each result goes
  std::vector<RadiusJob> jobs;
  auto add_node = [&](std::size_t p, double R, bool computed) {
    if (!computed) jobs.push_back({p, R, 1.0, RadiusRole::node});
    if (spec.error_bars.enabled) jobs.push_back({p, R, k, RadiusRole::coarse});
  };
  auto run_batch = [&]() {
    std::vector<table::RadiusCurves> got = run(jobs);
    AssertThrow(got.size() == jobs.size(), dealii::ExcMessage("fe_contact: the radius runner returned a wrong count"));
    std::vector<std::pair<RadiusJob, table::RadiusCurves>> out;
    for (std::size_t i = 0; i < jobs.size(); ++i) out.emplace_back(jobs[i], std::move(got[i]));
    jobs.clear();
    return out;
  };

  // intervals to check, with the force error of the interval they were split from (0: none)
  struct Interval {
    double low, high, parent_error;
  };
  std::vector<std::vector<Interval>> pending(n_pairs);
  for (std::size_t p = 0; p < n_pairs; ++p) {
    std::vector<double> radii = spec.pairs[p].radii_nm;
    std::sort(radii.begin(), radii.end());
    for (double R : radii) add_node(p, R, false);
    if (spec.node_check.enabled)
      for (std::size_t i = 0; i + 1 < radii.size(); ++i) pending[p].push_back({radii[i], radii[i + 1], 0.0});
  }
  // each round one batch: the radii to add (and their coarse runs), the midpoints to check (a
  // midpoint's run does not depend on the radii; its check does, so they are stored first)
  const double jump_tol = spec.node_check.jump_tolerance_over_z0 * spec.equilibrium_gap_nm;
  for (unsigned level = 0;; ++level) {
    for (std::size_t p = 0; p < n_pairs; ++p)
      for (const Interval& i : pending[p]) jobs.push_back({p, table::midpoint_radius(i.low, i.high), 1.0, RadiusRole::midpoint});
    if (jobs.empty()) break;
    auto results = run_batch();
    for (auto& [job, curves] : results)
      if (job.role != RadiusRole::midpoint) (job.role == RadiusRole::coarse ? coarse : fine)[job.pair][job.radius_nm] = std::move(curves);
    std::vector<std::vector<Interval>> next(n_pairs);
    for (auto& [job, curves] : results) {
      if (job.role != RadiusRole::midpoint) continue;
      const std::size_t p = job.pair;
      auto hi = fine[p].upper_bound(job.radius_nm), lo = std::prev(hi);
      const table::NodeCheck c =
          table::check_interval(headers[p], lo->second, hi->second, curves, spec.node_check.force_tolerance, jump_tol);
      // Linear interpolation in R*^{1/3} errs ∝ h²: a half interval should have a quarter of
      // the error. One that does not fall at least by half has hit what the spacing cannot
      // reduce (the curves' sampling in δ, the mesh changing between radii): not split again.
      double parent = 0.0;
      for (const Interval& i : pending[p])
        if (i.low == lo->first && i.high == hi->first) parent = i.parent_error;
      const bool converging = parent == 0.0 || c.force_error <= 0.5 * parent;
      if (c.passed || level >= spec.node_check.max_refinements || !converging) {
        checks[p][lo->first] = c;
        continue;
      }
      const double l = lo->first, h = hi->first, m = job.radius_nm;
      fine[p][m] = std::move(curves);  // the midpoint run becomes a radius of the table
      add_node(p, m, true);
      next[p].push_back({l, m, c.force_error});
      next[p].push_back({m, h, c.force_error});
    }
    pending = std::move(next);
  }

  for (std::size_t p = 0; p < n_pairs; ++p) {
    table::PairTable pt = headers[p];
    for (auto& [R, curves] : fine[p]) {
      if (spec.error_bars.enabled)
        curves.mesh_error = table::mesh_error_estimate(pt, curves, coarse[p].at(R), k, spec.error_bars.order);
      pt.radii.push_back(std::move(curves));
    }
    if (spec.node_check.enabled) {
      pt.node_force_tolerance = spec.node_check.force_tolerance;
      pt.node_jump_tolerance_nm = jump_tol;
      for (std::size_t i = 0; i + 1 < pt.radii.size(); ++i) pt.node_checks.push_back(checks[p].at(pt.radii[i].radius_nm));
    }
    t.pairs.push_back(std::move(pt));
  }
  table::validate(t, spec.output.empty() ? "fe_contact output" : spec.output);
  return t;
}

}  // namespace madem::fe
