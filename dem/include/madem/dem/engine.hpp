#pragma once
// The DEM engine: particles, periodic box, neighbour list, contact models, walls, velocity
// Verlet for translation and rotation, the energy budget and the bond-event log.
// Results are bitwise independent of the number of OpenMP threads: each pair is evaluated
// once into its own slot, then each particle sums its pairs in a fixed (ascending) order.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "madem/dem/boundary/walls.hpp"
#include "madem/dem/box.hpp"
#include "madem/dem/contact/contact_model.hpp"
#include "madem/dem/contact/jkr_columns.hpp"
#include "madem/dem/contact/pair_state.hpp"
#include "madem/dem/contact/table_columns.hpp"
#include "madem/dem/energy.hpp"
#include "madem/dem/neighbor/neighbor_list.hpp"

namespace madem::dem {
namespace detail {
class FirstError;  // the first exception of a parallel loop (engine.cpp)
}

/// The listed pairs' force-chain records, a cache line aligned (the pair loop writes a block's as whole
/// lines, past the caches for large lists: Engine::loads_past_caches).
using PairForces = std::vector<PairForce, CacheLineAllocator<PairForce>>;

struct EngineSettings {
  double time_step_ns = 1e-3;            // 1 ps
  double skin_nm = 0.5;
  double viscous_damping_per_ns = 0.0;   // global F = −γ m v (relaxation)
  double cundall_damping = 0.0;          // non-viscous F_k = −α |F_k| sgn v_k (Cundall 1987), α ∈ [0, 1)
  Vec3 body_acceleration = Vec3::Zero(); // nm/ns² (compaction body force)
  /// Contacts of the pair model through the lane kernel (contact/pair_lanes.hpp) where it
  /// implements the model's laws; false: every contact one by one (ContactModel::complete).
  /// The same bits either way (tests/dem/test_pair_lanes.cpp); false is for cross-checks.
  bool lane_kernel = true;
  /// The neighbour list holds the pairs that can be in contact before its next build first
  /// (NeighborList::set_near_gap: gap below the law's bond range plus the skin), then the
  /// others: the same forces and state bits either way (each particle sums its pairs in (i, j)
  /// order); the energies' sums run in list order, so they differ in round-off. false: one
  /// sorted list.
  bool contacts_first = true;
};

struct BondEventRecord {
  enum class Kind { formed, broken, sign_switch, stick_to_slip, slip_to_stick };
  std::int64_t step;
  double time_ns;
  Kind kind;
  ParticleId id_i, id_j;  // id_j = −1 substrate, −2 top wall, −3 indenter
  double normal_force_nN, sliding_force_nN;
};

/// Contact history of a pair, keyed by particle ids (for packing files and restarts).
struct PairHistoryRecord {
  ParticleId id_i, id_j;
  ContactHistory history;
};

/// Wall-clock time spent in each part of step() since construction (benchmarks, profiles).
struct EngineTimings {
  double neighbor_s = 0.0;     // rebuild criterion + list builds
  double pair_kernel_s = 0.0;  // contact laws of all listed pairs (includes table lookups)
  double wall_kernel_s = 0.0;  // substrate, lid, indenter contacts
  double force_sum_s = 0.0;    // per-particle sums, body force, global damping
  double bookkeeping_s = 0.0;  // finite checks, energy sums, events
  double integrate_s = 0.0;    // kicks, drift, wrap, boundary motion, kinetic energy
};

/// The complete dynamic state of an engine, for checkpoints (io/checkpoint_io.hpp): an
/// engine built from the same configuration (models, settings, boundaries) continues
/// bit-identically after restore_state().
struct EngineState {
  struct Wall {
    bool present = false;
    double height_nm = 0.0, velocity_z = 0.0, force_z_nN = 0.0;
    std::vector<ContactHistory> history;
  };
  struct Indenter {
    bool present = false;
    double radius_nm = 0.0;
    Vec3 center_nm = Vec3::Zero(), velocity = Vec3::Zero(), force_nN = Vec3::Zero();
    std::vector<ContactHistory> history;
  };
  Particles particles;  // with the forces and torques of the current step
  std::vector<PairIndex> pairs;
  std::vector<ContactHistory> pair_history;  // aligned with pairs
  PairForces pair_forces;                    // aligned with pairs
  std::vector<Vec3> neighbor_positions_at_build;
  std::int64_t neighbor_builds = 0;
  Wall substrate, top_wall;
  Indenter indenter;
  EnergyBudget energy;
  std::vector<BondEventRecord> events;  // not yet taken
  double time_ns = 0.0;
  std::int64_t step = 0;
  bool forces_valid = false;
  double viscous_damping_per_ns = 0.0, cundall_damping = 0.0;
  Vec3 body_acceleration = Vec3::Zero();
};

class Engine {
 public:
  Engine(Particles particles, Box box, std::shared_ptr<const ContactModel> pair_model, EngineSettings settings);

  void set_substrate(double height_nm, std::shared_ptr<const ContactModel> model);
  /// Compaction lid facing down at `height_nm`, moving at `velocity_z` (< 0: down).
  void set_top_wall(double height_nm, double velocity_z, std::shared_ptr<const ContactModel> model);
  void set_top_wall_velocity(double velocity_z);
  void remove_top_wall();
  void set_indenter(const Vec3& center_nm, double radius_nm, const Vec3& velocity,
                    std::shared_ptr<const ContactModel> model);
  void set_indenter_velocity(const Vec3& v);
  /// Changes the body force from now on (the current forces are corrected in place).
  void set_body_acceleration(const Vec3& g);
  /// Changes global damping from the next force evaluation on.
  void set_global_damping(double viscous_per_ns, double cundall);
  void remove_indenter();
  /// Drives particle `index` at `velocity` from now on, with zero spin: a kinematic body (as
  /// LAMMPS `fix move linear`), not accelerated by its forces; particles().force_nN[index] is
  /// the reaction its driver supplies. The driver's work, −∫ F·v dt (trapezoidal), is booked as
  /// wall work. Call again to change the velocity. Driven particles are not part of state():
  /// a protocol that uses them does not checkpoint (the `contact` protocol).
  void set_driven_velocity(std::size_t index, const Vec3& velocity);

  /// Advances n steps of velocity Verlet.
  void run(std::int64_t n_steps);
  void step();

  const Particles& particles() const { return p_; }
  /// Direct access for setting initial states (velocities); call before run().
  Particles& particles_for_setup() { return p_; }
  const Box& box() const { return box_; }
  const EnergyBudget& energy() const { return energy_; }
  const std::vector<BondEventRecord>& events() const { return events_; }
  /// Hands over the events logged since the last call (protocols record them as they occur).
  std::vector<BondEventRecord> take_events() { return std::exchange(events_, {}); }
  const NeighborList& neighbors() const { return neighbors_; }
  const PairForces& pair_forces() const { return pair_forces_; }
  /// Contact histories aligned with neighbors().pairs() (bond and slip states for output).
  std::vector<ContactHistory> pair_histories() const { return pair_state_.histories(); }
  /// The pair state itself, aligned with neighbors().pairs() (its flags and columns: for tests
  /// of what the lanes keep there beyond the histories, PairState::springs_clear).
  const PairState& pair_state() const { return pair_state_; }
  const std::optional<SphericalIndenter>& indenter() const { return indenter_; }
  const std::optional<PlaneWall>& substrate() const { return substrate_; }
  const std::optional<PlaneWall>& top_wall() const { return top_wall_; }
  double time_ns() const { return time_ns_; }
  std::int64_t step_count() const { return step_; }
  const EngineSettings& settings() const { return settings_; }
  const EngineTimings& timings() const { return timings_; }

  /// Histories of listed pairs that carry state (bonded or loaded springs).
  std::vector<PairHistoryRecord> pair_history_records() const;
  /// Restores pair histories by ids (pairs must be within neighbour range).
  void restore_pair_histories(const std::vector<PairHistoryRecord>& records);
  /// Sets the substrate's histories (one per particle; before the first step).
  void restore_substrate_histories(std::vector<ContactHistory> histories);
  /// Number of pairs in contact and mean coordination (pair contacts per particle).
  std::size_t contact_count() const;

  /// Everything needed to continue this run elsewhere (checkpoint).
  EngineState state() const;
  /// Continues from `s`. The engine must have been built like the one that saved it: same
  /// particles (ids, radii), the same boundaries set with their models; throws otherwise.
  void restore_state(EngineState s);

  /// Shortest contact time scale: π √(m*/k) with the normal stiffness k at δ = 5 % of R*
  /// for the lightest particle (pair with an equal particle, substrate, indenter). The first
  /// step refuses a time step above a tenth of it.
  double contact_time_scale_ns() const;

 private:
  // one force evaluation (compute_forces) and its four phases, in order
  void compute_forces();
  void evaluate_pairs();      // every listed pair into its own slot, energies and events per block
  struct PairEvents {  // a block's events, and each one's pair (its index into the list)
    std::vector<BondEventRecord> records;
    std::vector<std::uint32_t> pair;
    void clear() { records.clear(), pair.clear(); }
  };
  void pair_block_lanes(std::ptrdiff_t first, int size, detail::FirstError& error, ContactEnergy& sum,
                        PairEvents& events);
  void pair_block_one_by_one(std::ptrdiff_t first, int size, detail::FirstError& error, ContactEnergy& sum,
                             PairEvents& events);
  void append_pair_events(const ContactResult& r, std::size_t q, PairEvents& out) const;
  void append_pair_events(BondEvent event, bool sign_switch, SlipSwitch slip_switch, double normal_force_nN,
                          double sliding_force_nN, std::size_t q, PairEvents& out) const;
  void evaluate_walls();      // substrate, lid, indenter per particle, reactions per block
  void sum_particle_loads();  // per particle: its pairs in (i, j) order, walls, body force, damping
  void book_step();           // energies, events and wall reactions, serially in a fixed order
  double plane_height(const PlaneWall& w, std::ptrdiff_t k) const;  // particle k's centre above the wall's face
  bool plane_near(const PlaneWall& w, std::ptrdiff_t k) const;       // within the wall's range
  std::optional<ContactGeometry> plane_geometry(const PlaneWall& w, std::ptrdiff_t k) const;
  ContactBodies plane_bodies(const PlaneWall& w, std::ptrdiff_t k) const;
  std::optional<ContactResult> plane_contact(PlaneWall& w, std::ptrdiff_t k);
  /// plane_contact for particles[0, size) (size ≤ PairBlock::capacity) into out[0, size), the
  /// contacts' tangential part as lanes (run_contact_lanes with a plane body): the same results.
  void plane_contact_lanes(PlaneWall& w, const std::ptrdiff_t* particles, int size, std::optional<ContactResult>* out,
                           detail::FirstError& error);
  bool indenter_near(std::ptrdiff_t k) const;  // not far beyond the indenter's reach
  std::optional<ContactResult> indenter_contact(std::ptrdiff_t k);
  void rebuild_neighbors();
  void update_kinetic();
  void append_events(const ContactResult& r, ParticleId a, ParticleId b, std::vector<BondEventRecord>& out) const;
  void append_events(BondEvent event, bool sign_switch, SlipSwitch slip_switch, double normal_force_nN,
                     double sliding_force_nN, ParticleId a, ParticleId b, std::vector<BondEventRecord>& out) const;
  void require_not_started(const char* what) const;

  Particles p_;
  Box box_;
  std::shared_ptr<const ContactModel> pair_model_;
  EngineSettings settings_;
  NeighborList neighbors_;
  PairState pair_state_;  // the pairs' histories, aligned with neighbors_.pairs()
  // aligned with pairs: R*-constants and lookup hints, filled on first use — as columns for the
  // tabulated and the JKR law run as lanes (table_lanes_, jkr_lanes_), else a law cache per pair
  // (law_cache_per_pair())
  bool table_lanes_ = false;
  TableColumns table_columns_;
  bool jkr_lanes_ = false;
  JkrColumns jkr_columns_;
  std::vector<LawCache> pair_law_cache_;
  bool law_cache_per_pair() const { return !table_lanes_ && !jkr_lanes_; }
  struct RebuildSpare {  // the previous list's state during a rebuild; capacity kept between rebuilds
    std::vector<PairIndex> pairs;
    std::vector<std::uint32_t> key_order;
    PairState history;
    TableColumns table;
    JkrColumns jkr;
    std::vector<LawCache> law_cache;
  };
  RebuildSpare rebuild_spare_;
  struct PairLoad {  // what a pair applies to its two particles this step
    Vec3 force_on_i_nN = Vec3::Zero(), torque_on_i_aJ = Vec3::Zero(), torque_on_j_aJ = Vec3::Zero();
  };
  struct WallLoad {  // what a wall applies to a particle this step
    Vec3 force_on_i_nN = Vec3::Zero(), torque_on_i_aJ = Vec3::Zero();
  };
  std::vector<PairLoad, CacheLineAllocator<PairLoad>> pair_loads_;  // aligned with pairs (a block's: a cache line)
  static bool loads_past_caches(std::size_t n_pairs);  // whether the pair loop writes them past the caches
  PairForces pair_forces_;  // (a block's records at a cache line: see loads_past_caches)
  // The particles as the lanes read them: per particle x, y, z, R for the geometry lanes
  // (pack_bodies) and v, ω, R, m for the contact lanes (pack_motion, 64-byte records). Packed by
  // the drift for the step's force evaluation, else (the first one, after a restore or a setup)
  // by pack_particles; current only from the drift to that evaluation (step() clears the flag:
  // velocities, and through setup or a restore positions, change after it).
  std::vector<double> packed_bodies_;
  std::vector<double> motion_storage_;
  bool packed_current_ = false;
  double* packed_motion(std::size_t n);  // the records of n particles (the storage sized, 64-byte aligned)
  const double* packed_motion() const;    // the records as they are (no resize: safe inside parallel regions)
  void pack_particles();                 // what the lanes read, unless current
  std::optional<PlaneWall> substrate_, top_wall_;
  std::optional<SphericalIndenter> indenter_;
  struct DrivenParticle {
    std::size_t index;
    Vec3 velocity;
  };
  std::vector<DrivenParticle> driven_;  // kinematic particles (set_driven_velocity), in call order
  void hold_driven();                   // their velocities back to the prescribed ones after a kick
  // per particle: what the walls (substrate, top wall, indenter, added in that order) apply
  // this step — one slot, not one per wall (the per-particle sum read 3 × 48 B per step; only
  // a particle touching two walls at once sees different rounding from that)
  std::vector<WallLoad> wall_loads_;
  // Per wall (substrate, top wall, indenter) and particle: whether its history with the wall has
  // state (ContactHistory::has_state), so that a block lists the wall's candidates without reading
  // the histories of the particles out of its range. Rebuilt from the histories after any of them
  // is set or restored (walls_carrying_stale_), updated for each particle a wall evaluates.
  std::array<std::vector<std::uint8_t>, 3> wall_carrying_;
  bool walls_carrying_stale_ = true;
  void refresh_wall_carrying();
  const std::vector<ContactHistory>* wall_histories(int w) const;  // 0 substrate, 1 top wall, 2 indenter
  std::vector<double> particle_damping_;      // per particle global-damping work this step
  struct WallReactions {  // the walls' reactions summed over a block of particles
    Vec3 indenter = Vec3::Zero();
    double substrate = 0.0, top = 0.0;
    WallReactions& operator+=(const WallReactions& o) {
      indenter += o.indenter; substrate += o.substrate; top += o.top;
      return *this;
    }
  };
  struct ForceScratch {  // per-block results of one force evaluation (capacity kept between steps)
    std::vector<ContactEnergy> pair_energy, wall_energy;
    std::vector<PairEvents> pair_events;  // emptied by each evaluation
    std::vector<std::vector<BondEventRecord>> wall_events;
    std::vector<std::pair<PairIndex, BondEventRecord>> keyed_events;  // (book_step: the pairs' in key order)
    std::vector<WallReactions> wall_force;
  };
  ForceScratch scratch_;
  void half_kick();
  EnergyBudget energy_;
  std::vector<BondEventRecord> events_;
  double time_ns_ = 0.0;
  std::int64_t step_ = 0;
  bool forces_valid_ = false;
  EngineTimings timings_;
};

}  // namespace madem::dem
