#pragma once
// Verlet half list built from a cell list, with a skin (Allen & Tildesley §5.3).
// A pair (i < j) is listed if |x_i − x_j| < R_i + R_j + range + skin, where `range` covers
// the largest separation at which the contact law acts (adhesive pull-off distance, table
// cutoff). Rebuild when any particle moved more than skin/2 since the last build. The order of
// the pairs is a function of the positions alone (sorted by (i, j), or contacts first, below),
// so the list — and everything summed over it — is deterministic.
// O(N) per build; periodic in x and y through the Box's minimum image.
//
// Contacts first (contact layer v2, issue 22): with a near gap set (set_near_gap), the list
// runs in segments of `segment_particles` consecutive i; in each, the pairs whose gap
// |x_i − x_j| − R_i − R_j is below the near gap at the build (those that can hold a contact
// before the next build) come first, then the others (the van der Waals tail), each run sorted
// by (i, j). A block of the pair loop then holds mostly one kind, and a thread's contiguous
// share of the list still reads mostly its own particles. Whatever the order, each particle's
// incident pairs are listed in (i, j) order (key_order), so the sums over them — the forces —
// are those of one sorted list.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "madem/dem/box.hpp"
#include "madem/dem/types.hpp"

namespace madem::dem {

struct PairIndex {
  std::uint32_t i, j;
  bool operator<(const PairIndex& o) const { return i != o.i ? i < o.i : j < o.j; }
  bool operator==(const PairIndex& o) const { return i == o.i && j == o.j; }
};

class NeighborList {
 public:
  NeighborList(double range_nm, double skin_nm) : range_(range_nm), skin_(skin_nm) {}
  static constexpr std::size_t segment_particles = 512;
  /// Pairs with a gap below `gap_nm` at a build come first in their segment (−∞, the default:
  /// one sorted list).
  void set_near_gap(double gap_nm) { near_gap_ = gap_nm; }
  void build(const Particles& p, const Box& box);
  bool needs_rebuild(const Particles& p, const Box& box) const;
  /// Reinstates a list saved from build() (checkpoints): the pairs (in the list's order: any
  /// order, each pair once) and the positions at that build, so the rebuild criterion fires at
  /// the same step as in the original run.
  void restore(std::size_t n_particles, std::vector<PairIndex> pairs, std::vector<Vec3> position_at_build,
               std::size_t n_builds);
  const std::vector<Vec3>& position_at_build() const { return position_at_build_; }
  const std::vector<PairIndex>& pairs() const { return pairs_; }
  /// Whether pairs() is sorted by (i, j) (key_order() then the identity).
  bool in_key_order() const { return in_key_order_; }
  /// The indices into pairs() in (i, j) order.
  const std::vector<std::uint32_t>& key_order() const { return key_order_; }
  /// Pair `key`'s index into pairs(), or −1 if it is not listed.
  std::ptrdiff_t find(const PairIndex& key) const;
  /// Pairs containing particle k, as indices into pairs(), in (i, j) order (CSR).
  const std::uint32_t* incident_begin(std::size_t k) const { return incident_.data() + offset_[k]; }
  const std::uint32_t* incident_end(std::size_t k) const { return incident_.data() + offset_[k + 1]; }
  /// Splits k's incident pairs: [begin, split) hold k as j, [split, end) hold k as i.
  const std::uint32_t* incident_split(std::size_t k) const { return incident_.data() + split_[k]; }
  std::size_t n_builds() const { return n_builds_; }
  double skin_nm() const { return skin_; }
  double range_nm() const { return range_; }

 private:
  double range_, skin_;
  double near_gap_ = -std::numeric_limits<double>::infinity();
  std::vector<PairIndex> pairs_;
  bool in_key_order_ = true;
  std::vector<std::uint32_t> key_order_;
  std::vector<std::uint32_t> incident_, offset_, split_;
  std::vector<Vec3> position_at_build_;
  std::size_t n_builds_ = 0;
  // a build's working arrays, kept with their capacity between builds (fresh allocations page-
  // fault: bench/RESULTS.md)
  std::vector<std::uint32_t> cell_start_, cell_members_, cell_index_, fill_;
  std::vector<Vec3> cell_x_;
  std::vector<double> cell_r_;
  std::vector<std::vector<PairIndex>> found_, found_far_;  // per thread: near (or all) and far pairs
  void index_incident_pairs(std::size_t n_particles);
};

/// O(N²) reference (tests).
std::vector<PairIndex> brute_force_pairs(const Particles& p, const Box& box, double range_nm, double skin_nm);

}  // namespace madem::dem
