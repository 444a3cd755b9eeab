#pragma once
// The histories of the listed pairs stored as structures of arrays (contact layer v2, issue 22),
// aligned with the neighbour list's pairs: the flags one byte per pair, every other field of
// ContactHistory in blocks of the pair loop's 128 slots (BlockColumns: a block's fields one after
// another). The pair loop reads and writes the flags, stored energies and normal record in lanes
// over a block's fields (pair_lanes.hpp: run_live_lanes, run_booking_lanes, finish_slots) and
// moves the contacts' springs between them and the block's lanes (pack_contact_lanes/
// unpack_contact_springs): ten doubles per contact each way (lanes fed from whole 120-byte
// per-pair records lost 20 %, bench/RESULTS.md 2026-12-17, 12-23). Per-contact code (other law
// combinations, checkpoints, output) goes through get()/set(), the same numbers as a
// ContactHistory.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "madem/dem/contact/block_columns.hpp"
#include "madem/dem/contact/geometry.hpp"

namespace madem::dem {

struct PairState {
  // springs_clear: set only where the seven spring fields are all +0.0 — finish_slots sets it on a
  // tail slot, whose springs the booking pass has just released; every other writer of the flags
  // (set_normal, a lane or complete slot's finish, new slots) leaves it clear. The booking pass
  // then skips reading those slots' springs (the van der Waals tail's, ≈ 40 % of the FE table's
  // pairs: 56 bytes each that no other pass reads). Not part of any history (get_normal ignores it).
  enum Flag : std::uint8_t { bonded = 1, slipping = 2, compressive = 4, has_previous = 8, springs_clear = 16 };
  enum Field : int {
    // springs: Mindlin elastic force, rolling displacement, twist angle, and their stored energies
    sliding_x, sliding_y, sliding_z, rolling_x, rolling_y, rolling_z, twist, stored_sliding, stored_rolling,
    stored_twisting,
    // the last evaluation of the elastic normal force (work across bond events)
    previous_approach, previous_force, previous_energy,
    fields
  };
  std::vector<std::uint8_t> flags;
  BlockColumns<fields> d;  // (blocks of PairBlock::capacity slots, as the pair loop's)

  double& operator()(Field f, std::size_t q) { return d.at(f, q); }
  double operator()(Field f, std::size_t q) const { return d.at(f, q); }
  /// Field f of slots [first, first + size) of one block (`first` a multiple of the block).
  double* block(Field f, std::size_t first) { return d.field(f, first); }
  const double* block(Field f, std::size_t first) const { return d.field(f, first); }
  std::size_t size() const { return flags.size(); }
  /// Resizes every column; new entries are empty histories.
  void resize(std::size_t n) {
    flags.resize(n, 0);
    d.resize(n);
  }
  void swap(PairState& o) {
    flags.swap(o.flags);
    d.swap(o.d);
  }
  /// Slots [to, to + n) take the histories of `from`'s [at, at + n), column by column.
  void copy_run(std::size_t to, const PairState& from, std::size_t at, std::size_t n) {
    std::copy_n(from.flags.begin() + static_cast<std::ptrdiff_t>(at), n,
                flags.begin() + static_cast<std::ptrdiff_t>(to));
    d.copy_run(to, from.d, at, n);
  }
  void clear(std::size_t q) { set(q, ContactHistory{}); }

  /// Anything a law must still see (ContactHistory::has_state).
  bool has_state(std::size_t q) const {
    return (flags[q] & bonded) != 0 || d.at(stored_sliding, q) != 0.0 || d.at(stored_rolling, q) != 0.0 ||
           d.at(stored_twisting, q) != 0.0;
  }
  ContactHistory get(std::size_t q) const {
    ContactHistory h;
    get_normal(q, h);
    get_springs(q, h);
    return h;
  }
  /// The spring vectors (the rest of the history: get_normal).
  void get_springs(std::size_t q, ContactHistory& h) const {
    h.sliding_force = Vec3(d.at(sliding_x, q), d.at(sliding_y, q), d.at(sliding_z, q));
    h.rolling_displacement = Vec3(d.at(rolling_x, q), d.at(rolling_y, q), d.at(rolling_z, q));
    h.twist_angle = d.at(twist, q);
  }
  /// The flags, stored energies and normal record (all but the spring vectors: what the
  /// normal law, the tail test and the bond-event work need).
  void get_normal(std::size_t q, ContactHistory& h) const {
    const std::uint8_t f = flags[q];
    h.bonded = (f & bonded) != 0;
    h.slipping = (f & slipping) != 0;
    h.compressive = (f & compressive) != 0;
    h.has_previous = (f & has_previous) != 0;
    h.stored_sliding = d.at(stored_sliding, q);
    h.stored_rolling = d.at(stored_rolling, q);
    h.stored_twisting = d.at(stored_twisting, q);
    h.previous_approach_nm = d.at(previous_approach, q);
    h.previous_normal_force_nN = d.at(previous_force, q);
    h.previous_normal_energy_aJ = d.at(previous_energy, q);
  }
  void set(std::size_t q, const ContactHistory& h) {
    set_normal(q, h);
    d.at(sliding_x, q) = h.sliding_force.x();
    d.at(sliding_y, q) = h.sliding_force.y();
    d.at(sliding_z, q) = h.sliding_force.z();
    d.at(rolling_x, q) = h.rolling_displacement.x();
    d.at(rolling_y, q) = h.rolling_displacement.y();
    d.at(rolling_z, q) = h.rolling_displacement.z();
    d.at(twist, q) = h.twist_angle;
  }
  void set_normal(std::size_t q, const ContactHistory& h) {
    flags[q] = static_cast<std::uint8_t>((h.bonded ? bonded : 0) | (h.slipping ? slipping : 0) |
                                         (h.compressive ? compressive : 0) | (h.has_previous ? has_previous : 0));
    d.at(stored_sliding, q) = h.stored_sliding;
    d.at(stored_rolling, q) = h.stored_rolling;
    d.at(stored_twisting, q) = h.stored_twisting;
    d.at(previous_approach, q) = h.previous_approach_nm;
    d.at(previous_force, q) = h.previous_normal_force_nN;
    d.at(previous_energy, q) = h.previous_normal_energy_aJ;
  }
  std::vector<ContactHistory> histories() const {
    std::vector<ContactHistory> out(size());
    for (std::size_t q = 0; q < out.size(); ++q) out[q] = get(q);
    return out;
  }
  void assign(const std::vector<ContactHistory>& h) {
    resize(0);
    resize(h.size());
    for (std::size_t q = 0; q < h.size(); ++q) set(q, h[q]);
  }
};

}  // namespace madem::dem
