#pragma once
// Contact tables from analytic laws (JKR, DMT, Maugis–Dugdale, Hertz) in the same format as
// the FE calibrator's, so DEM work never waits for the FE stage. Each radius is built from
// the law's full equilibrium path (branch_builder.hpp), so jumps and stored energies follow
// from the same rules as for FE curves.
#include <string>
#include <vector>

#include "madem/config/schema.hpp"
#include "madem/table/contact_table.hpp"

namespace madem::table {

enum class AnalyticLaw { hertz, dmt, jkr, maugis_dugdale };
AnalyticLaw analytic_law_from_name(const std::string& name);
const char* analytic_law_name(AnalyticLaw law);

struct AnalyticPairSpec {
  std::string name;
  contact_theory::ElasticMaterial body1, body2;
  std::vector<double> radii_nm;  // effective radii R*
  double max_force_nN;             // tabulate the compression up to this load ...
  double max_approach_over_radius; // ... and at most to δ = this × R*
};

struct AnalyticTableSpec {
  AnalyticLaw law = AnalyticLaw::maugis_dugdale;
  double work_of_adhesion = 0.0;    // J/m²
  double equilibrium_gap_nm = 0.0;  // z0 of the LJ surface law (sets σ0 for Maugis–Dugdale)
  std::size_t samples_per_branch = 400;
  std::size_t path_points = 6000;
  std::vector<AnalyticPairSpec> pairs;
  std::string description;
};

/// The YAML schema of a table specification (see tables/silica_analytic_w7.yaml).
const config::Schema& analytic_table_schema();
/// Reads and validates a specification; cross-references (material names) are checked too.
AnalyticTableSpec analytic_table_spec_from(config::Document& doc);

/// Builds the table. `resolved_config` is stored as provenance.
ContactTable make_analytic_table(const AnalyticTableSpec& spec, const std::string& resolved_config);

/// One radius of one pair (used by tests and by make_analytic_table).
RadiusCurves analytic_radius_curves(AnalyticLaw law, const PairTable& pair, double radius_nm, double max_force_nN,
                                    double max_approach_over_radius, std::size_t samples_per_branch,
                                    std::size_t path_points);

}  // namespace madem::table
