// Displacement-controlled branches from equilibrium paths: jumps where JKR theory puts them,
// stored energy consistent with ∮F dδ.
#include <gtest/gtest.h>

#include <cmath>

#include "madem/contact_theory/jkr.hpp"
#include "madem/table/analytic_table.hpp"
#include "madem/table/branch_builder.hpp"

using namespace madem;
using namespace madem::table;
namespace ct = madem::contact_theory;

namespace {
PairTable jkr_pair() {
  PairTable p;
  p.name = "pp";
  p.effective_modulus_GPa = 37.07;
  p.work_of_adhesion = 0.7673;
  p.equilibrium_gap_nm = 0.165;
  return p;
}
double loop_integral(const BranchCurve& load, const BranchCurve& ret) {
  auto integral = [](const BranchCurve& c) {
    double s = 0;
    for (std::size_t i = 1; i < c.size(); ++i)
      s += 0.5 * (c.force_nN[i] + c.force_nN[i - 1]) * (c.approach_nm[i] - c.approach_nm[i - 1]);
    return s;
  };
  return integral(load) - integral(ret);  // work in on loading minus work out on retraction
}
}  // namespace

TEST(BranchBuilder, JKRJumpsAndPullOff) {
  const PairTable p = jkr_pair();
  const double R = 5.0;
  const auto ap = p.adhesive_pair(R);
  const RadiusCurves rc = analytic_radius_curves(AnalyticLaw::jkr, p, R, 2000.0, 0.6, 400, 20000);
  const double fs = ct::maugis_force_scale_nN(ap), ls = ct::maugis_length_scale_nm(ap);
  ASSERT_TRUE(rc.jump_in.present);
  ASSERT_TRUE(rc.pull_off.present);
  // Jump-in at δ = 0 from F = 0 onto the stable branch, P = −(4/3)πwR (a³ = 2πwR²/E*).
  EXPECT_NEAR(rc.jump_in.approach_nm, 0.0, 1e-4 * ls);
  EXPECT_EQ(rc.jump_in.force_before_nN, 0.0);
  EXPECT_NEAR(rc.jump_in.force_after_nN, -4.0 / 3.0 * fs, 2e-3 * fs);
  // Pull-off under displacement control at δ_c with P = −(5/6)πwR, landing at F = 0.
  EXPECT_NEAR(rc.pull_off.approach_nm, ct::jkr::pull_off_approach_nm(ap), 1e-3 * ls);
  EXPECT_NEAR(rc.pull_off.force_before_nN, -5.0 / 6.0 * fs, 5e-3 * fs);
  EXPECT_EQ(rc.pull_off.force_after_nN, 0.0);
  // The retraction passes through the load-controlled minimum −(3/2)πwR.
  double f_min = 0;
  for (double f : rc.retraction.force_nN) f_min = std::min(f_min, f);
  EXPECT_NEAR(f_min, -1.5 * fs, 2e-3 * fs);
  // Energy lost in the two jumps equals the area of the hysteresis loop.
  const double loss = (rc.jump_in.energy_before_aJ - rc.jump_in.energy_after_aJ) +
                      (rc.pull_off.energy_before_aJ - rc.pull_off.energy_after_aJ);
  EXPECT_GT(loss, 0.0);
  EXPECT_NEAR(loss, loop_integral(rc.loading, rc.retraction), 1e-2 * loss);
  // Energy after jump-in matches JKR's closed form at a³ = 2πwR²/E*.
  EXPECT_NEAR(rc.jump_in.energy_after_aJ, ct::jkr::energy_from_contact_radius_aJ(ap, ct::jkr::jump_in_contact_radius_nm(ap)),
              1e-3 * fs * ls);
}

TEST(BranchBuilder, ContinuousPathHasNoJump) {
  // Hertz: monotone path, no jump; contact onset marks δ = 0.
  PairTable p = jkr_pair();
  p.work_of_adhesion = 0.0;
  const RadiusCurves rc = analytic_radius_curves(AnalyticLaw::hertz, p, 5.0, 500.0, 0.6, 200, 4000);
  EXPECT_FALSE(rc.jump_in.present);
  EXPECT_FALSE(rc.pull_off.present);
  EXPECT_EQ(rc.jump_in.approach_nm, 0.0);
  EXPECT_EQ(rc.loading.force_nN, rc.retraction.force_nN);
}

TEST(BranchBuilder, RejectsPathWithTwoFolds) {
  std::vector<PathPoint> path;
  for (double d : {0.0, 0.1, 0.05, 0.2, 0.15, 0.3, 0.4}) path.push_back({d, d, 0.0});
  path.front().force_nN = 0.0;
  RadiusCurves rc;
  BranchBuildOptions opt;
  opt.separated_start_nm = -0.1;
  EXPECT_THROW(build_branches_from_path(path, Scales{1, 1, 1}, opt, rc), TableError);
}
