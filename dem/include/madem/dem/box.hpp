#pragma once
// Simulation domain: periodic in x and y (minimum image), open in z.
#include <cmath>

#include "madem/dem/types.hpp"

namespace madem::dem {

struct Box {
  double length_x_nm = 0.0, length_y_nm = 0.0;  // periods; origin at (0, 0)

  /// Minimum-image separation vector a − b.
  Vec3 separation(const Vec3& a, const Vec3& b) const {
    Vec3 d = a - b;
    d.x() = minimum_image(d.x(), length_x_nm);
    d.y() = minimum_image(d.y(), length_y_nm);
    return d;
  }
  /// d shifted once by ±L towards [−L/2, L/2], as selects (no branch): minimum_image itself,
  /// the same operations, for |d| < 1.5 L (differences of wrapped positions).
  static double minimum_image_one_shift(double d, double L) {
    const double half = 0.5 * L;
    return d > half ? d - L : (d < -half ? d + L : d);
  }
  /// d − L·nearbyint(d/L): one comparison for wrapped positions (|d| < 1.5 L), the rounding
  /// call (not inlined without SSE4.1) only beyond that.
  static double minimum_image(double d, double L) {
    const double half = 0.5 * L;
    if (d > half) {
      d -= L;
      if (d > half) d -= L * std::nearbyint(d / L);
    } else if (d < -half) {
      d += L;
      if (d < -half) d -= L * std::nearbyint(d / L);
    }
    return d;
  }
  /// Wraps x into [0, L) in x and y, counting crossings in `image`.
  void wrap(Vec3& x, Eigen::Vector3i& image) const {
    wrap_axis(x.x(), image.x(), length_x_nm);
    wrap_axis(x.y(), image.y(), length_y_nm);
  }
  /// x −= L·floor(x/L). For 0 ≤ x < L nothing moves: the double below L is at most
  /// L(1 − 2⁻⁵³), so x/L rounds below 1 and floor gives 0 — that test first, without the
  /// division (the same results everywhere).
  /// A NaN x stays NaN, its image count as it was (a NaN, or a count beyond an int, converted to
  /// int would be undefined behaviour: UBSan, 2026-12-25).
  static void wrap_axis(double& x, int& image, double L) {
    if (x >= 0.0 && x < L) return;
    const double f = std::floor(x / L);
    if (f != 0.0) {
      x -= f * L;
      if (std::fabs(f) <= 2147483647.0) image += static_cast<int>(f);
    }
  }
};

}  // namespace madem::dem
