#pragma once
// Internal helpers of the DEM's HDF5 files (packings, checkpoints): Vec3 arrays as n×3
// matrices, and contact histories as one dataset per field.
#include <cstdint>
#include <string>
#include <vector>

#include "madem/dem/contact/geometry.hpp"
#include "madem/hdf5/h5.hpp"

namespace madem::dem::io_detail {

/// The provenance every DEM file carries on its root: creator_version, git_commit,
/// created_utc and the resolved input configuration.
void write_program_provenance(const h5::Group& root, const std::string& input_config);

/// 1-D datasets that must hold `n` values: the error names the dataset and both lengths.
std::vector<double> read_reals(const h5::Group& g, const std::string& name, const std::string& unit, std::size_t n);
std::vector<std::int64_t> read_ints(const h5::Group& g, const std::string& name, std::size_t n);

std::vector<double> flatten(const std::vector<Vec3>& v);
std::vector<Vec3> unflatten(const std::vector<double>& f);
void write_vec3(const h5::Group& g, const std::string& name, const std::vector<Vec3>& v, const std::string& unit);
std::vector<Vec3> read_vec3(const h5::Group& g, const std::string& name, const std::string& unit, std::size_t n);

/// All fields of the histories into `g` (bonded, sliding_force, rolling_displacement,
/// twist_angle, stored, and the step-to-step state: slipping, compressive, previous_*).
void write_histories(const h5::Group& g, const std::vector<ContactHistory>& h);
/// Reads `n` histories; the step-to-step fields are optional (packings of format 1.0 lack them).
std::vector<ContactHistory> read_histories(const h5::Group& g, std::size_t n);

}  // namespace madem::dem::io_detail
