#pragma once
// In-memory form of a MADEM contact table (the contract between fe_contact and dem).
// The HDF5 layout is specified in tables/FORMAT.md; read/write in table_io.hpp.
//
// Sign conventions: approach δ > 0 is compression (overlap of the undeformed spheres,
// δ = R1 + R2 − d for a pair), δ < 0 separation; force F > 0 is repulsive.
// Stored energy Π(δ) is the energy of the equilibrium state (elastic + interfacial),
// zero at infinite separation, with dΠ/dδ = F along each smooth part of a branch.
//
// Each branch covers [δ_min, δ_max] with non-decreasing δ. A jump (jump-in on the loading
// branch, pull-off on the retraction branch) is one duplicated δ node: the sample before
// the jump, then the sample after it. At most one jump per branch.
#include <cstddef>
#include <string>
#include <vector>

#include "madem/contact_theory/elastic_pair.hpp"

namespace madem::table {

inline constexpr int format_major = 1;
inline constexpr int format_minor = 1;  // 1.1: optional error estimates (MeshError, NodeCheck)

enum class Branch { loading = 0, retraction = 1 };
inline const char* branch_name(Branch b) { return b == Branch::loading ? "loading" : "retraction"; }

struct BranchCurve {
  std::vector<double> approach_nm;
  std::vector<double> force_nN;
  std::vector<double> energy_aJ;
  std::vector<double> contact_radius_nm;  // optional: empty if not provided
  std::size_t size() const { return approach_nm.size(); }
  bool has_contact_radius() const { return !contact_radius_nm.empty(); }
};

/// A jump under displacement control; force/energy before and after. `present` is false for a
/// curve that is continuous, in which case the point marks the contact onset (used for bond
/// bookkeeping) and before == after.
struct JumpPoint {
  bool present = false;
  double approach_nm = 0.0;
  double force_before_nN = 0.0, force_after_nN = 0.0;
  double energy_before_aJ = 0.0, energy_after_aJ = 0.0;
};

/// Mesh-convergence estimate of one radius (format 1.1, optional): the radius computed again on
/// a mesh with surface cells k times larger, and Richardson's estimate of the stored curves'
/// error, |X_h − X_kh| / (k^p − 1) (p the method's order), per sample and for the jump points.
struct MeshError {
  bool present = false;
  std::vector<double> loading_force_nN, retraction_force_nN;  // one per sample of each branch
  double jump_in_approach_nm = 0.0, pull_off_approach_nm = 0.0;
  double pull_off_force_nN = 0.0;     // of the most tensile retraction force
  double max_relative_force = 0.0;    // max of the force error / max(πwR*, |F|), both branches, away from the jumps
};

/// Check of one radius interval (format 1.1, optional): a direct run at the interval's midpoint
/// in R*^{1/3} against what the interpolator gives there from the two end radii.
struct NodeCheck {
  double radius_low_nm = 0.0, radius_high_nm = 0.0, radius_mid_nm = 0.0;
  double force_error = 0.0;  // max |F_interp − F_direct| / max(πwR*, |F_direct|), both branches, away from the jumps
  double force_error_approach_nm = 0.0;  // the δ where it occurs
  double jump_in_error_nm = 0.0, pull_off_error_nm = 0.0;  // |interpolated − direct| jump-in / pull-off approach
  bool passed = false;       // all three within the pair's tolerances
};

struct RadiusCurves {
  double radius_nm = 0.0;  // effective radius R*
  double tabor_parameter = 0.0;
  double maugis_parameter = 0.0;
  BranchCurve loading, retraction;
  JumpPoint jump_in, pull_off;
  std::string convergence_info;  // solver/mesh statistics for this radius (free text, may be empty)
  MeshError mesh_error;          // optional (present = false: not estimated)
  const BranchCurve& branch(Branch b) const { return b == Branch::loading ? loading : retraction; }
};

struct PairTable {
  std::string name;                      // e.g. "particle-particle"
  contact_theory::ElasticMaterial body1, body2;
  double effective_modulus_GPa = 0.0;    // E*
  double work_of_adhesion = 0.0;         // w [J/m²]
  double equilibrium_gap_nm = 0.0;       // z0 of the LJ surface law
  double lj_r0_nm = 0.0;                 // r0 = 15^{1/6} z0 (pair-potential minimum)
  double lj_energy_density = 0.0;        // ε β1 β2 [aJ nm⁻⁶]
  std::string normal_model;              // "jkr", "dmt", "maugis_dugdale", "hertz", "fe_sauer_li"
  std::string mesh_info;                 // discretisation of the source (FE mesh or analytic sampling)
  std::vector<RadiusCurves> radii;       // strictly increasing radius_nm
  std::string mesh_error_method;         // how MeshError was estimated (empty if no radius has one)
  /// One per interval radii[i]–radii[i+1], or empty (not checked); with the tolerances used.
  std::vector<NodeCheck> node_checks;
  double node_force_tolerance = 0.0, node_jump_tolerance_nm = 0.0;

  contact_theory::AdhesivePair adhesive_pair(double radius_nm) const {
    return {radius_nm, effective_modulus_GPa, work_of_adhesion};
  }
};

struct Provenance {
  std::string creator;          // program name
  std::string creator_version;
  std::string git_commit;
  std::string created_utc;      // ISO 8601
  std::string source;           // "analytic" or "fe"
  std::string input_config;     // complete resolved input configuration (YAML text)
  std::string description;
};

struct ContactTable {
  int format_version_major = format_major;
  int format_version_minor = format_minor;
  Provenance provenance;
  std::vector<PairTable> pairs;
  const PairTable& pair(const std::string& name) const;  // throws if absent
};

/// Checks every invariant of the format (sizes, ordering, finiteness, jumps, cutoff).
/// Throws TableError naming `origin` (file name) and the offending pair/radius/branch.
void validate(const ContactTable& table, const std::string& origin);

/// Relative tolerance on |F(δ_min)| / (πwR*) (or E*R*² for w = 0): the separated end of
/// each branch is the interaction cutoff, beyond which the force is zero by definition.
inline constexpr double cutoff_force_tolerance = 1e-3;

}  // namespace madem::table
