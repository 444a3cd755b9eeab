// Schemas of the protocol sections (one per protocol; registry by key).
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "madem/dem/config/run_config.hpp"
#include "madem/dem/protocols/protocols.hpp"

namespace madem::dem {
namespace {
using namespace madem::config;

Key with_default(Key k, std::string yaml) {
  k.default_value = std::move(yaml);
  return k;
}

const Schema& relaxation_schema() {
  static const Schema s{
      "relaxation",
      {optional_choice("friction", "none", {"none", "production"},
                       "friction during relaxation: none (adhesive normal law only; sliding, rolling and twisting "
                       "springs start at zero when the indent switches the configured laws on — the paper prepares "
                       "one packing per w for every μs, so preparation must not depend on μs) or production (the "
                       "configured laws: the packing keeps the tangential preload built while it settles)")}};
  return s;
}

const Schema& prepare_schema() {
  static const Schema s{
      "prepare",
      {optional_integer("count", 4000, 1, 10000000, "number of particles"),
       optional_choice("diameter_distribution", "uniform", {"uniform", "normal", "lognormal", "file"},
                       "particle diameters: uniform in mean ± half width; normal or log-normal with mean and standard "
                       "deviation (truncated at 3 standard deviations); or drawn from the diameters listed in diameter_file"),
       optional_real("diameter_mean_nm", 20.0, 0.0, 1e4, "mean diameter (uniform, normal, lognormal)", true),
       optional_real("diameter_half_width_nm", 4.8, 0.0, 1e4, "uniform: diameters in mean ± half width"),
       optional_real("diameter_std_nm", 2.77, 0.0, 1e4, "normal, lognormal: standard deviation of the diameter"),
       optional_string("diameter_file", "", "file: text file of measured diameters in nm (one per line, # comments), "
                                            "relative to this file; `count` diameters are drawn from it with replacement"),
       optional_integer("seed", 1, 0, 4294967295L, "random seed"),
       optional_real("box_x_nm", 370.0, 0.0, 1e6, "periodic length in x", true),
       optional_real("box_y_nm", 370.0, 0.0, 1e6, "periodic length in y", true),
       optional_real("insertion_volume_fraction", 0.25, 0.0, 0.4, "solid fraction of the loose random insertion", true),
       optional_choice("compaction_contacts", "frictionless_hertz", {"frictionless_hertz", "configured"},
                       "contact laws while compacting: non-adhesive frictionless Hertz (dense random packing), "
                       "or the configured ones"),
       optional_real("compaction_acceleration_nm_per_ns2", 50.0, 0.0, 1e6, "downward body acceleration during compaction"),
       optional_real("compaction_time_ns", 40.0, 0.0, 1e6, "duration of the compaction stage"),
       optional_real("viscous_damping_per_ns", 1.0, 0.0, 1e3, "global viscous damping during preparation"),
       optional_real("cundall_damping", 0.1, 0.0, 0.99, "global non-viscous damping during preparation"),
       optional_section("relaxation", relaxation_schema(), "contact laws of the relaxation stage"),
       optional_real("relaxation_max_time_ns", 40.0, 0.0, 1e6, "upper bound of the relaxation stage"),
       optional_real("kinetic_energy_per_particle_aJ", 1e-5, 0.0, 1e6, "relaxed when KE/N is below this ...", true),
       optional_real("unbalanced_force_ratio", 1e-2, 0.0, 1.0, "... and mean|F_net|/mean|F_contact| below this", true),
       optional_integer("checkpoint_every_steps", 100000, 0, 1000000000000L,
                        "checkpoint (<output>.checkpoint.h5) every this many steps (0: never); continue with --restart"),
       required_string("output", "packing file to write (HDF5)")}};
  return s;
}

const Schema& location_schema() {
  static const Schema s{
      "location",
      {optional_integer("particle_id", 0, 0, 1000000000000L, "lower the tip above this particle's centre (0: at x_nm, y_nm); the spot is then resolved by targeting"),
       optional_real("x_nm", -1.0, -1.0, 1e6, "lateral position (-1: box centre)"),
       optional_real("y_nm", -1.0, -1.0, 1e6, "lateral position (-1: box centre)")}};
  return s;
}

const Schema& random_locations_schema() {
  static const Schema s{
      "random locations",
      {required_integer("random", 1, 10000, "number of spots, drawn uniformly over the surface"),
       optional_integer("seed", 1, 0, 4294967295L, "random seed (the same seed gives the same spots)"),
       optional_real("min_distance_nm", 30.0, 0.0, 1e6,
                     "least lateral distance (periodic) between the indenter axes of two spots")}};
  return s;
}

const Schema& snapshot_schema() {
  static const Schema s{
      "snapshots",
      {optional_real_list("at_times_ns", 0.0, 1e9, "snapshots at these times since the start of the location's run"),
       optional_real_list("at_depths_nm", 0.0, 1e4, "... when the depth first reaches these values while loading (every cycle)"),
       optional_real_list("at_loads_nN", 0.0, 1e7, "... when the load first reaches these values while loading (every cycle)"),
       optional_boolean("at_turning_points", true, "... at the maximum of each cycle and after each withdrawal"),
       optional_choice("format", "both", {"both", "lammps_dump", "vtk"}, "LAMMPS dump text (OVITO) and/or VTK PolyData (ParaView)"),
       optional_real("strain_cutoff_nm", 0.0, 0.0, 1e4,
                     "neighbour cutoff of the affine von Mises strain (0: 1.5 × the largest particle diameter)")}};
  return s;
}

const Schema& indent_schema() {
  static const Schema s{
      "indent",
      {required_string("packing", "packing file (from `prepare`), relative to this file"),
       optional_real("radius_nm", 8.0, 0.0, 1e4, "indenter radius", true),
       optional_integer("particle_id", 0, 0, 1000000000000L, "lower the tip above this particle's centre (0: at x_nm, y_nm); the spot is then resolved by targeting"),
       optional_real("x_nm", -1.0, -1.0, 1e6, "lateral position (-1: box centre)"),
       optional_real("y_nm", -1.0, -1.0, 1e6, "lateral position (-1: box centre)"),
       optional_section_list_or("locations", location_schema(), random_locations_schema(),
                                "several spots, each indented from the same packing (instead of particle_id / x_nm / "
                                "y_nm), as a list or as {random: N, seed: S, min_distance_nm: D}; results in "
                                "output_dir/location_NN/, locations.csv and locations_summary.csv"),
       optional_choice("targeting", "first_touch", {"first_touch", "nearest_centre"},
                       "how a location becomes the indenter axis: first_touch (lower the tip there, centre it on the "
                       "particle it touches first, repeat until that particle no longer changes) or nearest_centre "
                       "(the axis through the given particle, or the exposed particle whose centre is nearest to x, y)"),
       with_default(optional_real_list("measure_depths_nm", 0.0, 1e4,
                                       "the load is recorded where the depth first reaches these values while loading "
                                       "(every cycle; interpolated within the step; 9.27 nm: the paper's Fig. 1b depth)"),
                    "[2, 5, 9.27]"),
       optional_real("velocity_m_per_s", 0.1, 0.0, 1e4, "approach and withdrawal speed", true),
       optional_real("start_gap_nm", 1.0, 0.0, 1e3, "initial gap between indenter and particle surfaces"),
       optional_real("max_load_nN", 800.0, 0.0, 1e7, "load limit of each cycle", true),
       optional_real("max_depth_nm", 0.0, 0.0, 1e4, "depth limit of each cycle (0: none)"),
       optional_real("max_withdrawal_nm", 30.0, 0.0, 1e4,
                     "withdrawal ends when the indenter is free or this far above first contact, with particles still "
                     "adhering (picked up; counted in the results) (0: only when free)"),
       optional_real("hold_ns", 0.0, 0.0, 1e6, "hold at the turning point"),
       optional_integer("cycles", 1, 1, 1000, "repeated indents at the same spot"),
       optional_real("viscous_damping_per_ns", 0.0, 0.0, 1e3, "global viscous damping during indentation"),
       optional_integer("output_every_steps", 100, 1, 100000000, "sampling of curves and energies"),
       optional_section("snapshots", snapshot_schema(), "particle snapshots with strain and contact network"),
       optional_integer("checkpoint_every_steps", 50000, 0, 1000000000000L,
                        "checkpoint (output_dir/checkpoint.h5) every this many steps (0: never); continue with --restart"),
       optional_real("max_time_ns", 1e5, 0.0, 1e9, "abort if a cycle has not ended by then", true),
       required_string("output_dir", "directory for the results (created)")}};
  return s;
}

const Schema& contact_schema() {
  static const Schema s{
      "contact",
      {required_choice("pair", {"particle_particle", "particle_substrate", "particle_indenter"},
                       "which of the run's contact laws: two particles, a particle on the flat substrate, or a particle "
                       "and the spherical indenter (contacts.<pair>, with the run's table and materials)"),
       required_real("radius_nm", 0.0, 1e4, "radius of the driven particle", true),
       optional_real("partner_radius_nm", 0.0, 0.0, 1e4,
                     "particle_particle: radius of the held particle (0: radius_nm); particle_indenter: the indenter "
                     "radius (required); particle_substrate: not used"),
       optional_real("velocity_m_per_s", 0.1, 0.0, 1e4, "normal drive speed, approach and retraction", true),
       optional_real("start_gap_nm", -1.0, -1.0, 1e3,
                     "surface gap at the start, −δ (-1: 0.2 nm beyond the law's interaction range at this R*)"),
       optional_real("max_approach_nm", 0.0, 0.0, 1e4, "the drive turns at this approach δ (0: not used) ..."),
       optional_real("max_force_nN", 0.0, 0.0, 1e7, "... or at this normal force, whichever comes first (0: not used)"),
       optional_real("slide_distance_nm", 0.0, 0.0, 1e4,
                     "at the turning point, drive the particle this far along +x (tangential drive; 0: none), then retract"),
       optional_real("slide_velocity_m_per_s", 0.1, 0.0, 1e4, "speed of the tangential drive", true),
       optional_real("end_gap_nm", -1.0, -1.0, 1e3, "the retraction ends at this surface gap (-1: the start gap)"),
       optional_integer("output_every_steps", 10, 1, 100000000,
                        "sampling of curve.csv (the steps at which a bond forms or breaks, and the step before each, "
                        "are always written)"),
       required_string("output_dir", "directory for curve.csv and summary.txt (created)")}};
  return s;
}

const Schema& export_schema() {
  static const Schema s{"export",
                        {required_string("packing", "packing file to export"),
                         optional_string("lammps_data", "", "LAMMPS data file (atom_style sphere, units nano)"),
                         optional_string("xyz", "", "extended XYZ file"),
                         optional_real("top_margin_nm", 20.0, 0.0, 1e6, "free space above the film in the box")}};
  return s;
}

}  // namespace

void stop_as_if_killed(const char* protocol, std::int64_t steps_done) {
  std::fprintf(stderr, "%s: stopped after %lld steps (--stop-after-steps); continue with --restart\n", protocol,
               static_cast<long long>(steps_done));
  std::fflush(stderr);
  std::_Exit(3);
}

const std::vector<Protocol>& protocols() {
  static const std::vector<Protocol> table{
      {"prepare", "prepare a packing: insertion, compaction, relaxation", prepare_schema, "output",
       "<output>.checkpoint.h5", check_prepare_inputs, run_prepare},
      {"indent", "indent a packing with a spherical indenter", indent_schema, "output_dir", "output_dir/checkpoint.h5",
       check_indent_inputs, run_indent},
      {"export", "export a packing to a LAMMPS data file and/or extended XYZ", export_schema, "lammps_data", "",
       check_export_inputs, run_export},
      {"contact", "drive one contact of the run's laws through approach, jump-in, compression, retraction and pull-off",
       contact_schema, "output_dir", "", check_contact_inputs, run_contact}};
  return table;
}

const config::Schema& protocol_schema(const std::string& key) {
  for (const Protocol& p : protocols())
    if (key == p.name) return p.schema();
  throw std::invalid_argument("unknown protocol '" + key + "'");
}

}  // namespace madem::dem
