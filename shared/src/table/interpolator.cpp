#include "madem/table/interpolator.hpp"

#include <algorithm>
#include <cmath>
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
    : x_(std::move(x)), has_contact_radius_(!a.empty()) {
  for (std::size_t i = 1; i < x_.size(); ++i)
    if (!(x_[i] > x_[i - 1])) throw TableError("interpolation segment: approach not strictly increasing");
  const std::vector<double> dy = steffen_slopes(x_, y);
  const std::vector<double> da = has_contact_radius_ ? steffen_slopes(x_, a) : std::vector<double>(x_.size(), 0.0);
  if (!has_contact_radius_) a.assign(x_.size(), 0.0);
  node_.resize(x_.size());
  for (std::size_t i = 0; i < x_.size(); ++i) node_[i] = {x_[i], y[i], dy[i], e[i], a[i], da[i]};
  locator_ = IntervalLocator(x_);
}

void HermiteSegment::evaluate(double x, std::uint32_t& hint, double& y, double& dy, double& e, double& a) const {
  // the hinted interval if it holds x (then locate() would return it too), else the locator
  std::size_t i = hint;
  if (!(i + 1 < node_.size() && node_[i].x <= x && x < node_[i + 1].x)) {
    i = locator_.locate(x);
    hint = static_cast<std::uint32_t>(i);
  }
  const Node& p = node_[i];
  const Node& q = node_[i + 1];
  // cubic Hermite basis on [x_i, x_i+1], shared by force, energy and contact radius
  const double h = q.x - p.x;
  const double t = (x - p.x) / h;
  const double t2 = t * t, t3 = t2 * t;
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = (t3 - 2 * t2 + t) * h, h01 = -2 * t3 + 3 * t2, h11 = (t3 - t2) * h;
  const double d00 = (6 * t2 - 6 * t) / h, d10 = 3 * t2 - 4 * t + 1, d11 = 3 * t2 - 2 * t;
  y = h00 * p.y + h10 * p.dy + h01 * q.y + h11 * q.dy;
  dy = d00 * (p.y - q.y) + d10 * p.dy + d11 * q.dy;
  e = h00 * p.e + h10 * p.y + h01 * q.e + h11 * q.y;  // slope of Π̄ is F̄
  a = has_contact_radius_ ? std::max(0.0, h00 * p.a + h10 * p.da + h01 * q.a + h11 * q.da) : 0.0;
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

void PairInterpolator::evaluate_radius(const Radius& r, Branch b, double x, bool after_jump, std::uint32_t& hint,
                                       double& y, double& dy, double& e, double& a) const {
  if (x < r.x_min) {  // beyond the cutoff: no interaction
    y = dy = e = a = 0.0;
    return;
  }
  const BranchPieces& p = b == Branch::loading ? r.loading : r.retraction;
  const HermiteSegment& seg = (after_jump || p.before.empty()) ? p.after : p.before;
  seg.evaluate(x, hint, y, dy, e, a);
}

NormalResponse PairInterpolator::evaluate(double radius_nm, double approach_nm, Branch branch) const {
  return evaluate(context(radius_nm), approach_nm, branch);
}

NormalResponse PairInterpolator::evaluate(const RadiusContext& br, double approach_nm, Branch branch,
                                          LookupHint& hint) const {
  if (!(approach_nm <= br.max_approach_nm)) {
    std::ostringstream m;
    m << "approach " << approach_nm << " nm beyond the tabulated compression " << br.max_approach_nm
      << " nm at R* = " << std::pow((1.0 - br.t) * cbrt_radius_[br.i] + br.t * cbrt_radius_[br.i + 1], 3) << " nm";
    out_of_range(m.str());
  }
  const double x = approach_nm / br.s.approach_nm;
  const double w1 = br.t, w0 = 1.0 - br.t;
  const bool after_jump = !(x < (branch == Branch::loading ? br.x_jump_loading : br.x_jump_retraction));

  NormalResponse out;
  double y = 0, dy = 0, e = 0, a = 0;
  if (w0 > 0.0) {
    evaluate_radius(curves_[br.i], branch, x, after_jump, hint.interval[0], y, dy, e, a);
    out.force_nN += w0 * y; out.stiffness_nN_per_nm += w0 * dy; out.energy_aJ += w0 * e; out.contact_radius_nm += w0 * a;
  }
  if (w1 > 0.0) {
    evaluate_radius(curves_[br.i + 1], branch, x, after_jump, hint.interval[1], y, dy, e, a);
    out.force_nN += w1 * y; out.stiffness_nN_per_nm += w1 * dy; out.energy_aJ += w1 * e; out.contact_radius_nm += w1 * a;
  }
  out.force_nN *= br.s.force_nN;
  out.stiffness_nN_per_nm *= br.s.force_nN / br.s.approach_nm;
  out.energy_aJ *= br.s.energy_aJ();
  out.contact_radius_nm *= br.s.contact_radius_nm;
  return out;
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

}  // namespace madem::table
