// Indentation targeting: first touch and nearest centre (formulas in targeting.hpp).
#include "madem/dem/protocols/targeting.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "madem/dem/random.hpp"
#include "madem/error.hpp"

namespace madem::dem {
namespace {

double lateral_distance(const Box& box, const Vec3& a, double x, double y) {
  Vec3 d = box.separation(a, Vec3(x, y, 0.0));
  d.z() = 0.0;
  return d.norm();
}

// Exposed particle (no other particle overlaps the vertical column over its centre) whose
// centre is laterally nearest to (x, y); ties: the smaller id.
std::size_t surface_particle_near(const Particles& p, const Box& box, double x, double y) {
  std::size_t best = p.size();
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double d = lateral_distance(box, p.position_nm[k], x, y);
    if (d > best_d || (d == best_d && p.id[k] > p.id[best])) continue;
    bool exposed = true;
    for (std::size_t j = 0; j < p.size() && exposed; ++j) {
      if (j == k || p.position_nm[j].z() <= p.position_nm[k].z()) continue;
      exposed = lateral_distance(box, p.position_nm[j], p.position_nm[k].x(), p.position_nm[k].y()) > p.radius_nm[j];
    }
    if (exposed) {
      best = k;
      best_d = d;
    }
  }
  if (best == p.size()) throw Error("indent: no surface particle found");
  return best;
}

}  // namespace

FirstTouch first_touch(const Particles& p, const Box& box, double x, double y, double Ri) {
  FirstTouch t{p.size(), -std::numeric_limits<double>::infinity()};
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double reach = p.radius_nm[k] + Ri, rho = lateral_distance(box, p.position_nm[k], x, y);
    if (!(rho < reach)) continue;
    const double z = p.position_nm[k].z() + std::sqrt(reach * reach - rho * rho);
    if (z > t.z_center_nm || (z == t.z_center_nm && p.id[k] < p.id[t.particle])) t = {k, z};
  }
  return t;
}

ResolvedSpot resolve_spot(const Particles& p, const Box& box, const LocationSpec& spec, Targeting rule, double Ri,
                          const std::string& packing_name) {
  ResolvedSpot s;
  std::size_t given = p.size();
  if (spec.particle_id > 0) {
    for (std::size_t k = 0; k < p.size() && given == p.size(); ++k)
      if (p.id[k] == spec.particle_id) given = k;
    if (given == p.size())
      throw Error(spec.where + ": particle_id " + std::to_string(spec.particle_id) + " is not in the packing " + packing_name);
    s.requested_x_nm = p.position_nm[given].x();
    s.requested_y_nm = p.position_nm[given].y();
  } else {
    if (spec.x_nm > box.length_x_nm || spec.y_nm > box.length_y_nm) {
      char m[160];
      std::snprintf(m, sizeof m, ": (x_nm, y_nm) = (%g, %g) lies outside the packing's box [0, %g] × [0, %g] nm", spec.x_nm,
                    spec.y_nm, box.length_x_nm, box.length_y_nm);
      throw Error(spec.where + m);
    }
    s.requested_x_nm = spec.x_nm >= 0 ? spec.x_nm : 0.5 * box.length_x_nm;
    s.requested_y_nm = spec.y_nm >= 0 ? spec.y_nm : 0.5 * box.length_y_nm;
  }
  if (rule == Targeting::nearest_centre) {
    s.target = given != p.size() ? given : surface_particle_near(p, box, s.requested_x_nm, s.requested_y_nm);
  } else {
    FirstTouch t = first_touch(p, box, s.requested_x_nm, s.requested_y_nm, Ri);
    if (t.particle == p.size())
      throw Error(spec.where + ": no particle under the indenter at (" + std::to_string(s.requested_x_nm) + ", " +
                  std::to_string(s.requested_y_nm) + ") nm");
    // re-centre until the particle touched first is the one the axis passes through; the touch
    // height rises at every move, so at most one move per particle
    for (std::size_t guard = 0; guard <= p.size(); ++guard) {
      const FirstTouch next = first_touch(p, box, p.position_nm[t.particle].x(), p.position_nm[t.particle].y(), Ri);
      if (next.particle == t.particle) break;
      t = next;
      ++s.moves;
    }
    s.target = t.particle;
  }
  s.axis_x_nm = p.position_nm[s.target].x();
  s.axis_y_nm = p.position_nm[s.target].y();
  const FirstTouch on_axis = first_touch(p, box, s.axis_x_nm, s.axis_y_nm, Ri);
  s.first_touched = on_axis.particle;
  s.z_touch_nm = on_axis.z_center_nm;
  return s;
}

std::vector<ResolvedSpot> draw_random_spots(const Particles& p, const Box& box, const RandomLocations& r, Targeting rule,
                                            double Ri) {
  Uniform u(r.seed);
  std::vector<ResolvedSpot> kept;
  const std::int64_t max_draws = 1000 * r.count;
  std::int64_t draws = 0;
  for (; draws < max_draws && static_cast<std::int64_t>(kept.size()) < r.count; ++draws) {
    LocationSpec spec;
    spec.x_nm = u() * box.length_x_nm;  // u in [0, 1)
    spec.y_nm = u() * box.length_y_nm;
    spec.where = r.where;
    const ResolvedSpot s = resolve_spot(p, box, spec, rule, Ri, "");
    bool ok = true;
    for (const ResolvedSpot& o : kept) {
      ok = o.target != s.target &&
           lateral_distance(box, Vec3(s.axis_x_nm, s.axis_y_nm, 0.0), o.axis_x_nm, o.axis_y_nm) >= r.min_distance_nm;
      if (!ok) break;
    }
    if (ok) kept.push_back(s);
  }
  if (static_cast<std::int64_t>(kept.size()) < r.count)
    throw Error(r.where + ": indent.locations: only " + std::to_string(kept.size()) + " of " + std::to_string(r.count) +
                " random spots could be placed " + std::to_string(r.min_distance_nm) + " nm apart in " +
                std::to_string(draws) + " draws; lower min_distance_nm or random");
  return kept;
}

std::vector<ParticleId> footprint_particles(const Particles& p, const Box& box, const ResolvedSpot& s, double Ri,
                                            double depth_nm) {
  const Vec3 c(s.axis_x_nm, s.axis_y_nm, s.z_touch_nm - depth_nm);
  std::vector<ParticleId> ids;
  for (std::size_t k = 0; k < p.size(); ++k)
    if (k != s.target && box.separation(p.position_nm[k], c).norm() < p.radius_nm[k] + Ri) ids.push_back(p.id[k]);
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace madem::dem
