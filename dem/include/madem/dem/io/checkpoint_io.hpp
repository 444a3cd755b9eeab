#pragma once
// The engine's complete dynamic state in an HDF5 group (checkpoints). Bit-exact: every
// double is stored as written, so a restored run continues with the same bits.
//   <group>/particles   id, radius, mass, inertia, material, position, velocity,
//                       angular_velocity, force, torque, image
//   <group>/pairs       i, j (particle indices), histories (all fields), normal/sliding force,
//                       in_contact; positions_at_build, builds (neighbour list)
//   <group>/substrate, top_wall, indenter   presence, kinematics, force, per-particle histories
//   <group>/energy      every term of the budget (attributes)
//   attributes          time_ns, step, forces_valid, damping, body_acceleration
#include "madem/dem/engine.hpp"
#include "madem/hdf5/h5.hpp"

#include <string>

namespace madem::dem {

void write_engine_state(const h5::Group& g, const EngineState& s);
EngineState read_engine_state(const h5::Group& g);

/// A new checkpoint file (written under an exclusive temporary name, renamed by commit()) with its header: format
/// name, program version, git commit, time and the resolved configuration of the run.
h5::File create_checkpoint(const std::string& path, const std::string& format, const std::string& resolved_config);
/// Opens a checkpoint for --restart; throws (naming the file) if it is missing, of another
/// format, or written by a different configuration.
h5::File open_checkpoint(const std::string& path, const std::string& format, const std::string& resolved_config);

}  // namespace madem::dem
