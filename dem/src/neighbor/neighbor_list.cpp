#include "madem/dem/neighbor/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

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
    auto periodic_cell = [](double x, double h, int n_c) {  // the cell of x's image in [0, L)
      const double f = std::floor(x / h);
      return std::min(n_c - 1, std::max(0, static_cast<int>(f - n_c * std::floor(f / n_c))));
    };
    auto cell_of = [&](const Vec3& x, int& cx, int& cy, int& cz) {
      cx = periodic_cell(x.x(), hx, nx);
      cy = periodic_cell(x.y(), hy, ny);
      cz = std::min(nz - 1, std::max(0, static_cast<int>(std::floor((x.z() - z_lo) / cutoff))));
    };
    // counting sort of particles into cells (the buffers keep their capacity between builds)
    const std::size_t n_cells = static_cast<std::size_t>(nx) * ny * nz;
    cell_start_.assign(n_cells + 1, 0);
    cell_members_.resize(n);
    cell_index_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      int cx, cy, cz;
      cell_of(p.position_nm[k], cx, cy, cz);
      cell_index_[k] = static_cast<std::uint32_t>((cz * ny + cy) * nx + cx);
      ++cell_start_[cell_index_[k] + 1];
    }
    for (std::size_t c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
    fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t k = 0; k < n; ++k) cell_members_[fill_[cell_index_[k]]++] = static_cast<std::uint32_t>(k);
    // neighbouring cells (distinct, periodic in y; not in z); with fewer than 3 cells along a
    // periodic axis every cell is a neighbour once
    auto neighbours_1d = [](int c, int n_c, bool periodic, int (&out)[3]) {
      int m = 0;
      if (periodic && n_c < 3) {
        for (int k = 0; k < n_c; ++k) out[m++] = k;
        return m;
      }
      for (int d = -1; d <= 1; ++d) {
        int k = c + d;
        if (periodic) k = (k + n_c) % n_c;
        else if (k < 0 || k >= n_c) continue;
        out[m++] = k;
      }
      return m;
    };
    // along x (periodic, the fastest cell index) the neighbouring cells of a row are one run of
    // members, two where they wrap: [first, last) cell ranges within the row
    auto row_ranges = [nx](int c, int (&first)[2], int (&last)[2]) {
      if (nx < 3) {
        first[0] = 0, last[0] = nx;
        return 1;
      }
      if (c == 0) {
        first[0] = 0, last[0] = 2, first[1] = nx - 1, last[1] = nx;
        return 2;
      }
      if (c == nx - 1) {
        first[0] = 0, last[0] = 1, first[1] = nx - 2, last[1] = nx;
        return 2;
      }
      first[0] = c - 1, last[0] = c + 2;
      return 1;
    };
    // the candidates' positions and radii in cell order (a cell's members contiguous); with
    // positions wrapped into the box (as the engine keeps them; here within 0.2 L of it),
    // |x_i − x_j| < 1.5 L along x and y, where Box::minimum_image is one shift by ±L, taken
    // without a branch; else minimum_image itself
    cell_x_.resize(n);
    cell_r_.resize(n);
    const double Lx = box.length_x_nm, Ly = box.length_y_nm;
    bool wrapped = true;
    for (std::size_t m = 0; m < n; ++m) {
      const std::uint32_t k = cell_members_[m];
      cell_x_[m] = p.position_nm[k];
      cell_r_[m] = p.radius_nm[k];
      const Vec3& x = cell_x_[m];
      wrapped = wrapped && std::abs(x.x() - 0.5 * Lx) <= 0.7 * Lx && std::abs(x.y() - 0.5 * Ly) <= 0.7 * Ly;
    }
    const std::uint32_t* cell_start = cell_start_.data();
    const std::uint32_t* cell_members = cell_members_.data();
    const Vec3* cell_x = cell_x_.data();
    const double* cell_r = cell_r_.data();
    auto image = [wrapped](double d, double L) {
      return wrapped ? Box::minimum_image_one_shift(d, L) : Box::minimum_image(d, L);
    };
    // the search runs over contiguous ranges of i, one per thread, each into its own list,
    // each i's partners sorted by j (a few to a dozen: insertion sort); the lists joined in
    // range order are the list sorted by (i, j), whatever the number of threads
#pragma omp parallel if (static_cast<std::ptrdiff_t>(n) > light_parallel_min)
    {
      const std::pair<int, int> team = thread_and_team();  // (not a structured binding: clang 14 does not
      const int t = team.first, n_threads = team.second;   // let the `single` region below refer to one)
#pragma omp single
      {
        found_.resize(static_cast<std::size_t>(n_threads));
        found_far_.resize(static_cast<std::size_t>(n_threads));
      }
      std::vector<PairIndex>& out = found_[static_cast<std::size_t>(t)];
      std::vector<PairIndex>& out_far = found_far_[static_cast<std::size_t>(t)];
      out.clear();
      out_far.clear();
      const bool split = near_gap_ > -std::numeric_limits<double>::infinity();
      std::vector<std::uint32_t> partners(n);  // i's partners (at most n)
      int ay[3], az[3], x_first[2], x_last[2];
      const auto [i_begin, i_end] = thread_share(n);
      for (std::size_t i = i_begin; i < i_end; ++i) {
        const int c_i = static_cast<int>(cell_index_[i]);
        const int n_x = row_ranges(c_i % nx, x_first, x_last);
        const int n_ay = neighbours_1d((c_i / nx) % ny, ny, true, ay);
        const int n_az = neighbours_1d(c_i / (nx * ny), nz, false, az);
        const Vec3 x_i = p.position_nm[i];
        const double R_i = p.radius_nm[i];
        std::uint32_t* found = partners.data();
        std::size_t n_found = 0;
        for (int a = 0; a < n_az; ++a)
          for (int b = 0; b < n_ay; ++b)
            for (int e = 0; e < n_x; ++e) {
              const std::size_t row = static_cast<std::size_t>((az[a] * ny + ay[b]) * nx);
              const std::uint32_t m_end = cell_start[row + static_cast<std::size_t>(x_last[e])];
              for (std::uint32_t m = cell_start[row + static_cast<std::size_t>(x_first[e])]; m < m_end; ++m) {
                // Box::separation(x_i, x_j).squaredNorm() < reach² and j > i, as one test kept
                // without a branch (j > i alone holds for half the candidates, at random)
                const std::uint32_t j = cell_members[m];
                const double dx = image(x_i.x() - cell_x[m].x(), Lx), dy = image(x_i.y() - cell_x[m].y(), Ly);
                const double dz = x_i.z() - cell_x[m].z();
                const double reach = R_i + cell_r[m] + range_ + skin_;
                const bool listed = (j > i) & (dx * dx + dy * dy + dz * dz < reach * reach);
                found[n_found] = j;
                n_found += listed ? 1 : 0;
              }
            }
        for (std::size_t u = 1; u < n_found; ++u)  // (by j)
          for (std::size_t v = u; v > 0 && found[v] < found[v - 1]; --v) std::swap(found[v], found[v - 1]);
        for (std::size_t u = 0; u < n_found; ++u) {
          const std::uint32_t j = found[u];
          bool near = true;
          if (split) {  // the gap below the near gap (the same separation as the search's)
            const Vec3& x_j = p.position_nm[j];
            const double dx = image(x_i.x() - x_j.x(), Lx), dy = image(x_i.y() - x_j.y(), Ly);
            const double dz = x_i.z() - x_j.z();
            const double reach = R_i + p.radius_nm[j] + near_gap_;
            near = reach > 0.0 && dx * dx + dy * dy + dz * dz < reach * reach;
          }
          (near ? out : out_far).push_back({static_cast<std::uint32_t>(i), j});
        }
      }
    }
    // the threads' lists joined in range order — segment by segment its near pairs, then its far
    // ones: each run sorted by (i, j), whatever the number of threads — and the key order, each
    // segment's two runs merged
    std::size_t total = 0;
    for (const auto* lists : {&found_, &found_far_})
      for (const auto& list : *lists) total += list.size();
    pairs_.resize(total);
    key_order_.resize(total);
    const std::size_t n_threads = found_.size();
    std::vector<std::size_t> near_at(n_threads, 0), far_at(n_threads, 0);
    auto append_run = [&](std::vector<std::vector<PairIndex>>& lists, std::vector<std::size_t>& at, std::uint32_t i_end,
                          std::size_t& o) {
      for (std::size_t t = 0; t < n_threads; ++t)
        for (const std::vector<PairIndex>& l = lists[t]; at[t] < l.size() && l[at[t]].i < i_end; ++at[t])
          pairs_[o++] = l[at[t]];
    };
    std::size_t o = 0;
    in_key_order_ = true;
    for (std::size_t i0 = 0; i0 < n; i0 += segment_particles) {
      const std::uint32_t i_end = static_cast<std::uint32_t>(std::min(n, i0 + segment_particles));
      const std::size_t first = o;
      append_run(found_, near_at, i_end, o);
      const std::size_t mid = o;
      append_run(found_far_, far_at, i_end, o);
      for (std::size_t a = first, b = mid, k = first; k < o; ++k) {
        const bool near_first = b == o || (a < mid && pairs_[a] < pairs_[b]);
        key_order_[k] = static_cast<std::uint32_t>(near_first ? a++ : b++);
        in_key_order_ = in_key_order_ && key_order_[k] == k;
      }
    }
  } else {
    key_order_.clear();
    in_key_order_ = true;
  }
  index_incident_pairs(n);
  position_at_build_ = p.position_nm;
  ++n_builds_;
}

// The incidence lists (CSR), in key order.
void NeighborList::index_incident_pairs(std::size_t n) {
  offset_.assign(n + 1, 0);
  for (const auto& pr : pairs_) {
    ++offset_[pr.i + 1];
    ++offset_[pr.j + 1];
  }
  for (std::size_t k = 0; k < n; ++k) offset_[k + 1] += offset_[k];
  incident_.resize(offset_[n]);
  fill_.assign(offset_.begin(), offset_.end() - 1);
  for (const std::uint32_t q : key_order_) {
    incident_[fill_[pairs_[q].i]++] = q;
    incident_[fill_[pairs_[q].j]++] = q;
  }
  // in key order pairs run by i and i < j, so every pair holding k as j (its i < k) precedes
  // every pair holding k as i: the j-role entries come first
  split_.assign(n, 0);
  for (const auto& pr : pairs_) ++split_[pr.j];
  for (std::size_t k = 0; k < n; ++k) split_[k] += offset_[k];
}

void NeighborList::restore(std::size_t n, std::vector<PairIndex> pairs, std::vector<Vec3> position_at_build,
                           std::size_t n_builds) {
  if (position_at_build.size() != n) throw std::invalid_argument("neighbour list: restored state does not match the particles");
  for (const auto& pr : pairs)
    if (!(pr.i < pr.j && pr.j < n)) throw std::invalid_argument("neighbour list: restored pair out of range");
  // the key order by sorting (a restore is rare); no pair twice
  std::vector<std::uint32_t> order(pairs.size());
  for (std::size_t q = 0; q < order.size(); ++q) order[q] = static_cast<std::uint32_t>(q);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return pairs[a] < pairs[b]; });
  bool sorted = true;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k > 0 && pairs[order[k - 1]] == pairs[order[k]])
      throw std::invalid_argument("neighbour list: a restored pair is listed twice");
    sorted = sorted && order[k] == k;
  }
  pairs_ = std::move(pairs);
  key_order_ = std::move(order);
  in_key_order_ = sorted;
  index_incident_pairs(n);
  position_at_build_ = std::move(position_at_build);
  n_builds_ = n_builds;
}

std::ptrdiff_t NeighborList::find(const PairIndex& key) const {
  const auto it = std::lower_bound(key_order_.begin(), key_order_.end(), key,
                                   [&](std::uint32_t q, const PairIndex& k) { return pairs_[q] < k; });
  return it != key_order_.end() && pairs_[*it] == key ? static_cast<std::ptrdiff_t>(*it) : -1;
}

bool NeighborList::needs_rebuild(const Particles& p, const Box& box) const {
  if (position_at_build_.size() != p.size()) return true;
  const double limit = 0.25 * skin_ * skin_;  // (skin/2)²
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
  // The largest squared displacement since the build, as lanes: wrapped positions differ by
  // less than 1.5 L along x and y, where Box::minimum_image is one shift by ±L; a larger
  // difference (positions not wrapped) counts as far and the exact test below decides.
  // (In parallel from light_parallel_min particles: serial, it was 3 % of a 2-thread step at
  // 4000 particles.)
  const double* __restrict x = reinterpret_cast<const double*>(p.position_nm.data());
  const double* __restrict x0 = reinterpret_cast<const double*>(position_at_build_.data());
  const double Lx = box.length_x_nm, Ly = box.length_y_nm;
  double largest = 0.0;
  bool far = false;
#pragma omp parallel for simd schedule(static) reduction(max : largest) reduction(|| : far) \
    if (n > light_parallel_min)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const double raw_x = x[3 * k] - x0[3 * k], raw_y = x[3 * k + 1] - x0[3 * k + 1];
    far = far || !(std::abs(raw_x) < 1.5 * Lx) || !(std::abs(raw_y) < 1.5 * Ly);
    const double dx = Box::minimum_image_one_shift(raw_x, Lx), dy = Box::minimum_image_one_shift(raw_y, Ly);
    const double dz = x[3 * k + 2] - x0[3 * k + 2];
    largest = std::max(largest, dx * dx + dy * dy + dz * dz);
  }
  if (!far) return largest > limit;
  for (std::ptrdiff_t k = 0; k < n; ++k)
    if (box.separation(p.position_nm[k], position_at_build_[k]).squaredNorm() > limit) return true;
  return false;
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
