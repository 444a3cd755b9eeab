#pragma once
// The JKR law's per-pair constants as structures of arrays (contact layer v2, issue 22), aligned
// with the neighbour list beside PairState, in blocks of 128 slots (BlockColumns): the curve's
// constants (contact_theory::jkr::CurveConstants) and the law's branch thresholds and friction
// inputs (JkrCache), copied from the law's cache at the pair's first meeting. The JKR lanes (pair_lanes.hpp) read them; a pair the
// lanes cannot answer (columns not yet filled, the resolvent's trigonometric case, a cube root out
// of the fast range) goes through the law on a cache made from R* again (JKRNormal::cache depends
// on R* alone: the same numbers), so the engine keeps no LawCache per pair for this law. Derived
// state (never in a checkpoint).
#include <cstddef>
#include <vector>

#include "madem/dem/contact/block_columns.hpp"
#include "madem/dem/contact/normal_law.hpp"

namespace madem::dem {

struct JkrColumns {
  enum Field : int {
    radius,  // R*; 0: not yet filled
    c1, c2, d1, d2, e5, e7, e2, x_c, pq, q, delta_c,
    pull_off_distance, pull_off_loss, jump_in_loss, pull_off_force, zero_load_radius,
    fields
  };
  BlockColumns<fields> d;  // (blocks of PairBlock::capacity slots: the lanes read a block's fields at `first`)

  double& operator()(Field f, std::size_t s) { return d.at(f, s); }
  double operator()(Field f, std::size_t s) const { return d.at(f, s); }
  /// Field f of slots [first, first + size) of one block (`first` a multiple of the block).
  const double* block(Field f, std::size_t first) const { return d.field(f, first); }
  std::size_t size() const { return d.size(); }
  void resize(std::size_t n) { d.resize(n); }
  void swap(JkrColumns& o) { d.swap(o.d); }
  /// Slots [to, to + n) take `from`'s [at, at + n).
  void copy_run(std::size_t to, const JkrColumns& from, std::size_t at, std::size_t n) {
    d.copy_run(to, from.d, at, n);
  }
  void clear(std::size_t s) { d.at(radius, s) = 0.0; }
  bool filled(std::size_t s) const { return d.at(radius, s) != 0.0; }
  /// Pair s's columns from its (filled) law cache.
  void store(std::size_t s, const LawCache& k) {
    const JkrCache& j = std::get<JkrCache>(k.law);
    const contact_theory::jkr::CurveConstants c = j.curve.constants();
    JkrColumns& to = *this;
    to(c1, s) = c.c1;
    to(c2, s) = c.c2;
    to(d1, s) = c.d1;
    to(d2, s) = c.d2;
    to(e5, s) = c.e5;
    to(e7, s) = c.e7;
    to(e2, s) = c.e2;
    to(x_c, s) = c.x_c;
    to(pq, s) = c.pq;
    to(q, s) = c.q;
    to(delta_c, s) = j.curve.pull_off_approach_nm();
    to(pull_off_distance, s) = j.pull_off_distance_nm;
    to(pull_off_loss, s) = j.pull_off_loss_aJ;
    to(jump_in_loss, s) = j.jump_in_loss_aJ;
    to(pull_off_force, s) = j.pull_off_force_nN;
    to(zero_load_radius, s) = j.zero_load_radius_nm;
    to(radius, s) = k.radius_nm;
  }
};

}  // namespace madem::dem
