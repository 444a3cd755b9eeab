// Packing preparation: random insertion at low density, compaction onto the substrate by a
// downward body force with global damping — by default with frictionless, non-adhesive Hertz
// contacts, so the particles settle into a dense random packing (weights of a few pN could
// never break nN adhesive bonds) — then the configured adhesive, frictional laws are switched
// on, the body force is released, and the packing relaxes until the kinetic energy and the
// unbalanced-force ratio are below their thresholds. Adhesion then pulls the particles into
// its equilibrium overlaps, so the packing fraction rises with w.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "madem/dem/config/protocol_settings.hpp"
#include "madem/dem/io/checkpoint_io.hpp"
#include "madem/dem/random.hpp"
#include "madem/dem/io/packing_io.hpp"
#include "madem/dem/neighbor/spatial_order.hpp"
#include "madem/hdf5/h5.hpp"
#include "madem/dem/protocols/protocols.hpp"
#include "madem/error.hpp"
#include "progress.hpp"
#include "run_checks.hpp"

namespace madem::dem {
namespace {

// Standard normal deviate by Box–Muller from two portable uniforms (std::normal_distribution
// differs between standard libraries).
double standard_normal(Uniform& u) {
  const double u1 = 1.0 - u(), u2 = u();  // u1 in (0, 1]
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * units::pi * u2);
}

// Diameters read from a text file: one value (nm) per line, '#' starts a comment.
std::vector<double> read_diameter_file(const std::string& path) {
  // a regular file of bounded size (a device or pipe would be read for ever)
  constexpr std::uintmax_t max_bytes = 64u << 20;
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) throw Error(path + ": cannot read the diameter file (not found)");
  if (!std::filesystem::is_regular_file(st)) throw Error(path + ": the diameter file must be a regular file");
  if (std::filesystem::file_size(path, ec) > max_bytes || ec) throw Error(path + ": diameter file larger than 64 MiB");
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot read the diameter file");
  std::vector<double> d;
  std::string line;
  for (int no = 1; std::getline(in, line); ++no) {
    line = line.substr(0, line.find('#'));
    std::istringstream ss(line);
    double v;
    if (!(ss >> v)) {
      if (line.find_first_not_of(" \t\r") != std::string::npos)
        throw Error(path + ":" + std::to_string(no) + ": not a number: '" + line + "'");
      continue;
    }
    std::string rest;
    if (ss >> rest || !(v > 0.0) || !std::isfinite(v))
      throw Error(path + ":" + std::to_string(no) + ": a diameter must be one positive number per line");
    d.push_back(v);
  }
  if (d.empty()) throw Error(path + ": no diameters in the file");
  return d;
}

// Particle diameters of the `prepare` section (see its schema for the distributions; the
// settings reader has checked the combinations).
std::vector<double> draw_diameters(const PrepareSettings& s, Uniform& u) {
  const auto n = static_cast<std::size_t>(s.count);
  const std::string& dist = s.diameter_distribution;
  const double mean = s.diameter_mean_nm;
  std::vector<double> d(n);
  if (dist == "uniform") {
    const double half = s.diameter_half_width_nm;
    for (auto& x : d) x = mean - half + 2.0 * half * u();
  } else if (dist == "normal" || dist == "lognormal") {
    const double sd = s.diameter_std_nm;
    // log-normal with the given mean and standard deviation of the diameter:
    // σ² = ln(1 + (sd/mean)²), μ = ln(mean) − σ²/2
    const double s2 = std::log(1.0 + (sd / mean) * (sd / mean)), mu = std::log(mean) - 0.5 * s2;
    for (auto& x : d) {
      double z;
      do z = standard_normal(u);
      while (std::fabs(z) > 3.0);  // truncated at 3 standard deviations
      x = dist == "normal" ? mean + sd * z : std::exp(mu + std::sqrt(s2) * z);
    }
  } else {  // file: an empirical distribution, sampled with replacement
    const std::vector<double> sample = read_diameter_file(s.diameter_file);
    for (auto& x : d) x = sample[std::min(sample.size() - 1, static_cast<std::size_t>(u() * static_cast<double>(sample.size())))];
  }
  return d;
}

// Random sequential insertion without overlap in [0, Lx) × [0, Ly) × [z0, z0 + H), with a
// uniform grid for the overlap test (O(N)).
Particles insert_particles(const std::vector<double>& diameters, double lx, double ly, double phi, Uniform& u,
                           double density, double z0) {
  const std::size_t n = diameters.size();
  std::vector<double> radius(n);
  double volume = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double r = radius[k] = 0.5 * diameters[k];
    volume += 4.0 / 3.0 * units::pi * r * r * r;
  }
  const double r_max = *std::max_element(radius.begin(), radius.end());
  const double height = volume / (phi * lx * ly);
  const double cell = 2.0 * r_max;
  const int nx = std::max(1, static_cast<int>(lx / cell)), ny = std::max(1, static_cast<int>(ly / cell));
  const int nz = std::max(1, static_cast<int>(height / cell) + 1);
  std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(nx) * ny * nz);
  const Box box{lx, ly};
  Particles p;
  for (std::size_t k = 0; k < n; ++k) {
    bool placed = false;
    for (int attempt = 0; attempt < 10000 && !placed; ++attempt) {
      // the draws in a stated order (z, y, x), not as a constructor's arguments, whose order
      // of evaluation C++ leaves to the compiler (g++ and clang gave different packings)
      const double uz = u(), uy = u(), ux = u();
      const Vec3 x(lx * ux, ly * uy, z0 + radius[k] + (height - 2 * radius[k]) * uz);
      const int cx = std::min(nx - 1, static_cast<int>(x.x() / (lx / nx)));
      const int cy = std::min(ny - 1, static_cast<int>(x.y() / (ly / ny)));
      const int cz = std::min(nz - 1, std::max(0, static_cast<int>((x.z() - z0) / (height / nz))));
      bool ok = true;
      for (int dz = -1; dz <= 1 && ok; ++dz)
        for (int dy = -1; dy <= 1 && ok; ++dy)
          for (int dx = -1; dx <= 1 && ok; ++dx) {
            const int kz = cz + dz;
            if (kz < 0 || kz >= nz) continue;
            const int kx = (cx + dx + nx) % nx, ky = (cy + dy + ny) % ny;
            for (std::uint32_t j : grid[(static_cast<std::size_t>(kz) * ny + ky) * nx + kx])
              if (box.separation(x, p.position_nm[j]).norm() < radius[k] + p.radius_nm[j] + 0.5) {
                ok = false;
                break;
              }
          }
      if (ok) {
        grid[(static_cast<std::size_t>(cz) * ny + cy) * nx + cx].push_back(static_cast<std::uint32_t>(p.size()));
        p.add(static_cast<ParticleId>(k + 1), x, radius[k], density);
        placed = true;
      }
    }
    if (!placed)
      throw Error("prepare: could not insert particle " + std::to_string(k + 1) +
                  " without overlap; lower insertion_volume_fraction");
  }
  return p;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

}  // namespace

std::vector<double> draw_particle_diameters(const RunConfig& rc) {
  const PrepareSettings s = read_prepare_settings(rc);
  Uniform u(s.seed);
  return draw_diameters(s, u);
}

std::string prepare_checkpoint_path(const std::string& output) {
  return std::filesystem::path(output).replace_extension(".checkpoint.h5").string();
}

namespace {
// Checkpoints of `prepare` (<output>.checkpoint.h5): the stage (0 compaction, 1 relaxation),
// the engine of that stage, and the compaction time; written atomically between chunks.
struct PrepareCheckpoint {
  std::int64_t stage = 0;
  double compaction_time_ns = 0.0;
  EngineState engine;
};

void write_prepare_checkpoint(const std::string& path, const std::string& resolved, const PrepareCheckpoint& c) {
  h5::File f = create_checkpoint(path, "madem-prepare-checkpoint", resolved);
  const h5::Group& root = f.root();
  root.write_attribute("stage", c.stage);
  root.write_attribute("compaction_time_ns", c.compaction_time_ns);
  write_engine_state(root.create_group("engine"), c.engine);
  f.commit();
}

PrepareCheckpoint read_prepare_checkpoint(const std::string& path, const std::string& resolved) {
  const h5::File f = open_checkpoint(path, "madem-prepare-checkpoint", resolved);
  const h5::Group& root = f.root();
  PrepareCheckpoint c;
  c.stage = root.read_int_attribute("stage");
  c.compaction_time_ns = root.read_double_attribute("compaction_time_ns");
  c.engine = read_engine_state(root.open_group("engine"));
  return c;
}

}  // namespace

void check_prepare_inputs(const RunConfig& rc, const ProtocolOptions& opt, config::Document& doc) {
  namespace fs = std::filesystem;
  PrepareSettings s;
  if (!checks::attempt(doc, [&] { s = read_prepare_settings(rc); })) return;
  checks::output_usable(rc, doc, "prepare", "output", s.output, /*directory=*/false, opt.reuse());
  const std::string checkpoint = prepare_checkpoint_path(s.output);
  std::error_code ec;
  if (opt.reuse() == io::Reuse::fresh && fs::exists(fs::symlink_status(checkpoint, ec)))
    doc.add_problem(config::ErrorCode::io, config_position(rc, rc.root["prepare"]["output"]) + ": prepare.output: " + checkpoint +
                                               " holds an interrupted run: pass --restart to continue it or --overwrite to start over");
  if (opt.restart && !fs::exists(checkpoint)) doc.add_problem(config::ErrorCode::io, checkpoint + ": no checkpoint to restart from");
  // --restart: the checkpoint as the run reads it (its configuration, every field), so that
  // --check refuses what the run would
  if (opt.restart && fs::exists(checkpoint))
    checks::attempt(doc, [&] { (void)read_prepare_checkpoint(checkpoint, rc.resolved_yaml); });
  if (s.diameter_distribution == "file" &&
      !checks::attempt(doc, [&] {
        try {
          (void)read_diameter_file(s.diameter_file);
        } catch (const Error& e) {
          throw Error(config_position(rc, rc.root["prepare"]["diameter_file"]) + ": prepare.diameter_file: " + e.what());
        }
      }))
    return;
  checks::attempt(doc, [&] {
    const std::vector<double> d = draw_particle_diameters(rc);
    const auto [lo, hi] = std::minmax_element(d.begin(), d.end());
    if (lo != d.end()) checks::table_covers(rc, doc, 0.5 * *lo, 0.5 * *hi, 0.0, "");
  });
}

double sphere_slab_volume(double c, double R, double z1, double z2) {
  const double lo = std::max(z1, c - R) - c, hi = std::min(z2, c + R) - c;
  if (!(hi > lo)) return 0.0;
  auto F = [R](double u) { return units::pi * (R * R * u - u * u * u / 3.0); };
  return F(hi) - F(lo);
}

PackingStatistics packing_statistics(const Engine& e, double substrate_height) {
  const Particles& p = e.particles();
  PackingStatistics s;
  std::vector<double> tops;
  double d_mean = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    tops.push_back(p.position_nm[k].z() + p.radius_nm[k] - substrate_height);
    d_mean += 2.0 * p.radius_nm[k] / static_cast<double>(p.size());
  }
  s.thickness_nm = quantile(tops, 0.95);
  s.slab_bottom_nm = substrate_height + 2.0 * d_mean;
  s.slab_top_nm = substrate_height + s.thickness_nm - 2.0 * d_mean;
  if (s.slab_top_nm > s.slab_bottom_nm) {
    double v = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k)
      v += sphere_slab_volume(p.position_nm[k].z(), p.radius_nm[k], s.slab_bottom_nm, s.slab_top_nm);
    s.packing_fraction = v / (e.box().length_x_nm * e.box().length_y_nm * (s.slab_top_nm - s.slab_bottom_nm));
  } else {
    s.packing_fraction = std::nan("");
  }
  s.coordination = 2.0 * static_cast<double>(e.contact_count()) / static_cast<double>(p.size());
  s.kinetic_energy_per_particle_aJ = e.energy().kinetic() / static_cast<double>(p.size());
  double f_net = 0.0, f_contact = 0.0;
  std::size_t n_contact = 0;
  for (std::size_t k = 0; k < p.size(); ++k) f_net += p.force_nN[k].norm();
  for (const std::uint32_t q : e.neighbors().key_order()) {  // (in (i, j) order: the same sum whatever the list's runs)
    const PairForce& f = e.pair_forces()[q];
    if (f.in_contact) {
      f_contact += std::fabs(f.normal_force_nN);
      ++n_contact;
    }
  }
  s.unbalanced_force_ratio =
      n_contact > 0 && f_contact > 0 ? (f_net / static_cast<double>(p.size())) / (f_contact / static_cast<double>(n_contact)) : 1.0;
  return s;
}

ContactForceStatistics contact_force_statistics(const Engine& e) {
  ContactForceStatistics s;
  std::vector<double> fn, fs, ratio;
  const std::vector<ContactHistory> histories = e.pair_histories();
  for (const std::uint32_t q : e.neighbors().key_order()) {  // (in (i, j) order, whatever the list's runs)
    const PairForce& f = e.pair_forces()[q];
    if (f.in_contact) {
      fn.push_back(f.normal_force_nN);
      fs.push_back(f.sliding_force_nN);
      if (f.normal_force_nN != 0.0) ratio.push_back(f.sliding_force_nN / std::fabs(f.normal_force_nN));
    }
    s.stored_sliding_aJ += histories[q].stored_sliding;
    s.stored_rolling_aJ += histories[q].stored_rolling;
  }
  s.contacts = fn.size();
  s.normal_q05_nN = quantile(fn, 0.05);
  s.normal_median_nN = quantile(fn, 0.5);
  s.normal_q95_nN = quantile(fn, 0.95);
  s.sliding_median_nN = quantile(fs, 0.5);
  s.sliding_q95_nN = quantile(fs, 0.95);
  s.sliding_to_normal_median = quantile(ratio, 0.5);
  return s;
}

namespace {
// Steps this invocation may still run (--stop-after-steps; < 0: no limit).
struct StepBudget {
  std::int64_t left = -1, done = 0;
};

// Runs `e` from its current step to `total` steps. `after_chunk` (returns true to stop early)
// runs at every multiple of `chunk` steps (absolute, so its points do not depend on
// checkpointing or restarts) and at `total`; a checkpoint is written at every multiple of
// `every`; the step budget ends the process as a kill would, after any checkpoint due then.
template <class F, class C>
void run_in_chunks(Engine& e, std::int64_t total, std::int64_t every, StepBudget& budget, F&& after_chunk,
                   C&& checkpoint) {
  constexpr std::int64_t chunk = 1000;
  auto next_multiple = [](std::int64_t s, std::int64_t m) { return (s / m + 1) * m; };
  while (e.step_count() < total) {
    if (budget.left == 0) stop_as_if_killed("prepare", budget.done);
    const std::int64_t now = e.step_count();
    std::int64_t to = std::min(total, next_multiple(now, chunk));
    if (every > 0) to = std::min(to, next_multiple(now, every));
    if (budget.left >= 0) to = std::min(to, now + budget.left);
    e.run(to - now);
    (void)e.take_events();  // preparation keeps no bond-event log
    budget.done += to - now;
    if (budget.left >= 0) budget.left -= to - now;
    if ((to % chunk == 0 || to == total) && after_chunk()) return;
    if (every > 0 && to % every == 0) checkpoint();
    if (budget.left == 0) stop_as_if_killed("prepare", budget.done);
  }
}
}  // namespace

int run_prepare(const RunConfig& rc, const ProtocolOptions& opt) {
  namespace fs = std::filesystem;
  const PrepareSettings c = read_prepare_settings(rc);
  const fs::path out = c.output;
  const double substrate = 0.0;
  const std::string checkpoint_path = prepare_checkpoint_path(out.string());
  const auto every = c.checkpoint_every_steps;
  StepBudget budget{opt.stop_after_steps > 0 ? opt.stop_after_steps : -1, 0};
  PrepareCheckpoint resume;
  if (opt.restart) {
    resume = read_prepare_checkpoint(checkpoint_path, rc.resolved_yaml);
    std::fprintf(stderr, "prepare: restarting the %s stage at step %lld\n", resume.stage == 0 ? "compaction" : "relaxation",
                 static_cast<long long>(resume.engine.step));
  }
  const io::OutputClaim claim(out.string(), /*directory=*/false, opt.reuse());  // lock <output>.lock for the run
  EngineSettings es = rc.engine;
  es.viscous_damping_per_ns = c.viscous_damping_per_ns;
  es.cundall_damping = c.cundall_damping;
  es.body_acceleration = Vec3(0.0, 0.0, -c.compaction_acceleration_nm_per_ns2);
  const Box box{c.box_x_nm, c.box_y_nm};
  const bool frictionless = c.compaction_frictionless;
  auto compaction_model = [&](const ContactModelSpec& configured) {
    if (!frictionless) return std::make_shared<const ContactModel>(configured);
    ContactModelSpec s;
    s.normal.name = "hertz";
    s.normal.effective_modulus_GPa = configured.normal.effective_modulus_GPa;
    s.sliding = s.rolling = s.twisting = "none";
    return std::make_shared<const ContactModel>(s);
  };
  const double dt = es.time_step_ns;
  double t_compaction = resume.compaction_time_ns;
  Particles settled;
  std::vector<PairHistoryRecord> carried_pairs;
  std::vector<ContactHistory> carried_substrate;
  if (!(opt.restart && resume.stage == 1)) {
    Particles p;
    if (opt.restart) {
      p = resume.engine.particles;
    } else {
      Uniform u(c.seed);
      const std::vector<double> diameters = draw_diameters(c, u);
      p = insert_particles(diameters, c.box_x_nm, c.box_y_nm, c.insertion_volume_fraction, u, rc.particle_density, substrate);
      p = permuted(p, spatial_order(p));  // memory order along space (neighbor/spatial_order.hpp)
    }
    Engine compaction(std::move(p), box, compaction_model(rc.particle_particle), es);
    compaction.set_substrate(substrate, compaction_model(rc.particle_substrate));
    if (opt.restart) compaction.restore_state(std::move(resume.engine));
    std::fprintf(stderr, "prepare: %zu particles in %.0f x %.0f nm, dt = %.3g ps, contact time scale %.3g ps\n",
                 compaction.particles().size(), box.length_x_nm, box.length_y_nm, es.time_step_ns * 1e3,
                 compaction.contact_time_scale_ns() * 1e3);
    const auto compaction_steps = static_cast<std::int64_t>(c.compaction_time_ns / dt);
    Progress progress("compaction [ns]", static_cast<double>(compaction_steps) * dt, opt.progress_on_terminal);
    run_in_chunks(
        compaction, compaction_steps, every, budget,
        [&] {
          const auto st = packing_statistics(compaction, substrate);
          std::ostringstream extra;
          extra << "KE/N " << st.kinetic_energy_per_particle_aJ << " aJ, thickness " << st.thickness_nm << " nm";
          progress.update(compaction.time_ns(), extra.str());
          return false;
        },
        [&] { write_prepare_checkpoint(checkpoint_path, rc.resolved_yaml, {0, 0.0, compaction.state()}); });
    progress.finish();
    t_compaction = compaction.time_ns();
    // the particles moved during compaction: sorted again (the written packing keeps this order)
    const std::vector<std::size_t> order = spatial_order(compaction.particles());
    settled = permuted(compaction.particles(), order);
    if (!frictionless) {  // configured laws during compaction: their contacts carry over
      carried_pairs = compaction.pair_history_records();  // by particle id
      carried_substrate = permuted(compaction.substrate()->history, order);
    }
  }

  // release and relax with the configured laws: no body force, damping kept
  const bool resume_relaxation = opt.restart && resume.stage == 1;
  es.body_acceleration = Vec3::Zero();
  if (!resume_relaxation) {
    for (auto& v : settled.velocity) v = Vec3::Zero();
    for (auto& w : settled.angular_velocity) w = Vec3::Zero();
  }
  // relaxation laws: the configured normal law; friction as configured (production) or none —
  // then the packing holds no tangential preload and its springs start at zero in the indent
  const bool relax_frictionless = c.relaxation_friction == RelaxationFriction::none;
  auto relaxation_model = [&](const ContactModelSpec& configured) {
    ContactModelSpec m = configured;
    if (relax_frictionless) m.sliding = m.rolling = m.twisting = "none";
    return std::make_shared<const ContactModel>(m);
  };
  auto without_springs = [](ContactHistory& h) {
    h.sliding_force = h.rolling_displacement = Vec3::Zero();
    h.twist_angle = h.stored_sliding = h.stored_rolling = h.stored_twisting = 0.0;
  };
  if (relax_frictionless) {  // carried from configured compaction laws: no spring survives
    for (auto& r : carried_pairs) without_springs(r.history);
    for (auto& h : carried_substrate) without_springs(h);
  }
  Engine relaxed(resume_relaxation ? resume.engine.particles : settled, box, relaxation_model(rc.particle_particle), es);
  relaxed.set_substrate(substrate, relaxation_model(rc.particle_substrate));
  if (resume_relaxation) {
    relaxed.restore_state(std::move(resume.engine));
  } else if (!frictionless) {
    relaxed.restore_pair_histories(carried_pairs);
    relaxed.restore_substrate_histories(carried_substrate);
  }
  const double ke_max = c.kinetic_energy_per_particle_aJ;
  const double ufr_max = c.unbalanced_force_ratio;
  const auto relax_steps = static_cast<std::int64_t>(c.relaxation_max_time_ns / dt);
  Progress relax_progress("relaxation [ns]", static_cast<double>(relax_steps) * dt, opt.progress_on_terminal);
  PackingStatistics st;
  bool relaxed_ok = false;
  run_in_chunks(
      relaxed, relax_steps, every, budget,
      [&] {
        st = packing_statistics(relaxed, substrate);
        std::ostringstream extra;
        extra << "KE/N " << st.kinetic_energy_per_particle_aJ << " aJ, unbalanced " << st.unbalanced_force_ratio;
        relax_progress.update(relaxed.time_ns(), extra.str());
        relaxed_ok = st.kinetic_energy_per_particle_aJ < ke_max && st.unbalanced_force_ratio < ufr_max;
        return relaxed_ok;
      },
      [&] { write_prepare_checkpoint(checkpoint_path, rc.resolved_yaml, {1, t_compaction, relaxed.state()}); });
  relax_progress.finish();
  if (!relaxed_ok)
    throw Error("prepare: not relaxed after " + std::to_string(relaxed.time_ns()) + " ns of relaxation (KE/N " +
                std::to_string(st.kinetic_energy_per_particle_aJ) + " aJ, unbalanced-force ratio " +
                std::to_string(st.unbalanced_force_ratio) + "); raise relaxation_max_time_ns or the thresholds");

  PackingFile pf;
  pf.particles = relaxed.particles();
  pf.box = box;
  pf.substrate_height_nm = substrate;
  pf.pair_histories = relaxed.pair_history_records();
  pf.substrate_histories = relaxed.substrate()->history;
  pf.input_config = rc.resolved_yaml;
  pf.table_file = rc.table_file;
  pf.table_sha256 = rc.table_file.empty() ? "" : sha256_of_file(rc.table_file);
  pf.creator = "madem-dem prepare";
  pf.statistics = {{"packing_fraction", st.packing_fraction},
                   {"slab_bottom_nm", st.slab_bottom_nm},
                   {"slab_top_nm", st.slab_top_nm},
                   {"thickness_nm", st.thickness_nm},
                   {"coordination", st.coordination},
                   {"kinetic_energy_per_particle_aJ", st.kinetic_energy_per_particle_aJ},
                   {"unbalanced_force_ratio", st.unbalanced_force_ratio},
                   {"compaction_time_ns", t_compaction},
                   {"relaxation_time_ns", relaxed.time_ns()},
                   {"relaxation_friction_production", relax_frictionless ? 0.0 : 1.0}};
  const ContactForceStatistics cf = contact_force_statistics(relaxed);
  pf.statistics.insert({{"contacts", static_cast<double>(cf.contacts)},
                        {"normal_force_q05_nN", cf.normal_q05_nN},
                        {"normal_force_median_nN", cf.normal_median_nN},
                        {"normal_force_q95_nN", cf.normal_q95_nN},
                        {"sliding_force_median_nN", cf.sliding_median_nN},
                        {"sliding_force_q95_nN", cf.sliding_q95_nN},
                        {"sliding_to_normal_force_median", cf.sliding_to_normal_median},
                        {"stored_rolling_aJ", cf.stored_rolling_aJ},
                        {"stored_sliding_aJ", cf.stored_sliding_aJ}});
  write_packing(pf, out.string());
  std::error_code ec;
  fs::remove(checkpoint_path, ec);  // complete: the packing replaces the checkpoint
  std::printf("packing: %zu particles, thickness %.2f nm, packing fraction %.4f (slab %.1f–%.1f nm), "
              "coordination %.3f, KE/N %.3g aJ, unbalanced-force ratio %.3g\n"
              "contacts: %zu, normal force 5/50/95 %% %.3g / %.3g / %.3g nN, sliding force median %.3g nN (95 %% %.3g), "
              "median |F_s|/|F_n| %.3g; relaxed %s friction\nwrote %s\n",
              pf.particles.size(), st.thickness_nm, st.packing_fraction, st.slab_bottom_nm, st.slab_top_nm,
              st.coordination, st.kinetic_energy_per_particle_aJ, st.unbalanced_force_ratio, cf.contacts,
              cf.normal_q05_nN, cf.normal_median_nN, cf.normal_q95_nN, cf.sliding_median_nN, cf.sliding_q95_nN,
              cf.sliding_to_normal_median, relax_frictionless ? "without" : "with the production", out.string().c_str());
  return 0;
}

}  // namespace madem::dem
