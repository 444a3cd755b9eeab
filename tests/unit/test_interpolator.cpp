// Interpolator: exact at grid points, < 0.2 % from the analytic JKR and DMT laws between grid
// radii and approaches (away from the jumps), shape-preserving, and strict about its range.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "madem/contact_theory/dmt.hpp"
#include "madem/contact_theory/jkr.hpp"
#include "madem/error.hpp"
#include "madem/table/interpolator.hpp"
#include "support/table_fixtures.hpp"

using namespace madem;
using namespace madem::table;
namespace ct = madem::contact_theory;

namespace {
// Tolerance used throughout: 0.2 % of |F| plus a floor of 0.02 % of the adhesive force scale
// πwR* (relative error is meaningless where F crosses zero).
void expect_force_near(double got, double want, double scale, const std::string& what) {
  EXPECT_NEAR(got, want, 2e-3 * std::fabs(want) + 2e-4 * scale) << what;
}
const double off_grid_radii[] = {3.37, 4.9, 7.77, 11.9};
}  // namespace

TEST(Interpolator, ExactAtGridPoints) {
  const ContactTable t = test::silica_table(AnalyticLaw::maugis_dugdale);
  const PairInterpolator ip(t.pairs[0], "test");
  for (const auto& r : t.pairs[0].radii)
    for (Branch b : {Branch::loading, Branch::retraction}) {
      const auto& c = r.branch(b);
      for (std::size_t i = 0; i < c.size(); ++i) {
        if (i + 1 < c.size() && c.approach_nm[i + 1] == c.approach_nm[i]) continue;  // before-jump node
        const auto resp = ip.evaluate(r.radius_nm, c.approach_nm[i], b);
        EXPECT_NEAR(resp.force_nN, c.force_nN[i], 1e-11 * (1.0 + std::fabs(c.force_nN[i])));
        EXPECT_NEAR(resp.energy_aJ, c.energy_aJ[i], 1e-11 * (1.0 + std::fabs(c.energy_aJ[i])));
        EXPECT_NEAR(resp.contact_radius_nm, c.contact_radius_nm[i], 1e-11 * (1.0 + c.contact_radius_nm[i]));
      }
    }
}

TEST(Interpolator, MatchesJKROffGrid) {
  const ContactTable t = test::silica_table(AnalyticLaw::jkr);
  const PairTable& pt = t.pairs[0];
  const PairInterpolator ip(pt, "test");
  for (double R : off_grid_radii) {
    const auto p = pt.adhesive_pair(R);
    const double fs = ct::maugis_force_scale_nN(p), ls = ct::maugis_length_scale_nm(p);
    const double d_c = ct::jkr::pull_off_approach_nm(p);
    const double d_max = ip.max_approach_nm(R);
    EXPECT_NEAR(ip.pull_off_approach_nm(R), d_c, 2e-3 * ls);
    EXPECT_NEAR(ip.jump_in_approach_nm(R), 0.0, 1e-12);
    for (int k = 0; k <= 400; ++k) {
      const double d = std::min(d_max, d_c + 0.05 * ls + (d_max - d_c - 0.05 * ls) * k / 400.0);
      const double a = ct::jkr::contact_radius_from_approach_nm(p, d);
      const auto r = ip.evaluate(R, d, Branch::retraction);
      const std::string what = "R=" + std::to_string(R) + " d=" + std::to_string(d);
      expect_force_near(r.force_nN, ct::jkr::force_from_contact_radius_nN(p, a), fs, what);
      EXPECT_NEAR(r.energy_aJ, ct::jkr::energy_from_contact_radius_aJ(p, a),
                  2e-3 * std::fabs(ct::jkr::energy_from_contact_radius_aJ(p, a)) + 2e-4 * fs * ls) << what;
      EXPECT_NEAR(r.contact_radius_nm, a, 2e-3 * a) << what;
      if (d > d_c + 0.3 * ls) {  // the stiffness is singular at the pull-off point itself
        const double k_ref = ct::jkr::stiffness_from_approach_nN_per_nm(p, d);
        // 1 % of |k| plus 2 % of the stiffness scale πwR*/ℓ: k crosses zero at the load minimum,
        // where Steffen's limiter flattens the slope (the price of no overshoot).
        EXPECT_NEAR(r.stiffness_nN_per_nm, k_ref, 1e-2 * std::fabs(k_ref) + 2e-2 * fs / ls) << what;
      }
      // Loading branch: no force before the jump-in at δ = 0, the same contact curve after it.
      if (d < -0.05 * ls) {
        EXPECT_EQ(ip.evaluate(R, d, Branch::loading).force_nN, 0.0) << what;
      }
      if (d > 0.05 * ls) expect_force_near(ip.evaluate(R, d, Branch::loading).force_nN, r.force_nN, fs, what);
    }
  }
}

TEST(Interpolator, MatchesDMTOffGrid) {
  const ContactTable t = test::silica_table(AnalyticLaw::dmt);
  const PairTable& pt = t.pairs[1];
  const PairInterpolator ip(pt, "test");
  for (double R : off_grid_radii) {
    const auto p = pt.adhesive_pair(R);
    const double fs = ct::maugis_force_scale_nN(p), ls = ct::maugis_length_scale_nm(p);
    const double d_max = ip.max_approach_nm(R);
    for (int k = 0; k <= 400; ++k) {
      const double d = std::min(d_max, 0.02 * ls + (d_max - 0.02 * ls) * k / 400.0);
      for (Branch b : {Branch::loading, Branch::retraction}) {
        const auto r = ip.evaluate(R, d, b);
        expect_force_near(r.force_nN, ct::dmt::force_nN(p, d), fs, "d=" + std::to_string(d));
        EXPECT_NEAR(r.energy_aJ, ct::dmt::energy_aJ(p, d), 2e-3 * std::fabs(ct::dmt::energy_aJ(p, d)) + 2e-4 * fs * ls);
      }
    }
    EXPECT_EQ(ip.evaluate(R, -0.02 * ls, Branch::retraction).force_nN, 0.0);
    expect_force_near(ip.evaluate(R, 0.0, Branch::loading).force_nN, ct::dmt::pull_off_force_nN(p), fs, "jump");
  }
}

TEST(Interpolator, ShapePreservingNearPullOffWell) {
  // Between two samples the interpolant never leaves the range of their values.
  const ContactTable t = test::silica_table(AnalyticLaw::maugis_dugdale, 11.0, 6, 60);
  const PairTable& pt = t.pairs[0];
  const PairInterpolator ip(pt, "test");
  for (const auto& r : pt.radii) {
    const auto& c = r.retraction;
    for (std::size_t i = 0; i + 1 < c.size(); ++i) {
      if (c.approach_nm[i + 1] == c.approach_nm[i]) continue;
      const double lo = std::min(c.force_nN[i], c.force_nN[i + 1]), hi = std::max(c.force_nN[i], c.force_nN[i + 1]);
      for (int k = 1; k < 10; ++k) {
        const double d = c.approach_nm[i] + (c.approach_nm[i + 1] - c.approach_nm[i]) * k / 10.0;
        const double f = ip.evaluate(r.radius_nm, d, Branch::retraction).force_nN;
        EXPECT_GE(f, lo - 1e-9 * (1 + std::fabs(lo)));
        EXPECT_LE(f, hi + 1e-9 * (1 + std::fabs(hi)));
      }
    }
  }
}

TEST(Interpolator, BoundedAndEnergyConsistentNextToTheJumps) {
  // Between grid radii the blended jump points lie past one radius's own end of a branch; there
  // that radius's curve must be continued sensibly. On the bonded side of both jumps, up to
  // δ = 0, the Maugis–Dugdale and JKR forces never exceed the pull-off force in magnitude, and
  // the energy changes by the work of the force (Π' = F) — before the fix an end cubic
  // extrapolated past a pull-off gave −3000 nN (170 × F_po) within 1e-4 nm of it.
  for (AnalyticLaw law : {AnalyticLaw::maugis_dugdale, AnalyticLaw::jkr}) {
    const ContactTable t = test::silica_table(law);
    const PairInterpolator ip(t.pairs[0], "test");
    double worst = 0.0, worst_energy = 0.0;
    for (int i = 0; i <= 300; ++i) {
      const double R = ip.min_radius_nm() * std::pow(ip.max_radius_nm() / ip.min_radius_nm(), i / 300.0);
      const double f_po = ip.pull_off_force_nN(R);
      for (Branch b : {Branch::loading, Branch::retraction}) {
        const double d0 = b == Branch::loading ? ip.jump_in_approach_nm(R) : ip.pull_off_approach_nm(R);
        const double h = 1e-5;
        for (int k = 1; k <= 400; ++k) {  // (d0 itself may round to the other side of the jump)
          const double d = d0 + (0.0 - d0) * (k / 400.0) * (k / 400.0);  // dense next to the jump
          const NormalResponse r0 = ip.evaluate(R, d, b), r1 = ip.evaluate(R, d + h, b);
          worst = std::max(worst, std::fabs(r0.force_nN) / f_po);
          const double work = 0.5 * (r0.force_nN + r1.force_nN) * h;
          const double e_err = std::fabs((r1.energy_aJ - r0.energy_aJ) - work) / (f_po * h);
          worst_energy = std::max(worst_energy, e_err);
        }
      }
    }
    std::printf("%s: max |F| / F_po = %.4f, max |dPi - F d(delta)| / (F_po d(delta)) = %.2e\n",
                law == AnalyticLaw::jkr ? "JKR" : "Maugis-Dugdale", worst, worst_energy);
    EXPECT_LT(worst, 1.01);
    EXPECT_LT(worst_energy, 1e-2);  // the Hermite energy cubic itself: ≈ 3.5e-3 near the pull-off
  }
}

TEST(Interpolator, ThrowsOutsideTheTable) {
  const ContactTable t = test::silica_table(AnalyticLaw::jkr);
  const PairInterpolator ip(t.pairs[0], "silica.h5");
  EXPECT_THROW(ip.evaluate(2.9, 0.0, Branch::loading), OutOfTableRange);
  EXPECT_THROW(ip.evaluate(13.1, 0.0, Branch::loading), OutOfTableRange);
  EXPECT_THROW(ip.evaluate(std::nan(""), 0.0, Branch::loading), OutOfTableRange);
  const double d_max = ip.max_approach_nm(5.0);
  EXPECT_NO_THROW(ip.evaluate(5.0, d_max, Branch::retraction));
  try {
    ip.evaluate(5.0, d_max * 1.001, Branch::retraction);
    FAIL() << "no exception beyond the tabulated compression";
  } catch (const OutOfTableRange& e) {
    EXPECT_NE(std::string(e.what()).find("silica.h5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("beyond the tabulated compression"), std::string::npos) << e.what();
  }
  // Far beyond the separated end there is no interaction (the cutoff), by definition.
  EXPECT_EQ(ip.evaluate(5.0, ip.cutoff_approach_nm(5.0) * 3.0, Branch::loading).force_nN, 0.0);
}

TEST(Interpolator, IntervalLocatorAgreesWithBinarySearch) {
  std::vector<double> axis;
  double x = -3.0;
  for (int i = 0; i < 300; ++i) axis.push_back(x += 0.001 + 0.05 * std::fabs(std::sin(i * 0.37)));
  const IntervalLocator loc(axis);
  for (int k = 0; k < 20000; ++k) {
    const double q = axis.front() + (axis.back() - axis.front()) * k / 19999.0;
    std::size_t ref = static_cast<std::size_t>(std::upper_bound(axis.begin(), axis.end(), q) - axis.begin());
    ref = std::min<std::size_t>(std::max<std::size_t>(ref, 1) - 1, axis.size() - 2);
    EXPECT_EQ(loc.locate(q), ref) << q;
  }
}

// A contact's lookup hint (intervals and the blended piece it keeps) only saves work: a lookup
// with a warm hint gives the same bits as one with a fresh hint, along a contact-like path
// (small steps, both branches, across the jumps and the cutoff, sudden large jumps) at
// off-grid and grid radii. Restarts rely on this (hints are not checkpointed).
TEST(Interpolator, LookupHintNeverChangesTheResult) {
  const ContactTable t = test::silica_table(AnalyticLaw::maugis_dugdale);
  const PairInterpolator ip(t.pairs[0], "test");
  std::vector<double> radii(std::begin(off_grid_radii), std::end(off_grid_radii));
  radii.push_back(t.pairs[0].radii[3].radius_nm);
  std::size_t reused = 0, calls = 0;
  for (double R : radii) {
    const auto c = ip.context(R);
    const double lo = 1.5 * c.cutoff_approach_nm, hi = c.max_approach_nm;
    LookupHint warm;
    double d = lo;
    for (int k = 0; k < 20000; ++k) {
      // a slow sweep up and down, with a large jump now and then
      d = k % 2500 == 0 ? lo + (hi - lo) * std::fabs(std::sin(0.7 * k)) : d + (hi - lo) * 2e-4 * std::cos(k * 6e-4);
      d = std::clamp(d, lo, hi);
      const Branch b = (k / 1700) % 2 ? Branch::retraction : Branch::loading;
      const BlendedPiece before = warm.piece;
      const auto w = ip.evaluate(c, d, b, warm);
      LookupHint fresh;
      const auto f = ip.evaluate(c, d, b, fresh);
      ++calls;
      if (before.key == warm.piece.key && before.lo == warm.piece.lo && before.hi == warm.piece.hi) ++reused;
      ASSERT_EQ(w.force_nN, f.force_nN) << "R=" << R << " d=" << d;
      ASSERT_EQ(w.energy_aJ, f.energy_aJ) << "R=" << R << " d=" << d;
      ASSERT_EQ(w.stiffness_nN_per_nm, f.stiffness_nN_per_nm) << "R=" << R << " d=" << d;
      ASSERT_EQ(w.contact_radius_nm, f.contact_radius_nm) << "R=" << R << " d=" << d;
    }
  }
  EXPECT_GT(reused, calls / 2);  // the path does reuse pieces (else the test checks nothing)
}
