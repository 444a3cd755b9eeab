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
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "madem/table/contact_table.hpp"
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

/// The intervals a contact's last lookup landed in (one per bracketing radius). A contact's δ
/// moves little per step, so the next lookup checks these first; a wrong hint costs one
/// comparison and falls back to the locator. The result never depends on the hint.
struct LookupHint {
  std::uint32_t interval[2] = {0, 0};
};

/// One smooth piece of a branch at one radius, in normalised variables.
class HermiteSegment {
 public:
  HermiteSegment() = default;
  HermiteSegment(std::vector<double> x, std::vector<double> y, std::vector<double> e, std::vector<double> a);
  HermiteSegment(const HermiteSegment&) = delete;             // the locator points into x_
  HermiteSegment& operator=(const HermiteSegment&) = delete;
  HermiteSegment(HermiteSegment&&) = default;
  HermiteSegment& operator=(HermiteSegment&&) = default;
  bool empty() const { return x_.empty(); }
  double x_front() const { return x_.front(); }
  double x_back() const { return x_.back(); }
  /// Evaluates at x; outside [x_front, x_back] the end cubic is continued (used only next
  /// to a jump, where neighbouring radii disagree slightly on its position).
  /// Tries interval `hint` first (see LookupHint) and leaves the interval used in it.
  void evaluate(double x, std::uint32_t& hint, double& y, double& dy, double& e, double& a) const {
    // the hinted interval if it holds x (then locate() would return it too), else the locator
    std::size_t i = hint;
    if (!(i < cubic_.size() && cubic_[i].x0 <= x && x < cubic_[i].x1)) {
      i = locator_.locate(x);
      hint = static_cast<std::uint32_t>(i);
    }
    const Cubic& c = cubic_[i];
    const double t = (x - c.x0) * c.inv_h;
    y = c.y[0] + t * (c.y[1] + t * (c.y[2] + t * c.y[3]));
    dy = (c.y[1] + t * (2.0 * c.y[2] + t * (3.0 * c.y[3]))) * c.inv_h;
    e = c.e[0] + t * (c.e[1] + t * (c.e[2] + t * c.e[3]));
    a = std::max(0.0, c.a[0] + t * (c.a[1] + t * (c.a[2] + t * c.a[3])));  // all zero without a contact radius
  }

 private:
  // The cubic Hermite interpolant on [x0, x1) in power form in t = (x − x0)/h, h = x1 − x0:
  // force y (slopes: Steffen), energy e (slopes: the force, dΠ/dδ = F), contact radius a
  // (Steffen), computed once from the nodes. One record (one cache line pair) per lookup.
  struct Cubic {
    double x0, x1, inv_h;
    double y[4], e[4], a[4];
  };
  std::vector<double> x_;
  std::vector<Cubic> cubic_;  // interval i = [x_i, x_i+1)
  IntervalLocator locator_;
};

class PairInterpolator {
 public:
  /// Everything that depends only on R*: the radius bracket, blending weight and scales, and
  /// the blended jump points, limits and losses. A DEM pair's R* never changes, so the engine
  /// computes it once per pair and keeps it (a plain value, 120 bytes).
  struct RadiusContext {
    std::size_t i = 0;
    double t = 0.0;
    Scales s{0.0, 0.0, 0.0};
    double x_jump_loading = 0.0, x_jump_retraction = 0.0;  // normalised side-of-jump thresholds
    double max_approach_nm = 0.0, cutoff_approach_nm = 0.0;
    double jump_in_approach_nm = 0.0, pull_off_approach_nm = 0.0;
    double pull_off_force_nN = 0.0, jump_in_loss_aJ = 0.0, pull_off_loss_aJ = 0.0;
    double zero_load_contact_radius_nm = 0.0;
  };
  RadiusContext context(double radius_nm) const;
  NormalResponse evaluate(const RadiusContext& c, double approach_nm, Branch branch) const {
    LookupHint hint;
    return evaluate(c, approach_nm, branch, hint);
  }
  /// The same with a contact's lookup hint (updated; see LookupHint). Inline: the DEM's
  /// inner loop calls it for every contact and step.
  NormalResponse evaluate(const RadiusContext& c, double approach_nm, Branch branch, LookupHint& hint) const {
    if (!(approach_nm <= c.max_approach_nm)) beyond_compression(c, approach_nm);
    const double x = approach_nm / c.s.approach_nm;
    const double w1 = c.t, w0 = 1.0 - c.t;
    const bool after_jump = !(x < (branch == Branch::loading ? c.x_jump_loading : c.x_jump_retraction));
    NormalResponse out;
    double y = 0, dy = 0, e = 0, a = 0;
    if (w0 > 0.0) {
      evaluate_radius(curves_[c.i], branch, x, after_jump, hint.interval[0], y, dy, e, a);
      out.force_nN += w0 * y; out.stiffness_nN_per_nm += w0 * dy; out.energy_aJ += w0 * e; out.contact_radius_nm += w0 * a;
    }
    if (w1 > 0.0) {
      evaluate_radius(curves_[c.i + 1], branch, x, after_jump, hint.interval[1], y, dy, e, a);
      out.force_nN += w1 * y; out.stiffness_nN_per_nm += w1 * dy; out.energy_aJ += w1 * e; out.contact_radius_nm += w1 * a;
    }
    out.force_nN *= c.s.force_nN;
    out.stiffness_nN_per_nm *= c.s.force_nN / c.s.approach_nm;
    out.energy_aJ *= c.s.energy_aJ();
    out.contact_radius_nm *= c.s.contact_radius_nm;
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
  static void evaluate_radius(const Radius& r, Branch b, double x, bool after_jump, std::uint32_t& hint, double& y,
                              double& dy, double& e, double& a) {
    if (x < r.x_min) {  // beyond the cutoff: no interaction
      y = dy = e = a = 0.0;
      return;
    }
    const BranchPieces& p = b == Branch::loading ? r.loading : r.retraction;
    const HermiteSegment& seg = (after_jump || p.before.empty()) ? p.after : p.before;
    seg.evaluate(x, hint, y, dy, e, a);
  }
  [[noreturn]] void out_of_range(const std::string& what) const;
  [[noreturn]] void beyond_compression(const RadiusContext& c, double approach_nm) const;

  std::string name_, origin_;
  double modulus_ = 0.0, work_ = 0.0;
  bool has_contact_radius_ = false;
  std::vector<double> radius_, cbrt_radius_;
  ScaleFactors scale_factors_;
  IntervalLocator radius_locator_;
  std::vector<Radius> curves_;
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
