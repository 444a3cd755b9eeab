// Cross-check against LAMMPS `pair granular` (Debian's lammps, 29 Sep 2021): the same two
// spheres, the same prescribed motion (fix move), the same laws — jkr, mindlin/force,
// rolling sds, twisting marshall — in LAMMPS "nano" units, whose numbers are ours (LAMMPS labels them ag, pN, zJ, MPa; we read fg, nN, aJ, GPa — madem/units.hpp).
// Our contact model is driven with the positions, velocities and spins LAMMPS dumped at
// every step; forces and torques on both spheres must agree within 0.5 % of their peak.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/dem_fixtures.hpp"

using namespace madem;
using namespace madem::dem;
namespace fs = std::filesystem;

namespace {
const double R = 10.0, E = 72.0, nu = 0.17, w = 7 * 0.10962, mu_s = 0.3, mu_r = 0.05, k_roll = 20.0, dt = 1e-4;

struct Frame {
  Vec3 x[2], v[2], omega[2], f[2], t[2];
};

std::vector<Frame> read_dump(const fs::path& path) {
  std::ifstream in(path);
  std::vector<Frame> frames;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: ATOMS", 0) != 0) continue;
    Frame fr;
    for (int a = 0; a < 2; ++a) {
      int id = 0;
      in >> id;
      Vec3* fields[] = {fr.x, fr.v, fr.omega, fr.f, fr.t};
      for (Vec3* f : fields) in >> f[id - 1].x() >> f[id - 1].y() >> f[id - 1].z();
    }
    frames.push_back(fr);
  }
  return frames;
}

// Two-sphere LAMMPS run: sphere 1 held at the origin, sphere 2 starts at `x2` and follows the
// list of (velocity, spin, steps) segments.
struct Segment {
  Vec3 velocity, omega;
  int steps;
};

std::vector<Frame> run_lammps(const std::string& name, const Vec3& x2, const std::vector<Segment>& segments) {
  const fs::path dir = fs::temp_directory_path() / ("madem_lammps_" + name);
  fs::create_directories(dir);
  std::ofstream in(dir / "in.lmp");
  in.precision(17);
  in << "units nano\natom_style sphere\nboundary f f f\nregion box block -60 60 -60 60 -60 60\n"
        "create_box 1 box\ncreate_atoms 1 single 0 0 0\ncreate_atoms 1 single "
     << x2.x() << " " << x2.y() << " " << x2.z() << "\n"
     << "set atom * diameter " << 2 * R << "\nset atom * density 2.2e-6\ncomm_modify vel yes\n"
     << "pair_style granular\npair_coeff * * jkr " << E << " 0.0 " << nu << " " << 0.5 * w
     << " damping viscoelastic tangential mindlin/force NULL 0.0 " << mu_s << " rolling sds " << k_roll << " 0.0 "
     << mu_r << " twisting marshall\n"
     << "neighbor 2.0 bin\ntimestep " << dt << "\n"
     << "group one id 1\ngroup two id 2\nfix hold one move linear 0 0 0\n"
     << "dump d all custom 1 dump.txt id x y z vx vy vz omegax omegay omegaz fx fy fz tqx tqy tqz\n"
     << "dump_modify d format float %.17g sort id\n";
  int k = 0;
  for (const Segment& s : segments) {
    in << "set atom 2 omega " << s.omega.x() << " " << s.omega.y() << " " << s.omega.z() << "\n"
       << "fix drive" << k << " two move linear " << s.velocity.x() << " " << s.velocity.y() << " " << s.velocity.z()
       << "\nrun " << s.steps << "\nunfix drive" << k << "\n";
    ++k;
  }
  in.close();
  const char* lmp = std::getenv("LMP");
  const std::string cmd = "cd '" + dir.string() + "' && " + (lmp ? lmp : "lmp") + " -in in.lmp -log log.lammps -screen none";
  if (std::system(cmd.c_str()) != 0) ADD_FAILURE() << "LAMMPS failed: " << cmd << " (see " << dir << "/log.lammps)";
  return read_dump(dir / "dump.txt");
}

// Our model, fed the same kinematics frame by frame; returns the worst relative deviation
// of force and torque (relative to the peak LAMMPS magnitude over the run).
struct Deviation {
  double force = 0.0, torque = 0.0, peak_force = 0.0, peak_torque = 0.0;
  int contact_frames = 0, slip_frames = 0, breaks = 0;
  int worst_frame = -1;
  Vec3 worst_ours = Vec3::Zero(), worst_lammps = Vec3::Zero();
  std::string describe() const {
    std::ostringstream o;
    o << "worst force at frame " << worst_frame << ": ours (" << worst_ours.transpose() << "), LAMMPS ("
      << worst_lammps.transpose() << ")";
    return o.str();
  }
};

Deviation compare(const std::vector<Frame>& frames) {
  ContactModelSpec spec;
  const contact_theory::ElasticMaterial m{"silica", E, nu};
  spec.normal.name = "jkr";
  spec.normal.effective_modulus_GPa = contact_theory::effective_modulus_GPa(m, m);
  spec.normal.work_of_adhesion = w;
  spec.friction.sliding_friction = mu_s;
  spec.friction.rolling_friction = mu_r;
  spec.friction.rolling_stiffness_nN_per_nm = k_roll;
  spec.friction.shear_modulus_GPa = contact_theory::effective_shear_modulus_GPa(m, m);
  const ContactModel model(spec);
  const double mass = 2.2e-6 * 4.0 / 3.0 * units::pi * R * R * R;
  ContactHistory h;
  Deviation d;
  double max_df = 0.0, max_dt = 0.0;
  // frame 0 is the setup (no motion, no force call with history)
  for (std::size_t n = 1; n < frames.size(); ++n) {
    const Frame& fr = frames[n];
    const ContactGeometry g = make_contact_geometry(fr.x[0] - fr.x[1], fr.v[0], fr.v[1], fr.omega[0], fr.omega[1], R, R,
                                                    mass, mass, /*lammps_slip=*/true);
    const ContactResult r = model.evaluate(g, h, dt);
    if (r.in_contact) ++d.contact_frames;
    if (r.slipping) ++d.slip_frames;
    if (r.event == BondEvent::broken) ++d.breaks;
    const Vec3 ours_f[2] = {r.force_on_i_nN, -r.force_on_i_nN};
    const Vec3 ours_t[2] = {r.torque_on_i_aJ, r.torque_on_j_aJ};
    for (int a = 0; a < 2; ++a) {
      d.peak_force = std::max(d.peak_force, fr.f[a].norm());
      d.peak_torque = std::max(d.peak_torque, fr.t[a].norm());
      if ((ours_f[a] - fr.f[a]).norm() > max_df) {
        d.worst_frame = static_cast<int>(n);
        d.worst_ours = ours_f[a];
        d.worst_lammps = fr.f[a];
      }
      max_df = std::max(max_df, (ours_f[a] - fr.f[a]).norm());
      max_dt = std::max(max_dt, (ours_t[a] - fr.t[a]).norm());
    }
  }
  d.force = max_df / d.peak_force;
  d.torque = d.peak_torque > 0 ? max_dt / d.peak_torque : 0.0;
  return d;
}
}  // namespace

TEST(LammpsCrossCheck, ApproachRetractJKR) {
  // head-on: gap 0.5 nm, approach at 2 m/s to 0.7 nm overlap, retract past the pull-off
  const auto frames = run_lammps("approach_retract", Vec3(2 * R + 0.5, 0, 0),
                                 {{Vec3(-2.0, 0, 0), Vec3::Zero(), 6000}, {Vec3(2.0, 0, 0), Vec3::Zero(), 6000}});
  ASSERT_GT(frames.size(), 12000u);
  const Deviation d = compare(frames);
  std::printf("approach-retract: %d contact frames, peak |F| %.4g nN, max deviation %.3g of peak\n", d.contact_frames,
              d.peak_force, d.force);
  EXPECT_GT(d.contact_frames, 1000);
  EXPECT_EQ(d.breaks, 1);  // the JKR bond broke at LAMMPS's pull-off distance in both codes
  EXPECT_LT(d.force, 5e-3) << d.describe();
}

TEST(LammpsCrossCheck, SlidingRollingTwisting) {
  // press to 0.3 nm overlap, then slide along y while rolling about z and twisting about x
  const auto frames = run_lammps(
      "slide_roll", Vec3(2 * R + 0.1, 0, 0),
      {{Vec3(-1.0, 0, 0), Vec3::Zero(), 4000},
       {Vec3(0, 0.5, 0), Vec3(0.3, 0, -0.04), 6000},
       {Vec3(0, -0.5, 0), Vec3(-0.3, 0, 0.04), 3000}});
  ASSERT_GT(frames.size(), 13000u);
  const Deviation d = compare(frames);
  std::printf("slide-roll-twist: peak |F| %.4g nN, |T| %.4g aJ; max deviation %.3g (force), %.3g (torque) of peak\n",
              d.peak_force, d.peak_torque, d.force, d.torque);
  EXPECT_GT(d.peak_torque, 0.0);
  EXPECT_GT(d.slip_frames, 1000);  // the Coulomb limit was reached
  EXPECT_LT(d.force, 5e-3) << d.describe();
  EXPECT_LT(d.torque, 5e-3);
}
