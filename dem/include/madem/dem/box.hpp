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
    d.x() -= length_x_nm * std::nearbyint(d.x() / length_x_nm);
    d.y() -= length_y_nm * std::nearbyint(d.y() / length_y_nm);
    return d;
  }
  /// Wraps x into [0, L) in x and y, counting crossings in `image`.
  void wrap(Vec3& x, Eigen::Vector3i& image) const {
    const double fx = std::floor(x.x() / length_x_nm), fy = std::floor(x.y() / length_y_nm);
    if (fx != 0.0) { x.x() -= fx * length_x_nm; image.x() += static_cast<int>(fx); }
    if (fy != 0.0) { x.y() -= fy * length_y_nm; image.y() += static_cast<int>(fy); }
  }
};

}  // namespace madem::dem
