// Nanoindentation campaigns: for each location (one, or a list), a rigid spherical indenter
// is placed above a surface particle of the packing and runs the cycles of IndentSpot
// (approach, load to the limit, hold, withdraw until free). The indenter axis passes through
// the centre of the chosen surface particle; it starts start_gap above the highest particle
// under its footprint. Every location starts from the same packing. Checkpoints (engine and
// protocol state, output_dir/checkpoint.h5) are written atomically every
// checkpoint_every_steps; --restart continues from the last one bit-identically.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

#include "indent_spot.hpp"
#include "madem/dem/io/checkpoint_io.hpp"
#include "madem/dem/io/packing_io.hpp"
#include "madem/dem/protocols/protocols.hpp"
#include "madem/error.hpp"
#include "../io/output_file.hpp"
#include "progress.hpp"

namespace madem::dem {
namespace {
namespace fs = std::filesystem;

// Surface particle nearest to (x, y): exposed from above (no other particle overlaps the
// vertical column over its centre), then the smallest lateral distance.
std::size_t surface_particle_near(const Particles& p, const Box& box, double x, double y) {
  std::size_t best = p.size();
  double best_d = std::numeric_limits<double>::infinity();
  const Vec3 target(x, y, 0.0);
  for (std::size_t k = 0; k < p.size(); ++k) {
    Vec3 lateral = box.separation(p.position_nm[k], target);
    lateral.z() = 0.0;
    const double d = lateral.norm();
    if (d > best_d) continue;
    bool exposed = true;
    for (std::size_t j = 0; j < p.size() && exposed; ++j) {
      if (j == k || p.position_nm[j].z() <= p.position_nm[k].z()) continue;
      Vec3 s = box.separation(p.position_nm[j], p.position_nm[k]);
      s.z() = 0.0;
      exposed = s.norm() > p.radius_nm[j];
    }
    if (exposed) {
      best = k;
      best_d = d;
    }
  }
  if (best == p.size()) throw Error("indent: no surface particle found");
  return best;
}


using namespace indent_detail;

struct Location {
  ParticleId particle_id;  // 0: nearest surface particle to (x, y)
  double x_nm, y_nm;       // -1: box centre
  std::string where;       // file:line of its definition (messages)
};

std::string where(const RunConfig& rc, const YAML::Node& n) {
  const int line = n.Mark().line;
  return line >= 0 ? rc.file + ":" + std::to_string(line + 1) : rc.file;
}

std::vector<double> sorted_list(const YAML::Node& n) {
  std::vector<double> v = n.as<std::vector<double>>();
  std::sort(v.begin(), v.end());
  return v;
}

Settings read_settings(const YAML::Node& c) {
  Settings s;
  s.radius_nm = config::real(c, "radius_nm");
  s.velocity_m_per_s = config::real(c, "velocity_m_per_s");
  s.start_gap_nm = config::real(c, "start_gap_nm");
  s.max_load_nN = config::real(c, "max_load_nN");
  s.max_depth_nm = config::real(c, "max_depth_nm");
  s.max_withdrawal_nm = config::real(c, "max_withdrawal_nm");
  s.hold_ns = config::real(c, "hold_ns");
  s.max_time_ns = config::real(c, "max_time_ns");
  s.cycles = config::integer(c, "cycles");
  s.output_every_steps = config::integer(c, "output_every_steps");
  s.checkpoint_every_steps = config::integer(c, "checkpoint_every_steps");
  const YAML::Node& sn = c["snapshots"];
  s.snapshot_times_ns = sorted_list(sn["at_times_ns"]);
  s.snapshot_depths_nm = sorted_list(sn["at_depths_nm"]);
  s.snapshot_loads_nN = sorted_list(sn["at_loads_nN"]);
  s.snapshot_turning_points = config::boolean(sn, "at_turning_points");
  const std::string format = config::string(sn, "format");
  s.write_dump = format != "vtk";
  s.write_vtk = format != "lammps_dump";
  s.strain_cutoff_nm = config::real(sn, "strain_cutoff_nm");
  return s;
}

// The single spot of the section, or its `locations` list (which may not be combined with
// the single-spot keys).
std::vector<Location> read_locations(const RunConfig& rc, const YAML::Node& c) {
  auto loc = [&](const YAML::Node& n) {
    return Location{static_cast<ParticleId>(config::integer(n, "particle_id")), config::real(n, "x_nm"), config::real(n, "y_nm"),
                    where(rc, n["particle_id"])};
  };
  const YAML::Node& list = c["locations"];
  if (list.size() == 0) return {loc(c)};
  for (const char* key : {"particle_id", "x_nm", "y_nm"})
    if (config::real(c, key) != (std::string(key) == "particle_id" ? 0.0 : -1.0))
      throw Error(where(rc, c[key]) + ": indent." + key + " cannot be combined with indent.locations (give each spot there)");
  std::vector<Location> out;
  for (std::size_t k = 0; k < list.size(); ++k) out.push_back(loc(list[k]));
  return out;
}

std::size_t find_target(const Particles& p, const Box& box, const Location& l, const std::string& packing) {
  if (l.particle_id > 0) {
    for (std::size_t k = 0; k < p.size(); ++k)
      if (p.id[k] == l.particle_id) return k;
    throw Error(l.where + ": particle_id " + std::to_string(l.particle_id) + " is not in the packing " + packing);
  }
  return surface_particle_near(p, box, l.x_nm >= 0 ? l.x_nm : 0.5 * box.length_x_nm,
                               l.y_nm >= 0 ? l.y_nm : 0.5 * box.length_y_nm);
}

// Start position: `start_gap` above the highest particle under the indenter's footprint (the
// axis passes through the target particle's centre; a neighbour may stand higher off-axis).
Vec3 start_position(const Particles& p, const Box& box, std::size_t target, double radius, double gap) {
  Vec3 start = p.position_nm[target];
  double z_clear = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < p.size(); ++k) {
    Vec3 lateral = box.separation(p.position_nm[k], start);
    lateral.z() = 0.0;
    const double reach = p.radius_nm[k] + radius, rho = lateral.norm();
    if (rho < reach) z_clear = std::max(z_clear, p.position_nm[k].z() + std::sqrt(reach * reach - rho * rho));
  }
  start.z() = z_clear + gap;
  return start;
}

// Results of finished locations, kept in the checkpoint for the campaign summary.
struct LocationResult {
  std::int64_t location;
  ParticleId particle_id;
  Vec3 indenter_start;
  std::vector<CycleResult> cycles;
};

void write_checkpoint(const fs::path& path, const std::string& resolved, const std::string& packing_sha,
                      std::size_t location, const Engine& e, const SpotState& st, const std::vector<LocationResult>& done) {
  h5::File f = create_checkpoint(path.string(), "madem-indent-checkpoint", resolved);
  const h5::Group& root = f.root();
  root.write_attribute("packing_sha256", packing_sha);
  root.write_attribute("location", std::int64_t(location));
  write_engine_state(root.create_group("engine"), e.state());
  write_spot_state(root.create_group("spot"), st);
  const h5::Group dg = root.create_group("finished_locations");
  for (const auto& r : done) {
    const h5::Group g = dg.create_group("location_" + std::to_string(r.location));
    g.write_attribute("location", r.location);
    g.write_attribute("particle_id", std::int64_t(r.particle_id));
    g.write_dataset("indenter_start", {r.indenter_start.x(), r.indenter_start.y(), r.indenter_start.z()}, "nm");
    SpotState cycles_only;
    cycles_only.cycles = r.cycles;
    write_spot_state(g.create_group("spot"), cycles_only);
  }
  f.commit();
}

struct Checkpoint {
  std::size_t location = 0;
  EngineState engine;
  SpotState spot;
  std::vector<LocationResult> done;
};

Checkpoint read_checkpoint(const fs::path& path, const std::string& resolved, const std::string& packing_sha) {
  const h5::File f = open_checkpoint(path.string(), "madem-indent-checkpoint", resolved);
  const h5::Group& root = f.root();
  if (root.read_string_attribute("packing_sha256") != packing_sha)
    root.fail("/", "the checkpoint was written for a different packing file");
  Checkpoint c;
  c.location = static_cast<std::size_t>(root.read_int_attribute("location"));
  c.engine = read_engine_state(root.open_group("engine"));
  c.spot = read_spot_state(root.open_group("spot"));
  const h5::Group dg = root.open_group("finished_locations");
  for (const auto& name : dg.child_names()) {
    const h5::Group g = dg.open_group(name);
    LocationResult r;
    r.location = g.read_int_attribute("location");
    r.particle_id = g.read_int_attribute("particle_id");
    const auto x = g.read_dataset("indenter_start", "nm");
    if (x.size() != 3) g.fail(g.path(), "indenter_start needs 3 components");
    r.indenter_start = Vec3(x[0], x[1], x[2]);
    r.cycles = read_spot_state(g.open_group("spot")).cycles;
    c.done.push_back(r);
  }
  std::sort(c.done.begin(), c.done.end(), [](const auto& a, const auto& b) { return a.location < b.location; });
  return c;
}

// Where one location's wall time went (stderr only: timings are not results, and differ
// from run to run). "sampling, snapshots, progress" is what the protocol does between steps.
void report_time(std::size_t location, double total_s, const EngineTimings& t, double checkpoint_s, double results_s) {
  const double engine_s =
      t.neighbor_s + t.pair_kernel_s + t.wall_kernel_s + t.force_sum_s + t.bookkeeping_s + t.integrate_s;
  std::fprintf(stderr,
               "indent: location %zu took %.1f s: engine %.1f s (contact pairs %.1f, walls and indenter %.1f, force sums "
               "%.1f, energies and events %.1f, neighbour list %.1f, integration %.1f), sampling, snapshots and progress "
               "%.1f s, checkpoints %.1f s, writing the results %.1f s\n",
               location + 1, total_s, engine_s, t.pair_kernel_s, t.wall_kernel_s, t.force_sum_s, t.bookkeeping_s,
               t.neighbor_s, t.integrate_s, std::max(0.0, total_s - engine_s - checkpoint_s - results_s), checkpoint_s,
               results_s);
}

}  // namespace

void check_protocol_inputs(const RunConfig& rc, const std::string& key) {
  const YAML::Node& c = rc.root[key];
  if (key == "indent" || key == "export") {
    const std::string packing = resolve_config_path(rc.file, config::string(c, "packing"));
    const PackingFile pf = read_packing(packing, rc.particle_density);
    if (key == "indent")
      for (const Location& l : read_locations(rc, c)) (void)find_target(pf.particles, pf.box, l, packing);
    if (key == "export" && config::string(c, "lammps_data").empty() && config::string(c, "xyz").empty())
      throw Error(rc.file + ": export: give lammps_data and/or xyz");
  } else if (key == "prepare") {
    const fs::path out = resolve_config_path(rc.file, config::string(c, "output"));
    if (!out.parent_path().empty() && !fs::is_directory(out.parent_path()))
      throw Error(rc.file + ": prepare.output: directory '" + out.parent_path().string() + "' does not exist");
  }
}


int run_indent(const RunConfig& rc, const ProtocolOptions& opt) {
  const YAML::Node& c = rc.root["indent"];
  const fs::path packing_path = resolve_config_path(rc.file, config::string(c, "packing"));
  const fs::path out_dir = resolve_config_path(rc.file, config::string(c, "output_dir"));
  // particles in spatial order (a permutation: pairs' particles close in memory; see spatial_order.hpp)
  const PackingFile pf = in_spatial_order(read_packing(packing_path.string(), rc.particle_density));
  const Settings settings = read_settings(c);
  const std::vector<Location> locations = read_locations(rc, c);
  std::vector<std::size_t> targets;  // all checked before anything is written
  for (const Location& l : locations) targets.push_back(find_target(pf.particles, pf.box, l, packing_path.string()));
  const Provenance prov{rc.file, rc.resolved_yaml, rc.table_file, rc.table_file.empty() ? "" : sha256_of_file(rc.table_file),
                        packing_path.string(), sha256_of_file(packing_path.string())};
  const fs::path checkpoint_path = out_dir / "checkpoint.h5";
  Checkpoint resume;
  if (opt.restart) {  // before anything is created
    resume = read_checkpoint(checkpoint_path, rc.resolved_yaml, prov.packing_sha256);
    if (resume.location >= locations.size()) throw Error(checkpoint_path.string() + ": location index out of range");
    std::fprintf(stderr, "indent: restarting location %zu at step %lld (t = %.6g ns)\n", resume.location + 1,
                 static_cast<long long>(resume.engine.step), resume.engine.time_ns);
  }
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir)) throw Error(out_dir.string() + ": cannot create output directory");
  std::vector<LocationResult> done = resume.done;
  EngineSettings es = rc.engine;
  es.viscous_damping_per_ns = config::real(c, "viscous_damping_per_ns");
  const auto pair_model = std::make_shared<const ContactModel>(rc.particle_particle);
  const auto substrate_model = std::make_shared<const ContactModel>(rc.particle_substrate);
  const auto indenter_model = std::make_shared<const ContactModel>(rc.particle_indenter);
  Progress progress = Progress::fraction("indent", opt.progress_on_terminal);
  const std::size_t n_loc = locations.size();

  for (std::size_t loc = opt.restart ? resume.location : 0; loc < n_loc; ++loc) {
    char name[32];
    std::snprintf(name, sizeof name, "location_%02zu", loc + 1);
    const fs::path dir = n_loc == 1 ? out_dir : out_dir / name;
    fs::create_directories(dir, ec);
    if (ec) throw Error(dir.string() + ": cannot create output directory");

    Engine e(pf.particles, pf.box, pair_model, es);
    e.set_substrate(pf.substrate_height_nm, substrate_model);
    e.restore_pair_histories(pf.pair_histories);
    if (!pf.substrate_histories.empty()) *e.substrate_histories() = pf.substrate_histories;
    const std::size_t target = targets[loc];
    const Vec3 start = start_position(pf.particles, pf.box, target, settings.radius_nm, settings.start_gap_nm);
    e.set_indenter(start, settings.radius_nm, Vec3(0, 0, -settings.velocity_m_per_s), indenter_model);
    SpotState st;
    if (opt.restart && loc == resume.location) {
      e.restore_state(std::move(resume.engine));
      st = std::move(resume.spot);
    }
    const ParticleId pid = pf.particles.id[target];
    std::fprintf(stderr, "indent: location %zu/%zu above particle %lld at (%.2f, %.2f, %.2f) nm, R = %.3g nm, v = %.3g m/s, dt = %.3g ps\n",
                 loc + 1, n_loc, static_cast<long long>(pid), start.x(), start.y(), start.z(), settings.radius_nm,
                 settings.velocity_m_per_s, es.time_step_ns * 1e3);
    IndentSpot spot(e, settings, dir, pf.particles.position_nm, pf.particles.image, pid, std::move(st));
    const double sim_start = e.time_ns(), wall_start = progress.elapsed_s();  // simulated ns per wall second
    double checkpoint_s = 0.0;
    while (!spot.advance()) {
      if (settings.checkpoint_every_steps > 0 && e.step_count() % settings.checkpoint_every_steps == 0) {
        const double t0 = progress.elapsed_s();
        write_checkpoint(checkpoint_path, rc.resolved_yaml, prov.packing_sha256, loc, e, spot.state(), done);
        checkpoint_s += progress.elapsed_s() - t0;
      }
      if (e.step_count() % 64 == 0) {
        const SpotState& s = spot.state();
        const double depth = std::isnan(s.z_contact_nm) ? 0.0 : s.z_contact_nm - e.indenter()->center_nm.z();
        std::ostringstream extra;
        const double rate = (e.time_ns() - sim_start) / std::max(progress.elapsed_s() - wall_start, 1e-9);
        extra << "location " << loc + 1 << "/" << n_loc << ", cycle " << s.cycle << " " << phase_name(s.phase) << ", depth "
              << depth << " nm, load " << e.indenter()->force_on_indenter_nN.z() << " nN, " << rate << " ns/s";
        progress.update((static_cast<double>(loc) + spot.fraction_done()) / static_cast<double>(n_loc), extra.str());
      }
    }
    const double results_start = progress.elapsed_s();
    spot.write_outputs(prov);
    report_time(loc, progress.elapsed_s() - wall_start, e.timings(), checkpoint_s, progress.elapsed_s() - results_start);
    done.push_back({static_cast<std::int64_t>(loc), pid, start, spot.state().cycles});
  }
  progress.finish();

  if (n_loc > 1) {
    OutputFile table(out_dir / "locations.csv");
    table.stream() << prov.csv_header()
                   << "location,particle_id,indenter_x_nm,indenter_y_nm,cycle,max_depth_nm,max_load_nN,residual_depth_nm,"
                      "release_depth_nm\n";
    for (const auto& r : done)
      for (std::size_t k = 0; k < r.cycles.size(); ++k)
        table.stream() << r.location + 1 << ',' << r.particle_id << ',' << r.indenter_start.x() << ',' << r.indenter_start.y()
                       << ',' << k + 1 << ',' << r.cycles[k].max_depth_nm << ',' << r.cycles[k].max_load_nN << ','
                       << r.cycles[k].residual_depth_nm << ',' << r.cycles[k].release_depth_nm << '\n';
    table.commit();
  }
  fs::remove(checkpoint_path, ec);  // the run is complete: its outputs replace the checkpoint

  if (n_loc == 1) {
    const auto& c1 = done[0].cycles[0];
    std::printf("indent: %ld cycle(s); cycle 1 max depth %.3f nm at %.1f nN; results in %s\n", settings.cycles,
                c1.max_depth_nm, c1.max_load_nN, out_dir.string().c_str());
  } else {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& r : done) {
      lo = std::min(lo, r.cycles[0].max_depth_nm);
      hi = std::max(hi, r.cycles[0].max_depth_nm);
    }
    std::printf("indent: %zu locations x %ld cycle(s); cycle 1 max depths %.3f-%.3f nm; results in %s (locations.csv)\n",
                n_loc, settings.cycles, lo, hi, out_dir.string().c_str());
  }
  return 0;
}

}  // namespace madem::dem
