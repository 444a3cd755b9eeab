#pragma once
// fe_contact's job: for each material pair and radius of a YAML specification, trace the
// sphere–plane equilibrium path (path_following.h) and turn it into a table radius
// (shared/ branch builder: loading and retraction branches, jumps, stored energy), then write
// the table in the shared HDF5 format with full provenance.
#include <mpi.h>

#include <functional>
#include <string>
#include <vector>

#include "madem/config/schema.hpp"
#include "madem/table/contact_table.hpp"
#include "madem_fe/path_following.h"

namespace madem::fe {

struct FePairSpec {
  std::string name;
  contact_theory::ElasticMaterial body1, body2;
  std::vector<double> radii_nm;
  double max_force_nN = 2000.0;
  double max_approach_over_radius = 0.3;
  double fe_poisson_ratio = 0.17;  // ν of the FE sphere; E_FE = E*(1 − ν²)
  std::string fe_material = "neo_hookean";  // elastic law of the FE sphere (elastic_law.h)
};

struct FeMeshSpec {
  double surface_element_over_z0 = 0.33;
  double fine_zone_factor = 1.5;  // fine zone = factor × √(R δ_max) along the surface
  double grading = 0.35;
  unsigned degree = 2;
};

/// Mesh error bars (tables/FORMAT.md "Error estimates"): every radius of the table computed
/// again with surface cells `cell_factor` times larger; Richardson with order `order`.
struct FeErrorBarSpec {
  bool enabled = false;
  double cell_factor = 2.0;
  double order = 2.0;
};

/// Radius nodes by interpolation error: a direct run at the midpoint (in R*^{1/3}) of every
/// interval against the interpolated table; a failing interval gets its midpoint as a new
/// radius (the run is reused) and both halves are checked again, up to `max_refinements` times.
struct FeNodeCheckSpec {
  bool enabled = false;
  double force_tolerance = 0.01;         // of max(πwR*, |F|)
  double jump_tolerance_over_z0 = 0.1;   // jump-in and pull-off approach
  unsigned max_refinements = 2;
};

struct FeCalibrationSpec {
  double work_of_adhesion = 0.0;   // J/m²
  double equilibrium_gap_nm = 0.165;
  double cutoff_force_fraction = 5e-4;  // start where |F| ≤ this × πwR* (rigid-sphere estimate)
  FeMeshSpec mesh;
  PathControls path;
  double residual_tolerance_over_force_scale = 1e-9;
  std::string linear_solver = "petsc_mumps";
  std::size_t samples_per_branch = 400;
  FeErrorBarSpec error_bars;
  FeNodeCheckSpec node_check;
  std::vector<FePairSpec> pairs;
  std::string description;
  std::string output;
};

const config::Schema& fe_calibration_schema();
FeCalibrationSpec fe_calibration_spec_from(config::Document& doc);

/// Everything about one computed radius (the table entry plus diagnostics).
struct RadiusResult {
  table::RadiusCurves curves;
  PathRecord path;
  unsigned n_cells = 0, n_dofs = 0;
  double smallest_surface_cell_nm = 0.0;
  double max_reaction_mismatch = 0.0;    // max |F_body − F_reaction| / πwR*
  double max_energy_mismatch = 0.0;      // max |ΔΠ_FE − ∫F dδ| / max(πwR* δ_s, max |∫F dδ|)
  double wall_seconds = 0.0;
  unsigned n_processes = 1;              // MPI processes that shared the radius' cells
};

/// Why a radius is computed: a radius of the table, the midpoint of an interval to check, or
/// a table radius again on the coarse mesh of the error bars.
enum class RadiusRole { node, midpoint, coarse };
inline const char* role_name(RadiusRole r) {
  return r == RadiusRole::node ? "node" : r == RadiusRole::midpoint ? "midpoint" : "coarse";
}

/// One radius to compute: pair (index into spec.pairs), R*, and the mesh (cell_factor 1 = the
/// production mesh, > 1: the coarse mesh of the error bars).
struct RadiusJob {
  std::size_t pair = 0;
  double radius_nm = 0.0;
  double cell_factor = 1.0;
  RadiusRole role = RadiusRole::node;
};

/// Problem set-up for one radius of one pair (mesh and material follow from the spec).
ContactProblemParameters problem_parameters(const FeCalibrationSpec& spec, const FePairSpec& pair, double radius_nm,
                                            double cell_factor = 1.0);
/// Rigid-sphere gap D where the exact Hamaker sphere–plane force, F = −2AR³/(3D²(D+2R)²) with
/// A = 16π w z0² (fe_contact_notes §1), has fallen to `fraction` × πwR.
double separated_start_gap_nm(double radius_nm, double work_of_adhesion, double z0_nm, double fraction);

using RadiusProgress = std::function<void(const std::string& pair, double radius_nm, const ContactState&, unsigned)>;

/// Collective over `comm`: the radius' cells are split over its processes
/// (sphere_plane_contact.h); every process returns the same result.
RadiusResult compute_radius(const FeCalibrationSpec& spec, const FePairSpec& pair, double radius_nm,
                            const RadiusProgress& progress = {}, MPI_Comm comm = MPI_COMM_SELF, double cell_factor = 1.0);

using RadiusDone = std::function<void(const RadiusJob&, const RadiusResult&)>;
/// Computes a batch of radii, in order (serially here; over MPI groups in parallel_radii.h).
using RadiusRunner = std::function<std::vector<table::RadiusCurves>(const std::vector<RadiusJob>&)>;
RadiusRunner serial_runner(const FeCalibrationSpec& spec, const RadiusProgress& progress = {}, const RadiusDone& done = {});

/// Builds the whole table, `resolved_config` stored as provenance:
///   1. the spec's radii of every pair (and their coarse runs when error bars are asked for);
///   2. with node_check: the midpoint of every interval, checked against the interpolated table;
///      failing intervals split at their midpoint, their halves checked, up to max_refinements;
///   3. error bars and node checks stored with the curves (format 1.1).
/// Each step is one batch for `run`, so a parallel runner keeps all its ranks busy.
table::ContactTable make_fe_table(const FeCalibrationSpec& spec, const std::string& resolved_config, const RadiusRunner& run);
table::ContactTable make_fe_table(const FeCalibrationSpec& spec, const std::string& resolved_config,
                                  const RadiusProgress& progress = {}, const RadiusDone& done = {});

}  // namespace madem::fe
