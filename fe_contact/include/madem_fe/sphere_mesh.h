#pragma once
// The FE domain: the lower half of a sphere of radius R on the meridian plane (r ≥ 0),
// south pole at height `initial_gap_nm` above the rigid plane z = 0, equatorial plane on top.
// Boundary ids: 0 = spherical surface, 1 = symmetry axis r = 0, 2 = equatorial plane.
//
// Graded mesh: cells at the surface within `fine_zone_radius_nm` of the pole (measured along
// the surface) have size `surface_element_nm` (≈ z0/3: the attractive body force comes from a
// surface layer ~1.15 g deep, the repulsive one from ~0.3 g, fe_contact_notes §1); away from
// that zone the target size grows linearly, h = h_s + grading·distance. Q2 cells with 3×3
// Gauss points then put ≥ 3 points through the force layer.
#include <deal.II/grid/tria.h>

namespace madem::fe {

struct SphereMeshParameters {
  double radius_nm = 5.0;
  double initial_gap_nm = 5.0;
  double surface_element_nm = 0.055;
  double fine_zone_radius_nm = 2.0;
  double grading = 0.35;
  unsigned max_refinement_cycles = 24;
};

enum BoundaryId : unsigned { surface_boundary = 0, axis_boundary = 1, equator_boundary = 2 };

/// Builds the graded hemisphere; the curved surface carries manifold id 0 (SphericalManifold,
/// attached), all other cells are flat (so a MappingQ(2) is cheap and exact on the surface).
void make_graded_hemisphere(dealii::Triangulation<2>& tria, const SphereMeshParameters& p);

}  // namespace madem::fe
