#pragma once
// One indentation location: the cycle state machine (approach → load to the limit → hold →
// withdraw until free, repeated), what it records (load curve, energy budget, bond events,
// snapshots), its checkpointable state, and its output files.
//
// Definitions. Depth: indenter displacement from its position at first contact (the first
// step with a bonded particle–indenter contact in cycle 1). Load: z component of the force
// the particles exert on the indenter (> 0 pushes it back). Residual depth of a cycle: depth
// where the load first returns to zero while unloading; release depth: where the indenter
// comes free (adhesion holds it longer).
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "madem/dem/config/protocol_settings.hpp"
#include "madem/dem/engine.hpp"
#include "madem/hdf5/h5.hpp"

namespace madem::dem::indent_detail {

enum class Phase : int { loading = 0, holding = 1, unloading = 2 };
const char* phase_name(Phase p);

/// The protocol settings of the `indent` section (config/protocol_settings.hpp).
using Settings = IndentSettings;

enum class SnapshotReason : int { time = 0, depth = 1, load = 2, maximum = 3, withdrawn = 4 };

struct CurveRow {
  std::int64_t cycle;
  Phase phase;
  double time_ns, indenter_z_nm, depth_nm, load_nN;
};
struct EnergyRow {
  double time_ns;
  EnergyBudget budget;
};
struct EventRow {
  std::int64_t cycle;
  double depth_nm;
  BondEventRecord event;
};
struct SnapshotRow {
  std::int64_t index, cycle, step;
  SnapshotReason reason;
  double trigger_value, time_ns, depth_nm, load_nN;
  std::string file_stem() const;
};
struct CycleResult {
  double max_depth_nm, max_load_nN, residual_depth_nm, release_depth_nm;
  bool free_at_end;                 // the indenter came free (else the withdrawal limit ended the cycle)
  std::int64_t adhering_particles;  // still bonded to the indenter when the withdrawal ended (picked up)
  std::int64_t bonded_at_turn = 0;  // particles bonded to the indenter at the turning point (maximum)
  double indenter_work_aJ = 0.0;    // work of the indenter over the cycle
  double dissipated_aJ = 0.0;       // energy dissipated over the cycle (all channels)
  std::vector<double> loads_at_depths_nN;  // at Settings::measure_depths_nm while loading (NaN: not reached)
};

/// Everything of a location's run besides the engine (checkpointed with it).
struct SpotState {
  std::int64_t cycle = 1;
  Phase phase = Phase::loading;
  std::int64_t step_in_cycle = 0;
  double start_time_ns = 0.0, cycle_start_ns = 0.0, turn_time_ns = 0.0, hold_until_ns = 0.0;
  double z_contact_nm = std::numeric_limits<double>::quiet_NaN();
  double cycle_max_depth_nm = 0.0, cycle_max_load_nN = 0.0;
  double zero_load_depth_nm = std::numeric_limits<double>::quiet_NaN();
  double previous_depth_nm = 0.0, previous_load_nN = 0.0;  // last step (depth measures interpolate within a step)
  double cycle_start_work_aJ = 0.0, cycle_start_dissipated_aJ = 0.0;
  std::int64_t cycle_bonded_at_turn = 0;
  std::vector<double> cycle_loads_at_depths_nN;  // this cycle's, as measured so far
  std::uint64_t next_time_snapshot = 0, next_depth_snapshot = 0, next_load_snapshot = 0;
  bool finished = false;
  std::vector<CurveRow> curve;
  std::vector<EnergyRow> energy;
  std::vector<EventRow> events;
  std::vector<SnapshotRow> snapshots;
  std::vector<CycleResult> cycles;
};

void write_spot_state(const h5::Group& g, const SpotState& s);
SpotState read_spot_state(const h5::Group& g);

/// A file name on one header line: line breaks and other control characters escaped as \xNN
/// (a name with a newline would otherwise start a bare data line in a CSV).
std::string one_line(const std::string& s);

/// Provenance written into every output.
struct Provenance {
  std::string config_file, resolved_config, table_file, table_sha256, packing_file, packing_sha256;
  std::string table_uncertainty;   // what the table states about its errors here (run_checks.hpp), lines
  std::string csv_header() const;  // "# ..." lines
  void write(const h5::Group& root) const;
};

/// How the location was chosen (targeting.hpp), for the outputs.
struct SpotDescription {
  Targeting targeting = Targeting::first_touch;
  double requested_x_nm = 0.0, requested_y_nm = 0.0, axis_x_nm = 0.0, axis_y_nm = 0.0;
  ParticleId first_touched_id = 0;  // the particle the tip meets first on the axis (≠ particle_id: a flank)
  int moves = 0;                    // first touch: re-centrings
  std::vector<ParticleId> footprint_at_max;  // other particles in the tip's footprint at cycle 1's maximum depth
};

/// Runs one location. The engine is set up (packing, substrate, indenter at its start);
/// `reference_*` is the configuration strains and u_z refer to (the packing's).
class IndentSpot {
 public:
  IndentSpot(Engine& engine, const Settings& settings, std::filesystem::path out_dir, std::vector<Vec3> reference_position,
             std::vector<Eigen::Vector3i> reference_image, ParticleId particle_id, SpotState state);
  /// One engine step and its bookkeeping; returns true once the last cycle has ended.
  bool advance();
  const SpotState& state() const { return state_; }
  /// Estimated fraction of this location's run done, in [0, 1] (progress line).
  double fraction_done() const;
  /// The indenter's depth now (see the definitions above; 0 before first contact).
  double depth_nm() const;
  /// Writes load_curve.csv, energy.csv, bond_events.csv, snapshots.csv, summary.txt and
  /// indent.h5 into the output directory (each atomically).
  void write_outputs(const Provenance& prov, const SpotDescription& where) const;

 private:
  void snapshot(SnapshotReason reason, double value, double depth, double load);

  Engine& e_;
  const Settings& s_;
  std::filesystem::path out_dir_;
  std::vector<Vec3> ref_x_;
  std::vector<Eigen::Vector3i> ref_image_;
  ParticleId particle_id_;
  SpotState state_;
};

}  // namespace madem::dem::indent_detail
