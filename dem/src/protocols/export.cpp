// `export`: a packing to a LAMMPS data file (atom_style sphere, units nano: the same numbers as ours, LAMMPS reading masses as ag and forces as pN — madem/units.hpp)
// and to extended XYZ (OVITO, ASE), with ids, radii, velocities and spins.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "madem/dem/config/protocol_settings.hpp"
#include "madem/dem/io/packing_io.hpp"
#include "madem/dem/protocols/protocols.hpp"
#include "madem/error.hpp"
#include "madem/units.hpp"
#include "../io/output_file.hpp"
#include "run_checks.hpp"

namespace madem::dem {
namespace {
namespace fs = std::filesystem;

}  // namespace

void check_export_inputs(const RunConfig& rc, const ProtocolOptions& opt, config::Document& doc) {
  ExportSettings s;
  if (!checks::attempt(doc, [&] { s = read_export_settings(rc); })) return;
  checks::attempt(doc, [&] { (void)checks::read_packing_at(rc, "export", "packing", s.packing); });
  if (!s.lammps_data.empty()) checks::output_usable(rc, doc, "export", "lammps_data", s.lammps_data, false, opt.reuse());
  if (!s.xyz.empty()) checks::output_usable(rc, doc, "export", "xyz", s.xyz, false, opt.reuse());
  if (!s.xyz.empty() && fs::absolute(s.xyz).lexically_normal() == fs::absolute(s.lammps_data).lexically_normal())
    doc.add_problem(config::ErrorCode::invalid_reference,
                    config_position(rc, rc.root["export"]["xyz"]) + ": export.xyz names the same file as export.lammps_data");
}

int run_export(const RunConfig& rc, const ProtocolOptions& opt) {
  const ExportSettings c = read_export_settings(rc);
  std::vector<std::unique_ptr<io::OutputClaim>> claims;  // locks for the run
  for (const std::string* f : {&c.lammps_data, &c.xyz})
    if (!f->empty()) claims.push_back(std::make_unique<io::OutputClaim>(*f, false, opt.reuse()));
  const PackingFile pf = read_packing(c.packing, rc.particle_density);
  const Particles& p = pf.particles;
  double z_lo = pf.substrate_height_nm, z_hi = pf.substrate_height_nm;
  for (std::size_t k = 0; k < p.size(); ++k) z_hi = std::max(z_hi, p.position_nm[k].z() + p.radius_nm[k]);
  z_hi += c.top_margin_nm;
  char line[512];
  const std::string& data_file = c.lammps_data;
  if (!data_file.empty()) {
    std::string t = "LAMMPS data file from madem-dem export (atom_style sphere, units nano); packing " +
                    c.packing_as_given + "\n\n";
    std::snprintf(line, sizeof line, "%zu atoms\n1 atom types\n\n0 %.17g xlo xhi\n0 %.17g ylo yhi\n%.17g %.17g zlo zhi\n\nAtoms # sphere\n\n",
                  p.size(), pf.box.length_x_nm, pf.box.length_y_nm, z_lo, z_hi);
    t += line;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Vec3& x = p.position_nm[k];
      std::snprintf(line, sizeof line, "%lld 1 %.17g %.17g %.17g %.17g %.17g %d %d 0\n", static_cast<long long>(p.id[k]),
                    2.0 * p.radius_nm[k], rc.particle_density, x.x(), x.y(), x.z(), p.image[k].x(), p.image[k].y());
      t += line;
    }
    t += "\nVelocities\n\n";
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Vec3& v = p.velocity[k];
      const Vec3& w = p.angular_velocity[k];
      std::snprintf(line, sizeof line, "%lld %.17g %.17g %.17g %.17g %.17g %.17g\n", static_cast<long long>(p.id[k]),
                    v.x(), v.y(), v.z(), w.x(), w.y(), w.z());
      t += line;
    }
    write_file_atomically(data_file, t);
    std::printf("wrote %s\n", data_file.c_str());
  }
  const std::string& xyz_file = c.xyz;
  if (!xyz_file.empty()) {
    std::snprintf(line, sizeof line,
                  "%zu\nLattice=\"%.17g 0 0 0 %.17g 0 0 0 %.17g\" Origin=\"0 0 %.17g\" pbc=\"T T F\" "
                  "Properties=id:I:1:radius:R:1:pos:R:3:velo:R:3:omega:R:3 units=\"nm ns\"\n",
                  p.size(), pf.box.length_x_nm, pf.box.length_y_nm, z_hi - z_lo, z_lo);
    std::string t = line;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Vec3 &x = p.position_nm[k], &v = p.velocity[k], &w = p.angular_velocity[k];
      std::snprintf(line, sizeof line, "%lld %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g\n",
                    static_cast<long long>(p.id[k]), p.radius_nm[k], x.x(), x.y(), x.z(), v.x(), v.y(), v.z(), w.x(),
                    w.y(), w.z());
      t += line;
    }
    write_file_atomically(xyz_file, t);
    std::printf("wrote %s\n", xyz_file.c_str());
  }
  return 0;
}

}  // namespace madem::dem
