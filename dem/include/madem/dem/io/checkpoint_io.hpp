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

namespace madem::dem {

void write_engine_state(const h5::Group& g, const EngineState& s);
EngineState read_engine_state(const h5::Group& g);

}  // namespace madem::dem
