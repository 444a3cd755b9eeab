// madem-bench: throughput of the DEM engine and of the contact-table lookup (on demand; see
// bench/README.md). Not a test: it reports figures, it asserts nothing.
//   madem-bench dem RUN.yaml [--steps N] [--warmup W] [--tile K] [--tile-y KY] [--threads T]
//       RUN.yaml: a madem-dem run configuration with an `export` section naming the packing.
//       The packing is tiled K × KY in x and y (KY = K unless given; a periodic packing tiles
//       exactly: 4 × 2 copies of the 4000-particle packing make 32 000), run W steps,
//       then N timed steps; one line with particle-steps per second and the time breakdown.
//   madem-bench lookup RUN.yaml [--calls N]
//       ns per interpolator call (particle–particle table) over the approach range of contacts.
#include <CLI/CLI.hpp>
#include <omp.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <random>
#include <unordered_map>

#include "madem/dem/config/run_config.hpp"
#include "madem/dem/engine.hpp"
#include "madem/dem/io/packing_io.hpp"

using namespace madem;
using namespace madem::dem;

namespace {

// kx × ky periodic copies of a packing (ids offset by the copy index × max id).
PackingFile tile(const PackingFile& in, int kx, int ky) {
  if (kx <= 1 && ky <= 1) return in;
  PackingFile out = in;
  out.particles = Particles{};
  out.pair_histories.clear();
  out.substrate_histories.clear();
  out.box.length_x_nm = in.box.length_x_nm * kx;
  out.box.length_y_nm = in.box.length_y_nm * ky;
  ParticleId max_id = 0;
  for (ParticleId id : in.particles.id) max_id = std::max(max_id, id);
  const Particles& p = in.particles;
  std::unordered_map<ParticleId, std::size_t> index;
  for (std::size_t j = 0; j < p.size(); ++j) index[p.id[j]] = j;
  for (int ix = 0; ix < kx; ++ix)
    for (int iy = 0; iy < ky; ++iy) {
      const ParticleId offset = (ix * ky + iy) * max_id;
      const Vec3 shift(ix * in.box.length_x_nm, iy * in.box.length_y_nm, 0.0);
      for (std::size_t j = 0; j < p.size(); ++j) {
        const std::size_t n = out.particles.size();
        out.particles.add(p.id[j] + offset, p.position_nm[j] + shift, p.radius_nm[j], 1.0);
        out.particles.mass_fg[n] = p.mass_fg[j];
        out.particles.inertia[n] = p.inertia[j];
        out.particles.velocity[n] = p.velocity[j];
        out.particles.angular_velocity[n] = p.angular_velocity[j];
        if (!in.substrate_histories.empty()) out.substrate_histories.push_back(in.substrate_histories[j]);
      }
      for (PairHistoryRecord r : in.pair_histories) {
        // a pair across the original box boundary joins this copy to its neighbour copy
        const Vec3 d = p.position_nm[index.at(r.id_j)] - p.position_nm[index.at(r.id_i)];
        const int jx = (ix + (d.x() > 0.5 * in.box.length_x_nm ? -1 : d.x() < -0.5 * in.box.length_x_nm ? 1 : 0) + kx) % kx;
        const int jy = (iy + (d.y() > 0.5 * in.box.length_y_nm ? -1 : d.y() < -0.5 * in.box.length_y_nm ? 1 : 0) + ky) % ky;
        r.id_i += offset;
        r.id_j += (jx * ky + jy) * max_id;
        out.pair_histories.push_back(r);
      }
    }
  return out;
}

// FNV-1a over the bits of the dynamic state (positions, velocities, forces) and, separately,
// of the energy budget after the run: two builds (or thread counts) that print the same state
// checksum computed the same trajectory, bit for bit; the energy checksum also compares the
// order in which the budget was summed.
struct Checksums {
  std::uint64_t state = 1469598103934665603ull, energy = 1469598103934665603ull;
};
Checksums checksums(const Engine& e) {
  auto add = [](std::uint64_t& h, const void* data, std::size_t bytes) {
    const auto* c = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) h = (h ^ c[k]) * 1099511628211ull;
  };
  Checksums h;
  const Particles& p = e.particles();
  for (const auto* v : {&p.position_nm, &p.velocity, &p.angular_velocity, &p.force_nN, &p.torque_aJ})
    add(h.state, v->data(), v->size() * sizeof(Vec3));
  const EnergyBudget& b = e.energy();
  add(h.energy, &b, sizeof b);
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"madem-bench: DEM and table-lookup throughput"};
  app.require_subcommand(1);
  std::string config;
  long steps = 2000, warmup = 200, calls = 10000000;
  int tile_k = 1, tile_y = 0, threads = 0;
  CLI::App* dem_cmd = app.add_subcommand("dem", "engine throughput on a (tiled) packing");
  dem_cmd->add_option("config", config, "run configuration with an export section")->required();
  dem_cmd->add_option("--steps", steps, "timed steps");
  dem_cmd->add_option("--warmup", warmup, "untimed steps first");
  dem_cmd->add_option("--tile", tile_k, "K periodic copies of the packing in x (and in y, unless --tile-y)")->check(CLI::Range(1, 1024));
  dem_cmd->add_option("--tile-y", tile_y, "copies in y (default: as --tile)")->check(CLI::Range(1, 1024));
  dem_cmd->add_option("--threads", threads, "OpenMP threads (0: OMP_NUM_THREADS)");
  CLI::App* lookup_cmd = app.add_subcommand("lookup", "interpolator calls per second");
  lookup_cmd->add_option("config", config, "run configuration")->required();
  lookup_cmd->add_option("--calls", calls, "number of calls");
  CLI11_PARSE(app, argc, argv);
  try {
    const RunConfig rc = load_run_config(config, "export");
    if (threads > 0) omp_set_num_threads(threads);
    if (*lookup_cmd) {
      if (!rc.table) throw Error(config + ": lookup needs a tabulated configuration");
      const auto& pair = rc.table->pair(rc.particle_particle.normal.table_pair);
      std::mt19937_64 rng(1);
      // random R* over the table's range, approaches between the pull-off and 10 % of R*
      std::uniform_real_distribution<double> radius(pair.min_radius_nm(), pair.max_radius_nm()), frac(0.0, 1.0);
      std::vector<std::pair<double, double>> q(4096);
      for (auto& x : q) {
        const double R = radius(rng), lo = pair.pull_off_approach_nm(R) * 0.9, hi = std::min(0.1 * R, pair.max_approach_nm(R));
        x = {R, lo + (hi - lo) * frac(rng)};
      }
      double sink = 0.0;
      const auto t0 = std::chrono::steady_clock::now();
      for (long k = 0; k < calls; ++k) {
        const auto& x = q[static_cast<std::size_t>(k) & 4095];
        sink += pair.evaluate(x.first, x.second, k & 1 ? table::Branch::loading : table::Branch::retraction).force_nN;
      }
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("lookup: %ld calls, %.1f ns per call (checksum %.6g)\n", calls, 1e9 * s / static_cast<double>(calls), sink);
      return 0;
    }
    const YAML::Node& c = rc.root["export"];
    // the order the indent protocol runs in (spatial_order.hpp)
    const PackingFile pf = in_spatial_order(tile(read_packing(resolve_config_path(rc.file, config::string(c, "packing")), rc.particle_density), tile_k, tile_y > 0 ? tile_y : tile_k));
    Engine e(pf.particles, pf.box, std::make_shared<const ContactModel>(rc.particle_particle), rc.engine);
    e.set_substrate(pf.substrate_height_nm, std::make_shared<const ContactModel>(rc.particle_substrate));
    e.restore_pair_histories(pf.pair_histories);
    if (!pf.substrate_histories.empty()) e.restore_substrate_histories(pf.substrate_histories);
    e.run(warmup);
    const EngineTimings before = e.timings();
    const auto builds0 = e.neighbors().n_builds();
    const auto t0 = std::chrono::steady_clock::now();
    e.run(steps);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const EngineTimings& t = e.timings();
    auto pct = [&](double a, double b) { return 100.0 * (a - b) / s; };
    const Checksums sums = checksums(e);
    const double n = static_cast<double>(e.particles().size());
    std::printf("dem: %zu particles, %ld steps, %d threads, %.3f s, %.4g particle-steps/s, %.3g ns/s simulated | "
                "neighbour %.1f%% pairs %.1f%% walls %.1f%% sums %.1f%% bookkeeping %.1f%% integrate %.1f%% | "
                "%zu pairs listed, %zu contacts, %zu rebuilds | state checksum %016llx energy checksum %016llx\n",
                e.particles().size(), steps, omp_get_max_threads(), s, n * static_cast<double>(steps) / s,
                static_cast<double>(steps) * rc.engine.time_step_ns / s, pct(t.neighbor_s, before.neighbor_s),
                pct(t.pair_kernel_s, before.pair_kernel_s), pct(t.wall_kernel_s, before.wall_kernel_s),
                pct(t.force_sum_s, before.force_sum_s), pct(t.bookkeeping_s, before.bookkeeping_s),
                pct(t.integrate_s, before.integrate_s), e.neighbors().pairs().size(), e.contact_count(),
                e.neighbors().n_builds() - builds0, static_cast<unsigned long long>(sums.state),
                static_cast<unsigned long long>(sums.energy));
    return 0;
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "madem-bench: %s\n", ex.what());
    return 1;
  }
}
