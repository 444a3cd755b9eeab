#pragma once
// Memory order of particles along a space-filling curve (Morton / Z order of cells of one
// largest diameter), as LAMMPS's `atom_modify sort` does: the two particles of a pair then
// sit close in memory, and with the pair loop split into contiguous halves per thread each
// thread mostly reads particles that it also integrates (on a 2-core VM, 2 threads on the
// packing in its preparation order ran slower than 1 thread; sorted, 1.3–1.7× faster than 1 —
// bench/RESULTS.md).
// A permutation only: the physics does not depend on it; sums follow the new order, so the
// round-off does (reproducibly: the order is a pure function of the positions and radii).
#include <cstddef>
#include <vector>

#include "madem/dem/box.hpp"
#include "madem/dem/types.hpp"

namespace madem::dem {

/// Indices of `p` in Morton order of cells of edge max(2 R) (x, y over the periodic box,
/// z from the lowest particle); ties (same cell) keep their current order.
std::vector<std::size_t> spatial_order(const Particles& p);

/// `p` reordered: out[k] = p[order[k]], every per-particle field.
Particles permuted(const Particles& p, const std::vector<std::size_t>& order);
/// Per-particle values reordered the same way (out[k] = v[order[k]]); empty stays empty.
template <class T>
std::vector<T> permuted(const std::vector<T>& v, const std::vector<std::size_t>& order) {
  std::vector<T> out;
  if (v.empty()) return out;
  out.reserve(order.size());
  for (std::size_t k : order) out.push_back(v.at(k));
  return out;
}

}  // namespace madem::dem
