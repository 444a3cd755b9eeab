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
inline constexpr int format_minor = 0;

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

struct RadiusCurves {
  double radius_nm = 0.0;  // effective radius R*
  double tabor_parameter = 0.0;
  double maugis_parameter = 0.0;
  BranchCurve loading, retraction;
  JumpPoint jump_in, pull_off;
  std::string convergence_info;  // solver/mesh statistics for this radius (free text, may be empty)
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
