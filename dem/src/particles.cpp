#include "madem/dem/types.hpp"
#include "madem/units.hpp"

namespace madem::dem {

void Particles::add(ParticleId pid, const Vec3& x, double radius, double density, int mat) {
  id.push_back(pid);
  position_nm.push_back(x);
  velocity.push_back(Vec3::Zero());
  angular_velocity.push_back(Vec3::Zero());
  force_nN.push_back(Vec3::Zero());
  torque_aJ.push_back(Vec3::Zero());
  radius_nm.push_back(radius);
  const double m = density * 4.0 / 3.0 * units::pi * radius * radius * radius;
  mass_fg.push_back(m);
  inertia.push_back(0.4 * m * radius * radius);
  image.push_back(Eigen::Vector3i::Zero());
  material.push_back(mat);
}

}  // namespace madem::dem
