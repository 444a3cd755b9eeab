#pragma once
// Basic types of the DEM engine. Units: madem/units.hpp (nm, ns, fg; nN, aJ, GPa, m/s).
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

#include <cstdint>
#include <vector>

namespace madem::dem {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using ParticleId = std::int64_t;

/// Structure of arrays for the spheres. Indices are stable for a run (no reordering), so
/// pair lists and outputs are deterministic. Mass and inertia follow from radius and density:
/// m = ρ 4/3 π R³, I = (2/5) m R² (solid sphere).
struct Particles {
  std::vector<ParticleId> id;
  std::vector<Vec3> position_nm, velocity, angular_velocity;  // m/s = nm/ns; rad/ns
  std::vector<Vec3> force_nN, torque_aJ;
  std::vector<double> radius_nm, mass_fg, inertia;             // inertia in fg nm²
  std::vector<Eigen::Vector3i> image;                          // periodic image counters (x, y)
  std::vector<int> material;                                   // index into the material list

  std::size_t size() const { return id.size(); }
  void add(ParticleId pid, const Vec3& x, double radius, double density_fg_per_nm3, int mat = 0);
};

}  // namespace madem::dem
