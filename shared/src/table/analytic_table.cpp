#include "madem/table/analytic_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "madem/contact_theory/dmt.hpp"
#include "madem/contact_theory/jkr.hpp"
#include "madem/contact_theory/maugis_dugdale.hpp"
#include "madem/error.hpp"
#include "madem/table/branch_builder.hpp"
#include "madem/table/pair_spec.hpp"
#include "madem/table/table_io.hpp"
#include "madem/units.hpp"

namespace madem::table {
namespace ct = madem::contact_theory;
using units::pi;

AnalyticLaw analytic_law_from_name(const std::string& n) {
  if (n == "hertz") return AnalyticLaw::hertz;
  if (n == "dmt") return AnalyticLaw::dmt;
  if (n == "jkr") return AnalyticLaw::jkr;
  if (n == "maugis_dugdale") return AnalyticLaw::maugis_dugdale;
  throw Error("unknown analytic law '" + n + "' (allowed: hertz, dmt, jkr, maugis_dugdale)");
}
const char* analytic_law_name(AnalyticLaw l) {
  switch (l) {
    case AnalyticLaw::hertz: return "hertz";
    case AnalyticLaw::dmt: return "dmt";
    case AnalyticLaw::jkr: return "jkr";
    case AnalyticLaw::maugis_dugdale: return "maugis_dugdale";
  }
  return "?";
}

// ------------------------------------------------------------------ schema
const config::Schema& analytic_table_schema() {
  using namespace config;
  static const Schema adhesion{"adhesion",
                               {required_real("work_of_adhesion_mJ_per_m2", 0.0, 1e4, "reference work of adhesion w_ref"),
                                optional_real("work_of_adhesion_scale", 1.0, 0.0, 100.0, "w = scale × w_ref"),
                                optional_real("equilibrium_gap_nm", constants::default_equilibrium_gap_nm, 0.0, 10.0,
                                              "LJ equilibrium gap z0", true)}};
  static const Schema pair{"pair",
                           with_keys(table::pair_body_keys(), {
                            optional_real("max_force_nN", 2000.0, 0.0, 1e7, "tabulate compression up to this load", true),
                            optional_real("max_approach_over_radius", 0.6, 0.0, 2.0,
                                          "and at most up to this approach/R* (small-strain laws lose meaning beyond)", true)})};
  static const Schema sampling{"sampling",
                               {optional_integer("samples_per_branch", 400, 16, 100000, "samples stored per branch"),
                                optional_integer("path_points", 6000, 200, 10000000, "points of the dense equilibrium path")}};
  static const Schema root{"table specification",
                           {required_integer("version", 1, 1, "input format version"),
                            required_choice("law", {"hertz", "dmt", "jkr", "maugis_dugdale"}, "analytic normal law"),
                            optional_string("description", "", "free text stored in the table"),
                            required_section("adhesion", adhesion, "adhesion parameters"),
                            required_section_map("materials", table::material_schema(), "elastic materials by name"),
                            required_section_list("pairs", pair, "material pairs to tabulate"),
                            optional_section("sampling", sampling, "table resolution"),
                            optional_string("output", "", "output HDF5 file (the command line may override)")}};
  return root;
}

AnalyticTableSpec analytic_table_spec_from(config::Document& doc) {
  const YAML::Node& r = doc.root();
  AnalyticTableSpec s;
  s.law = analytic_law_from_name(config::string(r, "law"));
  s.description = config::string(r, "description");
  const YAML::Node& a = r["adhesion"];
  s.work_of_adhesion = config::real(a, "work_of_adhesion_mJ_per_m2") * units::mJ_per_m2 *
                       config::real(a, "work_of_adhesion_scale");
  s.equilibrium_gap_nm = config::real(a, "equilibrium_gap_nm");
  s.samples_per_branch = static_cast<std::size_t>(config::integer(r["sampling"], "samples_per_branch"));
  s.path_points = static_cast<std::size_t>(config::integer(r["sampling"], "path_points"));
  if (s.law != AnalyticLaw::hertz && !(s.work_of_adhesion > 0.0))
    doc.add_error(a["work_of_adhesion_mJ_per_m2"], config::ErrorCode::out_of_range,
                  std::string("law '") + analytic_law_name(s.law) + "' needs a work of adhesion > 0");
  const MaterialMap materials = read_materials(doc, r["materials"]);
  check_unique_pair_names(doc, r["pairs"]);
  for (const YAML::Node& p : r["pairs"]) {
    AnalyticPairSpec ps;
    PairBodies b = read_pair_bodies(doc, p, materials);
    ps.name = std::move(b.name);
    ps.body1 = b.body1;
    ps.body2 = b.body2;
    ps.radii_nm = std::move(b.radii_nm);
    ps.max_force_nN = config::real(p, "max_force_nN");
    ps.max_approach_over_radius = config::real(p, "max_approach_over_radius");
    s.pairs.push_back(std::move(ps));
  }
  doc.throw_if_any();
  return s;
}

// ------------------------------------------------------------------ equilibrium paths
namespace {

struct PathAndOnset {
  std::vector<PathPoint> path;
  std::size_t onset;
};

// δ at which the contact branch carries max_force (Hertz at F + 2πwR bounds every law from above).
double max_contact_radius_nm(const ct::AdhesivePair& p, double max_force) {
  const double d = ct::hertz::approach_from_force_nm(p.radius_nm, p.effective_modulus_GPa,
                                                     max_force + 2.0 * pi * p.work_of_adhesion * p.radius_nm);
  return ct::hertz::contact_radius_nm(p.radius_nm, d);
}

// Free approach at zero force up to δ = 0, the vertical force jump of the simple DMT/Hertz
// contact, then the Hertz(+constant) contact branch, δ = δ_max t².
PathAndOnset dmt_path(const ct::AdhesivePair& p, double max_force, std::size_t n, bool adhesive) {
  const double f_adh = adhesive ? ct::dmt::pull_off_force_nN(p) : 0.0;
  const double d_max = ct::hertz::approach_from_force_nm(p.radius_nm, p.effective_modulus_GPa, max_force - f_adh);
  PathAndOnset r{{{0.0, 0.0, 0.0}}, 0};
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(n - 1);
    const double d = d_max * t * t;
    r.path.push_back({d, ct::hertz::force_nN(p.radius_nm, p.effective_modulus_GPa, d) + f_adh,
                      ct::hertz::contact_radius_nm(p.radius_nm, d)});
  }
  if (!adhesive) r.path.erase(r.path.begin());  // no jump for Hertz
  return r;
}

// JKR curve parametrised by a from 0 (δ = 0, P = 0), through the unstable part, a = a_max t².
PathAndOnset jkr_path(const ct::AdhesivePair& p, double max_force, std::size_t n) {
  const double a_max = ct::jkr::contact_radius_from_force_nm(p, max_force);
  PathAndOnset r{{}, 0};
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(n - 1);
    const double a = a_max * t * t;
    r.path.push_back({ct::jkr::approach_from_contact_radius_nm(p, a), ct::jkr::force_from_contact_radius_nN(p, a), a});
  }
  return r;
}

PathAndOnset md_path(const ct::AdhesivePair& p, double lambda, double max_force, std::size_t n) {
  const ct::MaugisDugdale md(p, lambda);
  const auto states = md.equilibrium_path(max_contact_radius_nm(p, max_force), static_cast<int>(n / 5),
                                          static_cast<int>(n - n / 5));
  PathAndOnset r{{}, static_cast<std::size_t>(n / 5) - 1};  // last non-contact point: a → 0
  for (const auto& s : states) r.path.push_back({s.approach_nm, s.force_nN, s.contact_radius_nm});
  return r;
}

}  // namespace

RadiusCurves analytic_radius_curves(AnalyticLaw law, const PairTable& pair, double radius_nm, double max_force_nN,
                                    double max_approach_over_radius, std::size_t samples_per_branch,
                                    std::size_t path_points) {
  const ct::AdhesivePair p = pair.adhesive_pair(radius_nm);
  RadiusCurves rc;
  rc.radius_nm = radius_nm;
  const bool adhesive = pair.work_of_adhesion > 0.0;
  rc.tabor_parameter = adhesive ? ct::tabor_parameter(p, pair.equilibrium_gap_nm) : 0.0;
  rc.maugis_parameter =
      adhesive ? ct::maugis_parameter(p, ct::lj_peak_stress_GPa(pair.work_of_adhesion, pair.equilibrium_gap_nm)) : 0.0;
  PathAndOnset po;
  switch (law) {
    case AnalyticLaw::hertz: po = dmt_path(p, max_force_nN, path_points, false); break;
    case AnalyticLaw::dmt: po = dmt_path(p, max_force_nN, path_points, true); break;
    case AnalyticLaw::jkr: po = jkr_path(p, max_force_nN, path_points); break;
    case AnalyticLaw::maugis_dugdale: po = md_path(p, rc.maugis_parameter, max_force_nN, path_points); break;
  }
  // Stop the path at the first point beyond the compression limit (the path's δ is
  // monotone there, past every fold).
  const double d_limit = max_approach_over_radius * radius_nm;
  for (std::size_t k = 1; k < po.path.size(); ++k)
    if (po.path[k].approach_nm > d_limit &&
        po.path[k].force_nN > 0.0) {
      po.path.resize(k + 1);
      break;
    }
  const Scales sc = scales_for(pair, radius_nm);
  BranchBuildOptions opt;
  opt.samples_per_branch = samples_per_branch;
  opt.contact_onset_index = po.onset;
  // Table starts half a length scale (Hertz: 5 % of R*) outside the interaction range.
  double most_separated = po.path.front().approach_nm;
  for (const auto& q : po.path) most_separated = std::min(most_separated, q.approach_nm);
  opt.separated_start_nm = most_separated - (adhesive ? 0.5 : 0.05) * sc.approach_nm;
  build_branches_from_path(po.path, sc, opt, rc);
  std::ostringstream info;
  info << analytic_law_name(law) << " closed form; dense path " << po.path.size() << " points";
  rc.convergence_info = info.str();
  return rc;
}

ContactTable make_analytic_table(const AnalyticTableSpec& spec, const std::string& resolved_config) {
  ContactTable t;
  t.provenance.creator = "madem-table";
  t.provenance.creator_version = madem_version();
  t.provenance.git_commit = madem_git_commit();
  t.provenance.created_utc = current_utc_iso8601();
  t.provenance.source = std::string("analytic:") + analytic_law_name(spec.law);
  t.provenance.input_config = resolved_config;
  t.provenance.description = spec.description;
  for (const auto& ps : spec.pairs) {
    PairTable p;
    p.name = ps.name;
    p.body1 = ps.body1;
    p.body2 = ps.body2;
    p.effective_modulus_GPa = ct::effective_modulus_GPa(ps.body1, ps.body2);
    p.work_of_adhesion = spec.law == AnalyticLaw::hertz ? 0.0 : spec.work_of_adhesion;
    p.equilibrium_gap_nm = spec.equilibrium_gap_nm;
    // Sauer–Li LJ parameters reproducing (w, z0): r0 = 15^{1/6} z0, w = (15^{1/3}/8) π ε β1β2 r0⁴.
    p.lj_r0_nm = std::pow(15.0, 1.0 / 6.0) * spec.equilibrium_gap_nm;
    p.lj_energy_density = spec.work_of_adhesion / (std::cbrt(15.0) / 8.0 * pi * std::pow(p.lj_r0_nm, 4));
    p.normal_model = analytic_law_name(spec.law);
    std::ostringstream mi;
    mi << "analytic; " << spec.samples_per_branch << " samples per branch selected by arclength from a "
       << spec.path_points << "-point equilibrium path";
    p.mesh_info = mi.str();
    for (double r : ps.radii_nm)
      p.radii.push_back(analytic_radius_curves(spec.law, p, r, ps.max_force_nN, ps.max_approach_over_radius,
                                              spec.samples_per_branch, spec.path_points));
    t.pairs.push_back(std::move(p));
  }
  return t;
}

}  // namespace madem::table
