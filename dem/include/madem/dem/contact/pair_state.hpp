#pragma once
// The histories of the listed pairs stored as structures of arrays (contact layer v2, issue 22):
// one column per field of ContactHistory, aligned with the neighbour list's pairs. The pair loop
// reads and writes the flags, stored energies and normal record in lanes over a block's columns
// (pair_lanes.hpp: run_live_lanes, run_booking_lanes, finish_slots) and moves the contacts'
// springs between these columns and the block's lanes (pack_contact_lanes/unpack_contact_springs):
// ten doubles per contact each way (lanes fed from whole 120-byte per-pair records lost 20 %,
// bench/RESULTS.md 2026-12-17, 12-23). Per-contact code (other law combinations,
// checkpoints, output) goes through get()/set(), the same numbers as a ContactHistory.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "madem/dem/contact/column_runs.hpp"
#include "madem/dem/contact/geometry.hpp"

namespace madem::dem {

struct PairState {
  enum Flag : std::uint8_t { bonded = 1, slipping = 2, compressive = 4, has_previous = 8 };
  std::vector<std::uint8_t> flags;
  // springs: Mindlin elastic force, rolling displacement, twist angle, and their stored energies
  std::vector<double> sliding_x, sliding_y, sliding_z, rolling_x, rolling_y, rolling_z, twist;
  std::vector<double> stored_sliding, stored_rolling, stored_twisting;
  // the last evaluation of the elastic normal force (work across bond events)
  std::vector<double> previous_approach, previous_force, previous_energy;

  /// Every double column (to resize, swap and copy all of them alike).
  std::array<std::vector<double>*, 13> columns() {
    return {&sliding_x,         &sliding_y,      &sliding_z,      &rolling_x,      &rolling_y,
            &rolling_z,         &twist,          &stored_sliding, &stored_rolling, &stored_twisting,
            &previous_approach, &previous_force, &previous_energy};
  }
  std::size_t size() const { return flags.size(); }
  /// Resizes every column; new entries are empty histories.
  void resize(std::size_t n) {
    flags.resize(n, 0);
    for (std::vector<double>* c : columns()) c->resize(n, 0.0);
  }
  void swap(PairState& o) {
    flags.swap(o.flags);
    swap_columns(columns(), o.columns());
  }
  /// Slots [to, to + n) take the histories of `from`'s [at, at + n), column by column.
  void copy_run(std::size_t to, PairState& from, std::size_t at, std::size_t n) {
    copy_column_run(std::array<std::vector<std::uint8_t>*, 1>{&flags}, {&from.flags}, to, at, n);
    copy_column_run(columns(), from.columns(), to, at, n);
  }
  void clear(std::size_t q) { set(q, ContactHistory{}); }

  /// Anything a law must still see (ContactHistory::has_state).
  bool has_state(std::size_t q) const {
    return (flags[q] & bonded) != 0 || stored_sliding[q] != 0.0 || stored_rolling[q] != 0.0 ||
           stored_twisting[q] != 0.0;
  }
  ContactHistory get(std::size_t q) const {
    ContactHistory h;
    get_normal(q, h);
    get_springs(q, h);
    return h;
  }
  /// The spring vectors (the rest of the history: get_normal).
  void get_springs(std::size_t q, ContactHistory& h) const {
    h.sliding_force = Vec3(sliding_x[q], sliding_y[q], sliding_z[q]);
    h.rolling_displacement = Vec3(rolling_x[q], rolling_y[q], rolling_z[q]);
    h.twist_angle = twist[q];
  }
  /// The flags, stored energies and normal record (all but the spring vectors: what the
  /// normal law, the tail test and the bond-event work need).
  void get_normal(std::size_t q, ContactHistory& h) const {
    const std::uint8_t f = flags[q];
    h.bonded = (f & bonded) != 0;
    h.slipping = (f & slipping) != 0;
    h.compressive = (f & compressive) != 0;
    h.has_previous = (f & has_previous) != 0;
    h.stored_sliding = stored_sliding[q];
    h.stored_rolling = stored_rolling[q];
    h.stored_twisting = stored_twisting[q];
    h.previous_approach_nm = previous_approach[q];
    h.previous_normal_force_nN = previous_force[q];
    h.previous_normal_energy_aJ = previous_energy[q];
  }
  void set(std::size_t q, const ContactHistory& h) {
    set_normal(q, h);
    sliding_x[q] = h.sliding_force.x();
    sliding_y[q] = h.sliding_force.y();
    sliding_z[q] = h.sliding_force.z();
    rolling_x[q] = h.rolling_displacement.x();
    rolling_y[q] = h.rolling_displacement.y();
    rolling_z[q] = h.rolling_displacement.z();
    twist[q] = h.twist_angle;
  }
  void set_normal(std::size_t q, const ContactHistory& h) {
    flags[q] = static_cast<std::uint8_t>((h.bonded ? bonded : 0) | (h.slipping ? slipping : 0) |
                                         (h.compressive ? compressive : 0) | (h.has_previous ? has_previous : 0));
    stored_sliding[q] = h.stored_sliding;
    stored_rolling[q] = h.stored_rolling;
    stored_twisting[q] = h.stored_twisting;
    previous_approach[q] = h.previous_approach_nm;
    previous_force[q] = h.previous_normal_force_nN;
    previous_energy[q] = h.previous_normal_energy_aJ;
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
