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

#include "madem/dem/contact/column_runs.hpp"
#include "madem/dem/contact/normal_law.hpp"

namespace madem::dem {

struct TableColumns {
  // per-R* constants (RadiusContext); radius 0: not yet filled
  std::vector<double> radius, approach_scale, force_scale, radius_scale;
  std::vector<double> x_jump_loading, x_jump_retraction, max_approach, cutoff, jump_in, pull_off;
  std::vector<double> pull_off_force, zero_load_radius, jump_in_loss, pull_off_loss;
  // the current piece (BlendedPiece: key = 2 × branch + side of the jump, −1 before the first)
  std::vector<double> lo, hi, base, key;
  std::vector<double> y0, y1, y2, y3, e0, e1, e2, e3, a0, a1, a2, a3;
  std::vector<double> t;  // the blending weight across the radius bracket
  // the radius bracket and the intervals of the last lookup, one per bracketing radius
  std::vector<std::uint32_t> bracket, interval0, interval1;

  std::array<std::vector<double>*, 31> columns() {
    return {&radius,   &approach_scale, &force_scale,    &radius_scale,  &x_jump_loading, &x_jump_retraction,
            &max_approach, &cutoff,     &jump_in,        &pull_off,      &pull_off_force, &zero_load_radius,
            &jump_in_loss, &pull_off_loss, &lo,          &hi,            &base,           &key,
            &y0,       &y1,             &y2,             &y3,            &e0,             &e1,
            &e2,       &e3,             &a0,             &a1,            &a2,             &a3,
            &t};
  }
  std::array<std::vector<std::uint32_t>*, 3> index_columns() { return {&bracket, &interval0, &interval1}; }
  std::size_t size() const { return radius.size(); }
  /// Resizes every column; new entries are unfilled (radius 0).
  void resize(std::size_t n) {
    for (std::vector<double>* c : columns()) c->resize(n, 0.0);
    for (std::vector<std::uint32_t>* c : index_columns()) c->resize(n, 0);
  }
  void swap(TableColumns& o) {
    swap_columns(columns(), o.columns());
    swap_columns(index_columns(), o.index_columns());
  }
  /// Slots [to, to + n) take `from`'s [at, at + n).
  void copy_run(std::size_t to, TableColumns& from, std::size_t at, std::size_t n) {
    copy_column_run(columns(), from.columns(), to, at, n);
    copy_column_run(index_columns(), from.index_columns(), to, at, n);
  }
  /// Unfilled: of an unfilled slot only `radius` is read (cache() starts it from context(R*)).
  void clear(std::size_t q) { radius[q] = 0.0; }
  bool filled(std::size_t q) const { return radius[q] != 0.0; }
  /// Pair q's law cache (its context from the columns: the numbers context(R*) gave), or an
  /// empty one for R* = `radius_nm` if the columns are not yet filled.
  LawCache cache(std::size_t q, const table::PairInterpolator& table, double radius_nm) const {
    if (!filled(q)) return {radius_nm, TabulatedCache{table.context(radius_nm), {}}};
    return {radius[q], TabulatedCache{context(q), hint(q)}};
  }
  /// Pair q's context (filled columns: the numbers context(R*) gave).
  table::PairInterpolator::RadiusContext context(std::size_t q) const {
    table::PairInterpolator::RadiusContext x;
    x.i = bracket[q];
    x.t = t[q];
    x.s = table::Scales{force_scale[q], approach_scale[q], radius_scale[q]};
    x.stiffness_scale = x.s.force_nN / x.s.approach_nm;  // (as context() computes it)
    x.x_jump_loading = x_jump_loading[q];
    x.x_jump_retraction = x_jump_retraction[q];
    x.max_approach_nm = max_approach[q];
    x.cutoff_approach_nm = cutoff[q];
    x.jump_in_approach_nm = jump_in[q];
    x.pull_off_approach_nm = pull_off[q];
    x.pull_off_force_nN = pull_off_force[q];
    x.zero_load_contact_radius_nm = zero_load_radius[q];
    x.jump_in_loss_aJ = jump_in_loss[q];
    x.pull_off_loss_aJ = pull_off_loss[q];
    return x;
  }
  table::LookupHint hint(std::size_t q) const {
    table::LookupHint h;
    h.interval[0] = interval0[q];
    h.interval[1] = interval1[q];
    table::BlendedPiece& p = h.piece;
    p.lo = lo[q];
    p.hi = hi[q];
    p.base = base[q];
    p.key = static_cast<int>(key[q]);
    const double* y[] = {&y0[q], &y1[q], &y2[q], &y3[q]};
    const double* e[] = {&e0[q], &e1[q], &e2[q], &e3[q]};
    const double* a[] = {&a0[q], &a1[q], &a2[q], &a3[q]};
    for (int k = 0; k < 4; ++k) {
      p.y[k] = *y[k];
      p.e[k] = *e[k];
      p.a[k] = *a[k];
    }
    return h;
  }
  /// Writes a law cache (after the law evaluated it) into pair q's columns: its lookup hint,
  /// and its context too if the columns were not yet filled.
  void store(std::size_t q, const LawCache& k) {
    const TabulatedCache& c = std::get<TabulatedCache>(k.law);
    store_hint(q, c.hint);
    if (filled(q)) return;
    const table::PairInterpolator::RadiusContext& x = c.context;
    radius[q] = k.radius_nm;
    bracket[q] = static_cast<std::uint32_t>(x.i);
    t[q] = x.t;
    approach_scale[q] = x.s.approach_nm;
    force_scale[q] = x.s.force_nN;
    radius_scale[q] = x.s.contact_radius_nm;
    x_jump_loading[q] = x.x_jump_loading;
    x_jump_retraction[q] = x.x_jump_retraction;
    max_approach[q] = x.max_approach_nm;
    cutoff[q] = x.cutoff_approach_nm;
    jump_in[q] = x.jump_in_approach_nm;
    pull_off[q] = x.pull_off_approach_nm;
    pull_off_force[q] = x.pull_off_force_nN;
    zero_load_radius[q] = x.zero_load_contact_radius_nm;
    jump_in_loss[q] = x.jump_in_loss_aJ;
    pull_off_loss[q] = x.pull_off_loss_aJ;
  }
  void store_hint(std::size_t q, const table::LookupHint& h) {
    interval0[q] = h.interval[0];
    interval1[q] = h.interval[1];
    const table::BlendedPiece& p = h.piece;
    lo[q] = p.lo;
    hi[q] = p.hi;
    base[q] = p.base;
    key[q] = p.key;
    double* y[] = {&y0[q], &y1[q], &y2[q], &y3[q]};
    double* e[] = {&e0[q], &e1[q], &e2[q], &e3[q]};
    double* a[] = {&a0[q], &a1[q], &a2[q], &a3[q]};
    for (int j = 0; j < 4; ++j) {
      *y[j] = p.y[j];
      *e[j] = p.e[j];
      *a[j] = p.a[j];
    }
  }
};

}  // namespace madem::dem
