#pragma once
// Fast, shape-preserving evaluation of a contact table for the DEM inner loop.
//
// In δ: per radius and branch, monotone piecewise-cubic Hermite interpolation of the force
// with Steffen's slopes (Steffen 1990, A&A 239:443) — no overshoot near the pull-off well;
// the stiffness is its exact derivative. The stored energy is a cubic Hermite with the force
// as its exact slope (dΠ/dδ = F). A branch's jump (duplicated node) splits it into two smooth
// pieces; interpolation never crosses a jump.
// Across radii: linear in R*^{1/3} between neighbouring radii, in the normalised variables of
// scales.hpp (F̄ = F/πwR*, Δ̄ = δ/(π²w²R*/K²)^{1/3}), which makes JKR and DMT tables exact
// between radii and Maugis–Dugdale/FE tables smooth. Jump positions are blended the same way.
// Cost: O(1) per call (bucketed interval lookup), no allocation, const and thread-safe.
// Out of range: R* outside the tabulated radii or δ beyond the tabulated compression throws
// OutOfTableRange. Below the separated end (the cutoff) the force is zero by definition.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "madem/table/contact_table.hpp"
#include "madem/table/error_estimates.hpp"
#include "madem/table/scales.hpp"

namespace madem::table {

struct NormalResponse {
  double force_nN = 0.0;             // > 0 repulsive
  double stiffness_nN_per_nm = 0.0;  // dF/dδ along the branch
  double energy_aJ = 0.0;            // stored energy Π of the state (0 when separated)
  double contact_radius_nm = 0.0;    // 0 if the table has none
};

/// Sorted-axis lookup in O(1): uniform buckets point at the interval holding their start.
class IntervalLocator {
 public:
  IntervalLocator() = default;
  explicit IntervalLocator(const std::vector<double>& axis);
  /// Index i with axis[i] <= x < axis[i+1], clamped to [0, n−2].
  std::size_t locate(double x) const;

 private:
  const double* axis_ = nullptr;
  std::size_t n_ = 0;
  double x0_ = 0.0, inv_h_ = 0.0;
  std::vector<unsigned> bucket_;
};

/// A contact's current piece of its interpolant: on [lo, hi) the weighted sum of the two
/// bracketing radii's cubics (normalised variables) in power form in u = x − base, for one
/// branch and side of the jump (`key`). It is a pure function of the intervals the approach
/// falls in, so the next lookup in [lo, hi) reuses it with the same bits as rebuilding it.
/// Next to a jump the blended jump point can lie past one radius's own end of the branch;
/// there that radius's curve is continued at its end value (constant force and contact
/// radius, energy linear with that force), never by extrapolating its end cubic. (The contact
/// radius is clamped at zero after the blend; Steffen's slopes keep each radius's cubic ≥ 0
/// inside its interval.)
struct BlendedPiece {
  double lo = 0.0, hi = -1.0, base = 0.0;  // empty until built; base = base_of(lo)
  int key = -1;                             // 2 × branch + side of the jump
  double y[4] = {}, e[4] = {}, a[4] = {};   // force, energy, contact radius
  /// The base a piece with lower end `lo` has: lo where finite (lo = −∞ only if no radius
  /// contributes), else 0 — isfinite(lo) ? lo : 0, written as a select that vectorises (the
  /// DEM's table lanes derive it from lo rather than store it).
  static double base_of(double lo) { return std::fabs(lo) < std::numeric_limits<double>::infinity() ? lo : 0.0; }
};

/// What a contact's lookups keep (the DEM holds one per contact): the intervals its last
/// lookup landed in (one per bracketing radius; a contact's δ moves little per step, so the
/// next lookup checks these first) and its current blended piece. Results never depend on it.
struct LookupHint {
  std::uint32_t interval[2] = {0, 0};
  BlendedPiece piece;
};

/// One smooth piece of a branch at one radius, in normalised variables.
class HermiteSegment {
 public:
  /// The cubic Hermite interpolant on [x0, x1) in power form in t = (x − x0)/h, h = x1 − x0:
  /// force y (slopes: Steffen), energy e (slopes: the force, dΠ/dδ = F), contact radius a
  /// (Steffen; all zero without one), computed once from the nodes.
  struct Cubic {
    double x0, x1, inv_h;
    double y[4], e[4], a[4];
  };
  HermiteSegment() = default;
  HermiteSegment(std::vector<double> x, std::vector<double> y, std::vector<double> e, std::vector<double> a);
  HermiteSegment(const HermiteSegment&) = delete;             // the locator points into x_
  HermiteSegment& operator=(const HermiteSegment&) = delete;
  HermiteSegment(HermiteSegment&&) = default;
  HermiteSegment& operator=(HermiteSegment&&) = default;
  bool empty() const { return x_.empty(); }
  double x_front() const { return x_.front(); }
  double x_back() const { return x_.back(); }
  /// The interval holding x; outside [x_front, x_back] the end one (the caller continues the
  /// curve from its end node: next to a jump, where neighbouring radii disagree slightly on
  /// its position; see BlendedPiece).
  /// Tries interval `hint` and its two neighbours first (a moving contact mostly steps into
  /// the next interval) and leaves the interval used in it.
  const Cubic& interval(double x, std::uint32_t& hint) const {
    std::size_t i = hint;  // an interval that holds x is the one locate() would return
    const std::size_t n = cubic_.size();
    if (i < n && cubic_[i].x0 <= x) {
      if (x < cubic_[i].x1) return cubic_[i];
      if (i + 1 < n && x < cubic_[i + 1].x1) return cubic_[hint = static_cast<std::uint32_t>(i + 1)];
    } else if (i < n && i > 0 && cubic_[i - 1].x0 <= x) {
      return cubic_[hint = static_cast<std::uint32_t>(i - 1)];
    }
    i = locator_.locate(x);
    hint = static_cast<std::uint32_t>(i);
    return cubic_[i];
  }

 private:
  std::vector<double> x_;
  std::vector<Cubic> cubic_;  // interval i = [x_i, x_i+1)
  IntervalLocator locator_;
};

class PairInterpolator {
 public:
  /// Everything that depends only on R*: the radius bracket, blending weight and scales, and
  /// the blended jump points, limits and losses. A DEM pair's R* never changes, so the engine
  /// computes it once per pair and keeps it (a plain value, 128 bytes).
  struct RadiusContext {
    std::size_t i = 0;
    double t = 0.0;
    Scales s{0.0, 0.0, 0.0};
    double x_jump_loading = 0.0, x_jump_retraction = 0.0;  // normalised side-of-jump thresholds
    double max_approach_nm = 0.0, cutoff_approach_nm = 0.0;
    double jump_in_approach_nm = 0.0, pull_off_approach_nm = 0.0;
    double pull_off_force_nN = 0.0, jump_in_loss_aJ = 0.0, pull_off_loss_aJ = 0.0;
    double zero_load_contact_radius_nm = 0.0;
    double stiffness_scale = 0.0;  // F_s/Δ_s, folded for the inner loop
  };
  RadiusContext context(double radius_nm) const;
  NormalResponse evaluate(const RadiusContext& c, double approach_nm, Branch branch) const {
    LookupHint hint;
    return evaluate(c, approach_nm, branch, hint);
  }
  /// The same with a contact's lookup hint (updated; see LookupHint). Inline: the DEM's
  /// inner loop calls it for every contact and step.
  NormalResponse evaluate(const RadiusContext& c, double approach_nm, Branch branch, LookupHint& hint) const {
    const double x = prepare_piece(c, approach_nm, branch, hint);
    const BlendedPiece& p = hint.piece;
    return piece_value(x - p.base, p.y[0], p.y[1], p.y[2], p.y[3], p.e[0], p.e[1], p.e[2], p.e[3], p.a[0], p.a[1],
                       p.a[2], p.a[3], c.s.force_nN, c.stiffness_scale, c.s.energy_aJ(), c.s.contact_radius_nm);
  }
  /// evaluate()'s first half: hint.piece made the piece holding this approach on this branch
  /// (built if the one there is not: the DEM's lanes evaluate it then); returns x = δ/Δ_s.
  double prepare_piece(const RadiusContext& c, double approach_nm, Branch branch, LookupHint& hint) const {
    if (!(approach_nm <= c.max_approach_nm)) beyond_compression(c, approach_nm);
    const double x = approach_nm / c.s.approach_nm;  // a division: grid nodes exact
    const bool after_jump = !(x < (branch == Branch::loading ? c.x_jump_loading : c.x_jump_retraction));
    const int key = piece_key(branch, after_jump);
    const BlendedPiece& p = hint.piece;
    if (!(p.key == key && p.lo <= x && x < p.hi)) build_piece(c, branch, after_jump, x, hint);
    return x;
  }
  /// BlendedPiece::key of a branch and side of its jump.
  static int piece_key(Branch b, bool after_jump) { return 2 * static_cast<int>(b) + (after_jump ? 1 : 0); }
  /// A piece's cubics at u = x − base, scaled: evaluate()'s arithmetic, also run by the DEM's
  /// lanes over pieces held as columns (plain doubles by value, selects only: it vectorises).
  [[gnu::always_inline]] static NormalResponse piece_value(double u, double y0, double y1, double y2, double y3, double e0, double e1,
                                    double e2, double e3, double a0, double a1, double a2, double a3,
                                    double force_scale, double stiffness_scale, double energy_scale,
                                    double radius_scale) {
    NormalResponse out;
    // Horner's rule, each step a fused multiply-add (one rounding; std::fma gives the same bits
    // with or without FMA hardware)
    out.force_nN = std::fma(u, std::fma(u, std::fma(u, y3, y2), y1), y0) * force_scale;
    out.stiffness_nN_per_nm = std::fma(u, std::fma(u, 3.0 * y3, 2.0 * y2), y1) * stiffness_scale;
    out.energy_aJ = std::fma(u, std::fma(u, std::fma(u, e3, e2), e1), e0) * energy_scale;
    const double a = std::fma(u, std::fma(u, std::fma(u, a3, a2), a1), a0);
    out.contact_radius_nm = (0.0 < a ? a : 0.0) * radius_scale;  // std::max(0.0, a)
    return out;
  }

  PairInterpolator(const PairTable& pair, std::string origin);
  PairInterpolator(const PairInterpolator&) = delete;
  PairInterpolator(PairInterpolator&&) = default;

  NormalResponse evaluate(double radius_nm, double approach_nm, Branch branch) const;

  const std::string& name() const { return name_; }
  double min_radius_nm() const { return radius_.front(); }
  double max_radius_nm() const { return radius_.back(); }
  /// Jump-in approach (bond forms when δ ≥ this on the loading branch).
  double jump_in_approach_nm(double radius_nm) const;
  /// Pull-off approach (bond breaks when δ < this on the retraction branch).
  double pull_off_approach_nm(double radius_nm) const;
  /// Largest tabulated compression at this radius.
  double max_approach_nm(double radius_nm) const;
  /// Separated end of the table (most negative δ with possible interaction).
  double cutoff_approach_nm(double radius_nm) const;
  /// Magnitude of the most tensile force on the retraction branch (load-controlled pull-off).
  double pull_off_force_nN(double radius_nm) const;
  /// Energy dissipated by the jump-in / pull-off jump (Π before − Π after), ≥ 0.
  double jump_in_loss_aJ(double radius_nm) const;
  /// Contact radius where the retraction (contact) branch carries zero force (0 if none).
  double zero_load_contact_radius_nm(double radius_nm) const;
  double pull_off_loss_aJ(double radius_nm) const;
  bool has_contact_radius() const { return has_contact_radius_; }
  double effective_modulus_GPa() const { return modulus_; }
  double work_of_adhesion() const { return work_; }
  /// The table's stated mesh and interpolation errors for R* in [low, high] (error_estimates.hpp).
  StatedUncertainty stated_uncertainty(double low_nm, double high_nm) const;

 private:
  struct BranchPieces {
    HermiteSegment before, after;  // before/after the jump; `before` empty if no jump
    double x_jump = -std::numeric_limits<double>::infinity();
  };
  struct Radius {
    BranchPieces loading, retraction;
    double x_min = 0.0, x_max = 0.0;
    double max_approach_nm = 0.0;  // x_max in nm, exactly as tabulated (grid-radius queries)
    double x_jump_in = 0.0, x_pull_off = 0.0;
    double y_min = 0.0;                    // most tensile normalised retraction force
    double e_loss_in = 0.0, e_loss_off = 0.0;  // normalised jump losses
    double a_zero_load = 0.0;                  // normalised contact radius at F = 0
  };
  double blend(const RadiusContext& b, double Radius::*field, double Scales::*scale) const;
  /// Builds hint.piece for x (interpolator.cpp).
  void build_piece(const RadiusContext& c, Branch b, bool after_jump, double x, LookupHint& hint) const;
  [[noreturn]] void out_of_range(const std::string& what) const;
  [[noreturn]] void beyond_compression(const RadiusContext& c, double approach_nm) const;

  std::string name_, origin_;
  double modulus_ = 0.0, work_ = 0.0;
  bool has_contact_radius_ = false;
  std::vector<double> radius_, cbrt_radius_;
  ScaleFactors scale_factors_;
  IntervalLocator radius_locator_;
  std::vector<Radius> curves_;
  PairTable estimates_;  // the error estimates only (no curves)
};

/// All pairs of one table file.
class TableInterpolator {
 public:
  TableInterpolator(const ContactTable& table, const std::string& origin);
  const PairInterpolator& pair(const std::string& name) const;

 private:
  std::string origin_;
  std::unordered_map<std::string, PairInterpolator> pairs_;
};

}  // namespace madem::table
