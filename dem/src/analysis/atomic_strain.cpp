#include "madem/dem/analysis/atomic_strain.hpp"

#include <Eigen/LU>
#include <cmath>

namespace madem::dem {

double von_mises_strain(const Mat3& E) {
  const double dxx_yy = E(0, 0) - E(1, 1), dxx_zz = E(0, 0) - E(2, 2), dyy_zz = E(1, 1) - E(2, 2);
  return std::sqrt(E(0, 1) * E(0, 1) + E(0, 2) * E(0, 2) + E(1, 2) * E(1, 2) +
                   (dxx_yy * dxx_yy + dxx_zz * dxx_zz + dyy_zz * dyy_zz) / 6.0);
}

std::vector<AtomicStrain> atomic_strain(const std::vector<Vec3>& x0, const std::vector<Vec3>& u, const Box& box,
                                        double cutoff) {
  const std::size_t n = x0.size();
  std::vector<AtomicStrain> out(n);
  if (n == 0) return out;
  // cell grid over the reference configuration (periodic in x, y)
  double z_lo = x0[0].z(), z_hi = z_lo;
  for (const Vec3& x : x0) {
    z_lo = std::min(z_lo, x.z());
    z_hi = std::max(z_hi, x.z());
  }
  const int nx = std::max(1, static_cast<int>(box.length_x_nm / cutoff));
  const int ny = std::max(1, static_cast<int>(box.length_y_nm / cutoff));
  const int nz = std::max(1, static_cast<int>((z_hi - z_lo) / cutoff) + 1);
  auto cell = [&](const Vec3& x, int& cx, int& cy, int& cz) {
    cx = std::min(nx - 1, std::max(0, static_cast<int>(std::floor(x.x() / (box.length_x_nm / nx)))));
    cy = std::min(ny - 1, std::max(0, static_cast<int>(std::floor(x.y() / (box.length_y_nm / ny)))));
    cz = std::min(nz - 1, std::max(0, static_cast<int>(std::floor((x.z() - z_lo) / cutoff))));
  };
  std::vector<std::vector<std::uint32_t>> cells(static_cast<std::size_t>(nx) * ny * nz);
  for (std::size_t k = 0; k < n; ++k) {
    int cx, cy, cz;
    cell(x0[k], cx, cy, cz);
    cells[(static_cast<std::size_t>(cz) * ny + cy) * nx + cx].push_back(static_cast<std::uint32_t>(k));
  }
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
    int cx, cy, cz;
    cell(x0[i], cx, cy, cz);
    Mat3 V = Mat3::Zero(), W = Mat3::Zero();
    int count = 0;
    double d0_sq = 0.0;
    for (int dz = -1; dz <= 1; ++dz) {
      const int kz = cz + dz;
      if (kz < 0 || kz >= nz) continue;
      for (int dy = (ny < 3 ? 0 : -1); dy <= (ny < 3 ? ny - 1 : 1); ++dy)
        for (int dx = (nx < 3 ? 0 : -1); dx <= (nx < 3 ? nx - 1 : 1); ++dx) {
          const int kx = nx < 3 ? dx : (cx + dx + nx) % nx, ky = ny < 3 ? dy : (cy + dy + ny) % ny;
          for (std::uint32_t j : cells[(static_cast<std::size_t>(kz) * ny + ky) * nx + kx]) {
            if (j == static_cast<std::uint32_t>(i)) continue;
            const Vec3 d0 = box.separation(x0[j], x0[i]);
            if (d0.squaredNorm() >= cutoff * cutoff) continue;
            const Vec3 d = d0 + u[j] - u[i];
            V += d0 * d0.transpose();
            W += d * d0.transpose();
            d0_sq += d0.squaredNorm();
            ++count;
          }
        }
    }
    AtomicStrain& s = out[static_cast<std::size_t>(i)];
    if (count < 3 || std::fabs(V.determinant()) < 1e-12 * d0_sq * d0_sq * d0_sq) continue;
    const Mat3 F = W * V.inverse();
    const Mat3 E = 0.5 * (F.transpose() * F - Mat3::Identity());
    s.von_mises = von_mises_strain(E);
    s.volumetric = E.trace() / 3.0;
    s.valid = true;
  }
  return out;
}

}  // namespace madem::dem
