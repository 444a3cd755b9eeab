#pragma once
// Verlet half list built from a cell list, with a skin (Allen & Tildesley §5.3).
// A pair (i < j) is listed if |x_i − x_j| < R_i + R_j + range + skin, where `range` covers
// the largest separation at which the contact law acts (adhesive pull-off distance, table
// cutoff). Rebuild when any particle moved more than skin/2 since the last build. Pairs are
// sorted by (i, j), so the list — and everything summed over it — is deterministic.
// O(N) per build; periodic in x and y through the Box's minimum image.
#include <cstdint>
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
  void build(const Particles& p, const Box& box);
  bool needs_rebuild(const Particles& p, const Box& box) const;
  /// Reinstates a list saved from build() (checkpoints): the pairs (sorted) and the positions
  /// at that build, so the rebuild criterion fires at the same step as in the original run.
  void restore(std::size_t n_particles, std::vector<PairIndex> pairs, std::vector<Vec3> position_at_build,
               std::size_t n_builds);
  const std::vector<Vec3>& position_at_build() const { return position_at_build_; }
  const std::vector<PairIndex>& pairs() const { return pairs_; }
  /// Pairs containing particle k, as indices into pairs(), ascending (CSR).
  const std::uint32_t* incident_begin(std::size_t k) const { return incident_.data() + offset_[k]; }
  const std::uint32_t* incident_end(std::size_t k) const { return incident_.data() + offset_[k + 1]; }
  /// Splits k's incident pairs: [begin, split) hold k as j, [split, end) hold k as i.
  const std::uint32_t* incident_split(std::size_t k) const { return incident_.data() + split_[k]; }
  std::size_t n_builds() const { return n_builds_; }
  double skin_nm() const { return skin_; }
  double range_nm() const { return range_; }

 private:
  double range_, skin_;
  std::vector<PairIndex> pairs_;
  std::vector<std::uint32_t> incident_, offset_, split_;
  std::vector<Vec3> position_at_build_;
  std::size_t n_builds_ = 0;
  // a build's working arrays, kept with their capacity between builds (fresh allocations page-
  // fault: bench/RESULTS.md)
  std::vector<std::uint32_t> cell_start_, cell_members_, cell_index_, fill_;
  std::vector<Vec3> cell_x_;
  std::vector<double> cell_r_;
  std::vector<std::vector<PairIndex>> found_;
  void index_incident_pairs(std::size_t n_particles);
};

/// O(N²) reference (tests).
std::vector<PairIndex> brute_force_pairs(const Particles& p, const Box& box, double range_nm, double skin_nm);

}  // namespace madem::dem
