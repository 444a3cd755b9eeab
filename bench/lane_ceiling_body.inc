// The body of one lane-ceiling kernel variant (included by lane_ceiling.cpp once per
// instruction set, with LANE_FUNCTION, LANE_TARGET and LANE_LOOP defined). One contact's step,
// written over plain doubles in structure-of-arrays form: minimum geometry, the normal law as
// one blended cubic (the table's BlendedPiece), kinematics, Mindlin sliding, SDS rolling and
// Marshall twisting (the formulas of dem/src/contact/friction_laws.cpp, branches as selects),
// loads and energies. Not the engine's kernel: the measure of what such a kernel can cost.
LANE_TARGET void LANE_FUNCTION(Contacts& c, const Bodies& b, int steps) {
  const int n = c.size;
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
    for (int q = 0; q < n; ++q) {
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
      const double rvx = vx[i] - vx[j], rvy = vy[i] - vy[j], rvz = vz[i] - vz[j];
      const double vn = rvx * nx + rvy * ny + rvz * nz;
      const double li = rad[i] - 0.5 * delta, lj = rad[j] - 0.5 * delta;
      const double ax = li * wx[i] + lj * wx[j], ay = li * wy[i] + lj * wy[j], az = li * wz[i] + lj * wz[j];
      const double sx = rvx - vn * nx - (ay * nz - az * ny), sy = rvy - vn * ny - (az * nx - ax * nz),
                   sz = rvz - vn * nz - (ax * ny - ay * nx);
      const double ox = wx[i] - wx[j], oy = wy[i] - wy[j], oz = wz[i] - wz[j];
      const double rx = Rs[q] * (oy * nz - oz * ny), ry = Rs[q] * (oz * nx - ox * nz), rz = Rs[q] * (ox * ny - oy * nx);
      const double twist = ox * nx + oy * ny + oz * nz;
      // Mindlin: history rotated onto the tangent plane, incremented, capped at μs F_n0
      const double k = 8.0 * G * a;
      double hx = hfx[q], hy = hfy[q], hz = hfz[q];
      double len2 = hx * hx + hy * hy + hz * hz, dn = hx * nx + hy * ny + hz * nz;
      double tx = hx - dn * nx, ty = hy - dn * ny, tz = hz - dn * nz, lt2 = tx * tx + ty * ty + tz * tz;
      double sc = lt2 > 0.0 ? std::sqrt(len2 / (lt2 > 0.0 ? lt2 : 1.0)) : 0.0;
      const double fox = tx * sc, foy = ty * sc, foz = tz * sc;
      const double dsx = sx * dt, dsy = sy * dt, dsz = sz * dt;
      double gx = fox - k * dsx, gy = foy - k * dsy, gz = foz - k * dsz;
      const double fc = mu * fn0;
      double m2 = gx * gx + gy * gy + gz * gz;
      const bool cap = m2 > fc * fc;
      const double c_cap = cap ? fc / std::sqrt(m2 > 0.0 ? m2 : 1.0) : 1.0;
      gx *= c_cap; gy *= c_cap; gz *= c_cap;
      m2 = cap ? gx * gx + gy * gy + gz * gz : m2;
      const double st = k > 0.0 ? 0.5 * m2 / (k > 0.0 ? k : 1.0) : 0.0;
      dsl[q] = -0.5 * ((fox + gx) * dsx + (foy + gy) * dsy + (foz + gz) * dsz) - (st - s1[q]);
      s1[q] = st; hfx[q] = gx; hfy[q] = gy; hfz[q] = gz;
      // SDS rolling spring, capped at μr F_n0
      hx = hrx[q]; hy = hry[q]; hz = hrz[q];
      len2 = hx * hx + hy * hy + hz * hz; dn = hx * nx + hy * ny + hz * nz;
      tx = hx - dn * nx; ty = hy - dn * ny; tz = hz - dn * nz; lt2 = tx * tx + ty * ty + tz * tz;
      sc = lt2 > 0.0 ? std::sqrt(len2 / (lt2 > 0.0 ? lt2 : 1.0)) : 0.0;
      const double xox = tx * sc, xoy = ty * sc, xoz = tz * sc, drx = rx * dt, dry = ry * dt, drz = rz * dt;
      double xx = xox + drx, xy = xoy + dry, xz = xoz + drz;
      double frx = -kroll * xx, fry = -kroll * xy, frz = -kroll * xz;
      const double frc = mur * fn0, f2 = frx * frx + fry * fry + frz * frz;
      const bool rcap = f2 > frc * frc;
      const double c_roll = rcap ? frc / std::sqrt(f2 > 0.0 ? f2 : 1.0) : 1.0;
      frx *= c_roll; fry *= c_roll; frz *= c_roll;
      xx = rcap ? -frx / kroll : xx; xy = rcap ? -fry / kroll : xy; xz = rcap ? -frz / kroll : xz;
      const double rst = 0.5 * kroll * (xx * xx + xy * xy + xz * xz);
      dro[q] = 0.5 * ((kroll * xox + kroll * xx) * drx + (kroll * xoy + kroll * xy) * dry + (kroll * xoz + kroll * xz) * drz) -
               (rst - s2[q]);
      s2[q] = rst; hrx[q] = xx; hry[q] = xy; hrz[q] = xz;
      // Marshall twisting, capped at (2/3) a μs F_n0
      const double ktw = 0.5 * 8.0 * G * a * a * a, dth = twist * dt, th0 = htw[q];
      double th = th0 + dth, m = -ktw * th;
      const double mc = 2.0 / 3.0 * a * mu * fn0;
      const bool tcap = std::fabs(m) > mc;
      m = tcap ? (m > 0.0 ? mc : -mc) : m;
      th = tcap ? -m / (ktw > 0.0 ? ktw : 1.0) : th;
      const double tst = 0.5 * ktw * th * th;
      dtw[q] = 0.5 * ktw * (th0 + th) * dth - (tst - s3[q]);
      s3[q] = tst; htw[q] = th;
      // what the pair applies to its particles
      Fx[q] = F * nx + gx; Fy[q] = F * ny + gy; Fz[q] = F * nz + gz;
      const double cx = ny * gz - nz * gy, cy = nz * gx - nx * gz, cz = nx * gy - ny * gx;
      const double qx = Rs[q] * (ny * frz - nz * fry), qy = Rs[q] * (nz * frx - nx * frz), qz = Rs[q] * (nx * fry - ny * frx);
      Tix[q] = -li * cx + qx + m * nx; Tiy[q] = -li * cy + qy + m * ny; Tiz[q] = -li * cz + qz + m * nz;
      Tjx[q] = -lj * cx - qx - m * nx; Tjy[q] = -lj * cy - qy - m * ny; Tjz[q] = -lj * cz - qz - m * nz;
    }
  }
}
