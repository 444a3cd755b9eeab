#pragma once
// Where an indent lands. A rigid sphere of radius R_i lowered along the vertical axis through
// (x, y) first touches the particle k that maximises its centre height at contact,
//   z_touch,k = z_k + √((R_k + R_i)² − ρ_k²)   over particles with lateral distance ρ_k < R_k + R_i
// (ties: the smaller particle id, so the answer does not depend on memory order).
// First-touch targeting then centres the axis on that particle and repeats until the particle
// no longer changes: each change moves to a particle whose touch height on its own axis,
// z_k + R_k + R_i, is above the previous one's, so the sequence ends (at the latest at the
// highest particle). The paper indents with "only particle 1 bridging the indenter": a tip
// centred on the particle it meets first. Nearest-centre targeting (the earlier rule) puts the
// axis through the exposed particle whose centre is laterally nearest to (x, y), which can be
// a valley whose higher neighbour's flank the tip meets first.
#include <cstddef>
#include <string>
#include <vector>

#include "madem/dem/box.hpp"
#include "madem/dem/config/protocol_settings.hpp"
#include "madem/dem/types.hpp"

namespace madem::dem {

/// The particle a tip lowered at (x, y) touches first, and the tip centre's height then;
/// index p.size() if no particle lies under the footprint.
struct FirstTouch {
  std::size_t particle;
  double z_center_nm;
};
FirstTouch first_touch(const Particles& p, const Box& box, double x_nm, double y_nm, double tip_radius_nm);

/// A location resolved into the indenter axis.
struct ResolvedSpot {
  std::size_t target = 0;            // particle index: the axis passes through its centre
  double axis_x_nm = 0.0, axis_y_nm = 0.0;
  double requested_x_nm = 0.0, requested_y_nm = 0.0;  // where the tip was first lowered
  double z_touch_nm = 0.0;           // tip centre height at first geometric contact on this axis
  std::size_t first_touched = 0;     // the particle that contact is with (≠ target: a flank)
  int moves = 0;                     // first touch: re-centrings until the target stayed
};

/// Resolves a location (particle id, or (x, y) with −1 for the box centre) by `rule`.
/// Throws Error naming spec.where if the particle is not in the packing.
ResolvedSpot resolve_spot(const Particles& p, const Box& box, const LocationSpec& spec, Targeting rule,
                          double tip_radius_nm, const std::string& packing_name);

/// `r.count` spots drawn uniformly over the box, each resolved by `rule`, kept when its axis is
/// at least r.min_distance_nm (periodic, lateral) from every kept axis and its target is new.
/// Deterministic for a seed. Throws Error (naming r.where) if they cannot all be placed.
std::vector<ResolvedSpot> draw_random_spots(const Particles& p, const Box& box, const RandomLocations& r, Targeting rule,
                                            double tip_radius_nm);

/// Particles other than `spot.target` that the undeformed packing puts inside the tip when its
/// centre is `depth_nm` below its first-touch height on the spot's axis: a second particle in
/// the tip's footprint at that depth (ids, ascending).
std::vector<ParticleId> footprint_particles(const Particles& p, const Box& box, const ResolvedSpot& spot,
                                            double tip_radius_nm, double depth_nm);

}  // namespace madem::dem
