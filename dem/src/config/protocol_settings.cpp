// Protocol sections → typed settings (the only place their YAML keys are looked up).
#include "madem/dem/config/protocol_settings.hpp"

#include <algorithm>
#include <cstdio>

#include "madem/error.hpp"

namespace madem::dem {
namespace {

std::string where(const RunConfig& rc, const YAML::Node& n) { return config_position(rc, n); }

std::vector<double> sorted_list(const YAML::Node& n) {
  std::vector<double> v = n.as<std::vector<double>>();
  std::sort(v.begin(), v.end());
  return v;
}

std::string path_of(const RunConfig& rc, const YAML::Node& c, const char* key) {
  const std::string p = config::string(c, key);
  return p.empty() ? p : resolve_config_path(rc.file, p);
}

// A path that must be given (an empty one would name the configuration's own folder).
std::string required_path(const RunConfig& rc, const YAML::Node& c, const char* section, const char* key) {
  const std::string p = path_of(rc, c, key);
  if (p.empty()) throw Error(where(rc, c[key]) + ": " + section + "." + key + " must not be empty");
  return p;
}

// Runs are bounded: a time limit that needs more than this many steps is refused (a tiny time
// step would otherwise run with no visible progress for ever).
constexpr double max_steps = 1e12;
void check_step_bound(const RunConfig& rc, double time_ns, const std::string& what) {
  const double steps = time_ns / rc.engine.time_step_ns;
  if (!(steps <= max_steps))
  {
    char n[32];
    std::snprintf(n, sizeof n, "%.3g", steps);
    throw Error(where(rc, rc.root["integration"]["time_step_ps"]) + ": integration.time_step_ps: " + what + " would take " +
                n + " steps (bound 1e12): raise the time step or lower the time limit");
  }
}

// Where a spot is defined: its particle_id, x_nm or y_nm if set (not the default), else the
// section (defaults filled in by the schema carry no position of their own).
std::string spot_where(const RunConfig& rc, const YAML::Node& n) {
  if (config::integer(n, "particle_id") != 0) return where(rc, n["particle_id"]);
  for (const char* key : {"x_nm", "y_nm"})
    if (config::real(n, key) != -1.0) return where(rc, n[key]);
  return where(rc, n);
}

}  // namespace

const char* targeting_name(Targeting t) { return t == Targeting::first_touch ? "first_touch" : "nearest_centre"; }

PrepareSettings read_prepare_settings(const RunConfig& rc) {
  const YAML::Node& c = rc.root["prepare"];
  PrepareSettings s;
  s.count = config::integer(c, "count");
  s.diameter_distribution = config::string(c, "diameter_distribution");
  s.diameter_mean_nm = config::real(c, "diameter_mean_nm");
  s.diameter_half_width_nm = config::real(c, "diameter_half_width_nm");
  s.diameter_std_nm = config::real(c, "diameter_std_nm");
  s.diameter_file = path_of(rc, c, "diameter_file");
  s.seed = static_cast<std::uint64_t>(config::integer(c, "seed"));
  s.box_x_nm = config::real(c, "box_x_nm");
  s.box_y_nm = config::real(c, "box_y_nm");
  s.insertion_volume_fraction = config::real(c, "insertion_volume_fraction");
  s.compaction_frictionless = config::string(c, "compaction_contacts") == "frictionless_hertz";
  s.compaction_acceleration_nm_per_ns2 = config::real(c, "compaction_acceleration_nm_per_ns2");
  s.compaction_time_ns = config::real(c, "compaction_time_ns");
  s.viscous_damping_per_ns = config::real(c, "viscous_damping_per_ns");
  s.cundall_damping = config::real(c, "cundall_damping");
  s.relaxation_max_time_ns = config::real(c, "relaxation_max_time_ns");
  s.kinetic_energy_per_particle_aJ = config::real(c, "kinetic_energy_per_particle_aJ");
  s.unbalanced_force_ratio = config::real(c, "unbalanced_force_ratio");
  s.relaxation_friction = config::string(c["relaxation"], "friction") == "production" ? RelaxationFriction::production
                                                                                       : RelaxationFriction::none;
  s.checkpoint_every_steps = config::integer(c, "checkpoint_every_steps");
  s.output = required_path(rc, c, "prepare", "output");
  check_step_bound(rc, s.compaction_time_ns + s.relaxation_max_time_ns, "compaction_time_ns + relaxation_max_time_ns");
  if (s.diameter_distribution == "uniform" && !(s.diameter_half_width_nm < s.diameter_mean_nm))
    throw Error(where(rc, c["diameter_half_width_nm"]) + ": prepare.diameter_half_width_nm must be smaller than diameter_mean_nm");
  if (s.diameter_distribution == "normal" && !(3.0 * s.diameter_std_nm < s.diameter_mean_nm))
    throw Error(where(rc, c["diameter_std_nm"]) +
                ": prepare.diameter_std_nm: a normal distribution truncated at 3 sd needs sd < mean / 3");
  if (s.diameter_distribution == "file" && s.diameter_file.empty())
    throw Error(where(rc, c["diameter_distribution"]) + ": prepare.diameter_file is required with diameter_distribution: file");
  return s;
}

IndentSettings read_indent_settings(const RunConfig& rc) {
  const YAML::Node& c = rc.root["indent"];
  IndentSettings s;
  s.packing = required_path(rc, c, "indent", "packing");
  s.output_dir = required_path(rc, c, "indent", "output_dir");
  s.radius_nm = config::real(c, "radius_nm");
  s.velocity_m_per_s = config::real(c, "velocity_m_per_s");
  s.start_gap_nm = config::real(c, "start_gap_nm");
  s.max_load_nN = config::real(c, "max_load_nN");
  s.max_depth_nm = config::real(c, "max_depth_nm");
  s.max_withdrawal_nm = config::real(c, "max_withdrawal_nm");
  s.hold_ns = config::real(c, "hold_ns");
  s.max_time_ns = config::real(c, "max_time_ns");
  s.cycles = config::integer(c, "cycles");
  s.viscous_damping_per_ns = config::real(c, "viscous_damping_per_ns");
  s.output_every_steps = config::integer(c, "output_every_steps");
  s.checkpoint_every_steps = config::integer(c, "checkpoint_every_steps");
  check_step_bound(rc, s.max_time_ns, "indent.max_time_ns (the guard on a cycle)");
  s.targeting = config::string(c, "targeting") == "nearest_centre" ? Targeting::nearest_centre : Targeting::first_touch;
  s.measure_depths_nm = sorted_list(c["measure_depths_nm"]);
  s.measure_depths_nm.erase(std::unique(s.measure_depths_nm.begin(), s.measure_depths_nm.end()), s.measure_depths_nm.end());
  const YAML::Node& sn = c["snapshots"];
  s.snapshot_times_ns = sorted_list(sn["at_times_ns"]);
  s.snapshot_depths_nm = sorted_list(sn["at_depths_nm"]);
  s.snapshot_loads_nN = sorted_list(sn["at_loads_nN"]);
  s.snapshot_turning_points = config::boolean(sn, "at_turning_points");
  const std::string format = config::string(sn, "format");
  s.write_dump = format != "vtk";
  s.write_vtk = format != "lammps_dump";
  s.strain_cutoff_nm = config::real(sn, "strain_cutoff_nm");

  // the single spot of the section, or its `locations` (a list, or random spots), which may
  // not be combined with the single-spot keys
  auto spot = [&](const YAML::Node& n) {
    return LocationSpec{static_cast<ParticleId>(config::integer(n, "particle_id")), config::real(n, "x_nm"),
                        config::real(n, "y_nm"), spot_where(rc, n)};
  };
  const YAML::Node& list = c["locations"];
  const bool given = list.IsMap() || list.size() > 0;
  if (given)
    for (const char* key : {"particle_id", "x_nm", "y_nm"})
      if (config::real(c, key) != (std::string(key) == "particle_id" ? 0.0 : -1.0))
        throw Error(where(rc, c[key]) + ": indent." + key + " cannot be combined with indent.locations (give each spot there)");
  if (list.IsMap()) {
    s.random_locations = RandomLocations{config::integer(list, "random"), static_cast<std::uint64_t>(config::integer(list, "seed")),
                                         config::real(list, "min_distance_nm"), where(rc, list)};
  } else if (given) {
    for (std::size_t k = 0; k < list.size(); ++k) s.locations.push_back(spot(list[k]));
  } else {
    s.locations.push_back(spot(c));
  }
  return s;
}

const char* contact_pair_name(ContactPair p) {
  switch (p) {
    case ContactPair::particle_particle: return "particle_particle";
    case ContactPair::particle_substrate: return "particle_substrate";
    case ContactPair::particle_indenter: return "particle_indenter";
  }
  return "?";
}

ContactSettings read_contact_settings(const RunConfig& rc) {
  const YAML::Node& c = rc.root["contact"];
  ContactSettings s;
  const std::string pair = config::string(c, "pair");
  s.pair = pair == "particle_substrate"  ? ContactPair::particle_substrate
           : pair == "particle_indenter" ? ContactPair::particle_indenter
                                         : ContactPair::particle_particle;
  s.radius_nm = config::real(c, "radius_nm");
  s.partner_radius_nm = config::real(c, "partner_radius_nm");
  s.velocity_m_per_s = config::real(c, "velocity_m_per_s");
  s.start_gap_nm = config::real(c, "start_gap_nm");
  s.max_approach_nm = config::real(c, "max_approach_nm");
  s.max_force_nN = config::real(c, "max_force_nN");
  s.slide_distance_nm = config::real(c, "slide_distance_nm");
  s.slide_velocity_m_per_s = config::real(c, "slide_velocity_m_per_s");
  s.end_gap_nm = config::real(c, "end_gap_nm");
  s.output_every_steps = config::integer(c, "output_every_steps");
  s.output_dir = required_path(rc, c, "contact", "output_dir");
  if (s.pair == ContactPair::particle_particle && s.partner_radius_nm == 0.0) s.partner_radius_nm = s.radius_nm;
  if (s.pair == ContactPair::particle_indenter && !(s.partner_radius_nm > 0.0))
    throw Error(where(rc, c["pair"]) + ": contact.partner_radius_nm (the indenter radius) is required for pair particle_indenter");
  if (s.pair == ContactPair::particle_substrate && s.partner_radius_nm != 0.0)
    throw Error(where(rc, c["partner_radius_nm"]) + ": contact.partner_radius_nm: the substrate is flat (leave it out)");
  if (!(s.max_approach_nm > 0.0) && !(s.max_force_nN > 0.0))
    throw Error(where(rc, c) + ": contact: give max_approach_nm and/or max_force_nN (where the drive turns)");
  // the longest path the drive may take, at its velocity, in steps (the run is bounded)
  const double gap = std::max(s.start_gap_nm, s.end_gap_nm) + 2.0;  // (≤ 0 until resolved: 2 nm allowance)
  const double reach = s.max_approach_nm > 0.0 ? s.max_approach_nm : s.radius_nm;
  const double time_ns = 2.0 * (std::max(gap, 0.0) + reach + 10.0) / s.velocity_m_per_s +
                         (s.slide_distance_nm > 0.0 ? s.slide_distance_nm / s.slide_velocity_m_per_s : 0.0);
  check_step_bound(rc, time_ns, "contact: the drive");
  return s;
}

ExportSettings read_export_settings(const RunConfig& rc) {
  const YAML::Node& c = rc.root["export"];
  ExportSettings s;
  s.packing_as_given = config::string(c, "packing");
  s.packing = required_path(rc, c, "export", "packing");
  s.lammps_data = path_of(rc, c, "lammps_data");
  s.xyz = path_of(rc, c, "xyz");
  s.top_margin_nm = config::real(c, "top_margin_nm");
  if (s.lammps_data.empty() && s.xyz.empty()) throw Error(rc.file + ": export: give lammps_data and/or xyz");
  return s;
}

}  // namespace madem::dem
