#pragma once
// Rigid boundaries that touch particles through their own contact model: a flat substrate
// z = height (normal +z) and a spherical indenter moving at a prescribed velocity. Each keeps
// one contact history per particle.
#include <memory>
#include <vector>

#include "madem/dem/contact/contact_model.hpp"
#include "madem/dem/types.hpp"

namespace madem::dem {

/// A flat rigid wall z = height_nm facing +z (`facing_up`: the substrate) or −z (a
/// compaction lid), moving along z at `velocity_z` (the substrate stays at rest).
struct PlaneWall {
  double height_nm = 0.0;
  bool facing_up = true;
  double velocity_z = 0.0;
  std::shared_ptr<const ContactModel> model;
  std::vector<ContactHistory> history;  // per particle
  std::vector<double> range_nm;         // per particle: interaction range of the model at R*
  double force_on_wall_z_nN = 0.0;      // reaction
  std::vector<LawCache> law_cache;  // per particle: the model's LawCache, filled on first use
};
using Substrate = PlaneWall;

struct SphericalIndenter {
  Vec3 center_nm = Vec3::Zero();
  double radius_nm = 8.0;
  Vec3 velocity = Vec3::Zero();        // m/s = nm/ns, prescribed
  std::shared_ptr<const ContactModel> model;
  std::vector<ContactHistory> history;  // per particle
  std::vector<double> range_nm;         // per particle: interaction range of the model at R*
  Vec3 force_on_indenter_nN = Vec3::Zero();  // reaction: minus the sum of forces on particles
  std::vector<LawCache> law_cache;    // per particle: the model's LawCache, filled on first use
};

}  // namespace madem::dem
