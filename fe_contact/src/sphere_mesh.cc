#include "madem_fe/sphere_mesh.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>

#include <algorithm>
#include <cmath>

namespace madem::fe {

using dealii::Point;

void make_graded_hemisphere(dealii::Triangulation<2>& tria, const SphereMeshParameters& p) {
  AssertThrow(p.radius_nm > 0.0 && p.initial_gap_nm > 0.0 && p.surface_element_nm > 0.0 && p.grading > 0.0,
              dealii::ExcMessage("sphere mesh: radius, gap, surface element size and grading must be positive"));
  const double R = p.radius_nm;
  const Point<2> centre(0.0, R + p.initial_gap_nm);
  dealii::GridGenerator::quarter_hyper_ball(tria, Point<2>(), R);
  // quadrant (x ≥ 0, y ≥ 0) → lower-right quadrant below the centre: (x, y) ↦ (y, −x) + centre
  // (a rotation, so cell orientation is preserved)
  dealii::GridTools::transform([&](const Point<2>& q) { return Point<2>(q[1], -q[0]) + centre; }, tria);

  const double tol = 1e-9 * R;
  tria.set_all_manifold_ids(dealii::numbers::flat_manifold_id);
  for (const auto& cell : tria.active_cell_iterators())
    for (const auto& face : cell->face_iterators()) {
      if (!face->at_boundary()) continue;
      const Point<2> c = face->center();
      if (std::abs(c[1] - centre[1]) < tol)
        face->set_boundary_id(equator_boundary);
      else if (std::abs(c[0]) < tol)
        face->set_boundary_id(axis_boundary);
      else {
        face->set_boundary_id(surface_boundary);
        face->set_manifold_id(0);
      }
    }
  // Interior refinement: transfinite interpolation between the curved and flat faces
  // (avoids distorted cells next to the surface); dropped again once the mesh is final.
  tria.set_manifold(0, dealii::SphericalManifold<2>(centre));
  for (const auto& cell : tria.active_cell_iterators())
    if (cell->at_boundary()) cell->set_manifold_id(1);
  {
    dealii::TransfiniteInterpolationManifold<2> tfi;
    tfi.initialize(tria);
    tria.set_manifold(1, tfi);
  }
  tria.refine_global(2);

  const double h_s = p.surface_element_nm, fine = p.fine_zone_radius_nm;
  auto target_size = [&](const Point<2>& x, double cell_diameter) {
    const dealii::Tensor<1, 2> d = x - centre;
    const double depth = std::max(0.0, R - d.norm());
    const double arc = R * std::atan2(d[0], -d[1]);  // along the surface from the south pole
    const double lateral = std::max(0.0, arc - fine);
    const double distance = std::max(0.0, std::hypot(depth, lateral) - 0.5 * cell_diameter);
    return h_s + p.grading * distance;
  };
  for (unsigned cycle = 0;; ++cycle) {
    AssertThrow(cycle < p.max_refinement_cycles,
                dealii::ExcMessage("sphere mesh: refinement did not reach the target size in the allowed cycles"));
    bool any = false;
    for (const auto& cell : tria.active_cell_iterators()) {
      const double h = cell->diameter() / std::sqrt(2.0);
      if (h > 1.0001 * target_size(cell->center(), cell->diameter())) {
        cell->set_refine_flag();
        any = true;
      }
    }
    if (!any) break;
    tria.execute_coarsening_and_refinement();
  }
  // final geometry: only the surface is curved
  for (const auto& cell : tria.active_cell_iterators()) cell->set_manifold_id(dealii::numbers::flat_manifold_id);
  tria.reset_manifold(1);
}

}  // namespace madem::fe
