#pragma once
// Snapshots of a run for visualisation:
//  * LAMMPS dump text (OVITO, `ITEM: ATOMS id type radius x y z vx vy vz omegax omegay
//    omegaz u_z von_mises coordination`, type = material + 1; nm, m/s = nm/ns, rad/ns — the same numbers in LAMMPS "nano" units);
//  * legacy VTK PolyData (ParaView): one vertex per particle (point data: id, radius, velocity,
//    angular velocity, u_z, von Mises strain, coordination) and one line per pair contact
//    (cell data: f_n signed, > 0 repulsive; |f_s|; bonded; slipping). A contact across the
//    periodic boundary is drawn to the image of its partner (an extra point, `image` = 1).
//    Vertex cells carry zeros in the contact arrays and cell_kind = 0 (contacts: 1).
#include <string>
#include <vector>

#include "madem/dem/engine.hpp"

namespace madem::dem {

struct SnapshotFields {
  std::vector<double> displacement_z_nm;  // since the reference configuration (unwrapped)
  std::vector<double> von_mises_strain;   // affine (Shimizu et al. 2007)
  std::vector<int> coordination;          // pair contacts per particle
};

/// Per-particle fields relative to the reference configuration (wrapped positions and image
/// counters at the reference time); `strain_cutoff_nm` as in atomic_strain().
SnapshotFields snapshot_fields(const Engine& e, const std::vector<Vec3>& reference_position_nm,
                               const std::vector<Eigen::Vector3i>& reference_image, double strain_cutoff_nm);

/// Both writers go through a temporary file renamed into place; throw madem::Error naming the file.
void write_lammps_dump(const std::string& path, const Engine& e, const SnapshotFields& f);
void write_vtk_polydata(const std::string& path, const Engine& e, const SnapshotFields& f, const std::string& title);

}  // namespace madem::dem
