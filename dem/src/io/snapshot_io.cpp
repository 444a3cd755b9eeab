#include "madem/dem/io/snapshot_io.hpp"

#include <cstdio>
#include <sstream>

#include "madem/dem/analysis/atomic_strain.hpp"
#include "output_file.hpp"
#include "madem/error.hpp"

namespace madem::dem {
namespace {

Vec3 unwrapped(const Vec3& x, const Eigen::Vector3i& image, const Box& box) {
  return Vec3(x.x() + image.x() * box.length_x_nm, x.y() + image.y() * box.length_y_nm, x.z());
}

bool drawn(const PairForce& f, const ContactHistory& h) { return f.in_contact || h.bonded; }

}  // namespace

SnapshotFields snapshot_fields(const Engine& e, const std::vector<Vec3>& x_ref, const std::vector<Eigen::Vector3i>& image_ref,
                               double strain_cutoff_nm) {
  const Particles& p = e.particles();
  const std::size_t n = p.size();
  if (x_ref.size() != n || image_ref.size() != n) throw Error("snapshot: reference configuration has another size");
  SnapshotFields f;
  std::vector<Vec3> u(n);
  f.displacement_z_nm.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    u[k] = unwrapped(p.position_nm[k], p.image[k], e.box()) - unwrapped(x_ref[k], image_ref[k], e.box());
    f.displacement_z_nm[k] = u[k].z();
  }
  const auto strain = atomic_strain(x_ref, u, e.box(), strain_cutoff_nm);
  f.von_mises_strain.resize(n);
  for (std::size_t k = 0; k < n; ++k) f.von_mises_strain[k] = strain[k].von_mises;
  f.coordination.assign(n, 0);
  const auto& pairs = e.neighbors().pairs();
  for (std::size_t q = 0; q < pairs.size(); ++q)
    if (e.pair_forces()[q].in_contact) {
      ++f.coordination[pairs[q].i];
      ++f.coordination[pairs[q].j];
    }
  return f;
}

void write_lammps_dump(const std::string& path, const Engine& e, const SnapshotFields& f) {
  const Particles& p = e.particles();
  double z_lo = 0.0, z_hi = 1.0;
  if (p.size() > 0) {
    z_lo = z_hi = p.position_nm[0].z();
    for (std::size_t k = 0; k < p.size(); ++k) {
      z_lo = std::min(z_lo, p.position_nm[k].z() - p.radius_nm[k]);
      z_hi = std::max(z_hi, p.position_nm[k].z() + p.radius_nm[k]);
    }
  }
  if (e.substrate()) z_lo = std::min(z_lo, e.substrate()->height_nm);
  std::ostringstream o;
  o.precision(10);
  o << "ITEM: TIMESTEP\n" << e.step_count() << "\nITEM: NUMBER OF ATOMS\n" << p.size()
    << "\nITEM: BOX BOUNDS pp pp ff\n0 " << e.box().length_x_nm << "\n0 " << e.box().length_y_nm << "\n"
    << z_lo << ' ' << z_hi << "\nITEM: ATOMS id type radius x y z vx vy vz omegax omegay omegaz u_z von_mises coordination\n";
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec3 &x = p.position_nm[k], &v = p.velocity[k], &w = p.angular_velocity[k];
    o << p.id[k] << ' ' << p.material[k] + 1 << ' ' << p.radius_nm[k] << ' ' << x.x() << ' ' << x.y() << ' ' << x.z() << ' ' << v.x() << ' ' << v.y()
      << ' ' << v.z() << ' ' << w.x() << ' ' << w.y() << ' ' << w.z() << ' ' << f.displacement_z_nm[k] << ' '
      << f.von_mises_strain[k] << ' ' << f.coordination[k] << '\n';
  }
  write_file_atomically(path, o.str());
}

void write_vtk_polydata(const std::string& path, const Engine& e, const SnapshotFields& f, const std::string& title) {
  const Particles& p = e.particles();
  const std::size_t n = p.size();
  const auto& pairs = e.neighbors().pairs();
  const auto& forces = e.pair_forces();
  const auto& hist = e.pair_histories();
  // points: the particles, then images of partners across the periodic boundary
  std::vector<Vec3> points(p.position_nm);
  std::vector<std::size_t> point_particle(n);
  for (std::size_t k = 0; k < n; ++k) point_particle[k] = k;
  struct Line {
    std::size_t a, b, q;
  };
  std::vector<Line> lines;
  for (const std::size_t q : e.neighbors().key_order()) {  // (in (i, j) order, whatever the list's runs)
    if (!drawn(forces[q], hist[q])) continue;
    const std::size_t i = pairs[q].i, j = pairs[q].j;
    const Vec3 xj = p.position_nm[i] - e.box().separation(p.position_nm[i], p.position_nm[j]);
    std::size_t b = j;
    if ((xj - p.position_nm[j]).squaredNorm() > 1e-12) {
      b = points.size();
      points.push_back(xj);
      point_particle.push_back(j);
    }
    lines.push_back({i, b, q});
  }
  std::ostringstream o;
  o.precision(10);
  o << "# vtk DataFile Version 3.0\n" << title << "\nASCII\nDATASET POLYDATA\nPOINTS " << points.size() << " double\n";
  for (const Vec3& x : points) o << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
  o << "VERTICES " << n << ' ' << 2 * n << '\n';
  for (std::size_t k = 0; k < n; ++k) o << "1 " << k << '\n';
  o << "LINES " << lines.size() << ' ' << 3 * lines.size() << '\n';
  for (const Line& l : lines) o << "2 " << l.a << ' ' << l.b << '\n';

  o << "POINT_DATA " << points.size() << '\n';
  auto point_scalar = [&](const char* name, const char* type, auto value) {
    o << "SCALARS " << name << ' ' << type << " 1\nLOOKUP_TABLE default\n";
    for (std::size_t m = 0; m < points.size(); ++m) o << value(point_particle[m], m) << '\n';
  };
  auto point_vector = [&](const char* name, const std::vector<Vec3>& v) {
    o << "VECTORS " << name << " double\n";
    for (std::size_t m = 0; m < points.size(); ++m) {
      const Vec3& x = v[point_particle[m]];
      o << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
    }
  };
  point_scalar("id", "long", [&](std::size_t k, std::size_t) { return p.id[k]; });
  point_scalar("radius_nm", "double", [&](std::size_t k, std::size_t) { return p.radius_nm[k]; });
  point_scalar("u_z_nm", "double", [&](std::size_t k, std::size_t) { return f.displacement_z_nm[k]; });
  point_scalar("von_mises_strain", "double", [&](std::size_t k, std::size_t) { return f.von_mises_strain[k]; });
  point_scalar("coordination", "int", [&](std::size_t k, std::size_t) { return f.coordination[k]; });
  point_scalar("image", "int", [&](std::size_t, std::size_t m) { return m < n ? 0 : 1; });
  point_vector("velocity_m_per_s", p.velocity);
  point_vector("angular_velocity_rad_per_ns", p.angular_velocity);

  o << "CELL_DATA " << n + lines.size() << '\n';
  auto cell_scalar = [&](const char* name, const char* type, auto value) {
    o << "SCALARS " << name << ' ' << type << " 1\nLOOKUP_TABLE default\n";
    for (std::size_t k = 0; k < n; ++k) o << "0\n";
    for (const Line& l : lines) o << value(l.q) << '\n';
  };
  o << "SCALARS cell_kind int 1\nLOOKUP_TABLE default\n";
  for (std::size_t k = 0; k < n; ++k) o << "0\n";
  for (std::size_t m = 0; m < lines.size(); ++m) o << "1\n";
  cell_scalar("normal_force_nN", "double", [&](std::size_t q) { return forces[q].normal_force_nN; });
  cell_scalar("sliding_force_nN", "double", [&](std::size_t q) { return forces[q].sliding_force_nN; });
  cell_scalar("bonded", "int", [&](std::size_t q) { return hist[q].bonded ? 1 : 0; });
  cell_scalar("slipping", "int", [&](std::size_t q) { return hist[q].slipping ? 1 : 0; });
  write_file_atomically(path, o.str());
}

}  // namespace madem::dem
