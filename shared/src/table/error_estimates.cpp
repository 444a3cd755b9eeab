#include "madem/table/error_estimates.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "madem/table/interpolator.hpp"
#include "madem/table/scales.hpp"

namespace madem::table {
namespace {

// The samples [first, last] of one side of a branch's jump (the whole branch without a jump).
struct Piece {
  std::size_t first, last;
};
Piece side_of_jump(const BranchCurve& b, bool before_jump) {
  Piece p{0, b.size() - 1};
  for (std::size_t i = 1; i < b.size(); ++i)
    if (b.approach_nm[i] == b.approach_nm[i - 1]) (before_jump ? p.last : p.first) = before_jump ? i - 1 : i;
  return p;
}

// F of branch `b` at δ on piece `p`: linear between samples, the end value beyond either end of
// the piece, except past the top of the branch (the compression target, where two runs stop a
// few samples apart), which is continued linearly.
double force_on(const BranchCurve& b, Piece p, double x) {
  const auto& X = b.approach_nm;
  const auto& F = b.force_nN;
  const std::size_t lo = p.first, hi = p.last;
  if (x <= X[lo]) return F[lo];
  if (x >= X[hi]) {
    if (hi + 1 < X.size() || hi == lo) return F[hi];
    return F[hi] + (F[hi] - F[hi - 1]) / (X[hi] - X[hi - 1]) * (x - X[hi]);
  }
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(X.begin() + static_cast<std::ptrdiff_t>(lo),
                                                                  X.begin() + static_cast<std::ptrdiff_t>(hi) + 1, x) -
                                                 X.begin());
  const double t = (x - X[k - 1]) / (X[k] - X[k - 1]);
  return F[k - 1] + t * (F[k] - F[k - 1]);
}

// The jump zone left out of force errors: every jump point given ± jump_zone_nm.
struct Zone {
  double lo, hi;
  bool holds(double x) const { return x >= lo && x <= hi; }
};
Zone jump_zone(std::initializer_list<double> points) {
  return {std::min(points) - jump_zone_nm, std::max(points) + jump_zone_nm};
}

double jump_of(const RadiusCurves& r, Branch b) {
  return (b == Branch::loading ? r.jump_in : r.pull_off).approach_nm;
}
bool has_jump(const RadiusCurves& r, Branch b) { return (b == Branch::loading ? r.jump_in : r.pull_off).present; }

double most_tensile(const BranchCurve& b) { return *std::min_element(b.force_nN.begin(), b.force_nN.end()); }

}  // namespace

double midpoint_radius(double low_nm, double high_nm) {
  const double s = 0.5 * (std::cbrt(low_nm) + std::cbrt(high_nm));
  return s * s * s;
}

MeshError mesh_error_estimate(const PairTable& pair, const RadiusCurves& fine, const RadiusCurves& coarse,
                              double cell_factor, double order) {
  const double factor = 1.0 / (std::pow(cell_factor, order) - 1.0);
  const double fs = scales_for(pair, fine.radius_nm).force_nN;
  const Zone zone = jump_zone({fine.jump_in.approach_nm, fine.pull_off.approach_nm, coarse.jump_in.approach_nm,
                               coarse.pull_off.approach_nm});
  MeshError m;
  m.present = true;
  for (Branch b : {Branch::loading, Branch::retraction}) {
    const BranchCurve& f = fine.branch(b);
    std::vector<double>& e = b == Branch::loading ? m.loading_force_nN : m.retraction_force_nN;
    const BranchCurve& c = coarse.branch(b);
    // the coarse curve's pieces: the same side of its jump as the fine sample's (no jump: one piece)
    const Piece coarse_before = side_of_jump(c, true), coarse_after = side_of_jump(c, !has_jump(coarse, b));
    bool seen_jump = false;
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (i > 0 && f.approach_nm[i] == f.approach_nm[i - 1]) seen_jump = true;
      const bool before = !has_jump(fine, b) || !seen_jump;  // the side of the fine run's jump
      const double x = f.approach_nm[i];
      const double d = std::abs(f.force_nN[i] - force_on(c, before ? coarse_before : coarse_after, x)) * factor;
      e.push_back(d);
      if (!zone.holds(x)) m.max_relative_force = std::max(m.max_relative_force, d / std::max(fs, std::abs(f.force_nN[i])));
    }
  }
  m.jump_in_approach_nm = std::abs(jump_of(fine, Branch::loading) - jump_of(coarse, Branch::loading)) * factor;
  m.pull_off_approach_nm = std::abs(jump_of(fine, Branch::retraction) - jump_of(coarse, Branch::retraction)) * factor;
  m.pull_off_force_nN = std::abs(most_tensile(fine.retraction) - most_tensile(coarse.retraction)) * factor;
  return m;
}

NodeCheck check_interval(const PairTable& pair, const RadiusCurves& low, const RadiusCurves& high, const RadiusCurves& direct,
                         double force_tolerance, double jump_tolerance_nm) {
  PairTable two = pair;
  two.radii.clear();
  two.radii.push_back(low);
  two.radii.push_back(high);
  two.node_checks.clear();
  for (RadiusCurves& r : two.radii) r.mesh_error = MeshError{};
  const PairInterpolator interp(two, "node check of " + pair.name);
  const double R = direct.radius_nm;
  const auto ctx = interp.context(R);
  NodeCheck c;
  c.radius_low_nm = low.radius_nm;
  c.radius_high_nm = high.radius_nm;
  c.radius_mid_nm = R;
  c.jump_in_error_nm = std::abs(ctx.jump_in_approach_nm - direct.jump_in.approach_nm);
  c.pull_off_error_nm = std::abs(ctx.pull_off_approach_nm - direct.pull_off.approach_nm);
  const Zone zone = jump_zone({ctx.jump_in_approach_nm, ctx.pull_off_approach_nm, direct.jump_in.approach_nm,
                               direct.pull_off.approach_nm});
  const double fs = scales_for(pair, R).force_nN;
  // the later cutoff of the three radii (each radius's in the blend's normalised δ)
  const double ds = scales_for(pair, R).approach_nm;
  const double cutoff = std::max({direct.loading.approach_nm.front(),
                                  low.loading.approach_nm.front() / scales_for(pair, low.radius_nm).approach_nm * ds,
                                  high.loading.approach_nm.front() / scales_for(pair, high.radius_nm).approach_nm * ds});
  for (Branch b : {Branch::loading, Branch::retraction}) {
    const BranchCurve& d = direct.branch(b);
    for (std::size_t i = 0; i < d.size(); ++i) {
      const double x = d.approach_nm[i];
      // compared where every curve is defined: from the latest cutoff (beyond a cutoff the
      // force is zero by definition, FORMAT.md) to the interpolant's end (the smaller normalised
      // end of its two radii: no extrapolation)
      if (zone.holds(x) || x > ctx.max_approach_nm || x < cutoff) continue;
      const double f = interp.evaluate(ctx, x, b).force_nN;
      const double e = std::abs(f - d.force_nN[i]) / std::max(fs, std::abs(d.force_nN[i]));
      if (e > c.force_error) c.force_error = e, c.force_error_approach_nm = x;
    }
  }
  c.passed = c.force_error <= force_tolerance && c.jump_in_error_nm <= jump_tolerance_nm && c.pull_off_error_nm <= jump_tolerance_nm;
  return c;
}

StatedUncertainty stated_uncertainty(const PairTable& pair, double low_nm, double high_nm) {
  StatedUncertainty u;
  const auto& r = pair.radii;
  const std::size_t n = r.size();
  std::size_t first = 0, last = n - 1;  // the radii bracketing [low, high]
  while (first + 1 < n && r[first + 1].radius_nm <= low_nm) ++first;
  while (last > 0 && r[last - 1].radius_nm >= high_nm) --last;
  u.has_mesh_error = n > 0 && r.front().mesh_error.present;
  if (u.has_mesh_error)
    for (std::size_t i = first; i <= last; ++i) {
      const MeshError& m = r[i].mesh_error;
      u.mesh_force = std::max(u.mesh_force, m.max_relative_force);
      u.mesh_jump_nm = std::max({u.mesh_jump_nm, m.jump_in_approach_nm, m.pull_off_approach_nm});
    }
  u.has_node_check = !pair.node_checks.empty();
  if (u.has_node_check) {
    u.force_tolerance = pair.node_force_tolerance;
    u.jump_tolerance_nm = pair.node_jump_tolerance_nm;
    for (std::size_t i = first; i < last; ++i) {
      const NodeCheck& c = pair.node_checks[i];
      ++u.intervals;
      if (!c.passed) ++u.intervals_failed;
      u.interpolation_force = std::max(u.interpolation_force, c.force_error);
      u.interpolation_jump_nm = std::max({u.interpolation_jump_nm, c.jump_in_error_nm, c.pull_off_error_nm});
    }
  }
  return u;
}

}  // namespace madem::table
