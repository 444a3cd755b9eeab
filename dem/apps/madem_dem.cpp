// madem-dem: the DEM runner, one subcommand per protocol (protocols()):
//   madem-dem prepare RUN.yaml [--check] [--restart]   packing preparation → packing HDF5
//   madem-dem indent  RUN.yaml [--check] [--restart]   nanoindentation → load curves, energies,
//                                        bond events, snapshots; checkpoints
//   madem-dem export  RUN.yaml [--check]   a packing → LAMMPS data file / extended XYZ
#include <CLI/CLI.hpp>
#include <omp.h>

#include <cstdio>

#include "madem/dem/config/run_config.hpp"
#include "madem/dem/protocols/protocols.hpp"

int main(int argc, char** argv) {
  using namespace madem;
  CLI::App app{"madem-dem: adhesive frictional DEM (tabulated FE or analytic contact laws)"};
  app.require_subcommand(1);
  std::string config_path, output_override;
  bool check = false, quiet = false, restart = false, overwrite = false;
  std::int64_t stop_after_steps = 0;
  const auto& table = dem::protocols();
  std::vector<CLI::App*> apps;
  std::vector<CLI::Option*> outputs;
  for (const dem::Protocol& p : table) {
    CLI::App* a = app.add_subcommand(p.name, p.help);
    a->add_option("config", config_path, "YAML run configuration")->required();
    a->add_flag("--check", check, "validate the configuration (and the files it names) without running");
    a->add_flag("--quiet", quiet, "no progress lines");
    a->add_flag("--overwrite", overwrite,
                "replace an earlier run's results at the output (without it, existing results are refused)");
    if (*p.checkpoint) {
      a->add_flag("--restart", restart,
                  std::string("continue from the last checkpoint (") + p.checkpoint + ") of the same configuration");
      a->add_option("--stop-after-steps", stop_after_steps,
                    "stop as a kill would after this many steps of this invocation (no outputs; the last checkpoint "
                    "is kept; exit status 3): for restart tests and job schedulers")
          ->check(CLI::PositiveNumber);
    }
    outputs.push_back(a->add_option("-o,--output", output_override,
                  std::string("override ") + p.name + "." + p.output_key +
                      " (relative to the working directory; recorded in the resolved configuration)"));
    a->footer("Configuration keys:\n" + config::describe(dem::run_schema(p.name), 2));
    apps.push_back(a);
  }
  CLI11_PARSE(app, argc, argv);
  for (std::size_t k = 0; k < apps.size(); ++k) {
    if (!*apps[k]) continue;
    const dem::Protocol& p = table[k];
    if (outputs[k]->count() > 0 && output_override.empty()) {
      std::fprintf(stderr, "madem-dem %s: -o/--output must not be empty\n", p.name);
      return 1;
    }
    try {
      const dem::ProtocolOptions opt{!quiet, restart, overwrite, stop_after_steps};
      const dem::RunConfig rc = dem::validate_run(p, config_path, output_override, opt);  // all problems at once
      if (check) {
        std::printf("%s: valid %s configuration\n", config_path.c_str(), p.name);
        return 0;
      }
      if (rc.threads > 0) omp_set_num_threads(rc.threads);
      return p.run(rc, opt);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "madem-dem %s: %s\n", p.name, e.what());
      return 1;
    }
  }
  return 1;
}
