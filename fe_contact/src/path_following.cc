#include "madem_fe/path_following.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "madem/error.hpp"

namespace madem::fe {

PathRecord trace_equilibrium_path(SpherePlaneContact& problem, const PathControls& c, const PathTarget& target,
                                  const PathProgress& progress) {
  PathRecord rec;
  double kappa = c.kappa;
  const double z0 = problem.parameters().equilibrium_gap_nm;
  auto fail = [&](const char* what) {
    std::ostringstream m;
    const ContactState& last = rec.states.back();
    m << "fe_contact: " << what << " at R = " << problem.parameters().mesh.radius_nm << " nm, approach "
      << last.approach_nm << " nm (force " << last.body_force_nN << " nN) after " << rec.states.size()
      << " path points; try a finer mesh, smaller solver.step_arclength or larger solver.max_kappa";
    throw Error(m.str());
  };

  // separated start: equilibrium at ℓ = 0
  NewtonResult first = problem.solve(problem.control(kappa), kappa, c.newton);
  if (!first.converged) throw Error("fe_contact: no equilibrium at the separated start (R = " +
                                    std::to_string(problem.parameters().mesh.radius_nm) + " nm)");
  rec.newton_iterations += first.iterations;
  rec.states.push_back(problem.state());
  if (progress) progress(rec.states.back(), 0);

  dealii::Vector<double> u_prev, u_cur = problem.solution();
  double s_prev = 0.0, s_cur = problem.equator_displacement(), pole_prev = 0.0;
  bool have_prev = false;
  double h = c.initial_step_nm;
  for (unsigned step = 1; step <= c.max_steps; ++step) {
    const double l_cur = problem.control(kappa), l_new = l_cur - h;
    if (have_prev) {
      const double l_prev = s_prev + kappa * pole_prev;
      problem.predict_secant(u_prev, s_prev, h / (l_prev - l_cur));
    } else {
      problem.predict_rigid(l_new, kappa);
    }
    const NewtonResult nr = problem.solve(l_new, kappa, c.newton);
    rec.newton_iterations += nr.iterations;
    if (!nr.converged) {
      ++rec.failed_solves;
      problem.set_state(u_cur, s_cur);
      h *= 0.3;
      if (h < c.min_step_nm) {
        if (kappa * 2.0 > c.max_kappa) fail("Newton did not converge after step cutting");
        kappa *= 2.0;
        h = c.initial_step_nm;
      }
      --step;
      continue;
    }
    const ContactState st = problem.state();
    // a copy: the push_back below may move the states (a reference read after it was a
    // use-after-free — valgrind — whose garbage, now and then, changed the secant predictor:
    // run-to-run differences of tables, and under mpirun ranks that disagreed and hung)
    const ContactState last = rec.states.back();
    const double darc = std::hypot(std::asinh(st.approach_nm / target.approach_scale_nm) -
                                       std::asinh(last.approach_nm / target.approach_scale_nm),
                                   std::asinh(st.body_force_nN / target.force_scale_nN) -
                                       std::asinh(last.body_force_nN / target.force_scale_nN));
    // deformation at the pole (its motion relative to the equator), not the rigid approach
    const double dpole = std::abs((st.pole_displacement_nm - st.equator_displacement_nm) -
                                  (last.pole_displacement_nm - last.equator_displacement_nm));
    const double ratio = std::max(darc / c.step_arclength, dpole / (c.max_pole_step_over_z0 * z0));
    if (ratio > 2.5) {  // too coarse a sample of the path: redo shorter
      ++rec.rejected_steps;
      problem.set_state(u_cur, s_cur);
      h *= 0.8 / ratio;
      --step;
      continue;
    }
    rec.states.push_back(st);
    if (progress) progress(st, step);
    u_prev = u_cur;
    s_prev = s_cur;
    pole_prev = last.pole_displacement_nm;
    u_cur = problem.solution();
    s_cur = problem.equator_displacement();
    have_prev = true;
    double factor = ratio > 0.0 ? std::min(2.0, 0.9 / ratio) : 2.0;
    if (nr.iterations > 8) factor = std::min(factor, 0.7);
    h *= factor;
    if (st.body_force_nN >= target.max_force_nN || st.approach_nm >= target.max_approach_nm) {
      rec.final_kappa = kappa;
      return rec;
    }
  }
  fail("path did not reach the compression target within solver.max_steps");
  return rec;
}

}  // namespace madem::fe
