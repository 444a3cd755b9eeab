// madem-table: write an analytic contact table, summarise or check any table.
//   madem-table write SPEC.yaml [-o OUT.h5]   build a JKR/DMT/Maugis–Dugdale/Hertz table
//   madem-table check SPEC.yaml               validate a specification only
//   madem-table summary TABLE.h5              print provenance, pairs, jump points
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "madem/config/schema.hpp"
#include "madem/io/output_claim.hpp"
#include "madem/contact_theory/jkr.hpp"
#include "madem/contact_theory/maugis_dugdale.hpp"
#include "madem/table/analytic_table.hpp"
#include "madem/table/interpolator.hpp"
#include "madem/table/table_io.hpp"
#include "madem/units.hpp"

namespace {
using namespace madem;

int summarise(const std::string& path) {
  const table::ContactTable t = table::read_table(path);
  const table::TableInterpolator interp(t, path);
  const auto& pv = t.provenance;
  std::printf("%s\n  format %d.%d, created %s by %s %s (git %s)\n  source: %s\n", path.c_str(),
              t.format_version_major, t.format_version_minor, pv.created_utc.c_str(), pv.creator.c_str(),
              pv.creator_version.c_str(), pv.git_commit.c_str(), pv.source.c_str());
  if (!pv.description.empty()) std::printf("  %s\n", pv.description.c_str());
  for (const auto& p : t.pairs) {
    std::printf("\npair %s: %s (E=%g GPa, nu=%g) / %s (E=%g GPa, nu=%g)\n", p.name.c_str(), p.body1.name.c_str(),
                p.body1.youngs_modulus_GPa, p.body1.poisson_ratio, p.body2.name.c_str(), p.body2.youngs_modulus_GPa,
                p.body2.poisson_ratio);
    std::printf("  E* = %.4g GPa, w = %.5g J/m^2, z0 = %.4g nm, model %s, %zu radii %.4g..%.4g nm\n",
                p.effective_modulus_GPa, p.work_of_adhesion, p.equilibrium_gap_nm, p.normal_model.c_str(),
                p.radii.size(), p.radii.front().radius_nm, p.radii.back().radius_nm);
    std::printf("  %8s %7s %7s %11s %11s %11s %11s %9s %10s %11s\n", "R*[nm]", "Tabor", "Maugis", "d_in[nm]",
                "F_in[nN]", "d_off[nm]", "F_off[nN]", "F_off/piwR", "d_max[nm]", "F_max[nN]");
    for (const auto& r : p.radii) {
      const double scale = units::pi * p.work_of_adhesion * r.radius_nm;
      const double f_min_retraction = *std::min_element(r.retraction.force_nN.begin(), r.retraction.force_nN.end());
      std::printf("  %8.4g %7.3f %7.3f %11.4g %11.4g %11.4g %11.4g %9.4f %10.4g %11.5g\n", r.radius_nm,
                  r.tabor_parameter, r.maugis_parameter, r.jump_in.approach_nm, r.jump_in.force_after_nN,
                  r.pull_off.approach_nm, r.pull_off.force_before_nN,
                  scale > 0 ? f_min_retraction / scale : 0.0, r.loading.approach_nm.back(), r.loading.force_nN.back());
    }
    if (!p.mesh_error_method.empty()) {  // format 1.1 error estimates (error_estimates.hpp)
      std::printf("  mesh error bars (%s):\n  %8s %14s %12s %12s %13s\n", p.mesh_error_method.c_str(), "R*[nm]",
                  "F/max(piwR,F)", "d_in[nm]", "d_off[nm]", "F_off/piwR");
      for (const auto& r : p.radii)
        std::printf("  %8.4g %14.2e %12.1e %12.1e %13.1e\n", r.radius_nm, r.mesh_error.max_relative_force,
                    r.mesh_error.jump_in_approach_nm, r.mesh_error.pull_off_approach_nm,
                    r.mesh_error.pull_off_force_nN / (units::pi * p.work_of_adhesion * r.radius_nm));
    }
    if (!p.node_checks.empty()) {
      std::size_t failed = 0;
      for (const auto& c : p.node_checks) failed += c.passed ? 0 : 1;
      std::printf("  node check (direct run at each interval's midpoint vs the interpolated table; tolerance %g of "
                  "max(piwR*,|F|), %g nm): %zu of %zu intervals pass\n  %17s %9s %14s %9s %12s %12s %7s\n",
                  p.node_force_tolerance, p.node_jump_tolerance_nm, p.node_checks.size() - failed, p.node_checks.size(),
                  "interval[nm]", "mid[nm]", "F/max(piwR,F)", "at d[nm]", "d_in[nm]", "d_off[nm]", "");
      for (const auto& c : p.node_checks)
        std::printf("  %8.4g-%-8.4g %9.4g %14.2e %9.4g %12.1e %12.1e %7s\n", c.radius_low_nm, c.radius_high_nm, c.radius_mid_nm,
                    c.force_error, c.force_error_approach_nm, c.jump_in_error_nm, c.pull_off_error_nm, c.passed ? "pass" : "FAIL");
    }
    // One off-grid evaluation, to show the interpolator at work.
    const auto& pi_ = interp.pair(p.name);
    const double rm = std::sqrt(p.radii.front().radius_nm * p.radii[1].radius_nm);
    const auto resp = pi_.evaluate(rm, 0.0, table::Branch::retraction);
    std::printf("  interpolated at R* = %.4g nm, delta = 0 (retraction): F = %.5g nN, dF/dd = %.5g nN/nm, "
                "energy = %.5g aJ, a = %.4g nm\n",
                rm, resp.force_nN, resp.stiffness_nN_per_nm, resp.energy_aJ, resp.contact_radius_nm);
    std::printf("  hysteresis loss per cycle at R* = %.4g nm: %.5g aJ\n", p.radii.front().radius_nm,
                (p.radii.front().jump_in.energy_before_aJ - p.radii.front().jump_in.energy_after_aJ) +
                    (p.radii.front().pull_off.energy_before_aJ - p.radii.front().pull_off.energy_after_aJ));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"madem-table: analytic contact tables (JKR, DMT, Maugis-Dugdale, Hertz) in the MADEM HDF5 format"};
  app.require_subcommand(1);
  std::string spec_path, out_path, table_path;
  auto* write = app.add_subcommand("write", "build an analytic table from a YAML specification");
  write->add_option("spec", spec_path, "YAML table specification")->required();
  write->add_option("-o,--output", out_path, "output HDF5 file (default: the spec's 'output' key)");
  bool overwrite = false;
  write->add_flag("--overwrite", overwrite, "replace an existing output file (without it, an existing file is refused)");
  auto* check = app.add_subcommand("check", "validate a YAML table specification without writing anything");
  check->add_option("spec", spec_path, "YAML table specification")->required();
  auto* summary = app.add_subcommand("summary", "print the contents of a contact table");
  summary->add_option("table", table_path, "HDF5 contact table")->required();
  app.footer("Specification keys:\n" + config::describe(table::analytic_table_schema(), 2));
  CLI11_PARSE(app, argc, argv);

  try {
    if (*summary) return summarise(table_path);
    // the specification and the output in one pass: every problem reported together
    config::Document doc = config::Document::load_file(spec_path, table::analytic_table_schema(), /*collect=*/true);
    table::AnalyticTableSpec spec;
    std::string problems;
    auto add = [&](const std::string& why) { problems += (problems.empty() ? "" : "\n") + why; };
    try {
      doc.throw_if_any();
      spec = table::analytic_table_spec_from(doc);
    } catch (const config::ConfigError& e) {
      add(e.what());
    }
    const YAML::Node out_key = doc.root()["output"];
    if (out_path.empty() && out_key.IsDefined() && out_key.IsScalar()) out_path = out_key.Scalar();
    const io::Reuse reuse = overwrite ? io::Reuse::overwrite : io::Reuse::fresh;
    if (*write) {
      if (out_path.empty()) add(spec_path + ": no output file: give -o or the 'output' key");
      else
        for (const std::string& why : io::output_problems(out_path, false, reuse)) add(why);
    }
    if (!problems.empty()) throw Error(problems);
    if (*check) {
      std::printf("%s: valid (%zu pairs, law %s)\n", spec_path.c_str(), spec.pairs.size(),
                  table::analytic_law_name(spec.law));
      return 0;
    }
    const io::OutputClaim claim(out_path, false, reuse);  // <output>.lock while building
    std::printf("building %s table from %s ...\n", table::analytic_law_name(spec.law), spec_path.c_str());
    const table::ContactTable t = table::make_analytic_table(spec, doc.resolved_yaml());
    table::write_table(t, out_path);
    std::printf("wrote %s\n", out_path.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "madem-table: %s\n", e.what());
    return 1;
  }
}
