#include "madem/dem/engine.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

#include <unistd.h>  // (sysconf: the cache size)

#include "madem/dem/parallel.hpp"
#include "madem/error.hpp"

namespace madem::dem {
namespace {
using Clock = std::chrono::steady_clock;
// Adds the time since `t` to `acc` and restarts `t`.
inline void lap(Clock::time_point& t, double& acc) {
  const auto now = Clock::now();
  acc += std::chrono::duration<double>(now - t).count();
  t = now;
}
constexpr double inf = std::numeric_limits<double>::infinity();

// Loops shorter than these run on the calling thread: forking a team costs microseconds,
// more than a few hundred contact evaluations or a thousand kicks. The results do not
// depend on it (every loop writes its own slots; sums go through block_sum). Every loop
// over particles or pairs is split into contiguous ranges per thread (static; the pair loop
// and the force sums also let a thread take over the other's unreached blocks,
// for_each_block): with the
// particles in spatial order (indent protocol) each thread then integrates mostly the
// particles its pairs read, and keeps its pairs' histories in its own cache from step to
// step — on a 2-core VM, 2 threads went from 0.8× one thread to 1.3–1.9× (bench/RESULTS.md).
// (light_parallel_min: dem/parallel.hpp, shared with the neighbour list.)
constexpr std::ptrdiff_t heavy_parallel_min = 256;

// Runs f(b) for every b in [0, n_blocks): each thread first its contiguous share (so a
// thread's pairs and particles stay in its cache from step to step), then the blocks the
// others have not reached yet, from the far end of their shares — a slower core (one vCPU of
// a shared VM ran 30 % slower than the other, bench/RESULTS.md) does not hold the step. Each
// block is claimed once; which thread runs it never changes what it writes. A share's unclaimed
// blocks are [front, back) in one atomic word on its own cache line, which its owner advances
// and a thief shortens: a claim is an exchange on a line the owner holds (with one flag per
// block, both threads' claims met on the flags' shared lines, a transfer between the cores each,
// ≈ 0.17 µs on this VM's slow periods).
template <class F>
void for_each_block(std::ptrdiff_t n_blocks, bool parallel, F&& f) {
  struct alignas(64) Share {
    std::atomic<std::uint64_t> front_back;  // front in the low 32 bits, back in the high 32
  };
  static_assert(sizeof(Share) == 64, "one share per cache line");
#ifdef _OPENMP
  const int n_shares = parallel ? omp_get_max_threads() : 1;
#else
  const int n_shares = 1;
#endif
  std::vector<Share> shares(static_cast<std::size_t>(n_shares));
  for (int k = 0; k < n_shares; ++k)
    shares[static_cast<std::size_t>(k)].front_back.store(
        static_cast<std::uint64_t>(share_start(n_blocks, k, n_shares)) |
            static_cast<std::uint64_t>(share_start(n_blocks, k + 1, n_shares)) << 32,
        std::memory_order_relaxed);
  auto claim = [&](int k, bool from_front) -> std::ptrdiff_t {  // a block of share k, or −1
    std::atomic<std::uint64_t>& w = shares[static_cast<std::size_t>(k)].front_back;
    std::uint64_t v = w.load(std::memory_order_acquire);
    for (;;) {
      const std::uint64_t front = v & 0xffffffffu, back = v >> 32;
      if (front >= back) return -1;
      const std::uint64_t next = from_front ? v + 1 : (back - 1) << 32 | front;
      if (w.compare_exchange_weak(v, next, std::memory_order_acq_rel, std::memory_order_acquire))
        return static_cast<std::ptrdiff_t>(from_front ? front : back - 1);
    }
  };
#pragma omp parallel if (parallel)
  {
    const int t = thread_and_team().first;  // (a team smaller than n_shares: its shares are taken over)
    for (std::ptrdiff_t b; (b = claim(t, true)) >= 0;) f(b);
    for (int k = 1; k < n_shares; ++k)
      for (std::ptrdiff_t b; (b = claim((t + k) % n_shares, false)) >= 0;) f(b);
  }
}

}  // namespace

// Exceptions may not leave an OpenMP region: keep the one of the lowest index (so the
// message does not depend on the thread count) and rethrow after the loop.
class detail::FirstError {
 public:
  void capture(std::ptrdiff_t index) {
#pragma omp critical(madem_first_error)
    if (!error_ || index < index_) {
      error_ = std::current_exception();
      index_ = index;
    }
  }
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::exception_ptr error_;
  std::ptrdiff_t index_ = 0;
};

namespace {

// Largest interaction range over the pairs that can occur: R* runs from R_min/2 to R_max/2
// (R* = RiRj/(Ri+Rj) is monotone in each radius), sampled at both ends and in between.
template <class F>
double max_over_pairs(const Particles& p, F&& range) {
  if (p.size() < 2) return 0.0;  // no pairs (the pair law is then never asked, not even for its range)
  const auto [lo, hi] = std::minmax_element(p.radius_nm.begin(), p.radius_nm.end());
  double r = 0.0;
  for (int k = 0; k <= 8; ++k) {
    const double R = 0.5 * (*lo + (*hi - *lo) * k / 8.0);
    r = std::max(r, range(R));
  }
  return r;
}
double max_pair_range(const Particles& p, const ContactModel& m) {
  return max_over_pairs(p, [&](double R) { return m.interaction_range_nm(R); });
}
// Largest gap at which a pair can hold a contact (NormalLaw::bond_range_nm), the same samples.
double max_bond_range(const Particles& p, const ContactModel& m) {
  return max_over_pairs(p, [&](double R) { return m.normal_law().bond_range_nm(R); });
}

// Sums f(k) over k in [0, n) in fixed blocks: the blocks run in parallel, their partial sums
// are added in block order, so the result does not depend on the number of threads.
constexpr std::size_t sum_block = 1024;
template <class T, class F>
T block_sum(std::size_t n, F&& f) {
  constexpr std::size_t block = sum_block;
  const std::size_t n_blocks = (n + block - 1) / block;
  std::vector<T> partial(n_blocks, T{});
#pragma omp parallel for schedule(static) if (static_cast<std::ptrdiff_t>(n) > light_parallel_min)
  for (std::ptrdiff_t b = 0; b < static_cast<std::ptrdiff_t>(n_blocks); ++b) {
    const std::size_t lo = static_cast<std::size_t>(b) * block, hi = std::min(n, lo + block);
    T sum{};  // in a local: the blocks' partials share cache lines between the threads
    for (std::size_t k = lo; k < hi; ++k) sum += f(k);
    partial[static_cast<std::size_t>(b)] = sum;
  }
  T total{};
  for (const T& t : partial) total += t;
  return total;
}

void add_energy(EnergyBudget& e, const ContactEnergy& c) {
  e.normal_stored += c.stored_normal;
  e.sliding_stored += c.stored_sliding;
  e.rolling_stored += c.stored_rolling;
  e.twisting_stored += c.stored_twisting;
  e.sliding_dissipated += c.sliding;
  e.rolling_dissipated += c.rolling;
  e.twisting_dissipated += c.twisting;
  e.hysteresis_dissipated += c.hysteresis;
  e.contact_damping_dissipated += c.damping;
}

}  // namespace

Engine::Engine(Particles particles, Box box, std::shared_ptr<const ContactModel> pair_model, EngineSettings settings)
    : p_(std::move(particles)),
      box_(box),
      pair_model_(std::move(pair_model)),
      settings_(settings),
      neighbors_(0.0, settings.skin_nm) {
  if (!(settings_.time_step_ns > 0.0)) throw Error("engine: time step must be > 0");
  if (!(settings_.skin_nm > 0.0)) throw Error("engine: neighbour skin must be > 0");
  if (settings_.cundall_damping < 0.0 || settings_.cundall_damping >= 1.0)
    throw Error("engine: Cundall damping must be in [0, 1)");
  neighbors_ = NeighborList(max_pair_range(p_, *pair_model_), settings_.skin_nm);
  // a pair can move by up to the skin (both ends by half) before the next build
  if (settings_.contacts_first) neighbors_.set_near_gap(max_bond_range(p_, *pair_model_) + settings_.skin_nm);
  table_lanes_ = settings_.lane_kernel && pair_model_->normal_law().table();
  jkr_lanes_ = settings_.lane_kernel && pair_model_->normal_law().jkr_lanes();
  wall_loads_.resize(p_.size());
  rebuild_neighbors();
}

void Engine::set_substrate(double height_nm, std::shared_ptr<const ContactModel> model) {
  require_not_started("set_substrate");
  substrate_ = PlaneWall{height_nm, true, 0.0, std::move(model), std::vector<ContactHistory>(p_.size()), {}, 0.0,
                         std::vector<LawCache>(p_.size())};
  for (double R : p_.radius_nm) substrate_->range_nm.push_back(substrate_->model->interaction_range_nm(R));
  walls_carrying_stale_ = true;
  forces_valid_ = false;
}
void Engine::set_top_wall(double height_nm, double velocity_z, std::shared_ptr<const ContactModel> model) {
  require_not_started("set_top_wall");
  top_wall_ = PlaneWall{height_nm, false, velocity_z, std::move(model), std::vector<ContactHistory>(p_.size()), {}, 0.0,
                         std::vector<LawCache>(p_.size())};
  for (double R : p_.radius_nm) top_wall_->range_nm.push_back(top_wall_->model->interaction_range_nm(R));
  walls_carrying_stale_ = true;
  forces_valid_ = false;
}
void Engine::set_top_wall_velocity(double v) {
  if (top_wall_) top_wall_->velocity_z = v;
}
void Engine::remove_top_wall() {
  require_not_started("remove_top_wall");
  top_wall_.reset();
  walls_carrying_stale_ = true;
  forces_valid_ = false;
}
void Engine::set_indenter(const Vec3& c, double radius_nm, const Vec3& v, std::shared_ptr<const ContactModel> model) {
  require_not_started("set_indenter");
  indenter_ = SphericalIndenter{c, radius_nm, v, std::move(model), std::vector<ContactHistory>(p_.size()), {}, Vec3::Zero(),
                                std::vector<LawCache>(p_.size())};
  for (double R : p_.radius_nm) indenter_->range_nm.push_back(indenter_->model->interaction_range_nm(contact_theory::effective_radius_nm(R, radius_nm)));
  walls_carrying_stale_ = true;
  forces_valid_ = false;
}
void Engine::set_indenter_velocity(const Vec3& v) {
  if (indenter_) indenter_->velocity = v;
}
void Engine::set_driven_velocity(std::size_t index, const Vec3& v) {
  if (index >= p_.size()) throw Error("set_driven_velocity: no particle " + std::to_string(index));
  auto it = std::find_if(driven_.begin(), driven_.end(), [&](const DrivenParticle& d) { return d.index == index; });
  if (it == driven_.end()) it = driven_.insert(driven_.end(), DrivenParticle{index, v});
  it->velocity = v;
  p_.velocity[index] = v;
  p_.angular_velocity[index] = Vec3::Zero();
  if (forces_valid_) update_kinetic();
}

void Engine::hold_driven() {
  for (const DrivenParticle& d : driven_) {
    p_.velocity[d.index] = d.velocity;
    p_.angular_velocity[d.index] = Vec3::Zero();
  }
}

void Engine::set_global_damping(double viscous, double cundall) {
  if (viscous < 0.0 || cundall < 0.0 || cundall >= 1.0) throw Error("engine: damping out of range");
  settings_.viscous_damping_per_ns = viscous;
  settings_.cundall_damping = cundall;
}
void Engine::set_body_acceleration(const Vec3& g) {
  if (forces_valid_)
    for (std::size_t k = 0; k < p_.size(); ++k) p_.force_nN[k] += p_.mass_fg[k] * (g - settings_.body_acceleration);
  settings_.body_acceleration = g;
}
// Boundaries and histories change the forces; recomputing them mid-run would advance the
// friction histories twice, so they are set before the first step.
void Engine::require_not_started(const char* what) const {
  if (step_ > 0) throw Error(std::string("engine: ") + what + " must be called before the first step");
}
void Engine::remove_indenter() {
  require_not_started("remove_indenter");
  indenter_.reset();
  walls_carrying_stale_ = true;
  forces_valid_ = false;
}

std::vector<PairHistoryRecord> Engine::pair_history_records() const {
  std::vector<PairHistoryRecord> out;
  const auto& pairs = neighbors_.pairs();
  for (const std::uint32_t q : neighbors_.key_order())  // (in (i, j) order, whatever the runs)
    if (pair_state_.has_state(q)) out.push_back({p_.id[pairs[q].i], p_.id[pairs[q].j], pair_state_.get(q)});
  return out;
}

void Engine::restore_pair_histories(const std::vector<PairHistoryRecord>& records) {
  require_not_started("restore_pair_histories");
  std::unordered_map<ParticleId, std::uint32_t> index;
  for (std::size_t k = 0; k < p_.size(); ++k) index[p_.id[k]] = static_cast<std::uint32_t>(k);
  for (const auto& r : records) {
    const auto a = index.find(r.id_i), b = index.find(r.id_j);
    if (a == index.end() || b == index.end())
      throw Error("contact history refers to unknown particle id " + std::to_string(a == index.end() ? r.id_i : r.id_j));
    PairIndex key{std::min(a->second, b->second), std::max(a->second, b->second)};
    const std::ptrdiff_t q = neighbors_.find(key);
    if (q < 0)
      throw Error("contact history for particles " + std::to_string(r.id_i) + "–" + std::to_string(r.id_j) +
                  " but they are not within contact range");
    ContactHistory h = r.history;
    // stored from the other side: the force on i flips; rolling displacement R*(ωi−ωj)×n and
    // twist (ωi−ωj)·n do not (both factors change sign)
    if (a->second > b->second) h.sliding_force = -h.sliding_force;
    pair_state_.set(static_cast<std::size_t>(q), h);
  }
  forces_valid_ = false;
}

void Engine::restore_substrate_histories(std::vector<ContactHistory> histories) {
  require_not_started("restore_substrate_histories");
  if (!substrate_) throw Error("engine: substrate histories given but no substrate is set");
  if (histories.size() != p_.size())
    throw Error("engine: " + std::to_string(histories.size()) + " substrate histories for " +
                std::to_string(p_.size()) + " particles");
  substrate_->history = std::move(histories);
  walls_carrying_stale_ = true;
  forces_valid_ = false;
}

EngineState Engine::state() const {
  EngineState s;
  s.particles = p_;
  s.pairs = neighbors_.pairs();
  s.pair_history = pair_state_.histories();
  s.pair_forces = pair_forces_;
  s.neighbor_positions_at_build = neighbors_.position_at_build();
  s.neighbor_builds = static_cast<std::int64_t>(neighbors_.n_builds());
  auto wall = [](const std::optional<PlaneWall>& w) {
    EngineState::Wall out;
    if (w) out = {true, w->height_nm, w->velocity_z, w->force_on_wall_z_nN, w->history};
    return out;
  };
  s.substrate = wall(substrate_);
  s.top_wall = wall(top_wall_);
  if (indenter_)
    s.indenter = {true, indenter_->radius_nm, indenter_->center_nm, indenter_->velocity, indenter_->force_on_indenter_nN,
                  indenter_->history};
  s.energy = energy_;
  s.events = events_;
  s.time_ns = time_ns_;
  s.step = step_;
  s.forces_valid = forces_valid_;
  s.viscous_damping_per_ns = settings_.viscous_damping_per_ns;
  s.cundall_damping = settings_.cundall_damping;
  s.body_acceleration = settings_.body_acceleration;
  return s;
}

void Engine::restore_state(EngineState s) {
  const std::size_t n = p_.size();
  auto mismatch = [](const std::string& what) { throw Error("checkpoint does not match this run: " + what); };
  if (s.particles.size() != n || s.particles.id != p_.id || s.particles.radius_nm != p_.radius_nm)
    mismatch("different particles (count, ids or radii)");
  auto wall = [&](std::optional<PlaneWall>& w, EngineState::Wall& in, const char* name) {
    if (in.present != w.has_value()) mismatch(std::string(name) + (in.present ? " saved but not configured" : " configured but not saved"));
    if (!w) return;
    if (in.history.size() != n) mismatch(std::string(name) + " histories");
    w->height_nm = in.height_nm;
    w->velocity_z = in.velocity_z;
    w->force_on_wall_z_nN = in.force_z_nN;
    w->history = std::move(in.history);
  };
  walls_carrying_stale_ = true;
  wall(substrate_, s.substrate, "substrate");
  wall(top_wall_, s.top_wall, "top wall");
  if (s.indenter.present != indenter_.has_value()) mismatch("indenter presence");
  if (indenter_) {
    if (s.indenter.radius_nm != indenter_->radius_nm || s.indenter.history.size() != n) mismatch("indenter radius");
    indenter_->center_nm = s.indenter.center_nm;
    indenter_->velocity = s.indenter.velocity;
    indenter_->force_on_indenter_nN = s.indenter.force_nN;
    indenter_->history = std::move(s.indenter.history);
  }
  if (s.pair_history.size() != s.pairs.size() || s.pair_forces.size() != s.pairs.size()) mismatch("pair arrays");
  try {
    neighbors_.restore(n, std::move(s.pairs), std::move(s.neighbor_positions_at_build),
                       static_cast<std::size_t>(s.neighbor_builds));
  } catch (const std::invalid_argument& e) {
    mismatch(e.what());
  }
  p_ = std::move(s.particles);
  pair_state_.assign(s.pair_history);
  // derived: recomputed on first use
  if (table_lanes_) {
    table_columns_.resize(0);
    table_columns_.resize(pair_state_.size());
  }
  if (law_cache_per_pair()) pair_law_cache_.assign(pair_state_.size(), LawCache{});
  if (jkr_lanes_) {
    jkr_columns_.resize(0);
    jkr_columns_.resize(pair_state_.size());
  }
  pair_forces_ = std::move(s.pair_forces);
  pair_loads_.assign(pair_state_.size(), PairLoad{});
  energy_ = s.energy;
  events_ = std::move(s.events);
  time_ns_ = s.time_ns;
  step_ = s.step;
  forces_valid_ = s.forces_valid;
  settings_.viscous_damping_per_ns = s.viscous_damping_per_ns;
  settings_.cundall_damping = s.cundall_damping;
  settings_.body_acceleration = s.body_acceleration;
}

std::size_t Engine::contact_count() const {
  std::size_t n = 0;
  for (const auto& f : pair_forces_) n += f.in_contact ? 1 : 0;
  return n;
}

void Engine::rebuild_neighbors() {
  // The previous list's pairs, histories and law caches move to the spare buffers, which
  // keep their capacity from build to build: a rebuild then writes into memory the process
  // already has (fresh allocations page-faulted ≈ 2 % of a step on this VM, bench/RESULTS.md).
  rebuild_spare_.pairs = neighbors_.pairs();
  rebuild_spare_.key_order = neighbors_.key_order();
  rebuild_spare_.history.swap(pair_state_);
  rebuild_spare_.law_cache.swap(pair_law_cache_);
  rebuild_spare_.table.swap(table_columns_);
  rebuild_spare_.jkr.swap(jkr_columns_);
  const std::vector<PairIndex>& old_pairs = rebuild_spare_.pairs;
  const std::vector<std::uint32_t>& old_order = rebuild_spare_.key_order;
  PairState& old_history = rebuild_spare_.history;
  const std::vector<LawCache>& old_cache = rebuild_spare_.law_cache;
  TableColumns& old_table = rebuild_spare_.table;
  JkrColumns& old_jkr = rebuild_spare_.jkr;
  neighbors_.build(p_, box_);
  const auto& pairs = neighbors_.pairs();
  const std::vector<std::uint32_t>& order = neighbors_.key_order();
  // carry histories (and the law caches) over by pair key: both lists walked in key order;
  // new pairs start empty. Each slot is assigned once (the buffers hold
  // the state of two builds ago, overwritten in place), over contiguous ranges of the new
  // key order in parallel; runs of pairs consecutive in both lists copied column by column.
  const std::size_t n_new = pairs.size(), n_old = old_pairs.size();
  pair_state_.resize(n_new);
  const bool law_caches = law_cache_per_pair();
  if (table_lanes_) table_columns_.resize(n_new);
  if (jkr_lanes_) jkr_columns_.resize(n_new);
  if (law_caches) pair_law_cache_.resize(n_new);
  auto old_key = [&](std::size_t u) { return old_pairs[old_order[u]]; };
#pragma omp parallel if (n_new > static_cast<std::size_t>(light_parallel_min))
  {
    const auto [u_begin, u_end] = thread_share(n_new);
    // the first old position (in key order) not below the range's first key
    std::size_t a = n_old;
    if (u_begin < n_new)
      a = static_cast<std::size_t>(
          std::lower_bound(old_order.begin(), old_order.end(), pairs[order[u_begin]],
                           [&](std::uint32_t q, const PairIndex& k) { return old_pairs[q] < k; }) -
          old_order.begin());
    for (std::size_t u = u_begin; u < u_end;) {
      const std::size_t b = order[u];
      const PairIndex& key = pairs[b];
      while (a < n_old && old_key(a) < key) ++a;
      if (a < n_old && old_key(a) == key) {  // kept: with the pairs after it in both lists' slots
        const std::size_t from = old_order[a];
        std::size_t n = 1;
        while (u + n < u_end && a + n < n_old && order[u + n] == b + n && old_order[a + n] == from + n &&
               old_pairs[from + n] == pairs[b + n])
          ++n;
        pair_state_.copy_run(b, old_history, from, n);
        if (table_lanes_) table_columns_.copy_run(b, old_table, from, n);
        if (jkr_lanes_) jkr_columns_.copy_run(b, old_jkr, from, n);
        if (law_caches) std::copy_n(old_cache.begin() + static_cast<std::ptrdiff_t>(from), n,
                                    pair_law_cache_.begin() + static_cast<std::ptrdiff_t>(b));
        a += n;
        u += n;
      } else {
        pair_state_.clear(b);
        if (table_lanes_) table_columns_.clear(b);
        if (jkr_lanes_) jkr_columns_.clear(b);
        if (law_caches) pair_law_cache_[b] = LawCache{};
        ++u;
      }
    }
  }
  // a pair dropped from the list is out of range: its stored friction energy is released
  // (cannot happen for a contact: the list covers the interaction range plus skin)
  pair_loads_.assign(pairs.size(), PairLoad{});
  pair_forces_.assign(pairs.size(), PairForce{});
}

// Whether the pair loop writes the pairs' loads past the caches (streaming stores: no read of each
// line before it is written, and the loads do not push the pair state and columns out of the
// cache; the force sums then read them from memory). Only where the loads would not stay cached
// until the sums anyway: more than a quarter of the last-level cache (8 MB of 32 here). FE row, 1
// thread, streamed against not: 64 000 particles −4 % (2 threads −1.4 %), 256 000 −7 %; 4000
// particles (1.8 MB of loads) +15 %, so below the threshold never (bench/RESULTS.md 2026-12-24,
// evening). The same values either way.
bool Engine::loads_past_caches(std::size_t n_pairs) {
  static const std::size_t threshold = [] {
    const long l3 = sysconf(_SC_LEVEL3_CACHE_SIZE);  // (0 or −1 where the system does not say)
    return l3 > 0 ? static_cast<std::size_t>(l3) / 4 : std::size_t{8} << 20;
  }();
  return n_pairs * sizeof(PairLoad) > threshold;
}

double Engine::contact_time_scale_ns() const {
  double t = inf;
  if (p_.size() == 0) return t;
  std::size_t k_min = 0;
  for (std::size_t k = 1; k < p_.size(); ++k)
    if (p_.mass_fg[k] < p_.mass_fg[k_min]) k_min = k;
  const double R = p_.radius_nm[k_min], m = p_.mass_fg[k_min];
  auto scale = [&](const ContactModel& model, double r_eff, double m_eff) {
    bool bonded = true;
    try {
      const double k = model.normal_law().evaluate(r_eff, 0.05 * r_eff, bonded).stiffness_nN_per_nm;
      if (k > 0.0) t = std::min(t, units::pi * std::sqrt(m_eff / k));
    } catch (const OutOfTableRange&) {
    }
  };
  scale(*pair_model_, 0.5 * R, 0.5 * m);
  if (substrate_) scale(*substrate_->model, R, m);
  if (top_wall_) scale(*top_wall_->model, R, m);
  if (indenter_) scale(*indenter_->model, contact_theory::effective_radius_nm(R, indenter_->radius_nm), m);
  return t;
}

void Engine::append_events(const ContactResult& r, ParticleId a, ParticleId b, std::vector<BondEventRecord>& out) const {
  append_events(r.event, r.sign_switch, r.slip_switch, r.normal_force_nN, r.sliding_force_nN, a, b, out);
}
// A pair's events, with its index into the list (book_step puts them in (i, j) order).
void Engine::append_pair_events(const ContactResult& r, std::size_t q, PairEvents& out) const {
  append_pair_events(r.event, r.sign_switch, r.slip_switch, r.normal_force_nN, r.sliding_force_nN, q, out);
}
void Engine::append_pair_events(BondEvent event, bool sign_switch, SlipSwitch slip_switch, double normal_force_nN,
                                double sliding_force_nN, std::size_t q, PairEvents& out) const {
  const PairIndex& pr = neighbors_.pairs()[q];
  append_events(event, sign_switch, slip_switch, normal_force_nN, sliding_force_nN, p_.id[pr.i], p_.id[pr.j],
                out.records);
  out.pair.resize(out.records.size(), static_cast<std::uint32_t>(q));
}
void Engine::append_events(BondEvent event, bool sign_switch, SlipSwitch slip_switch, double normal_force_nN,
                           double sliding_force_nN, ParticleId a, ParticleId b, std::vector<BondEventRecord>& out) const {
  auto rec = [&](BondEventRecord::Kind k) { out.push_back({step_, time_ns_, k, a, b, normal_force_nN, sliding_force_nN}); };
  if (event == BondEvent::formed) rec(BondEventRecord::Kind::formed);
  if (event == BondEvent::broken) rec(BondEventRecord::Kind::broken);
  if (sign_switch) rec(BondEventRecord::Kind::sign_switch);
  if (slip_switch != SlipSwitch::none)
    rec(slip_switch == SlipSwitch::to_slip ? BondEventRecord::Kind::stick_to_slip : BondEventRecord::Kind::slip_to_stick);
}

// One force evaluation, in four phases (each timed in EngineTimings). Every phase writes its
// own slots (pairs, particles, blocks) and sums in a fixed order: the same bits at any thread count.
void Engine::compute_forces() {
  auto phase = Clock::now();
  if (settings_.lane_kernel) pack_particles();
  evaluate_pairs();
  lap(phase, timings_.pair_kernel_s);
  evaluate_walls();
  lap(phase, timings_.wall_kernel_s);
  sum_particle_loads();
  lap(phase, timings_.force_sum_s);
  book_step();
  lap(phase, timings_.bookkeeping_s);
}

// 1. Every listed pair once, into its own slot (force and torques, force-chain record), in
//    blocks of 128 pairs (PairBlock::capacity). Blocks also sum their energies (in list order,
//    then the blocks in order: the same bits at any thread count) and collect their events (in
//    list order, with their pairs: book_step puts them in (i, j) order). Blocks are split
//    statically (see light_parallel_min; dynamic hand-out moved
//    each block's pair state between cores every step): which thread runs a block never
//    changes what it writes. Blocks are small (128 pairs) so that for_each_block evens the
//    threads out to within a block. A block runs as lanes (pair_block_lanes) or, with
//    EngineSettings::lane_kernel = false, pair by pair (pair_block_one_by_one): the same bits.
void Engine::evaluate_pairs() {
  const std::ptrdiff_t n_pairs = static_cast<std::ptrdiff_t>(neighbors_.pairs().size());
  constexpr std::ptrdiff_t pair_block = PairBlock::capacity;
  const std::ptrdiff_t n_blocks = (n_pairs + pair_block - 1) / pair_block;
  // a block's sum and events are reset by the thread that runs it (set by this thread, they
  // would move between the cores' caches twice per step)
  scratch_.pair_energy.resize(static_cast<std::size_t>(n_blocks));
  scratch_.pair_events.resize(static_cast<std::size_t>(n_blocks));  // capacity kept between steps
  detail::FirstError pair_error;
  const bool lanes = settings_.lane_kernel;
  for_each_block(n_blocks, n_pairs > heavy_parallel_min, [&](std::ptrdiff_t blk) {
    const std::ptrdiff_t first = blk * pair_block;
    const int size = static_cast<int>(std::min(n_pairs, first + pair_block) - first);
    ContactEnergy& sum = scratch_.pair_energy[static_cast<std::size_t>(blk)];
    PairEvents& events = scratch_.pair_events[static_cast<std::size_t>(blk)];
    sum = ContactEnergy{};
    events.clear();  // (a step that threw left its events here)
    if (lanes) pair_block_lanes(first, size, pair_error, sum, events);
    else pair_block_one_by_one(first, size, pair_error, sum, events);
  });
  pair_error.rethrow();
}

double* Engine::packed_motion(std::size_t n) {
  motion_storage_.resize(8 * n + 8);  // (one record more: room to align)
  return const_cast<double*>(std::as_const(*this).packed_motion());
}
const double* Engine::packed_motion() const {
  const std::uintptr_t at = reinterpret_cast<std::uintptr_t>(motion_storage_.data());
  return reinterpret_cast<const double*>((at + 63) & ~std::uintptr_t{63});
}

// The particles as the lanes read them — positions and radii (pack_bodies), motion records
// (pack_motion) — where the drift did not pack them for this evaluation.
void Engine::pack_particles() {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p_.size()), chunk = 1024;
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "the lanes read Vec3 arrays as xyz triples");
  if (packed_current_) return;
  packed_bodies_.resize(4 * p_.size());
  double* const records = packed_motion(p_.size());
  const double* xyz = reinterpret_cast<const double*>(p_.position_nm.data());
  const double* v = reinterpret_cast<const double*>(p_.velocity.data());
  const double* w = reinterpret_cast<const double*>(p_.angular_velocity.data());
#pragma omp parallel for schedule(static) if (n > heavy_parallel_min)
  for (std::ptrdiff_t c = 0; c < (n + chunk - 1) / chunk; ++c) {
    const std::size_t begin = static_cast<std::size_t>(c * chunk);
    const std::size_t end = static_cast<std::size_t>(std::min(n, (c + 1) * chunk));
    pack_bodies(xyz, p_.radius_nm.data(), begin, end, packed_bodies_.data());
    pack_motion(v, w, p_.radius_nm.data(), p_.mass_fg.data(), begin, end, records);
  }
  packed_current_ = true;
}

// The reference: each pair as a wall contact is evaluated, through ContactModel::evaluate.
void Engine::pair_block_one_by_one(std::ptrdiff_t first, int size, detail::FirstError& error, ContactEnergy& sum,
                                   PairEvents& events) {
  const ContactModel& model = *pair_model_;
  const double range = neighbors_.range_nm();
  const bool full_radius_slip = model.spec().full_radius_slip;
  for (std::ptrdiff_t q = first; q < first + size; ++q) try {
    const std::size_t qu = static_cast<std::size_t>(q);
    const std::uint32_t i = neighbors_.pairs()[qu].i, j = neighbors_.pairs()[qu].j;
    const double Ri = p_.radius_nm[i], Rj = p_.radius_nm[j];
    const Vec3 d = box_.separation(p_.position_nm[i], p_.position_nm[j]);
    const double reach = Ri + Rj + range;
    if (d.squaredNorm() >= reach * reach && !pair_state_.has_state(qu)) {  // listed (skin) but out of range
      pair_loads_[qu] = PairLoad{};
      pair_forces_[qu] = PairForce{};
      continue;
    }
    ContactGeometry g = contact_normal_geometry(d, Ri, Rj);
    const ContactBodies bodies{p_.velocity[i], p_.velocity[j], p_.angular_velocity[i], p_.angular_velocity[j], Ri, Rj,
                               p_.mass_fg[i],  p_.mass_fg[j],  full_radius_slip};
    ContactHistory h = pair_state_.get(qu);  // (the law caches: without lane_kernel no law runs in lanes)
    const ContactResult r = model.evaluate(g, bodies, pair_law_cache_[qu], h, settings_.time_step_ns);
    pair_state_.set(qu, h);
    pair_loads_[qu] = PairLoad{r.force_on_i_nN, r.torque_on_i_aJ, r.torque_on_j_aJ};
    pair_forces_[qu] = PairForce{r.normal_force_nN, r.sliding_force_nN, r.in_contact};
    ContactEnergy e;
    e += r;
    sum += e;
    if (r.has_event()) append_pair_events(r, qu, events);
  } catch (...) {
    error.capture(q);
    pair_loads_[static_cast<std::size_t>(q)] = PairLoad{};
  }
}

// As lanes, in passes over the block's slots:
//  (a) the normal geometry (run_geometry_lanes); the old flags and who is live (run_live_lanes);
//      the normal law — the tabulated and the adhesive JKR law as lanes over their columns
//      (run_table_lanes, run_jkr_lanes), the slots those leave and any other law pair by pair
//      (through_law); the slots' kinds and the bookkeeping of the tail and the contacts before
//      the contact lanes (run_booking_lanes);
//  (b) the contacts packed into lanes (pack_contact_lanes), the contact lanes
//      (run_contact_lanes), their springs back into the columns (unpack_contact_springs);
//  (c) every tail, out-of-range and lane slot's loads, force-chain record, flags and energies
//      (finish_slots: a lane slot's from its lane), with the lists of lane slots with events and
//      of the other pairs, which go through ContactModel::complete; then the energies (when
//      summed per slot) and the events in list order (the same addends in the same order as
//      pair by pair).
void Engine::pair_block_lanes(std::ptrdiff_t first, int size, detail::FirstError& error, ContactEnergy& sum,
                              PairEvents& events) {
  // The loop reads the particle arrays through plain pointers: its writes (histories, loads)
  // could otherwise alias the vectors' own pointers, which the compiler then reloads per use.
  const PairIndex* pair = neighbors_.pairs().data() + first;
  const Vec3 *vel = p_.velocity.data(), *spin = p_.angular_velocity.data();
  const double *radius = p_.radius_nm.data(), *mass = p_.mass_fg.data();
  const LaneBodies lane_bodies{packed_motion()};  // (pack_particles: current)
  PairState& state = pair_state_;
  std::uint8_t* flags = state.flags.data() + first;
  PairLoad* loads = pair_loads_.data() + first;
  PairForce* chain = pair_forces_.data() + first;
  const ContactModel& model = *pair_model_;
  const table::PairInterpolator* table = table_lanes_ ? model.normal_law().table() : nullptr;
  const LaneLaws* lanes = model.lane_laws() ? &*model.lane_laws() : nullptr;
  const std::size_t q0 = static_cast<std::size_t>(first);
  struct Event {
    BondEvent event;
    bool sign_switch;
    SlipSwitch slip_switch;
    double normal_force_nN, sliding_force_nN;
  };
  // the block's slots and lanes: per thread, kept from block to block (≈ 100 kB: not on the
  // stack, and the uniform lanes are set once)
  thread_local struct Slots {
    PairBlock b;
    PairGeometry geometry;
    SlotLanes slot;
    NormalLanes normal;
    int lane_slot[PairBlock::capacity], complete_slot[PairBlock::capacity];
    int lane_of[PairBlock::capacity];  // a lane slot's lane (set for the block's lane slots only)
    ContactEnergy energy[PairBlock::capacity];
    Event event[PairBlock::capacity];
  } slots;
  PairBlock& b = slots.b;
  const PairGeometry& geo = slots.geometry;
  SlotLanes& sl = slots.slot;
  NormalLanes& nl = slots.normal;
  ContactEnergy* energy = slots.energy;
  Event* event = slots.event;
  auto known_radius = [&](int s) {  // R* where the law has met the pair (0 before)
    const std::size_t q = q0 + static_cast<std::size_t>(s);
    return table ? table_columns_(TableColumns::radius, q)
                 : (jkr_lanes_ ? jkr_columns_(JkrColumns::radius, q) : pair_law_cache_[q].radius_nm);
  };
  auto geometry = [&](int s) {  // a slot's normal part (contact_normal_geometry), from the geometry lanes
    ContactGeometry g;
    g.normal = Vec3(geo.nx[s], geo.ny[s], geo.nz[s]);
    g.approach_nm = geo.approach[s];
    const double known = known_radius(s);
    g.radius_nm = known != 0.0 ? known : contact_theory::effective_radius_nm(radius[pair[s].i], radius[pair[s].j]);
    return g;
  };
  // (a) geometry, live slots, the normal law
  // the block's columns that the passes after the geometry first read — the live lanes' stored
  // energies, the law's columns — fetched into the cache as the geometry lanes go (one line per
  // column per group of eight slots, AVX-512): 64 000 particles 0.87 of the time without, 4000
  // the same within the noise (bench/RESULTS.md 2026-12-25, evening); the springs as well were
  // slower (the L1 overflows), the normal records as well no faster (they follow below)
  static_assert(3 + TableColumns::lane_fields.size() <= BlockPrefetch::max_columns &&
                    3 + JkrColumns::fields <= BlockPrefetch::max_columns,
                "the prefetch list holds the stored energies and the law's columns");
  thread_local BlockPrefetch prefetch;
  prefetch.n = 0;
  auto fetch = [&](const double* column) { prefetch.column[prefetch.n++] = column; };
  for (PairState::Field f : {PairState::stored_sliding, PairState::stored_rolling, PairState::stored_twisting})
    fetch(state.block(f, q0));
  if (table)
    for (TableColumns::Field f : TableColumns::lane_fields) fetch(table_columns_.block(f, q0));
  else if (jkr_lanes_)
    for (int f = 0; f < JkrColumns::fields; ++f) fetch(jkr_columns_.block(static_cast<JkrColumns::Field>(f), q0));
  run_geometry_lanes(pair, size, packed_bodies_.data(), box_.length_x_nm, box_.length_y_nm, neighbors_.range_nm(),
                     slots.geometry, &prefetch);
  run_live_lanes(state, q0, size, geo, sl);
  // the booking pass's normal records, fetched while the normal law's lanes compute (64 000
  // particles 0.94 of the time without; the springs fetched here as well, no gain)
  prefetch.n = 0;
  for (PairState::Field f : {PairState::previous_approach, PairState::previous_force, PairState::previous_energy})
    fetch(state.block(f, q0));
  prefetch_columns(prefetch, size);
  auto through_law = [&](int s) {  // the law itself (the tabulated and JKR laws on a cache from their columns or R*)
    try {
      const std::size_t q = q0 + static_cast<std::size_t>(s);
      const ContactGeometry g = geometry(s);
      bool bonded = sl.was_bonded[s] != 0.0;
      NormalResponse n;
      if (table) {
        LawCache k = table_columns_.cache(q, *table, g.radius_nm);
        n = model.normal_law().evaluate(k, g.approach_nm, bonded);
        table_columns_.store(q, k);
      } else if (jkr_lanes_) {  // (the pair's first meeting, or a case the lanes leave: rare)
        LawCache k = model.law_cache(g.radius_nm);  // (R* alone: the same as the cache of its first meeting)
        if (!jkr_columns_.filled(q)) jkr_columns_.store(q, k);
        n = model.normal_law().evaluate(k, g.approach_nm, bonded);
      } else {
        LawCache& k = pair_law_cache_[q];
        if (k.radius_nm == 0.0) k = model.law_cache(g.radius_nm);  // (ContactModel::normal_response)
        n = model.normal_law().evaluate(k, g.approach_nm, bonded);
      }
      nl.set(s, n, bonded);
    } catch (...) {
      error.capture(first + s);
      sl.live[s] = 0.0;  // (its loads cleared below; the step rethrows)
    }
  };
  auto left_by_lanes = [&] { return count_left_by_lanes(sl, nl, size); };
  if (table) {
    // the lanes; a pair whose δ left its piece (52 % of the JKR table's contacts per step, 0.1 %
    // of the FE table's) gets its new piece — the one the law would build, on the branch the
    // law's hysteresis step gives — and the lanes run again, which answer it now; the other
    // slots they leave (beyond the compression, columns not yet filled) go through the law
    run_table_lanes(table_columns_, q0, size, sl.was_bonded, geo.approach, nl);
    int* rebuilt = slots.lane_slot;  // (both lists free until the kinds are known)
    int* by_law = slots.complete_slot;
    int n_rebuilt = 0, n_by_law = 0;
    for (int s = 0, n_left = left_by_lanes(); n_left > 0 && s < size; ++s) {
      if (sl.live[s] == 0.0 || nl.fixup[s] == 0.0) continue;
      --n_left;
      const std::size_t q = q0 + static_cast<std::size_t>(s);
      const double delta = geo.approach[s];
      if (!table_columns_.filled(q) || !(delta <= table_columns_(TableColumns::max_approach, q))) {
        by_law[n_by_law++] = s;
        continue;
      }
      try {  // (δ ≤ the compression: nothing here throws; if it did, the step would, as below)
        const table::PairInterpolator::RadiusContext c = table_columns_.context(q);
        table::LookupHint hint = table_columns_.hint(q);
        const bool bonded = kernels::table_bond_step(sl.was_bonded[s] != 0.0, delta, c.pull_off_approach_nm,
                                                     c.jump_in_approach_nm).bonded;
        (void)table->prepare_piece(c, delta, bonded ? table::Branch::retraction : table::Branch::loading, hint);
        table_columns_.store_hint(q, hint);
        rebuilt[n_rebuilt++] = s;
      } catch (...) {
        error.capture(first + s);
        sl.live[s] = 0.0;
      }
    }
    if (n_rebuilt > 0) {
      run_table_lanes(table_columns_, q0, size, sl.was_bonded, geo.approach, nl);
      for (int k = 0; k < n_rebuilt; ++k)  // (none expected: the piece now holds δ)
        if (nl.fixup[rebuilt[k]] != 0.0) by_law[n_by_law++] = rebuilt[k];
    }
    for (int k = 0; k < n_by_law; ++k) through_law(by_law[k]);
  } else if (jkr_lanes_) {  // the JKR lanes; what they leave through the law
    run_jkr_lanes(jkr_columns_, q0, size, sl.was_bonded, geo.approach, nl);
    for (int s = 0, n_left = left_by_lanes(); n_left > 0 && s < size; ++s)
      if (sl.live[s] != 0.0 && nl.fixup[s] != 0.0) {
        --n_left;
        through_law(s);
      }
  } else {
    for (int s = 0; s < size; ++s)
      if (sl.live[s] != 0.0) through_law(s);
  }
  run_booking_lanes(lanes != nullptr, state, q0, size, geo, nl, sl);
  // (b) the contacts into lanes (their inputs and springs), the lanes, their springs back
  // (R* of a contact: its law has met it, in its columns or its law cache)
  const double* radius_column = table ? table_columns_.block(TableColumns::radius, q0)
                                     : (jkr_lanes_ ? jkr_columns_.block(JkrColumns::radius, q0) : nullptr);  // (per slot)
  pack_contact_lanes(pair, radius_column, state, q0, size, geo, nl, sl, b, slots.lane_slot);
  const int n_lanes = b.lanes;
  int* lane_of = slots.lane_of;  // (read for the lane slots with events only)
  for (int k = 0; k < n_lanes; ++k) {
    const int s = slots.lane_slot[k];
    lane_of[s] = k;
    if (!radius_column) b.radius[k] = known_radius(s);
    b.rolling_stiffness[k] = lanes->marshall_rolling ? kernels::marshall_rolling_stiffness(
                                                           nl.pull_off_force[s], nl.contact_radius[s], nl.zero_load_radius[s])
                                                     : lanes->rolling_stiffness;
  }
  if (n_lanes > 0) {
    set_uniform_lanes(*lanes, b);
    run_contact_lanes(*lanes, settings_.time_step_ns, lane_bodies, b);
    unpack_contact_springs(b, sl, q0, size, state);
  }
  // (c) per slot (finish_slots): loads, force-chain records, energies and flags of the tail,
  // out-of-range and lane slots, the lane slots with events, and the list of the others (their
  // results are written below). Without those others (the rule) the energies go straight into
  // the block's sum, in list order; with them into `energy` per slot, summed after them.
  static_assert(sizeof(PairLoad) == 9 * sizeof(double), "a pair's load is nine doubles (finish_slots)");
  SlotResults results{reinterpret_cast<double*>(loads), chain, flags, slots.lane_slot /* (free now) */,
                      slots.complete_slot};
  results.stream_loads = loads_past_caches(pair_loads_.size());
  const bool direct_sum = count_complete_slots(sl, size) == 0;
  finish_slots(b, geo, nl, sl, size, direct_sum ? &sum : nullptr, energy, results);
  const int* event_slot = results.event_slot;
  const int n_events = results.n_events, n_complete = results.n_complete;
  for (int c = 0; c < n_complete; ++c) {  // the others one by one: their history from the columns
    const int s = slots.complete_slot[c];
    const std::size_t q = q0 + static_cast<std::size_t>(s);
    event[s] = Event{BondEvent::none, false, SlipSwitch::none, 0.0, 0.0};
    try {
      const std::uint32_t i = pair[s].i, j = pair[s].j;
      ContactGeometry g = geometry(s);
      ContactHistory h = state.get(q);  // (as before the step: only tail and lane slots were written)
      h.bonded = nl.bonded[s] != 0.0;
      const ContactBodies bodies{vel[i],    vel[j],  spin[i], spin[j], radius[i], radius[j],
                                 mass[i],   mass[j], model.spec().full_radius_slip};
      const ContactResult r = model.complete(nl.response(s), g, &bodies, h, settings_.time_step_ns);
      state.set(q, h);
      loads[s] = PairLoad{r.force_on_i_nN, r.torque_on_i_aJ, r.torque_on_j_aJ};
      chain[s] = PairForce{r.normal_force_nN, r.sliding_force_nN, r.in_contact};
      energy[s] = ContactEnergy{};
      energy[s] += r;
      event[s] = Event{r.event, r.sign_switch, r.slip_switch, r.normal_force_nN, r.sliding_force_nN};
    } catch (...) {
      error.capture(first + s);
      loads[s] = PairLoad{};
    }
  }
  // the energies in list order (a slot without a contribution holds zeros, which leave a sum as
  // it is: sums from +0 never become −0)
  if (!direct_sum)
    for (int s = 0; s < size; ++s) sum += energy[s];
  // the events in list order (book_step puts them in (i, j) order): the lanes' (rebuilt from
  // their lanes) and the others' merged
  auto lane_event = [&](int s) {
    const int k = lane_of[s];
    const bool compressive = b.compressive[k] != 0.0, slipping = b.slipping[k] != 0.0;
    const BondEvent bond = static_cast<BondEvent>(static_cast<int>(nl.event[s]));
    return Event{bond, compressive != (sl.was_compressive[s] != 0.0) && bond == BondEvent::none,
                 slip_switch(sl.was_slipping[s] != 0.0, slipping), b.normal_force[k], b.sliding_force[k]};
  };
  for (int l = 0, c = 0; l < n_events || c < n_complete;) {
    const bool from_lanes = c == n_complete || (l < n_events && event_slot[l] < slots.complete_slot[c]);
    const int s = from_lanes ? event_slot[l++] : slots.complete_slot[c++];
    const Event ev = from_lanes ? lane_event(s) : event[s];
    if (any_event(ev.event, ev.sign_switch, ev.slip_switch))
      append_pair_events(ev.event, ev.sign_switch, ev.slip_switch, ev.normal_force_nN, ev.sliding_force_nN,
                         q0 + static_cast<std::size_t>(s), events);
  }
}

// Particle k's centre above a plane wall's face (below it, for a wall facing down).
[[gnu::always_inline]] inline double Engine::plane_height(const PlaneWall& w, std::ptrdiff_t k) const {
  return w.facing_up ? p_.position_nm[k].z() - w.height_nm : w.height_nm - p_.position_nm[k].z();
}
// Whether particle k is within a plane wall's range.
[[gnu::always_inline]] inline bool Engine::plane_near(const PlaneWall& w, std::ptrdiff_t k) const {
  return plane_height(w, k) - p_.radius_nm[k] < w.range_nm[k];
}
// A plane wall's normal geometry with particle k, if within the wall's range or carrying state.
std::optional<ContactGeometry> Engine::plane_geometry(const PlaneWall& w, std::ptrdiff_t k) const {
  if (!(plane_near(w, k) || w.history[k].has_state())) return std::nullopt;
  const double dz = plane_height(w, k);
  return contact_normal_geometry(Vec3(0.0, 0.0, w.facing_up ? dz : -dz), p_.radius_nm[k], inf);
}
// The bodies of particle k's contact with a plane wall: the wall moves along z, does not spin.
ContactBodies Engine::plane_bodies(const PlaneWall& w, std::ptrdiff_t k) const {
  return {p_.velocity[k], Vec3(0.0, 0.0, w.velocity_z), p_.angular_velocity[k], Vec3::Zero(), p_.radius_nm[k], inf,
          p_.mass_fg[k],  inf};
}

// A plane wall's contact with particle k, if within the wall's range or carrying state.
std::optional<ContactResult> Engine::plane_contact(PlaneWall& w, std::ptrdiff_t k) {
  std::optional<ContactGeometry> g = plane_geometry(w, k);
  if (!g) return std::nullopt;
  return w.model->evaluate(*g, plane_bodies(w, k), w.law_cache[k], w.history[k], settings_.time_step_ns);
}

// plane_contact over a run of particles, the contacts' tangential part as lanes: each particle's
// normal law and tail test as plane_contact's ContactModel::evaluate does them; a contact's
// records before the tangential laws as ContactModel::complete (its events' work), its
// tangential part in lanes with a plane for body j (the same bits as complete(): the kernels
// are the laws' own, PairLanes.SubstrateLanesGiveThePerContactBits); a contact out of reach with springs to release
// through complete() itself. Lane k's contact result and history from its lane, as complete()
// fills them.
void Engine::plane_contact_lanes(PlaneWall& w, const std::ptrdiff_t* particles, int size,
                                 std::optional<ContactResult>* out, detail::FirstError& error) {
  const ContactModel& model = *w.model;
  const LaneLaws& laws = *model.lane_laws();
  thread_local PairBlock b;  // (≈ 60 kB: not on the stack; its uniform lanes are set once per model)
  int slot_of[PairBlock::capacity];
  const double dt = settings_.time_step_ns;
  int lanes = 0;
  for (int s = 0; s < size; ++s) try {
    const std::ptrdiff_t k = particles[s];
    out[s].reset();
    std::optional<ContactGeometry> geometry = plane_geometry(w, k);
    if (!geometry) continue;
    ContactGeometry& g = *geometry;
    ContactHistory& h = w.history[k];
    const NormalResponse n = model.normal_response(g, w.law_cache[k], h);
    if (ContactModel::tail(n, g, h)) {
      out[s] = ContactModel::tail_result(n, g);
      continue;
    }
    if (!n.in_contact) {  // (releases its springs: complete() without kinematics)
      const ContactBodies bodies = plane_bodies(w, k);
      out[s] = model.complete(n, g, &bodies, h, dt);
      continue;
    }
    out[s] = ContactModel::normal_records(n, g.approach_nm, h);  // (complete()'s, before the tangential laws)
    slot_of[lanes] = s;
    b.i[lanes] = static_cast<std::int32_t>(k);
    b.j[lanes] = 0;
    b.nx[lanes] = g.normal.x();
    b.ny[lanes] = g.normal.y();
    b.nz[lanes] = g.normal.z();
    b.approach[lanes] = g.approach_nm;
    b.radius[lanes] = g.radius_nm;
    b.force[lanes] = n.force_nN;
    b.contact_radius[lanes] = n.contact_radius_nm;
    b.pull_off_force[lanes] = n.pull_off_force_nN;
    b.rolling_stiffness[lanes] =
        laws.marshall_rolling
            ? kernels::marshall_rolling_stiffness(n.pull_off_force_nN, n.contact_radius_nm, n.zero_load_contact_radius_nm)
            : laws.rolling_stiffness;
    b.was_compressive[lanes] = h.compressive ? 1.0 : 0.0;
    b.was_slipping[lanes] = h.slipping ? 1.0 : 0.0;
    b.sliding_x[lanes] = h.sliding_force.x();
    b.sliding_y[lanes] = h.sliding_force.y();
    b.sliding_z[lanes] = h.sliding_force.z();
    b.stored_sliding[lanes] = h.stored_sliding;
    b.rolling_x[lanes] = h.rolling_displacement.x();
    b.rolling_y[lanes] = h.rolling_displacement.y();
    b.rolling_z[lanes] = h.rolling_displacement.z();
    b.stored_rolling[lanes] = h.stored_rolling;
    b.twist[lanes] = h.twist_angle;
    b.stored_twisting[lanes] = h.stored_twisting;
    ++lanes;
  } catch (...) {
    error.capture(particles[s]);
    out[s].reset();
  }
  if (lanes == 0) return;
  b.lanes = lanes;
  set_uniform_lanes(laws, b);
  LaneBodies bodies{packed_motion()};  // (pack_particles: current)
  bodies.plane = true;
  bodies.plane_velocity_z = w.velocity_z;
  run_contact_lanes(laws, dt, bodies, b);
  for (int l = 0; l < lanes; ++l) {
    const int s = slot_of[l];
    ContactHistory& h = w.history[particles[s]];
    ContactResult& r = *out[s];
    r.normal_force_nN = b.normal_force[l];
    r.sliding_force_nN = b.sliding_force[l];
    r.force_on_i_nN = Vec3(b.fx[l], b.fy[l], b.fz[l]);
    r.torque_on_i_aJ = Vec3(b.tix[l], b.tiy[l], b.tiz[l]);
    r.torque_on_j_aJ = Vec3(b.tjx[l], b.tjy[l], b.tjz[l]);
    r.stored_sliding = h.stored_sliding = b.stored_sliding[l];
    r.stored_rolling = h.stored_rolling = b.stored_rolling[l];
    r.stored_twisting = h.stored_twisting = b.stored_twisting[l];
    r.dissipated_sliding = b.dissipated_sliding[l];
    r.dissipated_rolling = b.dissipated_rolling[l];
    r.dissipated_twisting = b.dissipated_twisting[l];
    r.dissipated_damping = b.dissipated_damping[l];
    h.sliding_force = Vec3(b.sliding_x[l], b.sliding_y[l], b.sliding_z[l]);
    h.rolling_displacement = Vec3(b.rolling_x[l], b.rolling_y[l], b.rolling_z[l]);
    h.twist_angle = b.twist[l];
    ContactModel::record_switches(b.compressive[l] != 0.0, b.slipping[l] != 0.0, h, r);
  }
}

// Whether particle k is not far beyond the indenter's reach R + R_tip + range (by a relative 1e-6
// in |d|²): evaluate_walls lists only such particles, and those carrying state, for the indenter.
// Far beyond it, the gap indenter_contact computes is beyond the range too, whatever its
// roundings (each ≤ 2⁻⁵³ |d|): the root, whose latency was most of that function's time, is not
// needed to say so. Most particles are far by
// their height alone: the rounded |d|² is a sum of non-negative rounded squares, so it is at
// least the rounded dz² (z is not periodic: the separation's dz is this difference), and the
// periodic x and y images are not needed for them.
[[gnu::always_inline]] inline bool Engine::indenter_near(std::ptrdiff_t k) const {
  const double reach = p_.radius_nm[k] + indenter_->radius_nm + indenter_->range_nm[k];
  const double far_squared = reach * reach * (1.0 + 1e-6);
  const double dz = p_.position_nm[k].z() - indenter_->center_nm.z();
  if (reach > 0.0 && dz * dz > far_squared) return false;
  return !(reach > 0.0 && box_.separation(p_.position_nm[k], indenter_->center_nm).squaredNorm() > far_squared);
}
// The indenter's contact with particle k, if within its range or carrying state.
std::optional<ContactResult> Engine::indenter_contact(std::ptrdiff_t k) {
  const double R = p_.radius_nm[k];
  const Vec3 d = box_.separation(p_.position_nm[k], indenter_->center_nm);
  ContactHistory& h = indenter_->history[k];
  const double gap = d.norm() - R - indenter_->radius_nm;
  if (!(gap < indenter_->range_nm[k] || h.has_state())) return std::nullopt;
  ContactGeometry g = contact_normal_geometry(d, R, indenter_->radius_nm);
  const Vec3 no_spin = Vec3::Zero();
  const ContactBodies bodies{p_.velocity[k], indenter_->velocity, p_.angular_velocity[k], no_spin,
                             R,              indenter_->radius_nm, p_.mass_fg[k],        inf};
  return indenter_->model->evaluate(g, bodies, indenter_->law_cache[k], h, settings_.time_step_ns);
}

// The histories of wall w (0 substrate, 1 top wall, 2 indenter), or null if it is absent.
const std::vector<ContactHistory>* Engine::wall_histories(int w) const {
  if (w == 0) return substrate_ ? &substrate_->history : nullptr;
  if (w == 1) return top_wall_ ? &top_wall_->history : nullptr;
  return indenter_ ? &indenter_->history : nullptr;
}
void Engine::refresh_wall_carrying() {
  for (int w = 0; w < 3; ++w) {
    wall_carrying_[w].clear();
    if (const std::vector<ContactHistory>* history = wall_histories(w))
      for (const ContactHistory& h : *history) wall_carrying_[w].push_back(h.has_state() ? 1 : 0);
  }
  walls_carrying_stale_ = false;
}

// 2. Walls, into one slot per particle (the present walls' sum), in blocks of particles that
//    sum their energies, reactions and events in particle order (deterministic, as for the pairs).
//    A block first lists, per wall, the particles that pass its candidate test (within its range
//    or carrying state with it: about a tenth of the default packing against the substrate); the
//    others have no contact with that wall this step and only their slot is cleared. (Taking
//    every particle through the walls' full path was most of this phase's time.)
void Engine::evaluate_walls() {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p_.size());
  detail::FirstError wall_error;
  const std::ptrdiff_t block = static_cast<std::ptrdiff_t>(sum_block);
  const std::ptrdiff_t n_particle_blocks = (n + block - 1) / block;
  scratch_.wall_energy.resize(static_cast<std::size_t>(n_particle_blocks));  // (each set by its block's thread)
  scratch_.wall_force.resize(static_cast<std::size_t>(n_particle_blocks));
  scratch_.wall_events.resize(static_cast<std::size_t>(n_particle_blocks));
  const bool any_wall = substrate_ || top_wall_ || indenter_;
  const bool substrate_lanes = substrate_ && settings_.lane_kernel && substrate_->model->lane_laws().has_value();
  enum : int { w_substrate = 0, w_top = 1, w_tip = 2 };  // (the walls' order in a particle's sum)
  if (walls_carrying_stale_) refresh_wall_carrying();
  std::array<std::vector<std::uint8_t>, 3>& carrying = wall_carrying_;
#pragma omp parallel for schedule(static) if (n > heavy_parallel_min && any_wall)
  for (std::ptrdiff_t b = 0; b < n_particle_blocks; ++b) {
    ContactEnergy energy{};
    WallReactions reaction{};
    auto& events = scratch_.wall_events[static_cast<std::size_t>(b)];
    events.clear();
    const std::ptrdiff_t begin = b * block, end = std::min(n, (b + 1) * block);
    for (std::ptrdiff_t k = begin; k < end; ++k) wall_loads_[k] = WallLoad{};
    // each wall's candidates, in particle order: near it, or carrying state with it (the
    // histories' has_state, from the record, without reading them)
    std::ptrdiff_t listed[3][sum_block];
    int n_listed[3] = {0, 0, 0};
    auto list = [&](int w, auto&& near) {
      for (std::ptrdiff_t k = begin; k < end; ++k) {
        listed[w][n_listed[w]] = k;
        n_listed[w] += near(k) || carrying[w][k] ? 1 : 0;
      }
    };
    if (substrate_) list(w_substrate, [&](std::ptrdiff_t k) { return plane_near(*substrate_, k); });
    if (top_wall_) list(w_top, [&](std::ptrdiff_t k) { return plane_near(*top_wall_, k); });
    if (indenter_) list(w_tip, [&](std::ptrdiff_t k) { return indenter_near(k); });
    int next[3] = {0, 0, 0};  // each list's first particle not yet taken
    auto head = [&](int w) { return next[w] < n_listed[w] ? listed[w][next[w]] : end; };
    auto carried = [&](int w, std::ptrdiff_t k) {  // (after the wall evaluated k)
      carrying[w][k] = (*wall_histories(w))[static_cast<std::size_t>(k)].has_state() ? 1 : 0;
    };
    // the substrate's contacts as lanes, a run of its candidates at a time (plane_contact_lanes)
    // (per thread, kept between blocks: ≈ 25 kB that a local array would clear every block;
    // plane_contact_lanes sets each entry it hands out)
    thread_local std::optional<ContactResult> substrate_result[PairBlock::capacity];
    int run_first = 0, run_end = 0;
    for (std::ptrdiff_t k; (k = std::min({head(w_substrate), head(w_top), head(w_tip)})) < end;) try {
      WallLoad& load = wall_loads_[k];  // the walls' sum, in the order substrate, top wall, indenter
      auto account = [&](int w, const ContactResult& r) {
        load.force_on_i_nN += r.force_on_i_nN;
        load.torque_on_i_aJ += r.torque_on_i_aJ;
        energy += r;
        if (w == w_tip) reaction.indenter -= r.force_on_i_nN;
        else (w == w_substrate ? reaction.substrate : reaction.top) -= r.force_on_i_nN.z();
        if (r.has_event()) append_events(r, p_.id[k], -1 - w, events);
      };
      if (head(w_substrate) == k) {
        const int c = next[w_substrate]++;
        if (substrate_lanes) {
          if (c == run_end) {
            run_first = c;
            run_end = std::min(n_listed[w_substrate], c + PairBlock::capacity);
            plane_contact_lanes(*substrate_, listed[w_substrate] + c, run_end - c, substrate_result, wall_error);
          }
          if (const auto& r = substrate_result[c - run_first]) account(w_substrate, *r);
        } else if (const auto r = plane_contact(*substrate_, k)) {
          account(w_substrate, *r);
        }
        carried(w_substrate, k);
      }
      if (head(w_top) == k) {
        ++next[w_top];
        if (const auto r = plane_contact(*top_wall_, k)) account(w_top, *r);
        carried(w_top, k);
      }
      if (head(w_tip) == k) {
        ++next[w_tip];
        if (const auto r = indenter_contact(k)) account(w_tip, *r);
        carried(w_tip, k);
      }
    } catch (...) {
      wall_error.capture(k);
      for (int w : {w_substrate, w_top, w_tip})  // (the particle's remaining walls are skipped, as its sum is)
        if (head(w) == k) ++next[w];
      for (int w : {w_substrate, w_top, w_tip})  // (a history the throwing law may have changed)
        if (!carrying[w].empty()) carried(w, k);
    }
    scratch_.wall_energy[static_cast<std::size_t>(b)] = energy;
    scratch_.wall_force[static_cast<std::size_t>(b)] = reaction;
  }
  wall_error.rethrow();
}

// 3. Each particle sums its pairs in (i, j) order (NeighborList::key_order: deterministic,
//    whatever the list's order), plus walls, body force and global damping; and is checked for
//    finite results. In chunks handed out as the pair blocks are (for_each_block): on the 2-vCPU
//    VM one core took 2–3× as long as the other over its static half (bench/RESULTS.md
//    2026-12-18b).
void Engine::sum_particle_loads() {
  const double dt = settings_.time_step_ns;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p_.size());
  const double gamma = settings_.viscous_damping_per_ns, alpha = settings_.cundall_damping;
  particle_damping_.resize(p_.size());
  std::atomic<bool> non_finite{false};  // set only on failure: no traffic between the threads
  const std::ptrdiff_t particle_chunk = 128, n_chunks = (n + particle_chunk - 1) / particle_chunk;
  for_each_block(n_chunks, n > heavy_parallel_min, [&](std::ptrdiff_t chunk) {
    for (std::ptrdiff_t k = chunk * particle_chunk, end = std::min(n, (chunk + 1) * particle_chunk); k < end; ++k) {
      Vec3 f = Vec3::Zero(), t = Vec3::Zero();
      const std::uint32_t* split = neighbors_.incident_split(k);
      for (const std::uint32_t* q = neighbors_.incident_begin(k); q != split; ++q) {  // k is j
        f -= pair_loads_[*q].force_on_i_nN;
        t += pair_loads_[*q].torque_on_j_aJ;
      }
      for (const std::uint32_t* q = split; q != neighbors_.incident_end(k); ++q) {  // k is i
        f += pair_loads_[*q].force_on_i_nN;
        t += pair_loads_[*q].torque_on_i_aJ;
      }
      f += wall_loads_[k].force_on_i_nN;
      t += wall_loads_[k].torque_on_i_aJ;
      f += p_.mass_fg[k] * settings_.body_acceleration;
      const Vec3& v = p_.velocity[k];
      const Vec3& w = p_.angular_velocity[k];
      double diss = 0.0;
      if (gamma > 0.0) {
        f -= gamma * p_.mass_fg[k] * v;
        t -= gamma * p_.inertia[k] * w;
        diss += gamma * (p_.mass_fg[k] * v.squaredNorm() + p_.inertia[k] * w.squaredNorm()) * dt;
      }
      if (alpha > 0.0) {
        for (int c = 0; c < 3; ++c) {
          const double fd = -alpha * std::fabs(f[c]) * (v[c] > 0.0 ? 1.0 : (v[c] < 0.0 ? -1.0 : 0.0));
          const double td = -alpha * std::fabs(t[c]) * (w[c] > 0.0 ? 1.0 : (w[c] < 0.0 ? -1.0 : 0.0));
          diss -= (fd * v[c] + td * w[c]) * dt;
          f[c] += fd;
          t[c] += td;
        }
      }
      particle_damping_[k] = diss;
      p_.force_nN[k] = f;
      p_.torque_aJ[k] = t;
      if (!f.allFinite() || !t.allFinite()) non_finite.store(true, std::memory_order_relaxed);
    }
  });
  // the first non-finite particle in index order, whichever thread saw one
  if (non_finite.load(std::memory_order_relaxed))
    for (std::ptrdiff_t k = 0; k < n; ++k)
      if (!p_.force_nN[k].allFinite() || !p_.torque_aJ[k].allFinite()) {
        std::ostringstream m;
        m << "non-finite force on particle id " << p_.id[k] << " at step " << step_ << " (t = " << time_ns_
          << " ns): the time step is probably too large or particles overlap far beyond the contact table";
        throw Error(m.str());
      }
}

// 4. Energies, events and wall reactions, serially in a fixed order: the stored energies are
//    those of this evaluation; events pairs in (i, j) order, then walls in particle order.
void Engine::book_step() {
  energy_.normal_stored = energy_.sliding_stored = energy_.rolling_stored = energy_.twisting_stored = 0.0;
  ContactEnergy pair_energy{}, wall_energy{};
  for (const ContactEnergy& e : scratch_.pair_energy) pair_energy += e;
  add_energy(energy_, pair_energy);
  for (const ContactEnergy& e : scratch_.wall_energy) wall_energy += e;
  add_energy(energy_, wall_energy);
  // the pairs' events in (i, j) order: as the blocks give them if the list is in that order, else
  // sorted by key (stable: a pair's own records keep their order); then the walls'
  const auto& pairs = neighbors_.pairs();
  const bool sort_by_key = !neighbors_.in_key_order();
  std::vector<std::pair<PairIndex, BondEventRecord>>& keyed = scratch_.keyed_events;
  keyed.clear();
  for (const PairEvents& list : scratch_.pair_events)
    if (sort_by_key)
      for (std::size_t e = 0; e < list.records.size(); ++e) keyed.emplace_back(pairs[list.pair[e]], list.records[e]);
    else events_.insert(events_.end(), list.records.begin(), list.records.end());
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& k : keyed) events_.push_back(k.second);
  for (const auto& list : scratch_.wall_events) events_.insert(events_.end(), list.begin(), list.end());
  WallReactions wf{};
  for (const WallReactions& r : scratch_.wall_force) wf += r;
  if (substrate_) substrate_->force_on_wall_z_nN = wf.substrate;
  if (top_wall_) top_wall_->force_on_wall_z_nN = wf.top;
  if (indenter_) indenter_->force_on_indenter_nN = wf.indenter;
  energy_.global_damping_dissipated += block_sum<double>(p_.size(), [&](std::size_t k) { return particle_damping_[k]; });
}

void Engine::update_kinetic() {
  struct Kinetic {
    double t = 0.0, r = 0.0;
    Kinetic& operator+=(const Kinetic& o) { t += o.t; r += o.r; return *this; }
  };
  const Kinetic k = block_sum<Kinetic>(p_.size(), [&](std::size_t i) {
    return Kinetic{0.5 * p_.mass_fg[i] * p_.velocity[i].squaredNorm(), 0.5 * p_.inertia[i] * p_.angular_velocity[i].squaredNorm()};
  });
  energy_.kinetic_translational = k.t;
  energy_.kinetic_rotational = k.r;
}

void Engine::step() {
  const double dt = settings_.time_step_ns;
  packed_current_ = false;  // (the particles change between steps: the drift packs them anew)
  if (!forces_valid_) {
    if (step_ == 0) {
      const double tc = contact_time_scale_ns();
      if (dt > 0.1 * tc) {
        std::ostringstream m;
        m << "time step " << dt * 1e3 << " ps exceeds a tenth of the shortest contact time scale " << tc * 1e3
          << " ps (pi sqrt(m*/k) for the lightest particle): reduce time_step";
        throw Error(m.str());
      }
    }
    compute_forces();
    update_kinetic();
    if (step_ == 0) energy_.initial_content = energy_.kinetic() + energy_.stored();
    forces_valid_ = true;
  }
  const std::size_t n = p_.size();
  auto t = Clock::now();
  // half kick + drift
  half_kick();
  hold_driven();
  if (settings_.body_acceleration != Vec3::Zero())  // work of the body force over the drift
    energy_.body_force_work += block_sum<double>(n, [&](std::size_t k) {
      return p_.mass_fg[k] * settings_.body_acceleration.dot(dt * p_.velocity[k]);
    });
  // the drift; with the lanes, the particles packed for the lanes as they move, positions and
  // motion (one parallel region less per step than a pass of its own)
  const bool pack = settings_.lane_kernel;
  packed_bodies_.resize(pack ? 4 * n : 0);
  double* bodies = packed_bodies_.data();
  double* motion = pack ? packed_motion(n) : nullptr;
  const double* xyz = reinterpret_cast<const double*>(p_.position_nm.data());
  const double* v = reinterpret_cast<const double*>(p_.velocity.data());
  const double* w = reinterpret_cast<const double*>(p_.angular_velocity.data());
  // (in chunks, each packed as a run while it is in the L1: packed particle by particle, the two
  // calls cost ≈ 95 instructions per particle)
  const std::ptrdiff_t n_all = static_cast<std::ptrdiff_t>(n), chunk = 256;
#pragma omp parallel for schedule(static) if (n_all > light_parallel_min)
  for (std::ptrdiff_t c = 0; c < (n_all + chunk - 1) / chunk; ++c) {
    const std::ptrdiff_t begin = c * chunk, end = std::min(n_all, begin + chunk);
    for (std::ptrdiff_t k = begin; k < end; ++k) {
      p_.position_nm[k] += dt * p_.velocity[k];
      box_.wrap(p_.position_nm[k], p_.image[k]);
    }
    if (pack) {
      const std::size_t first = static_cast<std::size_t>(begin), last = static_cast<std::size_t>(end);
      pack_bodies(xyz, p_.radius_nm.data(), first, last, bodies);
      pack_motion(v, w, p_.radius_nm.data(), p_.mass_fg.data(), first, last, motion);
    }
  }
  packed_current_ = pack;
  Vec3 f_ind_old = Vec3::Zero();
  double f_top_old = 0.0;
  double driver_power_old = 0.0;  // Σ F·v of the driven particles at the start of the step
  for (const DrivenParticle& d : driven_) driver_power_old += p_.force_nN[d.index].dot(d.velocity);
  if (indenter_) {
    f_ind_old = indenter_->force_on_indenter_nN;
    indenter_->center_nm += dt * indenter_->velocity;
  }
  if (top_wall_) {
    f_top_old = top_wall_->force_on_wall_z_nN;
    top_wall_->height_nm += dt * top_wall_->velocity_z;
  }
  time_ns_ += dt;
  ++step_;
  lap(t, timings_.integrate_s);
  if (neighbors_.needs_rebuild(p_, box_)) rebuild_neighbors();
  lap(t, timings_.neighbor_s);
  compute_forces();
  t = Clock::now();
  if (indenter_)  // work done by the indenter on the particles, trapezoidal in time
    energy_.indenter_work -= 0.5 * (f_ind_old + indenter_->force_on_indenter_nN).dot(dt * indenter_->velocity);
  if (top_wall_) energy_.wall_work -= 0.5 * (f_top_old + top_wall_->force_on_wall_z_nN) * dt * top_wall_->velocity_z;
  if (!driven_.empty()) {  // the drivers' work against the forces on their particles, trapezoidal in time
    double driver_power = 0.0;
    for (const DrivenParticle& d : driven_) driver_power += p_.force_nN[d.index].dot(d.velocity);
    energy_.wall_work -= 0.5 * (driver_power_old + driver_power) * dt;
  }
  half_kick();
  hold_driven();
  update_kinetic();
  lap(t, timings_.integrate_s);
}

// v += ½Δt/m·F, ω += ½Δt/I·T. Per chunk of particles the scales first, as a loop over the
// contiguous mass and inertia arrays (its divisions vectorised; inside the update over the Vec3
// arrays they were one scalar division each), then the update with them (the same products:
// the same bits).
void Engine::half_kick() {
  const std::size_t n = p_.size();
  const double half_dt = 0.5 * settings_.time_step_ns;
  const double *__restrict m = p_.mass_fg.data(), *__restrict inertia = p_.inertia.data();
#pragma omp parallel if (static_cast<std::ptrdiff_t>(n) > light_parallel_min)
  {
    const auto [begin, end] = thread_share(n);
    constexpr std::size_t chunk = 256;
    double s[chunk], r[chunk];
    for (std::size_t k0 = begin; k0 < end; k0 += chunk) {
      const std::size_t size = std::min(chunk, end - k0);
#pragma omp simd
      for (std::size_t c = 0; c < size; ++c) {
        s[c] = half_dt / m[k0 + c];
        r[c] = half_dt / inertia[k0 + c];
      }
      for (std::size_t c = 0; c < size; ++c) {
        p_.velocity[k0 + c] += s[c] * p_.force_nN[k0 + c];
        p_.angular_velocity[k0 + c] += r[c] * p_.torque_aJ[k0 + c];
      }
    }
  }
}

void Engine::run(std::int64_t n_steps) {
  for (std::int64_t s = 0; s < n_steps; ++s) step();
}

}  // namespace madem::dem
