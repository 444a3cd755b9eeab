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
#include "madem/dem/protocols/targeting.hpp"
#include "madem/dem/io/checkpoint_io.hpp"
#include "madem/dem/io/packing_io.hpp"
#include "madem/dem/protocols/protocols.hpp"
#include "madem/error.hpp"
#include "madem/io/output_claim.hpp"
#include "../io/output_file.hpp"
#include "progress.hpp"
#include "run_checks.hpp"

namespace madem::dem {
namespace {
namespace fs = std::filesystem;

using namespace indent_detail;

// The spots of the section, each resolved into an indenter axis (targeting.hpp).
std::vector<ResolvedSpot> resolve_spots(const Settings& s, const Particles& p, const Box& box) {
  if (s.random_locations) return draw_random_spots(p, box, *s.random_locations, s.targeting, s.radius_nm);
  std::vector<ResolvedSpot> out;
  for (const LocationSpec& l : s.locations) out.push_back(resolve_spot(p, box, l, s.targeting, s.radius_nm, s.packing));
  return out;
}

// Results of finished locations, kept in the checkpoint for the campaign summary.
struct LocationResult {
  std::int64_t location;
  ParticleId particle_id;
  Vec3 indenter_start;
  std::vector<CycleResult> cycles;
  ParticleId first_touched_id = 0;
  double requested_x_nm = 0.0, requested_y_nm = 0.0;
  std::vector<ParticleId> footprint;  // others in the footprint at cycle 1's maximum depth
};

LocationResult location_result(std::size_t loc, const Particles& p, const Box& box, const ResolvedSpot& s,
                               const Settings& settings, const Vec3& start, std::vector<CycleResult> cycles) {
  LocationResult r{static_cast<std::int64_t>(loc), p.id[s.target], start, std::move(cycles), p.id[s.first_touched],
                   s.requested_x_nm, s.requested_y_nm, {}};
  if (!r.cycles.empty()) r.footprint = footprint_particles(p, box, s, settings.radius_nm, r.cycles[0].max_depth_nm);
  return r;
}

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

// `n_spots`: the run's locations (the checkpoint's must be one of them).
Checkpoint read_checkpoint(const fs::path& path, const std::string& resolved, const std::string& packing_sha,
                           std::size_t n_spots) {
  const h5::File f = open_checkpoint(path.string(), "madem-indent-checkpoint", resolved);
  const h5::Group& root = f.root();
  if (root.read_string_attribute("packing_sha256") != packing_sha)
    root.fail("/", "the checkpoint was written for a different packing file");
  Checkpoint c;
  c.location = static_cast<std::size_t>(root.read_int_attribute("location"));
  if (c.location >= n_spots) throw Error(path.string() + ": location index out of range");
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

void check_indent_inputs(const RunConfig& rc, const ProtocolOptions& opt, config::Document& doc) {
  Settings s;
  if (!checks::attempt(doc, [&] { s = read_indent_settings(rc); })) return;
  checks::output_usable(rc, doc, "indent", "output_dir", s.output_dir, /*directory=*/true, opt.reuse());
  const fs::path cp = fs::path(s.output_dir) / "checkpoint.h5";
  if (opt.restart && !fs::exists(cp)) doc.add_problem(config::ErrorCode::io, cp.string() + ": no checkpoint to restart from");
  std::size_t n_spots = 0;  // (0: the packing did not resolve)
  checks::attempt(doc, [&] {
    const PackingFile pf = checks::read_packing_at(rc, "indent", "packing", s.packing);
    const auto [r_min, r_max] = std::minmax_element(pf.particles.radius_nm.begin(), pf.particles.radius_nm.end());
    if (r_min != pf.particles.radius_nm.end())
      checks::table_covers(rc, doc, *r_min, *r_max, s.radius_nm, config_position(rc, rc.root["indent"]["radius_nm"]));
    n_spots = resolve_spots(s, pf.particles, pf.box).size();
    // A full disk is an input too: refuse a run whose snapshots alone cannot fit, before any
    // work. A lower bound, so that no run that fits is refused: the maximum load and the end of
    // withdrawal per spot; ≥ 64 B per particle in a LAMMPS dump (14 columns, a position at full
    // precision) and ≥ 96 B in VTK (its point and its nine point fields), against 174 and 377 B
    // (with the contact network) measured on the default packing.
    const double per_particle = (s.write_dump ? 64.0 : 0.0) + (s.write_vtk ? 96.0 : 0.0);
    const double needed = s.snapshot_turning_points ? 2.0 * static_cast<double>(n_spots) *
                                                          static_cast<double>(pf.particles.size()) * per_particle
                                                    : 0.0;
    const double free_bytes = static_cast<double>(io::writable_bytes(s.output_dir, opt.reuse()));
    if (needed > 0.0 && free_bytes < needed) {
      char m[512];
      std::snprintf(m, sizeof m,
                    "indent.output_dir: %s: not enough free space: %.2f MB free, the snapshots alone need at least "
                    "%.2f MB (2 per spot, %zu spot(s), %zu particles)",
                    s.output_dir.c_str(), free_bytes / 1e6, needed / 1e6, n_spots, pf.particles.size());
      doc.add_problem(config::ErrorCode::io, config_position(rc, rc.root["indent"]["output_dir"]) + ": " + m);
    }
  });
  // --restart: the checkpoint as the run reads it before its first step (its configuration and
  // packing, every field, its location among the spots), so that --check refuses what the run
  // would (it only looked for the file before)
  if (opt.restart && n_spots > 0 && fs::exists(cp))
    checks::attempt(doc, [&] { (void)read_checkpoint(cp, rc.resolved_yaml, sha256_of_file(s.packing), n_spots); });
}

namespace {
// Min, median, max, mean and sample standard deviation of the finite values (NaN: not reached).
struct Spread {
  std::size_t n = 0;
  double min = NAN, median = NAN, max = NAN, mean = NAN, sd = NAN;
};
Spread spread_of(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  Spread s;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  s.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  double q = 0.0;
  for (double x : v) q += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(q / static_cast<double>(v.size() - 1)) : 0.0;
  return s;
}

// locations.csv (one row per location and cycle) and locations_summary.csv (the spread of each
// measure over the locations, per cycle).
void write_location_tables(const fs::path& out_dir, const Provenance& prov, const Settings& settings,
                           const std::vector<LocationResult>& done) {
  OutputFile table(out_dir / "locations.csv");
  auto& t = table.stream();
  t << prov.csv_header() << "# targeting " << targeting_name(settings.targeting)
    << "; footprint_particles: others in the tip's footprint at cycle 1's maximum depth (undeformed packing)\n"
    << "location,particle_id,first_touched_id,footprint_particles,requested_x_nm,requested_y_nm,indenter_x_nm,"
       "indenter_y_nm,cycle,max_depth_nm,max_load_nN,residual_depth_nm,release_depth_nm,bonded_at_max,"
       "indenter_work_aJ,dissipated_aJ";
  for (double d : settings.measure_depths_nm) t << ",load_at_" << d << "nm_nN";
  t << '\n';
  for (const auto& r : done) {
    std::string fp;
    for (ParticleId id : r.footprint) fp += (fp.empty() ? "" : " ") + std::to_string(id);
    for (std::size_t k = 0; k < r.cycles.size(); ++k) {
      const CycleResult& c = r.cycles[k];
      t << r.location + 1 << ',' << r.particle_id << ',' << r.first_touched_id << ',' << fp << ',' << r.requested_x_nm << ','
        << r.requested_y_nm << ',' << r.indenter_start.x() << ',' << r.indenter_start.y() << ',' << k + 1 << ','
        << c.max_depth_nm << ',' << c.max_load_nN << ',' << c.residual_depth_nm << ',' << c.release_depth_nm << ','
        << c.bonded_at_turn << ',' << c.indenter_work_aJ << ',' << c.dissipated_aJ;
      for (double f : c.loads_at_depths_nN) t << ',' << f;
      t << '\n';
    }
  }
  OutputFile summary(out_dir / "locations_summary.csv");
  auto& m = summary.stream();
  m << prov.csv_header() << "# spread over the locations (sd: sample standard deviation; n: locations that reached it)\n"
    << "cycle,measure,n,min,median,max,mean,sd\n";
  for (long cycle = 0; cycle < settings.cycles; ++cycle) {
    auto row = [&](const std::string& name, auto get) {
      std::vector<double> v;
      for (const auto& r : done)
        if (static_cast<std::size_t>(cycle) < r.cycles.size()) v.push_back(get(r.cycles[static_cast<std::size_t>(cycle)]));
      const Spread s = spread_of(v);
      m << cycle + 1 << ',' << name << ',' << s.n << ',' << s.min << ',' << s.median << ',' << s.max << ',' << s.mean << ','
        << s.sd << '\n';
    };
    row("max_depth_nm", [](const CycleResult& c) { return c.max_depth_nm; });
    row("residual_depth_nm", [](const CycleResult& c) { return c.residual_depth_nm; });
    row("max_load_nN", [](const CycleResult& c) { return c.max_load_nN; });
    row("dissipated_aJ", [](const CycleResult& c) { return c.dissipated_aJ; });
    row("indenter_work_aJ", [](const CycleResult& c) { return c.indenter_work_aJ; });
    for (std::size_t d = 0; d < settings.measure_depths_nm.size(); ++d) {
      std::ostringstream name;
      name << "load_at_" << settings.measure_depths_nm[d] << "nm_nN";
      row(name.str(), [d](const CycleResult& c) { return c.loads_at_depths_nN[d]; });
    }
  }
  {
    std::vector<double> flagged;
    for (const auto& r : done) flagged.push_back(r.footprint.empty() ? 0.0 : 1.0);
    const Spread s = spread_of(flagged);
    m << 1 << ",second_particle_in_footprint," << s.n << ',' << s.min << ',' << s.median << ',' << s.max << ',' << s.mean
      << ',' << s.sd << '\n';
  }
  table.commit();
  summary.commit();
}
}  // namespace

int run_indent(const RunConfig& rc, const ProtocolOptions& opt) {
  const Settings settings = read_indent_settings(rc);
  const fs::path packing_path = settings.packing;
  const fs::path out_dir = settings.output_dir;
  // particles in spatial order (a permutation: pairs' particles close in memory; see spatial_order.hpp)
  const PackingFile pf = in_spatial_order(read_packing(packing_path.string(), rc.particle_density));
  const std::vector<ResolvedSpot> spots = resolve_spots(settings, pf.particles, pf.box);  // all before anything is written
  Provenance prov{rc.file, rc.resolved_yaml, rc.table_file, rc.table_file.empty() ? "" : sha256_of_file(rc.table_file),
                  packing_path.string(), sha256_of_file(packing_path.string()), ""};
  if (const auto [r_min, r_max] = std::minmax_element(pf.particles.radius_nm.begin(), pf.particles.radius_nm.end());
      r_min != pf.particles.radius_nm.end())
    prov.table_uncertainty = checks::table_uncertainty(rc, *r_min, *r_max, settings.radius_nm);
  const fs::path checkpoint_path = out_dir / "checkpoint.h5";
  Checkpoint resume;
  if (opt.restart) {  // before anything is created
    resume = read_checkpoint(checkpoint_path, rc.resolved_yaml, prov.packing_sha256, spots.size());
    std::fprintf(stderr, "indent: restarting location %zu at step %lld (t = %.6g ns)\n", resume.location + 1,
                 static_cast<long long>(resume.engine.step), resume.engine.time_ns);
  }
  io::OutputClaim claim(out_dir.string(), /*directory=*/true, opt.reuse());  // lock; an earlier run's results only with --overwrite
  std::error_code ec;
  std::vector<LocationResult> done = resume.done;
  EngineSettings es = rc.engine;
  es.viscous_damping_per_ns = settings.viscous_damping_per_ns;
  const auto pair_model = std::make_shared<const ContactModel>(rc.particle_particle);
  const auto substrate_model = std::make_shared<const ContactModel>(rc.particle_substrate);
  const auto indenter_model = std::make_shared<const ContactModel>(rc.particle_indenter);
  Progress progress = Progress::fraction("indent", opt.progress_on_terminal);
  std::int64_t steps_run = 0;  // by this invocation (--stop-after-steps)
  const std::size_t n_loc = spots.size();

  // the finished locations of a checkpoint, described again from the packing (deterministic)
  for (auto& r : done)
    r = location_result(static_cast<std::size_t>(r.location), pf.particles, pf.box, spots[static_cast<std::size_t>(r.location)],
                        settings, r.indenter_start, r.cycles);
  for (std::size_t loc = opt.restart ? resume.location : 0; loc < n_loc; ++loc) {
    char name[32];
    std::snprintf(name, sizeof name, "location_%02zu", loc + 1);
    const fs::path dir = n_loc == 1 ? out_dir : out_dir / name;
    madem::io::create_output_directory(dir.string());

    Engine e(pf.particles, pf.box, pair_model, es);
    e.set_substrate(pf.substrate_height_nm, substrate_model);
    e.restore_pair_histories(pf.pair_histories);
    if (!pf.substrate_histories.empty()) e.restore_substrate_histories(pf.substrate_histories);
    const ResolvedSpot& spot_at = spots[loc];
    const std::size_t target = spot_at.target;
    // start_gap above the tip's first contact on the spot's axis (through the target's centre)
    const Vec3 start(spot_at.axis_x_nm, spot_at.axis_y_nm, spot_at.z_touch_nm + settings.start_gap_nm);
    e.set_indenter(start, settings.radius_nm, Vec3(0, 0, -settings.velocity_m_per_s), indenter_model);
    SpotState st;
    if (opt.restart && loc == resume.location) {
      e.restore_state(std::move(resume.engine));
      st = std::move(resume.spot);
    }
    const ParticleId pid = pf.particles.id[target];
    std::fprintf(stderr,
                 "indent: location %zu/%zu above particle %lld (%s from (%.2f, %.2f) nm, %d re-centring(s)) at (%.2f, "
                 "%.2f, %.2f) nm, R = %.3g nm, v = %.3g m/s, dt = %.3g ps\n",
                 loc + 1, n_loc, static_cast<long long>(pid), targeting_name(settings.targeting), spot_at.requested_x_nm,
                 spot_at.requested_y_nm, spot_at.moves, start.x(), start.y(), start.z(), settings.radius_nm,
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
      if (opt.stop_after_steps > 0 && ++steps_run >= opt.stop_after_steps) stop_as_if_killed("indent", steps_run);
      if (e.step_count() % 64 == 0) {
        const SpotState& s = spot.state();
        std::ostringstream extra;
        const double rate = (e.time_ns() - sim_start) / std::max(progress.elapsed_s() - wall_start, 1e-9);
        extra << "location " << loc + 1 << "/" << n_loc << ", cycle " << s.cycle << " " << phase_name(s.phase) << ", depth "
              << spot.depth_nm() << " nm, load " << e.indenter()->force_on_indenter_nN.z() << " nN, " << rate << " ns/s";
        progress.update((static_cast<double>(loc) + spot.fraction_done()) / static_cast<double>(n_loc), extra.str());
      }
    }
    const double results_start = progress.elapsed_s();
    const LocationResult result = location_result(loc, pf.particles, pf.box, spot_at, settings, start, spot.state().cycles);
    spot.write_outputs(prov, {settings.targeting, spot_at.requested_x_nm, spot_at.requested_y_nm, spot_at.axis_x_nm,
                              spot_at.axis_y_nm, result.first_touched_id, spot_at.moves, result.footprint});
    report_time(loc, progress.elapsed_s() - wall_start, e.timings(), checkpoint_s, progress.elapsed_s() - results_start);
    done.push_back(result);
  }
  progress.finish();

  if (n_loc > 1) write_location_tables(out_dir, prov, settings, done);
  fs::remove(checkpoint_path, ec);  // the run is complete: its outputs replace the checkpoint
  claim.finish();                   // the manifest of what this run wrote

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
