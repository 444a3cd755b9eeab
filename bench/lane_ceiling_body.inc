// The body of one lane-ceiling kernel variant (included by lane_ceiling.cpp once per
// instruction set, with LANE_FUNCTION, LANE_TARGET and LANE_LOOP defined). One contact's step,
// written over plain doubles in structure-of-arrays form: minimum geometry, the normal law as
// one blended cubic (the table's BlendedPiece), kinematics, Mindlin sliding, SDS rolling and
// Marshall twisting (the laws' own cores, dem/…/contact/spring_kernels.hpp), loads and energies. Not the engine's kernel: the measure of what such a kernel can cost.
LANE_TARGET void LANE_FUNCTION(Contacts& c, const Bodies& b, int steps) {
  const int count = c.size;
  const double dt = c.dt, G = c.shear_modulus, mu = c.sliding_friction, kroll = c.rolling_stiffness,
               mur = c.rolling_friction;
  const int *I = c.i.data(), *J = c.j.data();
  const double *px = b.px.data(), *py = b.py.data(), *pz = b.pz.data(), *vx = b.vx.data(), *vy = b.vy.data(),
               *vz = b.vz.data(), *wx = b.wx.data(), *wy = b.wy.data(), *wz = b.wz.data(), *rad = b.radius.data();
  const double *Rs = c.reff.data(), *sA = c.scale_approach.data(), *sF = c.scale_force.data(),
               *sE = c.scale_energy.data(), *base = c.base.data(), *fpo = c.pull_off.data();
  const double *y = c.y.data(), *e = c.e.data(), *ar = c.a.data();  // 4 coefficients per contact, [4q + m]
  double *hfx = c.fx.data(), *hfy = c.fy.data(), *hfz = c.fz.data(), *hrx = c.rx.data(), *hry = c.ry.data(),
         *hrz = c.rz.data(), *htw = c.tw.data(), *s1 = c.stored_sliding.data(), *s2 = c.stored_rolling.data(),
         *s3 = c.stored_twisting.data();
  double *Fx = c.out_fx.data(), *Fy = c.out_fy.data(), *Fz = c.out_fz.data(), *Tix = c.out_tix.data(),
         *Tiy = c.out_tiy.data(), *Tiz = c.out_tiz.data(), *Tjx = c.out_tjx.data(), *Tjy = c.out_tjy.data(),
         *Tjz = c.out_tjz.data(), *stn = c.out_stored_normal.data(), *dsl = c.out_sliding.data(),
         *dro = c.out_rolling.data(), *dtw = c.out_twisting.data();
  for (int s = 0; s < steps; ++s) {
    LANE_LOOP
    for (int q = 0; q < count; ++q) {
      const int i = I[q], j = J[q];
      const double dx = px[i] - px[j], dy = py[i] - py[j], dz = pz[i] - pz[j];
      const double dist = std::sqrt(dx * dx + dy * dy + dz * dz), inv = 1.0 / dist;
      const double nx = dx * inv, ny = dy * inv, nz = dz * inv;
      const double delta = rad[i] + rad[j] - dist;
      const double u0 = delta / sA[q] - base[q], u = u0 < 0.0 ? 0.0 : (u0 > 1.0 ? 1.0 : u0);
      const double* yq = y + 4 * q; const double* eq = e + 4 * q; const double* aq = ar + 4 * q;
      const double F = (yq[0] + u * (yq[1] + u * (yq[2] + u * yq[3]))) * sF[q];
      stn[q] = (eq[0] + u * (eq[1] + u * (eq[2] + u * eq[3]))) * sE[q];
      const double a_raw = aq[0] + u * (aq[1] + u * (aq[2] + u * aq[3]));
      const double a = (a_raw > 0.0 ? a_raw : 0.0) * sA[q];
      const double fn0 = std::fabs(F + 2.0 * fpo[q]);
      // kinematics: slip at the contact point (lever arms R − δ/2), rolling velocity, twist rate
      const Lane3 n{nx, ny, nz};
      const Lane3 v_rel{vx[i] - vx[j], vy[i] - vy[j], vz[i] - vz[j]};
      const double vn = dot(v_rel, n);
      const double li = rad[i] - 0.5 * delta, lj = rad[j] - 0.5 * delta;
      const Lane3 arm{li * wx[i] + lj * wx[j], li * wy[i] + lj * wy[j], li * wz[i] + lj * wz[j]};
      const Lane3 slip = minus(minus(v_rel, scaled(n, vn)), cross(arm, n));
      const Lane3 rel_rot{wx[i] - wx[j], wy[i] - wy[j], wz[i] - wz[j]};
      const Lane3 roll = scaled(cross(rel_rot, n), Rs[q]);
      // the laws' cores (dem/…/contact/spring_kernels.hpp): Mindlin, SDS rolling, Marshall twisting
      const double k = 8.0 * G * a;
      const SlidingStep sl = sliding_spring_step({hfx[q], hfy[q], hfz[q]}, s1[q], n, scaled(slip, dt), k, mu * fn0);
      dsl[q] = sl.dissipated; s1[q] = sl.stored; hfx[q] = sl.force.x; hfy[q] = sl.force.y; hfz[q] = sl.force.z;
      const RollingStep ro = rolling_spring_step({hrx[q], hry[q], hrz[q]}, s2[q], n, scaled(roll, dt), kroll, kroll, mur * fn0);
      dro[q] = ro.dissipated; s2[q] = ro.stored;
      hrx[q] = ro.displacement.x; hry[q] = ro.displacement.y; hrz[q] = ro.displacement.z;
      const double ktw = 0.5 * 8.0 * G * a * a * a;
      const TwistingStep tw =
          twisting_spring_step(htw[q], s3[q], dot(rel_rot, n) * dt, ktw, 2.0 / 3.0 * a * mu * fn0);
      dtw[q] = tw.dissipated; s3[q] = tw.stored; htw[q] = tw.angle;
      const double gx = sl.force.x, gy = sl.force.y, gz = sl.force.z, m = tw.moment;
      const double frx = ro.force.x, fry = ro.force.y, frz = ro.force.z;
      // what the pair applies to its particles
      Fx[q] = F * nx + gx; Fy[q] = F * ny + gy; Fz[q] = F * nz + gz;
      const double cx = ny * gz - nz * gy, cy = nz * gx - nx * gz, cz = nx * gy - ny * gx;
      const double qx = Rs[q] * (ny * frz - nz * fry), qy = Rs[q] * (nz * frx - nx * frz), qz = Rs[q] * (nx * fry - ny * frx);
      Tix[q] = -li * cx + qx + m * nx; Tiy[q] = -li * cy + qy + m * ny; Tiz[q] = -li * cz + qz + m * nz;
      Tjx[q] = -lj * cx - qx - m * nx; Tjy[q] = -lj * cy - qy - m * ny; Tjz[q] = -lj * cz - qz - m * nz;
    }
  }
}
