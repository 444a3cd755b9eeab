// madem-lane-ceiling: what one contact's step costs when written as a lane loop over contacts
// in structure-of-arrays form (issue 22, contact layer v2), per instruction set, on this CPU —
// and whether the lanes give the same bits as the scalar loop (they must: no FMA contraction,
// the same operations in the same order per contact). Synthetic contacts shaped like the
// default packing's (14 262 contacts among 4000 particles, partners close in index as in spatial
// order); the kernel body is lane_ceiling_body.inc. Prints ns per contact, median of 5 runs.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "madem/dem/contact/spring_kernels.hpp"

namespace {
using namespace madem::dem::kernels;
using Column = std::vector<double>;
struct Bodies {
  Column px, py, pz, vx, vy, vz, wx, wy, wz, radius;
};
struct Contacts {
  int size = 0;
  double dt = 1e-3, shear_modulus = 31.0, sliding_friction = 0.3, rolling_stiffness = 20.0, rolling_friction = 0.05;
  std::vector<int> i, j;
  Column reff, scale_approach, scale_force, scale_energy, base, pull_off, y, e, a;
  Column fx, fy, fz, rx, ry, rz, tw, stored_sliding, stored_rolling, stored_twisting;
  Column out_fx, out_fy, out_fz, out_tix, out_tiy, out_tiz, out_tjx, out_tjy, out_tjz, out_stored_normal, out_sliding,
      out_rolling, out_twisting;
  std::vector<const Column*> state() const {
    return {&fx, &fy, &fz, &rx, &ry, &rz, &tw, &stored_sliding, &stored_rolling, &stored_twisting, &out_fx, &out_fy,
            &out_fz, &out_tix, &out_tiy, &out_tiz, &out_tjx, &out_tjy, &out_tjz, &out_stored_normal, &out_sliding,
            &out_rolling, &out_twisting};
  }
};

#if defined(__clang__)  // (clang: no per-function optimize attribute, a loop pragma instead)
#define LANE_LOOP _Pragma("clang loop vectorize(disable)")
#define LANE_TARGET
#else
#define LANE_LOOP
#define LANE_TARGET __attribute__((optimize("no-tree-vectorize")))
#endif
#define LANE_FUNCTION kernel_scalar
#include "lane_ceiling_body.inc"
#undef LANE_LOOP
#undef LANE_TARGET
#undef LANE_FUNCTION
#define LANE_LOOP _Pragma("omp simd")
#define LANE_TARGET
#define LANE_FUNCTION kernel_sse2
#include "lane_ceiling_body.inc"
#undef LANE_TARGET
#undef LANE_FUNCTION
#define LANE_TARGET __attribute__((target("avx2")))
#define LANE_FUNCTION kernel_avx2
#include "lane_ceiling_body.inc"
#undef LANE_TARGET
#undef LANE_FUNCTION
#if defined(__clang__)  // (clang 14's target attribute has no prefer-vector-width; it is a flag there)
#define LANE_TARGET __attribute__((target("avx512f,avx512dq,avx512vl")))
#else
#define LANE_TARGET __attribute__((target("avx512f,avx512dq,avx512vl,prefer-vector-width=512")))
#endif
#define LANE_FUNCTION kernel_avx512
#include "lane_ceiling_body.inc"

void make_system(Bodies& b, Contacts& c) {
  const int particles = 4000, contacts = 14262;
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Column* col : {&b.px, &b.py, &b.pz, &b.vx, &b.vy, &b.vz, &b.wx, &b.wy, &b.wz, &b.radius}) col->resize(particles);
  for (int p = 0; p < particles; ++p) {
    b.px[p] = 185.0 * u(rng); b.py[p] = 185.0 * u(rng); b.pz[p] = 100.0 * u(rng);
    b.vx[p] = 0.01 * u(rng); b.vy[p] = 0.01 * u(rng); b.vz[p] = 0.01 * u(rng);
    b.wx[p] = 1e-3 * u(rng); b.wy[p] = 1e-3 * u(rng); b.wz[p] = 1e-3 * u(rng);
    b.radius[p] = 10.0 + 2.4 * u(rng);
  }
  c.size = contacts;
  c.i.resize(contacts); c.j.resize(contacts);
  for (int q = 0; q < contacts; ++q) {  // partners a few places ahead, as in spatial order
    c.i[q] = std::min(particles - 2, q * particles / contacts);
    c.j[q] = std::min(particles - 1, c.i[q] + 1 + static_cast<int>(10.0 * (u(rng) + 1.0)));
  }
  auto fill = [&](Column& col, double lo, double hi, int per = 1) {
    col.resize(static_cast<std::size_t>(contacts * per));
    for (double& v : col) v = lo + (hi - lo) * 0.5 * (u(rng) + 1.0);
  };
  fill(c.reff, 4.0, 7.0); fill(c.scale_approach, 0.3, 0.6); fill(c.scale_force, 5.0, 15.0);
  fill(c.scale_energy, 2.0, 6.0); fill(c.base, -20.0, 20.0); fill(c.pull_off, 2.0, 6.0);
  fill(c.y, -1.0, 1.0, 4); fill(c.e, -1.0, 1.0, 4); fill(c.a, 0.0, 1.0, 4);
  fill(c.fx, -0.1, 0.1); fill(c.fy, -0.1, 0.1); fill(c.fz, -0.1, 0.1);
  fill(c.rx, -1e-3, 1e-3); fill(c.ry, -1e-3, 1e-3); fill(c.rz, -1e-3, 1e-3); fill(c.tw, -1e-3, 1e-3);
  for (Column* col : {&c.stored_sliding, &c.stored_rolling, &c.stored_twisting, &c.out_fx, &c.out_fy, &c.out_fz,
                      &c.out_tix, &c.out_tiy, &c.out_tiz, &c.out_tjx, &c.out_tjy, &c.out_tjz, &c.out_stored_normal,
                      &c.out_sliding, &c.out_rolling, &c.out_twisting})
    col->assign(contacts, 0.0);
}

bool same_bits(const Contacts& x, const Contacts& y) {
  const auto a = x.state(), b = y.state();
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::memcmp(a[k]->data(), b[k]->data(), a[k]->size() * sizeof(double)) != 0) return false;
  return true;
}
}  // namespace

int main() {
  Bodies b;
  Contacts initial;
  make_system(b, initial);
  struct Variant {
    const char* name;
    void (*run)(Contacts&, const Bodies&, int);
    bool available;
  };
  __builtin_cpu_init();
  const Variant variants[] = {{"scalar (not vectorised)", kernel_scalar, true},
                              {"SSE2 lanes (x86-64 baseline)", kernel_sse2, true},
                              {"AVX2 lanes", kernel_avx2, __builtin_cpu_supports("avx2") != 0},
                              {"AVX-512 lanes", kernel_avx512, __builtin_cpu_supports("avx512f") != 0 &&
                                                                  __builtin_cpu_supports("avx512dq") != 0 &&
                                                                  __builtin_cpu_supports("avx512vl") != 0}};
  const int steps = 200, runs = 5;
  Contacts reference = initial;
  kernel_scalar(reference, b, steps);
  std::printf("| kernel | ns per contact (median of %d × %d steps) | same bits as scalar |\n|---|---|---|\n", runs, steps);
  int failures = 0;
  for (const Variant& v : variants) {
    if (!v.available) {
      std::printf("| %s | (not on this CPU) | |\n", v.name);
      continue;
    }
    std::vector<double> ns;
    bool identical = true;
    for (int r = 0; r < runs; ++r) {
      Contacts c = initial;
      const auto t0 = std::chrono::steady_clock::now();
      v.run(c, b, steps);
      const auto t1 = std::chrono::steady_clock::now();
      ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / (steps * double(c.size)));
      identical = identical && same_bits(c, reference);
    }
    std::sort(ns.begin(), ns.end());
    std::printf("| %s | %.1f | %s |\n", v.name, ns[runs / 2], identical ? "yes" : "NO");
    failures += !identical;
  }
  return failures == 0 ? 0 : 1;
}
