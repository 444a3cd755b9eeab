#pragma once
// Turns an equilibrium path of a sphere–plane (or sphere–sphere) contact into the two
// displacement-controlled branches of a table, with the jumps where the path folds back.
//
// Under a rigid displacement δ the stable states are those with dδ/ds > 0 along the path
// parameter s (for an elastic adhesive contact: Greenwood 1997 §4; Johnson 1997). Walking
// forward from the separated end, the loading branch follows the running maximum of δ: where
// the path turns back, the state jumps (jump-in) at fixed δ to the next point of the path
// with the same δ. The retraction branch follows the running minimum walking backward from
// maximum compression (pull-off). The stored energy Π = ∫F dδ is integrated along the whole
// path (trapezoidal rule), so at a jump Π drops by the energy the jump dissipates.
#include <cstddef>
#include <vector>

#include "madem/table/contact_table.hpp"
#include "madem/table/scales.hpp"

namespace madem::table {

struct PathPoint {
  double approach_nm;
  double force_nN;
  double contact_radius_nm;
};

struct BranchBuildOptions {
  double separated_start_nm;            // δ_min: table starts here with F = 0 (the cutoff)
  std::size_t samples_per_branch = 400; // samples kept per branch (selected by arclength)
  std::size_t contact_onset_index = 0;  // path index marking contact for continuous curves
  bool with_contact_radius = true;
};

/// Fills out.loading, out.retraction, out.jump_in, out.pull_off from a dense path with
/// non-decreasing overall δ trend. Throws TableError if a branch would need two jumps.
void build_branches_from_path(const std::vector<PathPoint>& path, const Scales& scales,
                              const BranchBuildOptions& options, RadiusCurves& out);

}  // namespace madem::table
