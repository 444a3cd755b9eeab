#include "madem/table/interpolator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "madem/error.hpp"

namespace madem::table {

// ---------------------------------------------------------------- IntervalLocator
IntervalLocator::IntervalLocator(const std::vector<double>& axis) : axis_(axis.data()), n_(axis.size()) {
  if (n_ < 2) throw TableError("interpolation axis needs at least 2 points");
  x0_ = axis.front();
  const double span = axis.back() - x0_;
  const std::size_t n_buckets = 16 * n_;  // samples cluster near the pull-off well: keep walks short
  inv_h_ = span > 0.0 ? static_cast<double>(n_buckets) / span : 0.0;
  bucket_.resize(n_buckets + 1);
  std::size_t i = 0;
  for (std::size_t k = 0; k <= n_buckets; ++k) {
    const double xk = x0_ + static_cast<double>(k) / inv_h_;
    while (i + 2 < n_ && axis[i + 1] <= xk) ++i;
    bucket_[k] = static_cast<unsigned>(i);
  }
}

std::size_t IntervalLocator::locate(double x) const {
  double u = (x - x0_) * inv_h_;
  if (!(u > 0.0)) return 0;  // also catches NaN
  const std::size_t last_bucket = bucket_.size() - 1;
  std::size_t k = u >= static_cast<double>(last_bucket) ? last_bucket : static_cast<std::size_t>(u);
  std::size_t i = bucket_[k];
  while (i > 0 && axis_[i] > x) --i;  // a bucket start rounded above x
  while (i + 2 < n_ && axis_[i + 1] <= x) ++i;
  return i;
}

// ---------------------------------------------------------------- HermiteSegment
namespace {
double sign(double v) { return (v > 0.0) - (v < 0.0); }

// Steffen (1990) slopes: monotone between data points, third-order accurate elsewhere.
std::vector<double> steffen_slopes(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> d(n, 0.0);
  if (n < 2) return d;
  std::vector<double> h(n - 1), s(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x[i + 1] - x[i];
    s[i] = (y[i + 1] - y[i]) / h[i];
  }
  if (n == 2) {
    d[0] = d[1] = s[0];
    return d;
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double p = (s[i - 1] * h[i] + s[i] * h[i - 1]) / (h[i - 1] + h[i]);
    d[i] = (sign(s[i - 1]) + sign(s[i])) * std::min({std::fabs(s[i - 1]), std::fabs(s[i]), 0.5 * std::fabs(p)});
  }
  auto end_slope = [](double s0, double s1, double h0, double h1) {
    const double p = s0 * (1.0 + h0 / (h0 + h1)) - s1 * h0 / (h0 + h1);
    if (p * s0 <= 0.0) return 0.0;
    if (std::fabs(p) > 2.0 * std::fabs(s0)) return 2.0 * s0;
    return p;
  };
  d[0] = end_slope(s[0], s[1], h[0], h[1]);
  d[n - 1] = end_slope(s[n - 2], s[n - 3], h[n - 2], h[n - 3]);
  return d;
}

}  // namespace

HermiteSegment::HermiteSegment(std::vector<double> x, std::vector<double> y, std::vector<double> e,
                               std::vector<double> a)
    : x_(std::move(x)) {
  for (std::size_t i = 1; i < x_.size(); ++i)
    if (!(x_[i] > x_[i - 1])) throw TableError("interpolation segment: approach not strictly increasing");
  const bool has_contact_radius = !a.empty();
  const std::vector<double> dy = steffen_slopes(x_, y);
  const std::vector<double> da = has_contact_radius ? steffen_slopes(x_, a) : std::vector<double>(x_.size(), 0.0);
  if (!has_contact_radius) a.assign(x_.size(), 0.0);
  // Hermite data (values p0, p1, slopes m0, m1 in t) → power form c0 + c1 t + c2 t² + c3 t³
  auto power = [](double p0, double m0, double p1, double m1, double* c) {
    c[0] = p0;
    c[1] = m0;
    c[2] = -3.0 * p0 - 2.0 * m0 + 3.0 * p1 - m1;
    c[3] = 2.0 * p0 + m0 - 2.0 * p1 + m1;
  };
  cubic_.resize(x_.size() > 1 ? x_.size() - 1 : 0);
  for (std::size_t i = 0; i + 1 < x_.size(); ++i) {
    Cubic& c = cubic_[i];
    const double h = x_[i + 1] - x_[i];
    c.x0 = x_[i];
    c.x1 = x_[i + 1];
    c.inv_h = 1.0 / h;
    power(y[i], dy[i] * h, y[i + 1], dy[i + 1] * h, c.y);
    power(e[i], y[i] * h, e[i + 1], y[i + 1] * h, c.e);  // slope of Π̄ is F̄
    power(a[i], da[i] * h, a[i + 1], da[i + 1] * h, c.a);
  }
  locator_ = IntervalLocator(x_);
}

// ---------------------------------------------------------------- PairInterpolator
namespace {
// Splits a branch at its duplicated node and normalises it.
void make_pieces(const BranchCurve& c, const JumpPoint& jump, const Scales& sc, HermiteSegment& before,
                 HermiteSegment& after, double& x_jump) {
  const std::size_t n = c.size();
  std::size_t split = 0;
  if (jump.present)
    for (std::size_t i = 1; i < n; ++i)
      if (c.approach_nm[i] == c.approach_nm[i - 1]) { split = i; break; }
  auto piece = [&](std::size_t first, std::size_t last) {
    std::vector<double> x, y, e, a;
    for (std::size_t i = first; i < last; ++i) {
      x.push_back(c.approach_nm[i] / sc.approach_nm);
      y.push_back(c.force_nN[i] / sc.force_nN);
      e.push_back(c.energy_aJ[i] / sc.energy_aJ());
      if (c.has_contact_radius()) a.push_back(c.contact_radius_nm[i] / sc.contact_radius_nm);
    }
    return HermiteSegment(std::move(x), std::move(y), std::move(e), std::move(a));
  };
  if (split > 0) {
    before = piece(0, split);
    after = piece(split, n);
    x_jump = jump.approach_nm / sc.approach_nm;
  } else {
    after = piece(0, n);
    x_jump = -std::numeric_limits<double>::infinity();
  }
}
}  // namespace

PairInterpolator::PairInterpolator(const PairTable& p, std::string origin)
    : name_(p.name), origin_(std::move(origin)), modulus_(p.effective_modulus_GPa), work_(p.work_of_adhesion) {
  has_contact_radius_ = true;
  scale_factors_ = ScaleFactors(p.effective_modulus_GPa, p.work_of_adhesion);
  for (const auto& r : p.radii) {
    radius_.push_back(r.radius_nm);
    cbrt_radius_.push_back(std::cbrt(r.radius_nm));
    has_contact_radius_ = has_contact_radius_ && r.loading.has_contact_radius() && r.retraction.has_contact_radius();
  }
  radius_locator_ = IntervalLocator(cbrt_radius_);
  // the table's error estimates without the curves (per-sample errors dropped): what a run reports
  estimates_.name = p.name;
  estimates_.mesh_error_method = p.mesh_error_method;
  estimates_.node_checks = p.node_checks;
  estimates_.node_force_tolerance = p.node_force_tolerance;
  estimates_.node_jump_tolerance_nm = p.node_jump_tolerance_nm;
  for (const auto& r : p.radii) {
    RadiusCurves e;
    e.radius_nm = r.radius_nm;
    e.mesh_error = r.mesh_error;
    e.mesh_error.loading_force_nN.clear();
    e.mesh_error.retraction_force_nN.clear();
    estimates_.radii.push_back(std::move(e));
  }
  curves_.resize(p.radii.size());
  for (std::size_t i = 0; i < p.radii.size(); ++i) {
    const auto& r = p.radii[i];
    // the same arithmetic as queries use, so that grid radii reproduce the table exactly
    const Scales sc = scale_factors_.at(r.radius_nm, cbrt_radius_[i]);
    Radius& n = curves_[i];
    make_pieces(r.loading, r.jump_in, sc, n.loading.before, n.loading.after, n.loading.x_jump);
    make_pieces(r.retraction, r.pull_off, sc, n.retraction.before, n.retraction.after, n.retraction.x_jump);
    n.x_min = r.loading.approach_nm.front() / sc.approach_nm;
    n.max_approach_nm = std::min(r.loading.approach_nm.back(), r.retraction.approach_nm.back());
    n.x_max = n.max_approach_nm / sc.approach_nm;
    n.x_jump_in = r.jump_in.approach_nm / sc.approach_nm;
    n.x_pull_off = r.pull_off.approach_nm / sc.approach_nm;
    n.y_min = *std::min_element(r.retraction.force_nN.begin(), r.retraction.force_nN.end()) / sc.force_nN;
    n.e_loss_in = (r.jump_in.energy_before_aJ - r.jump_in.energy_after_aJ) / sc.energy_aJ();
    n.e_loss_off = (r.pull_off.energy_before_aJ - r.pull_off.energy_after_aJ) / sc.energy_aJ();
    // first sign change − → + of the force on the retraction branch, in contact (a > 0)
    const auto& c = r.retraction;
    if (c.has_contact_radius())
      for (std::size_t k = 1; k < c.size(); ++k)
        if (c.force_nN[k - 1] < 0.0 && c.force_nN[k] >= 0.0 && c.contact_radius_nm[k] > 0.0) {
          const double t = -c.force_nN[k - 1] / (c.force_nN[k] - c.force_nN[k - 1]);
          n.a_zero_load = (c.contact_radius_nm[k - 1] + t * (c.contact_radius_nm[k] - c.contact_radius_nm[k - 1])) /
                          sc.contact_radius_nm;
          break;
        }
  }
}

void PairInterpolator::out_of_range(const std::string& what) const {
  throw OutOfTableRange(origin_ + ": pair '" + name_ + "': " + what);
}

PairInterpolator::RadiusContext PairInterpolator::context(double radius_nm) const {
  if (!(radius_nm >= radius_.front() && radius_nm <= radius_.back())) {
    std::ostringstream m;
    m << "effective radius " << radius_nm << " nm outside the tabulated range [" << radius_.front() << ", "
      << radius_.back() << "] nm";
    out_of_range(m.str());
  }
  RadiusContext b;
  const double s = std::cbrt(radius_nm);
  b.i = radius_locator_.locate(s);
  b.t = (s - cbrt_radius_[b.i]) / (cbrt_radius_[b.i + 1] - cbrt_radius_[b.i]);
  if (radius_nm == radius_[b.i]) b.t = 0.0;
  if (radius_nm == radius_[b.i + 1]) b.t = 1.0;
  b.s = scale_factors_.at(radius_nm, s);
  b.stiffness_scale = b.s.force_nN / b.s.approach_nm;
  const Radius& r0 = curves_[b.i];
  const Radius& r1 = curves_[b.i + 1];
  // Side of a jump: the blended jump position where both radii have one, else the one there is.
  auto side = [&](const BranchPieces& j0, const BranchPieces& j1) {
    if (std::isfinite(j0.x_jump) && std::isfinite(j1.x_jump)) return (1.0 - b.t) * j0.x_jump + b.t * j1.x_jump;
    return std::isfinite(j0.x_jump) ? j0.x_jump : j1.x_jump;
  };
  b.x_jump_loading = side(r0.loading, r1.loading);
  b.x_jump_retraction = side(r0.retraction, r1.retraction);
  // grid radii keep their tabulated end exactly; between radii the smaller normalised end
  b.max_approach_nm = b.t == 0.0 ? r0.max_approach_nm
                      : b.t == 1.0 ? r1.max_approach_nm
                                   : std::min(r0.x_max, r1.x_max) * b.s.approach_nm;
  b.cutoff_approach_nm = std::min(r0.x_min, r1.x_min) * b.s.approach_nm;
  b.jump_in_approach_nm = ((1.0 - b.t) * r0.x_jump_in + b.t * r1.x_jump_in) * b.s.approach_nm;
  b.pull_off_approach_nm = ((1.0 - b.t) * r0.x_pull_off + b.t * r1.x_pull_off) * b.s.approach_nm;
  b.pull_off_force_nN = std::max(0.0, -blend(b, &Radius::y_min, &Scales::force_nN));
  b.jump_in_loss_aJ = std::max(0.0, blend(b, &Radius::e_loss_in, nullptr));
  b.pull_off_loss_aJ = std::max(0.0, blend(b, &Radius::e_loss_off, nullptr));
  b.zero_load_contact_radius_nm = blend(b, &Radius::a_zero_load, &Scales::contact_radius_nm);
  return b;
}

double PairInterpolator::blend(const RadiusContext& b, double Radius::*field, double Scales::*scale) const {
  const double v = (1.0 - b.t) * (curves_[b.i].*field) + b.t * (curves_[b.i + 1].*field);
  return v * (scale ? b.s.*scale : b.s.energy_aJ());
}

NormalResponse PairInterpolator::evaluate(double radius_nm, double approach_nm, Branch branch) const {
  return evaluate(context(radius_nm), approach_nm, branch);
}

// Each radius k with weight w_k > 0 contributes, in x ≥ its cutoff x_min, its cubic on the
// interval holding x, P(t) = Σ c_j t^j with t = (x − x0)/h = α + β u (u = x − base,
// α = (base − x0)/h, β = 1/h), re-expanded in u:
//   d0 = c0 + c1α + c2α² + c3α³, d1 = β(c1 + 2c2α + 3c3α²), d2 = β²(c2 + 3c3α), d3 = β³c3;
// below its cutoff, nothing. The piece holds on the intersection of those intervals.
void PairInterpolator::build_piece(const RadiusContext& c, Branch b, bool after_jump, double x, LookupHint& hint) const {
  constexpr double infinity = std::numeric_limits<double>::infinity();
  BlendedPiece& p = hint.piece;
  p.key = piece_key(b, after_jump);
  p.lo = -infinity;
  p.hi = infinity;
  const HermiteSegment::Cubic* cubic[2] = {nullptr, nullptr};
  HermiteSegment::Cubic continued[2];  // a radius's curve continued past its end (below)
  const double weight[2] = {1.0 - c.t, c.t};
  for (int k = 0; k < 2; ++k) {
    if (!(weight[k] > 0.0)) continue;
    const Radius& r = curves_[c.i + static_cast<std::size_t>(k)];
    if (x < r.x_min) {  // beyond this radius's cutoff: no interaction
      p.hi = std::min(p.hi, r.x_min);
      continue;
    }
    const BranchPieces& pieces = b == Branch::loading ? r.loading : r.retraction;
    const HermiteSegment& seg = (after_jump || pieces.before.empty()) ? pieces.after : pieces.before;
    const HermiteSegment::Cubic& q = seg.interval(x, hint.interval[k]);
    if (x < seg.x_front() || x > seg.x_back()) {
      // Beyond this radius's own end of the branch (next to a jump, where the blended jump
      // point lies past this radius's): its curve is continued at its end value — constant
      // force and contact radius, energy growing with that force — not by its end cubic,
      // which near a pull-off (vertical tangent) reached up to 819 times the pull-off force on
      // the shipped Maugis–Dugdale table (168 times within 1e-5 nm of one).
      const bool front = x < seg.x_front();
      const double t = front ? 0.0 : 1.0;
      auto at_end = [t](const double* w) { return w[0] + t * (w[1] + t * (w[2] + t * w[3])); };
      HermiteSegment::Cubic& c_end = continued[k];  // x1 unused: add() below reads x0 and inv_h
      c_end.x0 = front ? q.x0 : q.x1;
      c_end.inv_h = q.inv_h;
      c_end.y[0] = at_end(q.y);
      c_end.e[0] = at_end(q.e);
      c_end.e[1] = q.e[1] + t * (2.0 * q.e[2] + t * 3.0 * q.e[3]);  // dΠ/dt at the end (∝ its force)
      c_end.a[0] = at_end(q.a);
      c_end.y[1] = c_end.y[2] = c_end.y[3] = c_end.e[2] = c_end.e[3] = c_end.a[1] = c_end.a[2] = c_end.a[3] = 0.0;
      cubic[k] = &c_end;
      if (front) {
        p.lo = std::max(p.lo, r.x_min);
        p.hi = std::min(p.hi, seg.x_front());
      } else {  // (x_back itself belongs to the end cubic)
        p.lo = std::max({p.lo, r.x_min, std::nextafter(seg.x_back(), infinity)});
      }
      continue;
    }
    cubic[k] = &q;
    p.lo = std::max({p.lo, r.x_min, q.x0});
    p.hi = std::min(p.hi, q.x1);
  }
  p.base = BlendedPiece::base_of(p.lo);
  auto add = [](const double* cj, double w, double alpha, double beta, double* d) {
    const double a2 = alpha * alpha, b2 = beta * beta;
    d[0] += w * (cj[0] + cj[1] * alpha + cj[2] * a2 + cj[3] * a2 * alpha);
    d[1] += w * (beta * (cj[1] + 2.0 * cj[2] * alpha + 3.0 * cj[3] * a2));
    d[2] += w * (b2 * (cj[2] + 3.0 * cj[3] * alpha));
    d[3] += w * (b2 * beta * cj[3]);
  };
  // summed in registers, then stored: clearing the piece in place (`p = BlendedPiece{}`)
  // compiled to `rep stos`, whose start-up cost was a sixth of this function's time on the
  // benchmark's moving contacts
  double y[4] = {0.0, 0.0, 0.0, 0.0}, e[4] = {0.0, 0.0, 0.0, 0.0}, a[4] = {0.0, 0.0, 0.0, 0.0};
  for (int k = 0; k < 2; ++k) {
    if (!cubic[k]) continue;
    const HermiteSegment::Cubic& q = *cubic[k];
    const double alpha = (p.base - q.x0) * q.inv_h, beta = q.inv_h;
    add(q.y, weight[k], alpha, beta, y);
    add(q.e, weight[k], alpha, beta, e);
    add(q.a, weight[k], alpha, beta, a);
  }
  for (int j = 0; j < 4; ++j) {
    p.y[j] = y[j];
    p.e[j] = e[j];
    p.a[j] = a[j];
  }
}

void PairInterpolator::beyond_compression(const RadiusContext& c, double approach_nm) const {
  std::ostringstream m;
  m << "approach " << approach_nm << " nm beyond the tabulated compression " << c.max_approach_nm
    << " nm at R* = " << std::pow((1.0 - c.t) * cbrt_radius_[c.i] + c.t * cbrt_radius_[c.i + 1], 3) << " nm";
  out_of_range(m.str());
}

double PairInterpolator::jump_in_approach_nm(double r) const { return context(r).jump_in_approach_nm; }
double PairInterpolator::pull_off_approach_nm(double r) const { return context(r).pull_off_approach_nm; }
double PairInterpolator::cutoff_approach_nm(double r) const { return context(r).cutoff_approach_nm; }
double PairInterpolator::pull_off_force_nN(double r) const { return context(r).pull_off_force_nN; }
double PairInterpolator::jump_in_loss_aJ(double r) const { return context(r).jump_in_loss_aJ; }
double PairInterpolator::pull_off_loss_aJ(double r) const { return context(r).pull_off_loss_aJ; }
double PairInterpolator::zero_load_contact_radius_nm(double r) const { return context(r).zero_load_contact_radius_nm; }
double PairInterpolator::max_approach_nm(double radius_nm) const { return context(radius_nm).max_approach_nm; }

// ---------------------------------------------------------------- TableInterpolator
TableInterpolator::TableInterpolator(const ContactTable& table, const std::string& origin) : origin_(origin) {
  for (const auto& p : table.pairs) pairs_.emplace(p.name, PairInterpolator(p, origin));
}
const PairInterpolator& TableInterpolator::pair(const std::string& name) const {
  const auto it = pairs_.find(name);
  if (it == pairs_.end()) throw TableError(origin_ + ": no pair '" + name + "' in the table");
  return it->second;
}

StatedUncertainty PairInterpolator::stated_uncertainty(double low_nm, double high_nm) const {
  return table::stated_uncertainty(estimates_, low_nm, high_nm);
}

}  // namespace madem::table
