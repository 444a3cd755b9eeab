#include "madem/dem/neighbor/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "madem/dem/parallel.hpp"

namespace madem::dem {

void NeighborList::build(const Particles& p, const Box& box) {
  const std::size_t n = p.size();
  pairs_.clear();
  if (n > 0) {
    const double r_max = *std::max_element(p.radius_nm.begin(), p.radius_nm.end());
    const double cutoff = 2.0 * r_max + range_ + skin_;
    if (box.length_x_nm < 2.0 * cutoff || box.length_y_nm < 2.0 * cutoff)
      throw std::runtime_error("neighbour list: periodic box (" + std::to_string(box.length_x_nm) + " x " +
                               std::to_string(box.length_y_nm) + " nm) must exceed twice the cutoff " +
                               std::to_string(cutoff) + " nm");
    double z_lo = p.position_nm[0].z(), z_hi = z_lo;
    for (const Vec3& x : p.position_nm) {
      z_lo = std::min(z_lo, x.z());
      z_hi = std::max(z_hi, x.z());
    }
    const int nx = std::max(1, static_cast<int>(box.length_x_nm / cutoff));
    const int ny = std::max(1, static_cast<int>(box.length_y_nm / cutoff));
    const int nz = std::max(1, static_cast<int>((z_hi - z_lo) / cutoff) + 1);
    const double hx = box.length_x_nm / nx, hy = box.length_y_nm / ny;
    auto cell_of = [&](const Vec3& x, int& cx, int& cy, int& cz) {
      cx = std::min(nx - 1, std::max(0, static_cast<int>(std::floor(x.x() / hx))));
      cy = std::min(ny - 1, std::max(0, static_cast<int>(std::floor(x.y() / hy))));
      cz = std::min(nz - 1, std::max(0, static_cast<int>(std::floor((x.z() - z_lo) / cutoff))));
    };
    // counting sort of particles into cells
    const std::size_t n_cells = static_cast<std::size_t>(nx) * ny * nz;
    std::vector<std::uint32_t> cell_start(n_cells + 1, 0), cell_members(n);
    std::vector<std::uint32_t> cell_index(n);
    for (std::size_t k = 0; k < n; ++k) {
      int cx, cy, cz;
      cell_of(p.position_nm[k], cx, cy, cz);
      cell_index[k] = static_cast<std::uint32_t>((cz * ny + cy) * nx + cx);
      ++cell_start[cell_index[k] + 1];
    }
    for (std::size_t c = 0; c < n_cells; ++c) cell_start[c + 1] += cell_start[c];
    {
      std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
      for (std::size_t k = 0; k < n; ++k) cell_members[fill[cell_index[k]]++] = static_cast<std::uint32_t>(k);
    }
    // neighbouring cells (distinct, periodic in x/y); with fewer than 3 cells along a
    // periodic axis every cell is a neighbour once
    auto neighbours_1d = [](int c, int n_c, bool periodic, std::vector<int>& out) {
      out.clear();
      if (periodic && n_c < 3) {
        for (int k = 0; k < n_c; ++k) out.push_back(k);
        return;
      }
      for (int d = -1; d <= 1; ++d) {
        int k = c + d;
        if (periodic) k = (k + n_c) % n_c;
        else if (k < 0 || k >= n_c) continue;
        out.push_back(k);
      }
    };
    // the search runs over contiguous ranges of i, one per thread, each into its own list;
    // the lists are joined in range order and sorted, so the result does not depend on the
    // number of threads
    std::vector<std::vector<PairIndex>> found;
#pragma omp parallel if (static_cast<std::ptrdiff_t>(n) > light_parallel_min)
    {
      const auto [t, n_threads] = thread_and_team();
#pragma omp single
      found.resize(static_cast<std::size_t>(n_threads));
      std::vector<PairIndex>& out = found[static_cast<std::size_t>(t)];
      std::vector<int> ax, ay, az;
      const auto [i_begin, i_end] = thread_share(n);
      for (std::size_t i = i_begin; i < i_end; ++i) {
        int cx, cy, cz;
        cell_of(p.position_nm[i], cx, cy, cz);
        neighbours_1d(cx, nx, true, ax);
        neighbours_1d(cy, ny, true, ay);
        neighbours_1d(cz, nz, false, az);
        for (int kz : az)
          for (int ky : ay)
            for (int kx : ax) {
              const std::size_t c = static_cast<std::size_t>((kz * ny + ky) * nx + kx);
              for (std::uint32_t m = cell_start[c]; m < cell_start[c + 1]; ++m) {
                const std::uint32_t j = cell_members[m];
                if (j <= i) continue;
                const double reach = p.radius_nm[i] + p.radius_nm[j] + range_ + skin_;
                if (box.separation(p.position_nm[i], p.position_nm[j]).squaredNorm() < reach * reach)
                  out.push_back({static_cast<std::uint32_t>(i), j});
              }
            }
      }
    }
    for (const auto& list : found) pairs_.insert(pairs_.end(), list.begin(), list.end());
    std::sort(pairs_.begin(), pairs_.end());
  }
  index_incident_pairs(n);
  position_at_build_ = p.position_nm;
  ++n_builds_;
}

// incidence lists (CSR), ascending pair index per particle
void NeighborList::index_incident_pairs(std::size_t n) {
  offset_.assign(n + 1, 0);
  for (const auto& pr : pairs_) {
    ++offset_[pr.i + 1];
    ++offset_[pr.j + 1];
  }
  for (std::size_t k = 0; k < n; ++k) offset_[k + 1] += offset_[k];
  incident_.resize(offset_[n]);
  std::vector<std::uint32_t> fill(offset_.begin(), offset_.end() - 1);
  for (std::uint32_t q = 0; q < pairs_.size(); ++q) {
    incident_[fill[pairs_[q].i]++] = q;
    incident_[fill[pairs_[q].j]++] = q;
  }
  // pairs are sorted by i and i < j, so every pair holding k as j (its i < k) precedes every
  // pair holding k as i: the j-role entries come first
  split_.assign(n, 0);
  for (const auto& pr : pairs_) ++split_[pr.j];
  for (std::size_t k = 0; k < n; ++k) split_[k] += offset_[k];
}

void NeighborList::restore(std::size_t n, std::vector<PairIndex> pairs, std::vector<Vec3> position_at_build,
                           std::size_t n_builds) {
  if (position_at_build.size() != n || !std::is_sorted(pairs.begin(), pairs.end()))
    throw std::invalid_argument("neighbour list: restored state does not match the particles");
  for (const auto& pr : pairs)
    if (!(pr.i < pr.j && pr.j < n)) throw std::invalid_argument("neighbour list: restored pair out of range");
  pairs_ = std::move(pairs);
  position_at_build_ = std::move(position_at_build);
  n_builds_ = n_builds;
  index_incident_pairs(n);
}

bool NeighborList::needs_rebuild(const Particles& p, const Box& box) const {
  if (position_at_build_.size() != p.size()) return true;
  const double limit = 0.25 * skin_ * skin_;  // (skin/2)²
  bool moved = false;
  // (in parallel from light_parallel_min particles: serial, it was 3 % of a 2-thread step at
  // 4000 particles)
#pragma omp parallel for schedule(static) reduction(|| : moved) \
    if (static_cast<std::ptrdiff_t>(p.size()) > light_parallel_min)
  for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(p.size()); ++k)
    moved = moved || box.separation(p.position_nm[k], position_at_build_[k]).squaredNorm() > limit;
  return moved;
}

std::vector<PairIndex> brute_force_pairs(const Particles& p, const Box& box, double range, double skin) {
  std::vector<PairIndex> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double reach = p.radius_nm[i] + p.radius_nm[j] + range + skin;
      if (box.separation(p.position_nm[i], p.position_nm[j]).squaredNorm() < reach * reach)
        out.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
    }
  return out;
}

}  // namespace madem::dem
