#pragma once
// Packing files (HDF5): particles, box, substrate, contact histories and bond states, so an
// indentation starts from the relaxed, bonded state. Layout:
//   (from 1.2 sealed: the SHA-256 of the file in its user block, sealed_file.hpp; 1.0 and 1.1
//   files, unsealed, still read)
//   /            format "madem-packing", format_version "1.2", creator, creator_version,
//                git_commit, created_utc, input_config (resolved YAML), table_file, table_sha256
//   /box         attributes length_x_nm, length_y_nm, substrate_height_nm
//   /particles   id (1), radius (nm), position (nm, n×3), velocity (m/s, n×3),
//                angular_velocity (rad ns-1, n×3), image (1, n×3)
//   /contacts    id_i, id_j (1), bonded (1), sliding_force (nN, n×3),
//                rolling_displacement (nm, n×3), twist_angle (rad), stored (aJ, n×3);
//                since 1.1 also slipping, compressive, has_previous (1), previous_approach (nm),
//                previous_normal_force (nN), previous_normal_energy (aJ) — 1.0 files still read
//   /substrate_contacts  same per particle (id_j = −1)
//   /statistics  attributes of the preparation (packing fraction, coordination, …)
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "madem/dem/engine.hpp"

namespace madem::dem {

struct PackingFile {
  Particles particles;
  Box box;
  double substrate_height_nm = 0.0;
  std::vector<PairHistoryRecord> pair_histories;
  std::vector<ContactHistory> substrate_histories;  // per particle (may be empty)
  std::string input_config, table_file, table_sha256, created_utc, git_commit, creator;
  std::map<std::string, double> statistics;
};

void write_packing(const PackingFile& p, const std::string& path);
/// Reads and checks a packing; density sets masses (fg/nm³).
PackingFile read_packing(const std::string& path, double density);

/// The packing with its particles (and substrate histories) in spatial_order — the order the
/// runs use (neighbor/spatial_order.hpp); pair histories are keyed by id and stay as they are.
PackingFile in_spatial_order(PackingFile p);

/// SHA-256 of a file's bytes (after its first `skip_bytes`), as 64 hex digits.
std::string sha256_of_file(const std::string& path, std::uintmax_t skip_bytes = 0);
/// SHA-256 of `bytes`, as 64 hex digits.
std::string sha256_of_bytes(std::string_view bytes);

}  // namespace madem::dem
