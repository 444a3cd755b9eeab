#pragma once
// The tabulated normal law's per-pair memory as structures of arrays (contact layer v2, issue
// 22), aligned with the neighbour list beside PairState: what the law derives from R* alone
// (table::PairInterpolator::RadiusContext, less the two scales the lanes recompute with the
// same operations: F_s/Δ_s and F_s·Δ_s) and the pair's current blended piece and lookup hint
// (table::LookupHint). The normal lanes (pair_lanes.hpp) read the columns of a block of pairs
// and evaluate the piece. A pair whose δ left its piece (0.1 % of pairs and steps on the FE
// benchmark, 52 % on the JKR table's) gets its new piece from its own context and hint
// (context/hint/store_hint) and the lanes run again; a pair beyond the compression or whose R*
// constants are not yet filled goes through the law itself, on the LawCache this struct hands
// out and takes back (cache/store): the same bits either way.
// The columns are derived state: rebuilt from R* on first use (never in a checkpoint).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "madem/dem/contact/block_columns.hpp"
#include "madem/dem/contact/column_runs.hpp"
#include "madem/dem/contact/normal_law.hpp"

namespace madem::dem {

struct TableColumns {
  enum Field : int {
    // per-R* constants (RadiusContext); radius 0: not yet filled
    radius, approach_scale, force_scale, radius_scale, x_jump_loading, x_jump_retraction, max_approach, cutoff,
    jump_in, pull_off, pull_off_force, zero_load_radius, jump_in_loss, pull_off_loss,
    // the current piece (BlendedPiece: key = 2 × branch + side of the jump, −1 before the first;
    // its base is not stored: table::BlendedPiece::base_of(lo) gives it)
    lo, hi, key, y0, y1, y2, y3, e0, e1, e2, e3, a0, a1, a2, a3,
    t,  // the blending weight across the radius bracket
    fields
  };
  /// The columns the table lanes read for every slot (all but `t` and the bond events' losses).
  static constexpr std::array<Field, 27> lane_fields = {
      radius, approach_scale, force_scale, radius_scale, x_jump_loading, x_jump_retraction, max_approach,
      cutoff, jump_in, pull_off, pull_off_force, zero_load_radius, lo, hi, key, y0, y1, y2, y3, e0, e1, e2, e3,
      a0, a1, a2, a3};
  BlockColumns<fields> d;  // (blocks of PairBlock::capacity slots: the lanes read a block's fields at `first`)
  // the radius bracket and the intervals of the last lookup, one per bracketing radius (read
  // only when a piece is built: plain columns)
  std::vector<std::uint32_t> bracket, interval0, interval1;

  double& operator()(Field f, std::size_t q) { return d.at(f, q); }
  double operator()(Field f, std::size_t q) const { return d.at(f, q); }
  /// Field f of slots [first, first + size) of one block (`first` a multiple of the block).
  const double* block(Field f, std::size_t first) const { return d.field(f, first); }
  std::array<std::vector<std::uint32_t>*, 3> index_columns() { return {&bracket, &interval0, &interval1}; }
  std::size_t size() const { return d.size(); }
  /// Resizes every column; new entries are unfilled (radius 0).
  void resize(std::size_t n) {
    d.resize(n);
    for (std::vector<std::uint32_t>* c : index_columns()) c->resize(n, 0);
  }
  void swap(TableColumns& o) {
    d.swap(o.d);
    swap_columns(index_columns(), o.index_columns());
  }
  /// Slots [to, to + n) take `from`'s [at, at + n).
  void copy_run(std::size_t to, TableColumns& from, std::size_t at, std::size_t n) {
    d.copy_run(to, from.d, at, n);
    copy_column_run(index_columns(), from.index_columns(), to, at, n);
  }
  /// Unfilled: of an unfilled slot only `radius` is read (cache() starts it from context(R*)).
  void clear(std::size_t q) { d.at(radius, q) = 0.0; }
  bool filled(std::size_t q) const { return d.at(radius, q) != 0.0; }
  /// Pair q's law cache (its context from the columns: the numbers context(R*) gave), or an
  /// empty one for R* = `radius_nm` if the columns are not yet filled.
  LawCache cache(std::size_t q, const table::PairInterpolator& table, double radius_nm) const {
    if (!filled(q)) return {radius_nm, TabulatedCache{table.context(radius_nm), {}}};
    return {d.at(radius, q), TabulatedCache{context(q), hint(q)}};
  }
  /// Pair q's context (filled columns: the numbers context(R*) gave).
  table::PairInterpolator::RadiusContext context(std::size_t q) const {
    const TableColumns& c = *this;
    table::PairInterpolator::RadiusContext x;
    x.i = bracket[q];
    x.t = c(t, q);
    x.s = table::Scales{c(force_scale, q), c(approach_scale, q), c(radius_scale, q)};
    x.stiffness_scale = x.s.force_nN / x.s.approach_nm;  // (as context() computes it)
    x.x_jump_loading = c(x_jump_loading, q);
    x.x_jump_retraction = c(x_jump_retraction, q);
    x.max_approach_nm = c(max_approach, q);
    x.cutoff_approach_nm = c(cutoff, q);
    x.jump_in_approach_nm = c(jump_in, q);
    x.pull_off_approach_nm = c(pull_off, q);
    x.pull_off_force_nN = c(pull_off_force, q);
    x.zero_load_contact_radius_nm = c(zero_load_radius, q);
    x.jump_in_loss_aJ = c(jump_in_loss, q);
    x.pull_off_loss_aJ = c(pull_off_loss, q);
    return x;
  }
  table::LookupHint hint(std::size_t q) const {
    const TableColumns& c = *this;
    table::LookupHint h;
    h.interval[0] = interval0[q];
    h.interval[1] = interval1[q];
    table::BlendedPiece& p = h.piece;
    p.lo = c(lo, q);
    p.hi = c(hi, q);
    p.base = table::BlendedPiece::base_of(p.lo);
    p.key = static_cast<int>(c(key, q));
    for (int k = 0; k < 4; ++k) {
      p.y[k] = c(static_cast<Field>(y0 + k), q);
      p.e[k] = c(static_cast<Field>(e0 + k), q);
      p.a[k] = c(static_cast<Field>(a0 + k), q);
    }
    return h;
  }
  /// Writes a law cache (after the law evaluated it) into pair q's columns: its lookup hint,
  /// and its context too if the columns were not yet filled.
  void store(std::size_t q, const LawCache& k) {
    const TabulatedCache& c = std::get<TabulatedCache>(k.law);
    store_hint(q, c.hint);
    if (filled(q)) return;
    TableColumns& to = *this;
    const table::PairInterpolator::RadiusContext& x = c.context;
    to(radius, q) = k.radius_nm;
    bracket[q] = static_cast<std::uint32_t>(x.i);
    to(t, q) = x.t;
    to(approach_scale, q) = x.s.approach_nm;
    to(force_scale, q) = x.s.force_nN;
    to(radius_scale, q) = x.s.contact_radius_nm;
    to(x_jump_loading, q) = x.x_jump_loading;
    to(x_jump_retraction, q) = x.x_jump_retraction;
    to(max_approach, q) = x.max_approach_nm;
    to(cutoff, q) = x.cutoff_approach_nm;
    to(jump_in, q) = x.jump_in_approach_nm;
    to(pull_off, q) = x.pull_off_approach_nm;
    to(pull_off_force, q) = x.pull_off_force_nN;
    to(zero_load_radius, q) = x.zero_load_contact_radius_nm;
    to(jump_in_loss, q) = x.jump_in_loss_aJ;
    to(pull_off_loss, q) = x.pull_off_loss_aJ;
  }
  void store_hint(std::size_t q, const table::LookupHint& h) {
    TableColumns& to = *this;
    interval0[q] = h.interval[0];
    interval1[q] = h.interval[1];
    const table::BlendedPiece& p = h.piece;
    to(lo, q) = p.lo;
    to(hi, q) = p.hi;
    to(key, q) = p.key;
    for (int j = 0; j < 4; ++j) {
      to(static_cast<Field>(y0 + j), q) = p.y[j];
      to(static_cast<Field>(e0 + j), q) = p.e[j];
      to(static_cast<Field>(a0 + j), q) = p.a[j];
    }
  }
};

}  // namespace madem::dem
