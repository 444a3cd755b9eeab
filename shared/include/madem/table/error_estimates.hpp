#pragma once
// Error estimates stored with a table (format 1.1, tables/FORMAT.md "Error estimates"):
//  - the mesh error of one radius, by Richardson extrapolation from a second run on a mesh with
//    surface cells k times larger: e = |X_h − X_kh| / (k^p − 1) for a method of order p
//    (Richardson 1911; Roache, Verification and Validation in Computational Science, 1998, §5);
//  - the interpolation error between two radii: a direct run at the interval's midpoint in
//    R*^{1/3} against what the DEM's interpolator (interpolator.hpp) gives there.
// Forces are compared at equal δ on the same branch and, at a jump, on the same side of it
// (a shifted jump is reported as the jump point's own error, not as a force error); the force
// errors leave out the jump zone, every jump point of the runs compared ± jump_zone_nm.
#include "madem/table/contact_table.hpp"

namespace madem::table {

inline constexpr double jump_zone_nm = 0.01;

/// Richardson estimate of `fine`'s mesh error from `coarse` (the same radius, surface cells
/// `cell_factor` times larger), for a method of order `order`.
MeshError mesh_error_estimate(const PairTable& pair, const RadiusCurves& fine, const RadiusCurves& coarse,
                              double cell_factor, double order);

/// Check of the interval between radii `low` and `high` of `pair` (neighbours, low < high)
/// against `direct`, the radius computed at the interval's midpoint in R*^{1/3} (midpoint_radius).
NodeCheck check_interval(const PairTable& pair, const RadiusCurves& low, const RadiusCurves& high,
                         const RadiusCurves& direct, double force_tolerance, double jump_tolerance_nm);

/// ((R_lo^{1/3} + R_hi^{1/3}) / 2)³: where linear interpolation in R*^{1/3} is least accurate.
double midpoint_radius(double low_nm, double high_nm);

/// The largest errors a table states for the radii in [low_nm, high_nm] of one pair (the mesh
/// error of every radius from the one at or below low_nm to the one at or above high_nm, the
/// node checks of every interval overlapping the range). `has_*` false: not in the table.
struct StatedUncertainty {
  bool has_mesh_error = false, has_node_check = false;
  double mesh_force = 0.0, mesh_jump_nm = 0.0;                 // relative force, approach
  double interpolation_force = 0.0, interpolation_jump_nm = 0.0;
  std::size_t intervals = 0, intervals_failed = 0;
  double force_tolerance = 0.0, jump_tolerance_nm = 0.0;
};
StatedUncertainty stated_uncertainty(const PairTable& pair, double low_nm, double high_nm);

}  // namespace madem::table
