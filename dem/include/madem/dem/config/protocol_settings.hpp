#pragma once
// Typed settings of the protocol sections (`prepare`, `indent`, `export`): each section of a
// validated run configuration is read once, here, into a struct; protocols never look up YAML
// keys themselves. Paths are resolved against the configuration file. Schemas (keys, ranges,
// defaults, help): protocols/protocol_schemas.cpp.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "madem/dem/config/run_config.hpp"
#include "madem/dem/types.hpp"

namespace madem::dem {

// ------------------------------------------------------------------ prepare
enum class RelaxationFriction { none, production };

struct PrepareSettings {
  std::int64_t count = 4000;
  std::string diameter_distribution = "uniform";  // uniform | normal | lognormal | file
  double diameter_mean_nm = 20.0, diameter_half_width_nm = 4.8, diameter_std_nm = 2.77;
  std::string diameter_file;                      // resolved; file distribution only
  std::uint64_t seed = 1;
  double box_x_nm = 370.0, box_y_nm = 370.0, insertion_volume_fraction = 0.25;
  bool compaction_frictionless = true;            // compaction_contacts: frictionless_hertz
  double compaction_acceleration_nm_per_ns2 = 50.0, compaction_time_ns = 40.0;
  double viscous_damping_per_ns = 1.0, cundall_damping = 0.1;
  double relaxation_max_time_ns = 40.0, kinetic_energy_per_particle_aJ = 1e-5, unbalanced_force_ratio = 1e-2;
  RelaxationFriction relaxation_friction = RelaxationFriction::none;
  std::int64_t checkpoint_every_steps = 100000;
  std::string output;                             // resolved
};
PrepareSettings read_prepare_settings(const RunConfig& rc);

// ------------------------------------------------------------------ indent
/// How a requested location becomes the indenter axis.
///  first_touch: lower the tip at (x, y) (or above the given particle), find the particle it
///    would touch first, centre the axis on it, and repeat until that particle no longer
///    changes (the highest touch point rises at every change, so this ends).
///  nearest_centre: the axis through the centre of the given particle, or of the exposed
///    particle whose centre is laterally nearest to (x, y) (the rule before first touch).
enum class Targeting { first_touch, nearest_centre };
const char* targeting_name(Targeting t);

struct LocationSpec {
  ParticleId particle_id = 0;  // 0: by position
  double x_nm = -1.0, y_nm = -1.0;  // -1: box centre
  std::string where;           // file:line of its definition (messages)
};

/// `locations: {random: N, seed: S, min_distance_nm: D}`: N spots drawn uniformly over the
/// surface, each resolved by the targeting rule; a drawn spot is kept only if its indenter axis
/// lies at least D (laterally, periodic) from every spot already kept.
struct RandomLocations {
  std::int64_t count = 0;
  std::uint64_t seed = 1;
  double min_distance_nm = 30.0;
  std::string where;
};

struct IndentSettings {
  std::string packing, output_dir;  // resolved
  double radius_nm = 8.0, velocity_m_per_s = 0.1, start_gap_nm = 1.0;
  double max_load_nN = 800.0, max_depth_nm = 0.0, hold_ns = 0.0, max_time_ns = 1e5;
  double max_withdrawal_nm = 30.0;  // withdrawal ends this far above first contact (0: only when free)
  long cycles = 1;
  double viscous_damping_per_ns = 0.0;
  std::int64_t output_every_steps = 100;
  std::int64_t checkpoint_every_steps = 0;
  Targeting targeting = Targeting::first_touch;
  std::vector<LocationSpec> locations;  // the spots given one by one (one entry when none is listed)
  std::optional<RandomLocations> random_locations;  // instead of `locations`
  std::vector<double> measure_depths_nm;            // load recorded at these depths while loading; ascending
  // snapshots
  std::vector<double> snapshot_times_ns, snapshot_depths_nm, snapshot_loads_nN;  // ascending
  bool snapshot_turning_points = true, write_dump = true, write_vtk = true;
  double strain_cutoff_nm = 0.0;
};
/// Throws Error naming file:line for combinations the schema cannot express.
IndentSettings read_indent_settings(const RunConfig& rc);

// ------------------------------------------------------------------ contact
/// `contact`: one contact of the run's laws, driven along its normal (protocols/contact.cpp).
enum class ContactPair { particle_particle, particle_substrate, particle_indenter };
const char* contact_pair_name(ContactPair p);

struct ContactSettings {
  ContactPair pair = ContactPair::particle_particle;
  double radius_nm = 10.0;          // the driven particle
  double partner_radius_nm = 0.0;   // particle_particle: the held particle (0: = radius_nm); particle_indenter: the tip
  double velocity_m_per_s = 0.1;    // normal drive, approach and retraction
  double start_gap_nm = -1.0;       // surface gap at the start (< 0: 0.2 nm beyond the law's interaction range)
  double max_approach_nm = 0.0, max_force_nN = 0.0;  // turning point: whichever comes first (0: not used)
  double slide_distance_nm = 0.0, slide_velocity_m_per_s = 0.1;  // tangential drive (+x) at the turning point
  double end_gap_nm = -1.0;         // retraction ends at this gap (< 0: the start gap)
  std::int64_t output_every_steps = 10;
  std::string output_dir;           // resolved
};
/// Throws Error naming file:line for combinations the schema cannot express.
ContactSettings read_contact_settings(const RunConfig& rc);

// ------------------------------------------------------------------ export
struct ExportSettings {
  std::string packing, packing_as_given, lammps_data, xyz;  // resolved (packing_as_given: for the file's title)
  double top_margin_nm = 20.0;
};
ExportSettings read_export_settings(const RunConfig& rc);

}  // namespace madem::dem
