// Nanoindentation: a rigid spherical indenter placed above a surface particle approaches at
// constant speed, loads until the load (or depth) limit, optionally holds, and withdraws until
// it is free of particles; repeated `cycles` times at the same spot.
// The indenter axis passes through the centre of the chosen surface particle; it starts
// start_gap above the highest particle under its footprint. Depth is the indenter displacement
// from its position at first contact (the first step with a particle–indenter contact in
// cycle 1); load is the z component of the force the particles exert on the indenter
// (> 0 pushing it back).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "madem/dem/io/packing_io.hpp"
#include "madem/dem/protocols/protocols.hpp"
#include "madem/error.hpp"
#include "output_file.hpp"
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

bool indenter_in_contact(const Engine& e) {
  for (const auto& h : e.indenter()->history)
    if (h.bonded) return true;
  return false;
}

}  // namespace

void check_protocol_inputs(const RunConfig& rc, const std::string& key) {
  const YAML::Node& c = rc.root[key];
  if (key == "indent" || key == "export") {
    (void)read_packing(resolve_config_path(rc.file, config::string(c, "packing")), rc.particle_density);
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
  const PackingFile pf = read_packing(packing_path.string(), rc.particle_density);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir)) throw Error(out_dir.string() + ": cannot create output directory");

  EngineSettings es = rc.engine;
  es.viscous_damping_per_ns = config::real(c, "viscous_damping_per_ns");
  Engine e(pf.particles, pf.box, std::make_shared<const ContactModel>(rc.particle_particle), es);
  e.set_substrate(pf.substrate_height_nm, std::make_shared<const ContactModel>(rc.particle_substrate));
  e.restore_pair_histories(pf.pair_histories);
  if (!pf.substrate_histories.empty()) *e.substrate_histories() = pf.substrate_histories;

  // location
  const Particles& p = e.particles();
  std::size_t target = p.size();
  const auto pid = config::integer(c, "particle_id");
  if (pid > 0) {
    for (std::size_t k = 0; k < p.size(); ++k)
      if (p.id[k] == pid) target = k;
    if (target == p.size()) throw Error(rc.file + ": indent.particle_id " + std::to_string(pid) + " is not in the packing");
  } else {
    const double x = config::real(c, "x_nm") >= 0 ? config::real(c, "x_nm") : 0.5 * pf.box.length_x_nm;
    const double y = config::real(c, "y_nm") >= 0 ? config::real(c, "y_nm") : 0.5 * pf.box.length_y_nm;
    target = surface_particle_near(p, pf.box, x, y);
  }
  const double R_ind = config::real(c, "radius_nm");
  const double v = config::real(c, "velocity_m_per_s");
  // Start `start_gap_nm` above the highest particle under the indenter's footprint (the axis
  // passes through the target particle's centre; a neighbour may stand higher off-axis).
  Vec3 start = p.position_nm[target];
  double z_clear = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < p.size(); ++k) {
    Vec3 lateral = pf.box.separation(p.position_nm[k], start);
    lateral.z() = 0.0;
    const double reach = p.radius_nm[k] + R_ind, rho = lateral.norm();
    if (rho < reach) z_clear = std::max(z_clear, p.position_nm[k].z() + std::sqrt(reach * reach - rho * rho));
  }
  start.z() = z_clear + config::real(c, "start_gap_nm");
  e.set_indenter(start, R_ind, Vec3(0, 0, -v), std::make_shared<const ContactModel>(rc.particle_indenter));
  std::fprintf(stderr, "indent: above particle %lld at (%.2f, %.2f, %.2f) nm, R = %.3g nm, v = %.3g m/s, dt = %.3g ps\n",
               static_cast<long long>(p.id[target]), start.x(), start.y(), start.z(), R_ind, v, es.time_step_ns * 1e3);

  const double max_load = config::real(c, "max_load_nN");
  const double max_depth = config::real(c, "max_depth_nm");
  const double hold = config::real(c, "hold_ns");
  const long cycles = config::integer(c, "cycles");
  const auto every = static_cast<std::int64_t>(config::integer(c, "output_every_steps"));
  const double max_time = config::real(c, "max_time_ns");

  OutputFile curve(out_dir / "load_curve.csv"), energy(out_dir / "energy.csv"), events(out_dir / "bond_events.csv"),
      summary(out_dir / "summary.txt");
  curve.stream() << "# madem-dem indent; depth from first contact in cycle 1; load = z force on the indenter\n"
                 << "cycle,phase,time_ns,indenter_z_nm,depth_nm,load_nN\n";
  energy.stream() << "# energy budget [aJ]; imbalance = kinetic + stored + dissipated - initial - input\n"
                  << "time_ns,kinetic_translational,kinetic_rotational,normal_stored,sliding_stored,rolling_stored,"
                     "twisting_stored,sliding_dissipated,rolling_dissipated,twisting_dissipated,hysteresis_dissipated,"
                     "contact_damping_dissipated,global_damping_dissipated,indenter_work,wall_work,body_force_work,imbalance\n";
  auto write_energy = [&]() {
    const EnergyBudget& b = e.energy();
    energy.stream() << e.time_ns() << ',' << b.kinetic_translational << ',' << b.kinetic_rotational << ','
                    << b.normal_stored << ',' << b.sliding_stored << ',' << b.rolling_stored << ',' << b.twisting_stored
                    << ',' << b.sliding_dissipated << ',' << b.rolling_dissipated << ',' << b.twisting_dissipated << ','
                    << b.hysteresis_dissipated << ',' << b.contact_damping_dissipated << ','
                    << b.global_damping_dissipated << ',' << b.indenter_work << ',' << b.wall_work << ','
                    << b.body_force_work << ',' << b.imbalance() << '\n';
  };

  double z_contact = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> max_depths, residual_depths, release_depths, max_loads;
  std::size_t events_written = 0;
  auto flush_events = [&]() {
    static const char* kind[] = {"formed", "broken", "sign_switch", "stick_to_slip", "slip_to_stick"};
    const auto& ev = e.events();
    for (; events_written < ev.size(); ++events_written) {
      const auto& r = ev[events_written];
      events.stream() << r.step << ',' << r.time_ns << ',' << kind[static_cast<int>(r.kind)] << ',' << r.id_i << ','
                      << r.id_j << ',' << r.normal_force_nN << ',' << r.sliding_force_nN << '\n';
    }
  };
  events.stream() << "step,time_ns,event,id_i,id_j,normal_force_nN,sliding_force_nN\n";

  const double t0 = e.time_ns();
  Progress progress("indent [ns]", 0.0, opt.progress_on_terminal);
  for (long cycle = 1; cycle <= cycles; ++cycle) {
    enum Phase { loading, holding, unloading } phase = loading;
    const char* phase_name[] = {"loading", "holding", "unloading"};
    e.set_indenter_velocity(Vec3(0, 0, -v));
    double hold_until = 0.0, cycle_max_depth = 0.0, cycle_max_load = 0.0;
    // residual depth: where the load first returns to zero on unloading (the conventional
    // definition); the indenter is released later, once adhesion lets go (release depth)
    double zero_load_depth = std::numeric_limits<double>::quiet_NaN();
    const double cycle_start = e.time_ns();
    for (std::int64_t s = 0;; ++s) {
      e.step();
      const double z = e.indenter()->center_nm.z();
      const double load = e.indenter()->force_on_indenter_nN.z();
      const bool touching = indenter_in_contact(e);
      if (std::isnan(z_contact) && touching) z_contact = z;
      const double depth = std::isnan(z_contact) ? 0.0 : z_contact - z;
      cycle_max_depth = std::max(cycle_max_depth, depth);
      cycle_max_load = std::max(cycle_max_load, load);
      const Phase phase_before = phase;
      if (phase == loading && (load >= max_load || (max_depth > 0 && depth >= max_depth))) {
        phase = hold > 0 ? holding : unloading;
        hold_until = e.time_ns() + hold;
        e.set_indenter_velocity(phase == holding ? Vec3::Zero() : Vec3(0, 0, v));
      } else if (phase == holding && e.time_ns() >= hold_until) {
        phase = unloading;
        e.set_indenter_velocity(Vec3(0, 0, v));
      }
      if (phase == unloading && phase_before == unloading && std::isnan(zero_load_depth) && load <= 0.0)
        zero_load_depth = depth;
      const bool done = phase == unloading && !touching && load == 0.0;
      if (s % every == 0 || done || phase != phase_before) {  // turning points always recorded
        curve.stream() << cycle << ',' << phase_name[phase_before] << ',' << e.time_ns() << ',' << z << ',' << depth << ','
                       << load << '\n';
        write_energy();
        flush_events();
        std::ostringstream extra;
        extra << "cycle " << cycle << " " << phase_name[phase] << ", depth " << depth << " nm, load " << load << " nN";
        progress.update(e.time_ns() - t0, extra.str());
      }
      if (done) {
        residual_depths.push_back(std::isnan(zero_load_depth) ? depth : zero_load_depth);
        release_depths.push_back(depth);
        break;
      }
      if (e.time_ns() - cycle_start > max_time)
        throw Error("indent: cycle " + std::to_string(cycle) + " did not finish within max_time_ns = " + std::to_string(max_time) +
                    " (depth " + std::to_string(depth) + " nm, load " + std::to_string(load) + " nN)");
    }
    max_depths.push_back(cycle_max_depth);
    max_loads.push_back(cycle_max_load);
    // back to the start height for the next cycle (the indenter moves freely above the surface)
  }
  progress.finish();
  auto& sm = summary.stream();
  sm << "# madem-dem indent summary\npacking: " << packing_path.string() << "\ntable: " << rc.table_file
     << "\nparticle: " << p.id[target] << "\nindenter_radius_nm: " << R_ind << "\nvelocity_m_per_s: " << v
     << "\nmax_load_nN: " << max_load << "\n";
  for (std::size_t k = 0; k < max_depths.size(); ++k)
    sm << "cycle " << k + 1 << ": max depth " << max_depths[k] << " nm, max load " << max_loads[k]
       << " nN, residual depth " << residual_depths[k] << " nm (load back to zero), released at depth "
       << release_depths[k] << " nm\n";
  const EnergyBudget& b = e.energy();
  sm << "energy [aJ]: input " << b.input() << ", dissipated " << b.dissipated() << " (sliding " << b.sliding_dissipated
     << ", rolling " << b.rolling_dissipated << ", twisting " << b.twisting_dissipated << ", hysteresis "
     << b.hysteresis_dissipated << ", damping " << b.contact_damping_dissipated + b.global_damping_dissipated
     << "), stored " << b.stored() << ", kinetic " << b.kinetic() << ", initial " << b.initial_content
     << ", imbalance " << b.imbalance() << "\n";
  curve.commit();
  energy.commit();
  events.commit();
  summary.commit();
  std::printf("indent: %ld cycle(s); cycle 1 max depth %.3f nm at %.1f nN; results in %s\n", cycles, max_depths[0],
              max_loads[0], out_dir.string().c_str());
  return 0;
}

}  // namespace madem::dem
