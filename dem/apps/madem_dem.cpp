// madem-dem: the DEM runner.
//   madem-dem prepare RUN.yaml [--check] [--restart]   packing preparation → packing HDF5
//   madem-dem indent  RUN.yaml [--check] [--restart]   nanoindentation → load curves, energies,
//                                        bond events, snapshots; checkpoints
//   madem-dem export  RUN.yaml [--check]   a packing → LAMMPS data file / extended XYZ
#include <CLI/CLI.hpp>
#include <omp.h>

#include <cstdio>
#include <filesystem>

#include "madem/dem/config/run_config.hpp"
#include "madem/dem/protocols/protocols.hpp"

int main(int argc, char** argv) {
  using namespace madem;
  CLI::App app{"madem-dem: adhesive frictional DEM (tabulated FE or analytic contact laws)"};
  app.require_subcommand(1);
  std::string config_path, output_override;
  bool check = false, quiet = false, restart = false;
  struct Sub {
    const char* name;
    const char* help;
    int (*run)(const dem::RunConfig&, const dem::ProtocolOptions&);
  };
  const Sub subs[] = {{"prepare", "prepare a packing: insertion, compaction, relaxation", dem::run_prepare},
                      {"indent", "indent a packing with a spherical indenter", dem::run_indent},
                      {"export", "export a packing to a LAMMPS data file and/or extended XYZ", dem::run_export}};
  std::vector<CLI::App*> apps;
  for (const Sub& s : subs) {
    CLI::App* a = app.add_subcommand(s.name, s.help);
    a->add_option("config", config_path, "YAML run configuration")->required();
    a->add_flag("--check", check, "validate the configuration (and the files it names) without running");
    a->add_flag("--quiet", quiet, "no progress lines");
    if (std::string(s.name) != "export")
      a->add_flag("--restart", restart,
                  std::string("continue from the last checkpoint (") +
                      (std::string(s.name) == "indent" ? "output_dir/checkpoint.h5" : "<output>.checkpoint.h5") +
                      ") of the same configuration");
    a->add_option("-o,--output", output_override,
                  std::string("override ") +
                      (std::string(s.name) == "prepare" ? "prepare.output"
                                                        : std::string(s.name) == "indent" ? "indent.output_dir" : "export.lammps_data") +
                      " (relative to the working directory)");
    a->footer("Configuration keys:\n" + config::describe(dem::run_schema(s.name), 2));
    apps.push_back(a);
  }
  CLI11_PARSE(app, argc, argv);
  for (std::size_t k = 0; k < apps.size(); ++k) {
    if (!*apps[k]) continue;
    try {
      dem::RunConfig rc = dem::load_run_config(config_path, subs[k].name);
      if (!output_override.empty()) {
        const std::string name = subs[k].name;
        const char* key = name == "prepare" ? "output" : name == "indent" ? "output_dir" : "lammps_data";
        rc.root[subs[k].name][key] = std::filesystem::absolute(output_override).string();
      }
      if (check) {
        dem::check_protocol_inputs(rc, subs[k].name);
        std::printf("%s: valid %s configuration\n", config_path.c_str(), subs[k].name);
        return 0;
      }
      if (rc.threads > 0) omp_set_num_threads(rc.threads);
      return subs[k].run(rc, dem::ProtocolOptions{!quiet, restart});
    } catch (const std::exception& e) {
      std::fprintf(stderr, "madem-dem %s: %s\n", subs[k].name, e.what());
      return 1;
    }
  }
  return 1;
}
