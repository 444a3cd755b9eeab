#pragma once
// The JKR law's per-pair constants as structures of arrays (contact layer v2, issue 22), aligned
// with the neighbour list beside PairState: the curve's constants (contact_theory::jkr::
// CurveConstants) and the law's branch thresholds and friction inputs (JkrCache), copied from the
// law's cache at the pair's first meeting. The JKR lanes (pair_lanes.hpp) read them; a pair the
// lanes cannot answer (columns not yet filled, the resolvent's trigonometric case, a cube root out
// of the fast range) goes through the law on a cache made from R* again (JKRNormal::cache depends
// on R* alone: the same numbers), so the engine keeps no LawCache per pair for this law. Derived
// state (never in a checkpoint).
#include <array>
#include <cstddef>
#include <vector>

#include "madem/dem/contact/column_runs.hpp"
#include "madem/dem/contact/normal_law.hpp"

namespace madem::dem {

struct JkrColumns {
  std::vector<double> radius;  // R*; 0: not yet filled
  std::vector<double> c1, c2, d1, d2, e5, e7, e2, x_c, pq, q, delta_c;
  std::vector<double> pull_off_distance, pull_off_loss, jump_in_loss, pull_off_force, zero_load_radius;

  std::array<std::vector<double>*, 17> columns() {
    return {&radius, &c1, &c2, &d1, &d2, &e5, &e7, &e2, &x_c, &pq, &q, &delta_c, &pull_off_distance,
            &pull_off_loss, &jump_in_loss, &pull_off_force, &zero_load_radius};
  }
  std::size_t size() const { return radius.size(); }
  void resize(std::size_t n) {
    for (std::vector<double>* c : columns()) c->resize(n, 0.0);
  }
  void swap(JkrColumns& o) {
    swap_columns(columns(), o.columns());
  }
  /// Slots [to, to + n) take `from`'s [at, at + n).
  void copy_run(std::size_t to, JkrColumns& from, std::size_t at, std::size_t n) {
    copy_column_run(columns(), from.columns(), to, at, n);
  }
  void clear(std::size_t q_) { radius[q_] = 0.0; }
  bool filled(std::size_t q_) const { return radius[q_] != 0.0; }
  /// Pair q's columns from its (filled) law cache.
  void store(std::size_t q_, const LawCache& k) {
    const JkrCache& j = std::get<JkrCache>(k.law);
    const contact_theory::jkr::CurveConstants c = j.curve.constants();
    c1[q_] = c.c1;
    c2[q_] = c.c2;
    d1[q_] = c.d1;
    d2[q_] = c.d2;
    e5[q_] = c.e5;
    e7[q_] = c.e7;
    e2[q_] = c.e2;
    x_c[q_] = c.x_c;
    pq[q_] = c.pq;
    q[q_] = c.q;
    delta_c[q_] = j.curve.pull_off_approach_nm();
    pull_off_distance[q_] = j.pull_off_distance_nm;
    pull_off_loss[q_] = j.pull_off_loss_aJ;
    jump_in_loss[q_] = j.jump_in_loss_aJ;
    pull_off_force[q_] = j.pull_off_force_nN;
    zero_load_radius[q_] = j.zero_load_radius_nm;
    radius[q_] = k.radius_nm;
  }
};

}  // namespace madem::dem
