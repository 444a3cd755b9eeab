#include "madem/table/branch_builder.hpp"

#include <algorithm>
#include <cmath>

#include "madem/error.hpp"

namespace madem::table {
namespace {

struct Sample {
  double d, f, e, a;
};

// Linear state on the segment p→q at approach d (energy by the trapezoidal rule from p).
Sample crossing(const Sample& p, const Sample& q, double d) {
  const double t = (q.d == p.d) ? 0.0 : (d - p.d) / (q.d - p.d);
  Sample s{d, p.f + t * (q.f - p.f), 0.0, p.a + t * (q.a - p.a)};
  s.e = p.e + 0.5 * (p.f + s.f) * (d - p.d);
  return s;
}

// Dense branch following the running extremum of δ, in walking order. `forward` walks the
// path from its start (running max), otherwise from its end (running min).
std::vector<Sample> follow(const std::vector<Sample>& path, bool forward, JumpPoint& jump,
                           const char* what) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(path.size());
  auto at = [&](std::ptrdiff_t k) -> const Sample& { return path[static_cast<std::size_t>(forward ? k : n - 1 - k)]; };
  auto beyond = [&](double d, double extreme) { return forward ? d > extreme : d < extreme; };
  std::vector<Sample> out{at(0)};
  double extreme = at(0).d;
  bool retreating = false;
  for (std::ptrdiff_t k = 1; k < n; ++k) {
    const Sample& s = at(k);
    if (!beyond(s.d, extreme)) {
      retreating = true;
      continue;
    }
    if (retreating) {
      if (jump.present) throw TableError(std::string("equilibrium path needs two jumps on the ") + what + " branch");
      const Sample landing = crossing(at(k - 1), s, extreme);
      jump.present = true;
      jump.approach_nm = extreme;
      jump.force_before_nN = out.back().f;
      jump.energy_before_aJ = out.back().e;
      jump.force_after_nN = landing.f;
      jump.energy_after_aJ = landing.e;
      out.push_back(landing);
      retreating = false;
    }
    out.push_back(s);
    extreme = s.d;
  }
  if (retreating) throw TableError(std::string("equilibrium path ends while unstable on the ") + what + " branch");
  if (!forward) std::reverse(out.begin(), out.end());
  return out;
}

// Keeps ~m samples of [first, last) chosen uniformly in arclength of (asinh Δ̄, asinh F̄),
// which clusters them where the curve bends (pull-off well, vertical tangents) and thins
// the long power-law tail at high load. Both ends are always kept.
void select_by_arclength(const std::vector<Sample>& dense, std::size_t first, std::size_t last,
                         std::size_t m, const Scales& sc, std::vector<Sample>& kept) {
  const std::size_t n = last - first;
  if (n <= m) {
    kept.insert(kept.end(), dense.begin() + static_cast<std::ptrdiff_t>(first), dense.begin() + static_cast<std::ptrdiff_t>(last));
    return;
  }
  std::vector<double> s(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    const Sample& p = dense[first + i - 1];
    const Sample& q = dense[first + i];
    const double dx = std::asinh(q.d / sc.approach_nm) - std::asinh(p.d / sc.approach_nm);
    const double dy = std::asinh(q.f / sc.force_nN) - std::asinh(p.f / sc.force_nN);
    s[i] = s[i - 1] + std::hypot(dx, dy);
  }
  kept.push_back(dense[first]);
  std::size_t last_kept = 0;
  for (std::size_t j = 1; j + 1 < m; ++j) {
    const double target = s.back() * static_cast<double>(j) / static_cast<double>(m - 1);
    std::size_t i = static_cast<std::size_t>(std::lower_bound(s.begin(), s.end(), target) - s.begin());
    if (i <= last_kept) i = last_kept + 1;
    if (i >= n - 1) break;
    kept.push_back(dense[first + i]);
    last_kept = i;
  }
  kept.push_back(dense[last - 1]);
}

BranchCurve to_curve(const std::vector<Sample>& dense, const JumpPoint& jump, const Scales& sc,
                     std::size_t samples, bool with_a) {
  // split at the duplicated node so each smooth part is thinned separately
  std::size_t split = dense.size();
  if (jump.present)
    for (std::size_t i = 1; i < dense.size(); ++i)
      if (dense[i].d == dense[i - 1].d) { split = i; break; }
  std::vector<Sample> kept;
  const std::size_t m_total = std::max<std::size_t>(samples, 8);
  if (split == dense.size()) {
    select_by_arclength(dense, 0, dense.size(), m_total, sc, kept);
  } else {
    const std::size_t m1 = std::max<std::size_t>(4, m_total * split / dense.size());
    const std::size_t m2 = std::max<std::size_t>(4, m_total - std::min(m_total - 4, m1));
    select_by_arclength(dense, 0, split, m1, sc, kept);
    select_by_arclength(dense, split, dense.size(), m2, sc, kept);
  }
  BranchCurve c;
  for (const Sample& s : kept) {
    c.approach_nm.push_back(s.d);
    c.force_nN.push_back(s.f);
    c.energy_aJ.push_back(s.e);
    if (with_a) c.contact_radius_nm.push_back(s.a);
  }
  return c;
}

}  // namespace

void build_branches_from_path(const std::vector<PathPoint>& path, const Scales& scales,
                              const BranchBuildOptions& opt, RadiusCurves& out) {
  if (path.size() < 4) throw TableError("equilibrium path too short");
  if (opt.contact_onset_index >= path.size()) throw TableError("contact onset index outside the path");
  std::vector<Sample> full;
  full.reserve(path.size() + 1);
  std::size_t onset = opt.contact_onset_index;
  if (opt.separated_start_nm < path.front().approach_nm) {
    if (path.front().force_nN != 0.0)
      throw TableError("path must start at zero force to be extended to the separated start");
    full.push_back({opt.separated_start_nm, 0.0, 0.0, 0.0});
    ++onset;
  }
  for (const auto& p : path) full.push_back({p.approach_nm, p.force_nN, 0.0, p.contact_radius_nm});
  for (std::size_t k = 1; k < full.size(); ++k)
    full[k].e = full[k - 1].e + 0.5 * (full[k].f + full[k - 1].f) * (full[k].d - full[k - 1].d);

  out.jump_in = JumpPoint{};
  out.pull_off = JumpPoint{};
  const auto loading = follow(full, true, out.jump_in, "loading");
  const auto retraction = follow(full, false, out.pull_off, "retraction");
  // A continuous curve: mark the contact onset for bond bookkeeping (no force jump).
  for (JumpPoint* j : {&out.jump_in, &out.pull_off}) {
    if (j->present) continue;
    const Sample& s = full[onset];
    *j = JumpPoint{false, s.d, s.f, s.f, s.e, s.e};
  }
  out.loading = to_curve(loading, out.jump_in, scales, opt.samples_per_branch, opt.with_contact_radius);
  out.retraction = to_curve(retraction, out.pull_off, scales, opt.samples_per_branch, opt.with_contact_radius);
}

}  // namespace madem::table
