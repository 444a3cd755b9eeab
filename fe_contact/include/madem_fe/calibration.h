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

struct FeCalibrationSpec {
  double work_of_adhesion = 0.0;   // J/m²
  double equilibrium_gap_nm = 0.165;
  double cutoff_force_fraction = 5e-4;  // start where |F| ≤ this × πwR* (rigid-sphere estimate)
  FeMeshSpec mesh;
  PathControls path;
  double residual_tolerance_over_force_scale = 1e-9;
  std::string linear_solver = "petsc_mumps";
  std::size_t samples_per_branch = 400;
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

/// Problem set-up for one radius of one pair (mesh and material follow from the spec).
ContactProblemParameters problem_parameters(const FeCalibrationSpec& spec, const FePairSpec& pair, double radius_nm);
/// Rigid-sphere gap D where the exact Hamaker sphere–plane force, F = −2AR³/(3D²(D+2R)²) with
/// A = 16π w z0² (fe_contact_notes §1), has fallen to `fraction` × πwR.
double separated_start_gap_nm(double radius_nm, double work_of_adhesion, double z0_nm, double fraction);

using RadiusProgress = std::function<void(const std::string& pair, double radius_nm, const ContactState&, unsigned)>;

/// Collective over `comm`: the radius' cells are split over its processes
/// (sphere_plane_contact.h); every process returns the same result.
RadiusResult compute_radius(const FeCalibrationSpec& spec, const FePairSpec& pair, double radius_nm,
                            const RadiusProgress& progress = {}, MPI_Comm comm = MPI_COMM_SELF);

/// Builds the whole table (pairs × radii). `resolved_config` is stored as provenance.
using RadiusDone = std::function<void(const std::string& pair, const RadiusResult&)>;
/// Where finished radii come from when they were computed elsewhere (parallel_radii.h).
using RadiusProvider = std::function<table::RadiusCurves(const FePairSpec&, double radius_nm)>;
table::ContactTable make_fe_table(const FeCalibrationSpec& spec, const std::string& resolved_config,
                                  const RadiusProgress& progress = {}, const RadiusDone& done = {},
                                  const RadiusProvider& provider = {});

}  // namespace madem::fe
