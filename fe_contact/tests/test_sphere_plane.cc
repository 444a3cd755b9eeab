// The FE calibrator against independent references, on reduced meshes (CI-sized):
//  - rigid limit: a very stiff sphere's pull-off equals the exact volume integral of the 9-3
//    law over a rigid sphere (computed here by quadrature, independently of the FE code);
//  - the contact force evaluated two ways (total body force, equator reaction) agrees, and the
//    FE energy equals ∫F dδ along the path (the path is an equilibrium path of Π);
//  - a soft, strongly adhesive sphere (Tabor μ ≈ 2.3) jumps in and pulls off: hysteresis with
//    positive loss, the two branches coincide beyond jump-in;
//  - a written table passes the shared reader/interpolator, and interpolating between two
//    computed radii agrees with a direct FE run at the middle radius within 1 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "madem/table/interpolator.hpp"
#include "madem/table/table_io.hpp"
#include "madem/units.hpp"
#include "madem_fe/calibration.h"
#include "sphere_on_rigid_plane.h"

using namespace madem;
using madem::units::pi;

namespace {

fe::FeCalibrationSpec spec_for(double w, double E, double nu, double R1, double R2, double max_approach_over_R) {
  fe::FeCalibrationSpec s = fe::testing::sphere_on_rigid_plane(w, E, nu, {R1, R2}, max_approach_over_R);
  s.mesh.surface_element_over_z0 = 0.5;  // reduced mesh (production: 0.33)
  return s;
}

double min_force(const fe::PathRecord& r) {
  double f = 0.0;
  for (const auto& s : r.states) f = std::min(f, s.body_force_nN);
  return f;
}

// Exact force of the 9-3 law on a rigid sphere at gap D: ∫ −β1Φ′(z) π(R² − (z−D−R)²) dz,
// Simpson's rule on a grid graded toward the surface.
double rigid_sphere_force(const fe::LJHalfSpace& lj, double R, double D) {
  const int n = 20000;  // even
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;          // z = D + 2R t³ clusters points near z = D
    const double z = D + 2.0 * R * t * t * t, dz_dt = 6.0 * R * t * t;
    const double area = pi * (R * R - (z - D - R) * (z - D - R));
    const double f = -lj.energy_density_derivative(z) * area * dz_dt;
    sum += f * (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0));
  }
  return sum / (3.0 * n);
}

}  // namespace

TEST(SpherePlane, RigidLimitPullOffMatchesExactVolumeIntegral) {
  const double w = 0.10962, R = 20.0 * 0.165;  // R/z0 = 20
  const auto spec = spec_for(w, 2000.0, 0.3, R, 1.1 * R, 0.02);  // Tabor μ ≈ 0.01
  const fe::RadiusResult r = fe::compute_radius(spec, spec.pairs[0], R);
  // reference: minimum over D of the rigid-sphere force (golden section)
  const fe::LJHalfSpace lj(w, 0.165);
  double a = 0.12, b = 0.25;
  for (int k = 0; k < 80; ++k) {
    const double c = b - 0.618033988749895 * (b - a), d = a + 0.618033988749895 * (b - a);
    if (rigid_sphere_force(lj, R, c) < rigid_sphere_force(lj, R, d))
      b = d;
    else
      a = c;
  }
  const double reference = rigid_sphere_force(lj, R, 0.5 * (a + b));
  // fe_contact_notes §2: F/(2πwR) = −0.938 at R/z0 = 20 (Derjaguin would give −1)
  EXPECT_NEAR(reference / (2.0 * pi * w * R), -0.938, 0.002);
  EXPECT_NEAR(min_force(r.path) / reference, 1.0, 0.005) << "FE " << min_force(r.path) << " nN, exact " << reference;
  EXPECT_LT(r.max_reaction_mismatch, 1e-6);
  EXPECT_LT(r.max_energy_mismatch, 2e-3);
  EXPECT_FALSE(r.curves.pull_off.present);  // μ ≈ 0.01: no instability
}

TEST(SpherePlane, SoftAdhesiveSphereJumpsInAndPullsOff) {
  const double w = 7 * 0.10962, R = 3.0;  // E* = 5.5 GPa: Tabor μ ≈ 2.4
  const auto spec = spec_for(w, 5.0, 0.3, R, 3.3, 0.1);
  const fe::RadiusResult r = fe::compute_radius(spec, spec.pairs[0], R);
  const auto& c = r.curves;
  EXPECT_GT(c.tabor_parameter, 2.0);
  ASSERT_TRUE(c.jump_in.present);
  ASSERT_TRUE(c.pull_off.present);
  EXPECT_LT(c.pull_off.approach_nm, c.jump_in.approach_nm);
  // each jump dissipates: the stored energy drops at fixed δ
  EXPECT_GT(c.jump_in.energy_before_aJ - c.jump_in.energy_after_aJ, 0.0);
  EXPECT_GT(c.pull_off.energy_before_aJ - c.pull_off.energy_after_aJ, 0.0);
  EXPECT_LT(c.jump_in.force_after_nN, c.jump_in.force_before_nN);  // snaps into attraction
  EXPECT_GT(c.pull_off.force_after_nN, c.pull_off.force_before_nN);
  EXPECT_LT(r.max_reaction_mismatch, 1e-6);
  EXPECT_LT(r.max_energy_mismatch, 2e-3);
}

TEST(SpherePlane, TableBetweenRadiiMatchesDirectRun) {
  const double w = 0.10962;
  auto spec = spec_for(w, 72.0, 0.17, 3.0, 3.6, 0.1);
  spec.output = "fe_between_radii.h5";
  const table::ContactTable t = fe::make_fe_table(spec, "version: 1\n# test\n");
  table::write_table(t, spec.output);
  const table::ContactTable back = table::read_table(spec.output);
  const table::TableInterpolator ip(back, spec.output);
  const auto& pair = ip.pair("sphere-plane");
  const double R_mid = std::sqrt(3.0 * 3.6);
  const fe::RadiusResult direct = fe::compute_radius(spec, spec.pairs[0], R_mid);
  const double scale = pi * w * R_mid;
  int compared = 0;
  for (const auto& s : direct.path.states) {
    if (s.approach_nm < -0.3 || s.approach_nm > 0.25) continue;
    const double f = pair.evaluate(R_mid, s.approach_nm, table::Branch::retraction).force_nN;
    EXPECT_NEAR(f, s.body_force_nN, 0.01 * std::max(scale, std::abs(s.body_force_nN))) << "delta " << s.approach_nm;
    ++compared;
  }
  EXPECT_GT(compared, 50);
}
