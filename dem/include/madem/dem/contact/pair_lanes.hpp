#pragma once
// The pair loop's lane kernels (contact layer v2, issue 22). The contact kernel: the tangential part of a contact's
// step — kinematics, normal damping, Mindlin sliding, SDS or Marshall rolling, Marshall
// twisting, the stick/slip and f_n-sign records — for a block of consecutive listed pairs at
// once, as a branch-free loop over lanes (vectorised by GCC; compiled for AVX-512, AVX2 and the
// x86-64 baseline, the best the CPU has runs), over the block's contacts packed into lanes. The
// formulas are those of the per-contact laws (spring_kernels.hpp), the same operations in the
// same order: the same bits as ContactModel::complete. The geometry kernel: the normal geometry
// of a block's pairs (PairGeometry), the same bits as Box::separation and contact_normal_geometry.
#include <cstddef>
#include <cstdint>

#include "madem/dem/contact/contact_result.hpp"
#include "madem/dem/contact/jkr_columns.hpp"
#include "madem/dem/contact/pair_state.hpp"
#include "madem/dem/contact/table_columns.hpp"
#include "madem/dem/neighbor/neighbor_list.hpp"

namespace madem::dem {

/// What the lane kernel needs of a contact model (ContactModel::lane_laws): set only for the
/// law combinations it implements (sliding mindlin, rolling sds or marshall, twisting marshall).
struct LaneLaws {
  bool marshall_rolling = false;  // false: SDS
  bool cohesive = true;           // F_n0 = |F_ne + 2F_po| (else |F_n|)
  bool full_radius_slip = false;
  double normal_damping = 0.0;  // η0 (1/(ns·nm))
  double shear_modulus = 0.0, sliding_friction = 0.0, twisting_friction = -1.0;
  double rolling_friction = 0.0, rolling_stiffness = 0.0, rolling_damping = 0.0;
  double critical_rolling_displacement = 0.0, tangential_damping_ratio = 0.0;
};

/// The contacts of one block of consecutive pairs of the list, packed: lane k is a contact of
/// the kernel's kind (the pair loop fills its inputs from the normal law's response and its
/// springs from the pair state's columns, and writes the springs back); the kernel fills the
/// outputs of lanes [0, lanes).
struct PairBlock {
  static constexpr int capacity = 128;
  int lanes = 0;
  // inputs
  std::int32_t i[capacity], j[capacity];
  double nx[capacity], ny[capacity], nz[capacity], approach[capacity], radius[capacity];
  double force[capacity], contact_radius[capacity], pull_off_force[capacity];
  // the rolling stiffness: Marshall's k_R (its power law evaluated per contact, not in lanes), or SDS's k_roll
  double rolling_stiffness[capacity];
  double was_compressive[capacity], was_slipping[capacity];  // the records of the last step (1/0)
  // the model's switches, the same in every lane: GCC 12 vectorises a select only on a per-lane
  // condition, so what decides one comes as a lane value (set by set_uniform_lanes)
  double full_radius_slip[capacity], cohesive[capacity], normal_damping[capacity];
  double rolling_damping[capacity], twisting_friction[capacity];
  bool uniform_set = false;  // whether they are filled (set_uniform_lanes)
  // the springs (ContactHistory's), read and written
  double sliding_x[capacity], sliding_y[capacity], sliding_z[capacity], stored_sliding[capacity];
  double rolling_x[capacity], rolling_y[capacity], rolling_z[capacity], stored_rolling[capacity];
  double twist[capacity], stored_twisting[capacity];
  // the bodies' motion, per lane (run_contact_lanes fills them from LaneBodies): body i's and body
  // j's fields in the order of a motion record (pack_motion); body j's not for a plane
  enum BodyField { velocity_x, velocity_y, velocity_z, spin_x, spin_y, spin_z, body_radius, body_mass, body_fields };
  double body_i[body_fields][capacity], body_j[body_fields][capacity];
  // outputs
  double normal_force[capacity], sliding_force[capacity];
  double fx[capacity], fy[capacity], fz[capacity];
  double tix[capacity], tiy[capacity], tiz[capacity], tjx[capacity], tjy[capacity], tjz[capacity];
  double dissipated_sliding[capacity], dissipated_rolling[capacity], dissipated_twisting[capacity];
  double dissipated_damping[capacity];
  double compressive[capacity], slipping[capacity];  // the new records (1/0)
};

/// The instruction sets the kernels are compiled for (each kernel once per set, in one binary:
/// the same bits from each, tests/dem/test_pair_lanes.cpp). Higher is faster; a CPU runs those
/// up to best_lane_isa().
enum class LaneIsa { baseline = 0, avx2 = 1, avx512 = 2 };
LaneIsa best_lane_isa();  // x86-64-v4 (AVX-512), x86-64-v3 (AVX2) or the baseline, as the CPU reports
bool lane_isa_available(LaneIsa isa);
const char* lane_isa_name(LaneIsa isa);

/// The particles' motion as the kernel reads it: `motion`, per particle one 64-byte record
/// (pack_motion, aligned to 64 bytes), which AVX-512 reads as one load per body. `plane`: body j
/// of every lane is a plane wall moving along z at `plane_velocity_z` (PairBlock::j unused), as
/// Engine::plane_contact has it; else lane k's j is particle PairBlock::j[k].
struct LaneBodies {
  const double* motion;
  bool plane = false;
  double plane_velocity_z = 0.0;
};
/// Particles [first, end) as motion records: `motion[8k … 8k + 7]` = v_k (xyz), ω_k (xyz), R_k,
/// m_k (the order of PairBlock::BodyField; velocity and angular_velocity xyz triples).
void pack_motion(const double* velocity, const double* angular_velocity, const double* radius, const double* mass,
                 std::size_t first, std::size_t end, double* motion);

/// The normal geometry of a block of consecutive listed pairs, per slot, as lanes: the minimum-
/// image separation (periodic x, y; Box::separation), its squared length, the unit normal from j
/// to i and the approach δ = Ri + Rj − d (contact_normal_geometry), and the squared reach
/// (Ri + Rj + range)² of the range test — the same operations, the same bits.
struct PairGeometry {
  double nx[PairBlock::capacity], ny[PairBlock::capacity], nz[PairBlock::capacity];
  double approach[PairBlock::capacity], distance2[PairBlock::capacity], reach2[PairBlock::capacity];
};
/// `pairs`: the block's `size` pairs; `bodies`: per particle x, y, z, R (pack_bodies). AVX-512
/// reads each body as one 256-bit load (the other sets element by element).
/// `prefetch`: columns of the block (each at its first slot) that the passes after this one
/// read, fetched into the cache as the lanes go, a line per column for each eight slots
/// (AVX-512 only; a hint: no value changes).
struct BlockPrefetch {
  static constexpr int max_columns = 32;
  const double* column[max_columns] = {};
  int n = 0;
};
void run_geometry_lanes(const PairIndex* pairs, int size, const double* bodies, double length_x, double length_y,
                        double range, PairGeometry& g, const BlockPrefetch* prefetch = nullptr,
                        LaneIsa isa = best_lane_isa());
/// The columns of `prefetch` for slots [0, size) fetched into the cache (a line per column for
/// each eight slots), all at once.
void prefetch_columns(const BlockPrefetch& prefetch, int size);
/// Particles [first, end) as run_geometry_lanes reads them: `bodies[4k … 4k + 3]` = x, y, z of
/// `position` (xyz triples) and `radius[k]`.
void pack_bodies(const double* position, const double* radius, std::size_t first, std::size_t end, double* bodies);

/// The tabulated normal law (TabulatedNormal::evaluate) for a block of consecutive listed pairs,
/// per slot, as lanes over their columns (TableColumns): the hysteresis step and the current
/// piece's cubics, the same operations, the same bits. `fixup` marks the slots the lanes cannot
/// answer — δ outside the pair's piece, beyond the table's compression, or the columns not yet
/// filled — which the pair loop evaluates through the law itself (from the pair's bonded flag as
/// it was: the lanes write no state). The outputs of the other slots are the law's response.
/// (The pair loop fills the same arrays from the other laws pair by pair.)
struct NormalLanes {
  static constexpr int capacity = PairBlock::capacity;
  double force[capacity], stiffness[capacity], energy[capacity], contact_radius[capacity];
  double pull_off_force[capacity], zero_load_radius[capacity], loss[capacity];
  double event[capacity];       // BondEvent as −1, 0, 1
  double bonded[capacity];      // the new bonded flag (1/0)
  double in_contact[capacity];  // (1/0)
  double fixup[capacity];       // 1: evaluate through the law
  /// Slot s as a law's response, and a law's response (with the new bonded flag) into slot s.
  NormalResponse response(int s) const {
    NormalResponse n;
    n.force_nN = force[s];
    n.stiffness_nN_per_nm = stiffness[s];
    n.stored_energy_aJ = energy[s];
    n.contact_radius_nm = contact_radius[s];
    n.pull_off_force_nN = pull_off_force[s];
    n.zero_load_contact_radius_nm = zero_load_radius[s];
    n.hysteresis_loss_aJ = loss[s];
    n.in_contact = in_contact[s] != 0.0;
    n.event = static_cast<BondEvent>(static_cast<int>(event[s]));
    return n;
  }
  void set(int s, const NormalResponse& n, bool is_bonded) {
    force[s] = n.force_nN;
    stiffness[s] = n.stiffness_nN_per_nm;
    energy[s] = n.stored_energy_aJ;
    contact_radius[s] = n.contact_radius_nm;
    pull_off_force[s] = n.pull_off_force_nN;
    zero_load_radius[s] = n.zero_load_contact_radius_nm;
    loss[s] = n.hysteresis_loss_aJ;
    in_contact[s] = n.in_contact ? 1.0 : 0.0;
    event[s] = static_cast<double>(static_cast<int>(n.event));
    bonded[s] = is_bonded ? 1.0 : 0.0;
  }
};
/// The adhesive JKR law (JKRNormal::evaluate) for a block's pairs, per slot, as lanes over their
/// columns (JkrColumns): the hysteresis step and, in contact, a(δ) by Ferrari and Cardano and the
/// curve's force, stiffness and energy (contact_theory::jkr::kernels), the same operations, the
/// same bits. `fixup` marks what the lanes cannot answer: the columns not yet filled, and in
/// contact the resolvent's trigonometric case (its discriminant < 0), a cube root outside the
/// fast range, or δ below the stable branch's end.
void run_jkr_lanes(const JkrColumns& c, std::size_t first, int size, const double* was_bonded, const double* approach,
                   NormalLanes& out, LaneIsa isa = best_lane_isa());
/// What the pair loop knows of each slot of a block besides its geometry and normal response.
struct SlotLanes {
  static constexpr int capacity = PairBlock::capacity;
  // the kinds, as lane values (doubles: compared with the kind column without a conversion)
  static constexpr double out = 0.0, tail = 1.0, lane = 2.0, complete = 3.0;
  double live[capacity];  // within the reach or carrying state: the law acts (1/0)
  // the pair's flags before this step (1/0)
  double was_bonded[capacity], had_previous[capacity], was_compressive[capacity], was_slipping[capacity];
  double springs_clear[capacity];  // PairState::springs_clear: the springs known to be +0.0
  double kind[capacity];        // Kind: out of range; van der Waals tail (ContactModel::tail);
                                // a contact for the contact lanes; complete() pair by pair
  double hysteresis[capacity];  // bond-event work of tail and lane slots (ContactModel::bond_event_work)
};
/// Per slot: the flags before the step as lane values and `live` — d² < reach² or the history
/// carries state (PairState::has_state).
void run_live_lanes(const PairState& state, std::size_t first, int size, const PairGeometry& g, SlotLanes& out,
                    LaneIsa isa = best_lane_isa());
/// `first`: the block's first pair; `was_bonded`: the bonded flags before the step (SlotLanes);
/// `approach`: δ per slot. (Slots where the law does not act are marked or not: the pair loop
/// looks at live slots only — reading `live` here made the FE row 5 % slower.)
void run_table_lanes(const TableColumns& c, std::size_t first, int size, const double* was_bonded,
                     const double* approach, NormalLanes& out, LaneIsa isa = best_lane_isa());
/// Per live slot, from its normal response: its kind (the contact lanes only if
/// `contact_lanes`), and for tail and lane slots the bookkeeping ContactModel::tail and the pair
/// loop do before the contact lanes, straight into the pair's columns: the bond-event work, the
/// normal record (previous δ, F, Π) and, for the tail, the springs released. Flags are written by
/// finish_slots (bytes: not in these lanes).
void run_booking_lanes(bool contact_lanes, PairState& state, std::size_t first, int size, const PairGeometry& g,
                       const NormalLanes& n, SlotLanes& out, LaneIsa isa = best_lane_isa());
/// How many live slots the normal lanes left to the law (`fixup`).
int count_left_by_lanes(const SlotLanes& sl, const NormalLanes& n, int size, LaneIsa isa = best_lane_isa());
/// How many slots are of kind SlotLanes::complete.
int count_complete_slots(const SlotLanes& sl, int size, LaneIsa isa = best_lane_isa());
/// The block's contact slots (kind SlotLanes::lane) packed into the lanes of `b`, in slot order:
/// their pairs, normal geometry, normal response, records and springs (the pair state's columns
/// at `first` + slot), and R* from `known_radius` (the block's, per slot: slot s's at
/// `known_radius[s]`; nullptr: the caller fills b.radius); `lane_slot[k]`: lane k's slot. Sets
/// b.lanes. The rolling stiffness is left to the caller (SDS's constant or Marshall's k_R).
/// AVX-512 compresses eight slots at a time; the other sets copy slot by slot (the same values).
void pack_contact_lanes(const PairIndex* pairs, const double* known_radius, const PairState& state, std::size_t first,
                        int size, const PairGeometry& g, const NormalLanes& n, const SlotLanes& sl, PairBlock& b,
                        int* lane_slot, LaneIsa isa = best_lane_isa());
/// The lanes' springs back into their pairs' columns (the inverse of pack_contact_lanes' springs;
/// the columns of other slots untouched).
void unpack_contact_springs(const PairBlock& b, const SlotLanes& sl, std::size_t first, int size, PairState& state,
                            LaneIsa isa = best_lane_isa());
/// Where pass (c) of the pair loop writes a block's per-slot results (each array at the block's
/// first pair) and lists the slots it leaves to the caller.
struct SlotResults {
  double* load;          // per slot nine doubles: force on i, torque on i, torque on j (the engine's pair loads)
  PairForce* chain;      // per slot its force-chain record
  std::uint8_t* flags;   // per slot the pair state's flags (PairState::Flag)
  int* event_slot;       // out: the lane slots with an event (a bond, an f_n sign or a stick/slip switch), ascending
  int* complete_slot;    // out: the slots of kind SlotLanes::complete, ascending (their results the caller's)
  int n_events = 0, n_complete = 0;
  // `load` and `chain` written past the caches (streaming stores: AVX-512, each where 64-byte
  // aligned; the same values)
  bool stream_loads = false;
};
/// Pass (c) per slot: loads, force-chain records, energies and flags of the tail, out-of-range and
/// lane slots — a lane slot's from its lane of `b` (the lanes hold the block's lane slots in slot
/// order), a tail slot's F·n and its normal record, an out-of-range slot's zeros — and the lists of
/// SlotResults. The energies (ContactEnergy's fields, a slot without a contribution zeros) go
/// into `*sum` in slot order if `sum` is set — only for a block without complete slots — else
/// into `per_slot[s]`. The flags: a tail slot has a previous step and f_n's sign, a lane slot
/// also its bond and stick/slip; the others' untouched. AVX-512 does eight slots at a time (the
/// direct sum), the other sets and the per-slot energies slot by slot: the same values.
void finish_slots(const PairBlock& b, const PairGeometry& g, const NormalLanes& n, const SlotLanes& sl, int size,
                  ContactEnergy* sum, ContactEnergy* per_slot, SlotResults& out, LaneIsa isa = best_lane_isa());
/// Fills the uniform lanes of `b` (its switches) for all capacity slots, unless they hold these.
void set_uniform_lanes(const LaneLaws& laws, PairBlock& b);
/// Runs the lanes of `b`.
void run_contact_lanes(const LaneLaws& laws, double dt, const LaneBodies& bodies, PairBlock& b,
                       LaneIsa isa = best_lane_isa());

}  // namespace madem::dem
