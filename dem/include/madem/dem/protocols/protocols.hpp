#pragma once
// Protocols of the DEM runner: packing preparation, nanoindentation, export, one driven contact.
#include <cstdint>
#include <string>
#include <vector>

#include "madem/dem/config/run_config.hpp"
#include "madem/io/output_claim.hpp"

namespace madem::dem {

struct ProtocolOptions {
  bool progress_on_terminal = true;  // progress: a line with rate and ETA (terminal), plain periodic lines (log); false: none
  bool restart = false;              // continue from the checkpoint in the output directory
  bool overwrite = false;            // replace an earlier run's results (madem/io/output_claim.hpp)
  /// > 0: after this many steps of this invocation, stop as a kill would (no outputs written,
  /// the last checkpoint kept, exit status 3) — deterministic restart tests and schedulers.
  std::int64_t stop_after_steps = 0;
  io::Reuse reuse() const { return restart ? io::Reuse::restart : overwrite ? io::Reuse::overwrite : io::Reuse::fresh; }
};

/// Ends the process as a kill would (no destructors, no outputs), saying where (stderr).
[[noreturn]] void stop_as_if_killed(const char* protocol, std::int64_t steps_done);

/// `prepare`: random insertion, compaction onto the substrate, release, relaxation; writes the
/// packing (HDF5) and prints its statistics. Returns 0 on success.
int run_prepare(const RunConfig& rc, const ProtocolOptions& opt);
/// `indent`: indentation cycles at one or several locations; writes load curves, energy budget,
/// bond events, snapshots (indent_spot.hpp); checkpoints and restarts.
int run_indent(const RunConfig& rc, const ProtocolOptions& opt);

/// `export`: a packing to a LAMMPS data file (atom_style sphere) and/or extended XYZ.
int run_export(const RunConfig& rc, const ProtocolOptions& opt);

/// `contact`: two bodies of one contact law (particle–particle, particle–substrate,
/// particle–indenter) driven along the normal through approach, jump-in, compression to a set
/// δ or force, an optional tangential slide, retraction and pull-off: the force the engine
/// applies, as curve.csv, with jump points and the energy budget in summary.txt.
int run_contact(const RunConfig& rc, const ProtocolOptions& opt);

/// What a protocol adds to the validation pass: reads the section's settings and the files it
/// names (packing readable, spots resolvable, table radii covering the run, output target
/// usable) without running; every problem is added to `doc`.
void check_prepare_inputs(const RunConfig& rc, const ProtocolOptions& opt, config::Document& doc);
void check_indent_inputs(const RunConfig& rc, const ProtocolOptions& opt, config::Document& doc);
void check_export_inputs(const RunConfig& rc, const ProtocolOptions& opt, config::Document& doc);
void check_contact_inputs(const RunConfig& rc, const ProtocolOptions& opt, config::Document& doc);

/// The protocols of madem-dem, one row each: the section key (= subcommand), its help, its
/// schema, the key that `-o` overrides, the input check and the run.
struct Protocol {
  const char* name;
  const char* help;
  const config::Schema& (*schema)();
  const char* output_key;
  const char* checkpoint;  // where --restart reads from (empty: no restart)
  void (*check)(const RunConfig&, const ProtocolOptions&, config::Document&);
  int (*run)(const RunConfig&, const ProtocolOptions&);
};
const std::vector<Protocol>& protocols();

/// The one validation pass, the same for a run and for --check: schema, table, contact models,
/// then the protocol's check (settings, packing, spots, table coverage, output target), with the
/// `-o` override applied first. Every problem is collected; throws config::ConfigError listing
/// them all (file:line:column each) before anything is created. (run_checks.cpp)
RunConfig validate_run(const Protocol& p, const std::string& config_path, const std::string& output_override,
                       const ProtocolOptions& opt);

/// Statistics of a packing on a substrate.
struct PackingStatistics {
  double packing_fraction = 0.0;     // in the slab [substrate + 2 d, surface − 2 d]
  double slab_bottom_nm = 0.0, slab_top_nm = 0.0;
  double thickness_nm = 0.0;         // 95th percentile of particle tops above the substrate
  double coordination = 0.0;         // 2 × (pair contacts) / N
  double kinetic_energy_per_particle_aJ = 0.0;
  double unbalanced_force_ratio = 0.0;  // mean |F_net| / mean |F_n| over contacts
};
PackingStatistics packing_statistics(const Engine& e, double substrate_height_nm);

/// Distribution of the pair contact forces (in contact: bonded): normal force quantiles (> 0
/// compressive), elastic sliding force quantiles, median |F_s|/|F_n|, stored spring energies.
/// The tangential preload a packing carries into an indent.
struct ContactForceStatistics {
  std::size_t contacts = 0;
  double normal_q05_nN = 0.0, normal_median_nN = 0.0, normal_q95_nN = 0.0;
  double sliding_median_nN = 0.0, sliding_q95_nN = 0.0, sliding_to_normal_median = 0.0;
  double stored_sliding_aJ = 0.0, stored_rolling_aJ = 0.0;
};
ContactForceStatistics contact_force_statistics(const Engine& e);

/// The particle diameters (nm) `prepare` draws for its section of `rc` (distribution, count, seed).
std::vector<double> draw_particle_diameters(const RunConfig& rc);

/// Volume of a sphere (centre z = c, radius R) between the planes z1 < z2.
double sphere_slab_volume(double c, double R, double z1, double z2);

}  // namespace madem::dem
