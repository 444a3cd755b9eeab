// fe_contact: Sauer–Li finite-element contact tables for the DEM.
//   [mpirun -np N] fe_contact run SPEC.yaml [-o OUT.h5] [--paths DIR] [--processes-per-radius P] [--quiet]
//   fe_contact check SPEC.yaml
// For each pair and radius: graded axisymmetric hemisphere, Neo-Hookean, LJ body force,
// equilibrium path through jump-in and pull-off, both branches into one HDF5 table.
#include <deal.II/base/mpi.h>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <unistd.h>

#include "madem/config/schema.hpp"
#include "madem/io/atomic_file.hpp"
#include "madem/io/output_claim.hpp"
#include "madem/table/table_io.hpp"
#include "madem_fe/calibration.h"
#include "madem_fe/parallel_radii.h"

namespace {
using namespace madem;

// One radius' equilibrium path as CSV, written atomically (madem/io/atomic_file.hpp): a full disk
// is an error naming the file, never a truncated file under the final name.
void write_path_csv(const std::string& path, const fe::PathRecord& rec) {
  std::ostringstream f;
  f << "approach_nm,body_force_nN,reaction_nN,contact_radius_nm,min_gap_nm,pole_displacement_nm,"
       "equator_displacement_nm,elastic_energy_aJ,interaction_energy_aJ,max_green_strain\n";
  f.precision(12);
  for (const auto& s : rec.states)
    f << s.approach_nm << ',' << s.body_force_nN << ',' << s.reaction_nN << ',' << s.contact_radius_nm << ','
      << s.min_gap_nm << ',' << s.pole_displacement_nm << ',' << s.equator_displacement_nm << ','
      << s.elastic_energy_aJ << ',' << s.interaction_energy_aJ << ',' << s.max_green_strain << '\n';
  io::write_atomically(path, f.str());
}

// The file of one radius' path in the --paths directory (the error bars' coarse runs marked).
std::string path_csv_name(const std::string& pair, double radius_nm, double cell_factor) {
  char name[256];
  if (cell_factor == 1.0) std::snprintf(name, sizeof name, "%s_R%.4f.csv", pair.c_str(), radius_nm);
  else std::snprintf(name, sizeof name, "%s_R%.4f_coarse%g.csv", pair.c_str(), radius_nm, cell_factor);
  return name;
}

}  // namespace

int main(int argc, char** argv) {
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  CLI::App app{"fe_contact: finite-element (Sauer-Li) adhesive contact tables in the MADEM HDF5 format"};
  app.require_subcommand(1);
  std::string spec_path, out_path, paths_dir;
  bool quiet = false, overwrite = false;
  unsigned per_radius = 0;
  auto* run = app.add_subcommand("run", "compute the table of a YAML specification");
  run->add_option("spec", spec_path, "YAML specification")->required();
  run->add_option("-o,--output", out_path, "output HDF5 file (default: the spec's 'output' key)");
  run->add_option("--paths", paths_dir, "also write each radius' full equilibrium path as CSV into this directory");
  run->add_option("--processes-per-radius", per_radius,
                  "MPI ranks sharing the cells of one radius (default 0: radii over ranks, one radius on several "
                  "ranks when there are fewer radii than ranks; parallel_radii.h)");
  run->add_flag("-q,--quiet", quiet, "no progress output");
  auto* check = app.add_subcommand("check", "validate a YAML specification (and the outputs a run would write) without computing");
  check->add_option("spec", spec_path, "YAML specification")->required();
  for (CLI::App* a : {run, check}) {
    if (a == check) {
      a->add_option("-o,--output", out_path, "output HDF5 file the run would write (default: the spec's 'output' key)");
      a->add_option("--paths", paths_dir, "path CSV directory the run would write");
    }
    a->add_flag("--overwrite", overwrite,
                "replace an existing output file / the earlier results in the --paths directory (without it, they are refused)");
  }
  const std::string keys = "Specification keys:\n" + config::describe(fe::fe_calibration_schema(), 2);
  app.footer(keys);
  run->footer(keys);
  check->footer(keys);
  CLI11_PARSE(app, argc, argv);

  // Until the radii are handed out every rank does the same work and meets the same errors
  // (input, output directory): only the first rank reports those.
  const unsigned rank = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  bool same_on_every_rank = true;
  try {
    // The specification and the outputs in one pass: every problem reported together, before
    // hours of work (a file that cannot be read or parsed stops at once).
    config::Document doc = config::Document::load_file(spec_path, fe::fe_calibration_schema(), /*collect=*/true);
    fe::FeCalibrationSpec spec;
    std::string problems;  // one per line
    auto add = [&](const std::string& why) { problems += (problems.empty() ? "" : "\n") + why; };
    try {
      doc.throw_if_any();  // the schema's problems, then the cross-references' (materials, pair names, ν)
      spec = fe::fe_calibration_spec_from(doc);
    } catch (const config::ConfigError& e) {
      add(e.what());
      const YAML::Node out = doc.root()["output"];
      if (out.IsDefined() && out.IsScalar()) spec.output = out.Scalar();
    }
    if (!out_path.empty()) spec.output = out_path;
    // Outputs: the first rank checks them and, for a run, claims them for the whole run (locks;
    // madem/io/output_claim.hpp); every rank learns the outcome before any work (the others must
    // not look themselves: they would see the first rank's lock).
    const io::Reuse reuse = overwrite ? io::Reuse::overwrite : io::Reuse::fresh;
    std::unique_ptr<io::OutputClaim> table_claim, paths_claim;
    if (rank == 0) try {
        if (spec.output.empty()) add(spec_path + ": no output file (key 'output' or -o)");
        else
          for (const std::string& why : io::output_problems(spec.output, false, reuse)) add(why);
        if (!paths_dir.empty())
          for (const std::string& why : io::output_problems(paths_dir, true, reuse)) add("--paths " + why);
        if (problems.empty() && !*check) {
          table_claim = std::make_unique<io::OutputClaim>(spec.output, false, reuse);
          if (!paths_dir.empty()) paths_claim = std::make_unique<io::OutputClaim>(paths_dir, true, reuse);
        }
      } catch (const Error& e) {
        add(e.what());
      }
    if (dealii::Utilities::MPI::min(problems.empty() ? 1 : 0, MPI_COMM_WORLD) == 0) {
      if (rank == 0) std::fprintf(stderr, "%s\n", problems.c_str());
      return 1;
    }
    if (*check) {
      if (rank != 0) return 0;
      std::size_t n = 0;
      for (const auto& p : spec.pairs) n += p.radii_nm.size();
      std::printf("%s: valid (%zu pairs, %zu radii)\n", spec_path.c_str(), spec.pairs.size(), n);
      return 0;
    }
    const bool tty = isatty(fileno(stderr)) && dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) == 1;
    const std::string rank_tag = dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) > 1
                                     ? "[rank " + std::to_string(rank) + "] " : "";
    auto progress = [&](const std::string& pair, double R, const fe::ContactState& st, unsigned step) {
      if (quiet) return;
      if (tty || step % 25 == 0)
        std::fprintf(stderr, "%s%s%s R*=%.4g nm step %4u: delta %+.4f nm, F %+.4g nN, a %.3f nm%s", tty ? "\r" : "",
                     rank_tag.c_str(), pair.c_str(), R, step, st.approach_nm, st.body_force_nN, st.contact_radius_nm, tty ? "   " : "\n");
    };
    auto done = [&](const fe::RadiusJob& job, const fe::RadiusResult& r) {
      const std::string& pair = spec.pairs.at(job.pair).name;
      if (!quiet) std::fprintf(stderr, "%s%s%s R*=%.4g nm (%s): %s\n", tty ? "\n" : "", rank_tag.c_str(), pair.c_str(), r.curves.radius_nm,
                               fe::role_name(job.role), r.curves.convergence_info.c_str());
      if (!paths_dir.empty())
        write_path_csv((std::filesystem::path(paths_dir) / path_csv_name(pair, r.curves.radius_nm, job.cell_factor)).string(), r.path);
    };
    same_on_every_rank = false;
    const table::ContactTable t = fe::make_fe_table_distributed(spec, doc.resolved_yaml(), MPI_COMM_WORLD, progress, done, per_radius);
    if (rank == 0) {
      table::write_table(t, spec.output);
      if (!quiet) std::fprintf(stderr, "wrote %s\n", spec.output.c_str());
      if (paths_claim) {  // the manifest: the path files of every rank (all written once the table is gathered)
        // every radius run: the table's radii (and their coarse runs), the node check's midpoints
        for (const auto& pair : t.pairs) {
          std::vector<std::pair<double, double>> runs;
          for (const auto& r : pair.radii) {
            runs.emplace_back(r.radius_nm, 1.0);
            if (spec.error_bars.enabled) runs.emplace_back(r.radius_nm, spec.error_bars.cell_factor);
          }
          for (const auto& c : pair.node_checks) runs.emplace_back(c.radius_mid_nm, 1.0);
          for (const auto& [R, k] : runs)
            if (const std::string f = (std::filesystem::path(paths_dir) / path_csv_name(pair.name, R, k)).string();
                std::filesystem::exists(f))
              io::record_written(f);
        }
        paths_claim->finish();
      }
    }
    return 0;
  } catch (const config::ConfigError& e) {
    if (rank == 0 || !same_on_every_rank) std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    if (rank == 0 || !same_on_every_rank) std::fprintf(stderr, "fe_contact: error: %s\n", e.what());
    return 1;
  }
}
