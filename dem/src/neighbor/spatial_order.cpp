#include "madem/dem/neighbor/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>

namespace madem::dem {
namespace {

// The low 21 bits of v, spread to every third bit (Morton interleaving of three 21-bit keys).
std::uint64_t spread_bits(std::uint64_t v) {
  std::uint64_t x = v & 0x1fffffull;
  x = (x | x << 32) & 0x1f00000000ffffull;
  x = (x | x << 16) & 0x1f0000ff0000ffull;
  x = (x | x << 8) & 0x100f00f00f00f00full;
  x = (x | x << 4) & 0x10c30c30c30c30c3ull;
  x = (x | x << 2) & 0x1249249249249249ull;
  return x;
}

}  // namespace

std::vector<std::size_t> spatial_order(const Particles& p) {
  const std::size_t n = p.size();
  double cell = 0.0, z_min = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    cell = std::max(cell, 2.0 * p.radius_nm[k]);
    z_min = k == 0 ? p.position_nm[k].z() : std::min(z_min, p.position_nm[k].z());
  }
  std::vector<std::pair<std::uint64_t, std::size_t>> key(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 x = p.position_nm[k] - Vec3(0.0, 0.0, z_min);
    auto c = [&](double v) { return static_cast<std::uint64_t>(cell > 0.0 ? std::max(0.0, std::floor(v / cell)) : 0.0); };
    key[k] = {spread_bits(c(x.x())) | spread_bits(c(x.y())) << 1 | spread_bits(c(x.z())) << 2, k};
  }
  std::stable_sort(key.begin(), key.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = key[k].second;
  return order;
}

Particles permuted(const Particles& p, const std::vector<std::size_t>& order) {
  if (order.size() != p.size()) throw std::invalid_argument("permuted: order has the wrong size");
  Particles out;
  out.id = permuted(p.id, order);
  out.position_nm = permuted(p.position_nm, order);
  out.velocity = permuted(p.velocity, order);
  out.angular_velocity = permuted(p.angular_velocity, order);
  out.force_nN = permuted(p.force_nN, order);
  out.torque_aJ = permuted(p.torque_aJ, order);
  out.radius_nm = permuted(p.radius_nm, order);
  out.mass_fg = permuted(p.mass_fg, order);
  out.inertia = permuted(p.inertia, order);
  out.image = permuted(p.image, order);
  out.material = permuted(p.material, order);
  return out;
}

}  // namespace madem::dem
