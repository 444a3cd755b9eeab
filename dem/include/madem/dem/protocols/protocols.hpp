#pragma once
// Protocols of the DEM runner: packing preparation and nanoindentation.
#include <string>
#include <vector>

#include "madem/dem/config/run_config.hpp"

namespace madem::dem {

struct ProtocolOptions {
  bool progress_on_terminal = true;  // progress: a line with rate and ETA (terminal), plain periodic lines (log); false: none
  bool restart = false;              // continue from the checkpoint in the output directory
};

/// `prepare`: random insertion, compaction onto the substrate, release, relaxation; writes the
/// packing (HDF5) and prints its statistics. Returns 0 on success.
int run_prepare(const RunConfig& rc, const ProtocolOptions& opt);
/// `indent`: indentation cycles at one or several locations; writes load curves, energy budget,
/// bond events, snapshots (indent_spot.hpp); checkpoints and restarts.
int run_indent(const RunConfig& rc, const ProtocolOptions& opt);

/// `export`: a packing to a LAMMPS data file (atom_style sphere) and/or extended XYZ.
int run_export(const RunConfig& rc, const ProtocolOptions& opt);

/// Checks the files a protocol section names (packing readable, output directory usable)
/// without running: what `--check` adds to the schema validation. Throws with file names.
void check_protocol_inputs(const RunConfig& rc, const std::string& protocol_key);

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

/// The particle diameters (nm) `prepare` draws for its section of `rc` (distribution, count, seed).
std::vector<double> draw_particle_diameters(const RunConfig& rc);

/// Volume of a sphere (centre z = c, radius R) between the planes z1 < z2.
double sphere_slab_volume(double c, double R, double z1, double z2);

}  // namespace madem::dem
