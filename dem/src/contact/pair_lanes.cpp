// The pair loop's lane kernel (pair_lanes.hpp): ContactModel::complete's in-contact part for a
// block of pairs as one vectorised loop over the kernels of spring_kernels.hpp. Compiled with
// -ffp-contract=off -fno-math-errno -fno-trapping-math (dem/CMakeLists.txt): the only fused
// multiply-adds are the kernels' explicit `std::fma` (spring_kernels.hpp, piece_value), exact on
// every target (one instruction on x86-64-v3 and v4, glibc's routine on the baseline), so every
// target clone gives the bits of the per-contact code.
#include "madem/dem/contact/pair_lanes.hpp"

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>

#include "madem/dem/box.hpp"
#include "madem/dem/contact/spring_kernels.hpp"

// The lanes' columns do not alias: g++'s `ivdep` and clang's `assume_safety` let the compilers
// vectorise loops they would otherwise version or skip (clang without it: the FE row's pair loop
// 2.5× slower). The loops are element-wise, so the bits are those of the scalar loop.
#if defined(__clang__)
#define MADEM_IVDEP _Pragma("clang loop vectorize(assume_safety)")
#else
#define MADEM_IVDEP _Pragma("GCC ivdep")
#endif

namespace madem::dem {
namespace {
using namespace kernels;

// A block's lanes rounded up to whole vectors of eight (≤ PairBlock::capacity, a multiple of eight).
constexpr int padded_lanes(int lanes) { return (lanes + 7) & ~7; }
static_assert(PairBlock::capacity % 8 == 0, "the lanes pad to whole vectors of eight");

// `Damped`: normal damping on (η0 ≠ 0). Without it every dashpot but the rolling one is zero (η_t =
// ratio × η_n, η_tw ∝ η_n): the undamped variant gives them as zeros, so that neither m* (a
// division) nor the damped sliding force (a root) is computed in every lane for nothing — the same
// values (the tangential damping ratio is finite, run_config.cpp).
// `Plane`: body j is a plane wall (Engine::plane_contact's bodies: at rest but for its velocity
// along z, no spin, infinite radius and mass; b.j unused), else particle j.
template <bool MarshallRolling, bool Damped, bool Plane>
[[gnu::always_inline]] inline void contact_lanes(const LaneLaws& laws, double dt, const LaneBodies& bodies,
                                                 PairBlock& b) {
  const LaneLaws p = laws;  // by value: read once, not per lane
  const double plane_vz = bodies.plane_velocity_z, inf = std::numeric_limits<double>::infinity();
  const int size = padded_lanes(b.lanes);  // (lanes past b.lanes: copies of the last, results not read)
  using Field = PairBlock::BodyField;
  const auto &bi = b.body_i, &bj = b.body_j;  // (filled by body_lanes)
MADEM_IVDEP
  for (int s = 0; s < size; ++s) {  // (baseline: scalar, its std::fma are glibc calls: x86-64 has no FMA)
    const Lane3 n{b.nx[s], b.ny[s], b.nz[s]};
    const double R = b.radius[s], a = b.contact_radius[s], F = b.force[s], F_po = b.pull_off_force[s];
    const Lane3 v_i{bi[Field::velocity_x][s], bi[Field::velocity_y][s], bi[Field::velocity_z][s]};
    const Lane3 w_i{bi[Field::spin_x][s], bi[Field::spin_y][s], bi[Field::spin_z][s]};
    const Lane3 v_j = Plane ? Lane3{0.0, 0.0, plane_vz}
                            : Lane3{bj[Field::velocity_x][s], bj[Field::velocity_y][s], bj[Field::velocity_z][s]};
    const Lane3 w_j = Plane ? Lane3{0.0, 0.0, 0.0} : Lane3{bj[Field::spin_x][s], bj[Field::spin_y][s], bj[Field::spin_z][s]};
    const double R_j = Plane ? inf : bj[Field::body_radius][s], m_j = Plane ? inf : bj[Field::body_mass][s];
    const Kinematics k = contact_kinematics(n, b.approach[s], R, v_i, v_j, w_i, w_j, bi[Field::body_radius][s], R_j,
                                            bi[Field::body_mass][s], m_j, Plane, Plane, b.full_radius_slip[s] != 0.0);
    const NormalDamping nd = Damped ? normal_damping(b.normal_damping[s], k.effective_mass, a, k.normal_velocity, dt)
                                    : NormalDamping{0.0, 0.0, 0.0};  // (normal_damping for η0 = 0)
    const double normal = F + nd.force;
    const ContactLoad load0{scaled(n, normal), {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
    const double fn0 = friction_scale(b.cohesive[s] != 0.0, F, F_po, normal);
    double damping = 0.0 + nd.dissipated;
    const MindlinStep m = mindlin_step({b.sliding_x[s], b.sliding_y[s], b.sliding_z[s]}, b.stored_sliding[s], n,
                                       k.slip_velocity, dt, k.lever_i, k.lever_j, p.shear_modulus, a,
                                       p.sliding_friction, fn0, Damped ? p.tangential_damping_ratio * nd.eta : 0.0,
                                       load0);
    damping += m.damping;
    const Lane3 xi_old{b.rolling_x[s], b.rolling_y[s], b.rolling_z[s]};
    RollingSpring spring;
    if constexpr (MarshallRolling)  // MarshallRolling::apply, with k_R of the normal response
      spring = marshall_rolling_spring(b.rolling_stiffness[s], R, xi_old, b.stored_rolling[s],
                                       p.critical_rolling_displacement);
    else  // SDSRolling::apply
      spring = {b.rolling_stiffness[s], b.rolling_stiffness[s], p.rolling_friction * fn0};
    const RollingLawStep r = rolling_law_step(xi_old, b.stored_rolling[s], n, k.rolling_velocity, dt, R, spring.k,
                                              spring.k_prev, spring.f_crit, b.rolling_damping[s], m.load);
    damping += r.damping;
    const TwistingLawStep t =
        twisting_law_step(b.twist[s], b.stored_twisting[s], n, k.twist_rate, dt, p.shear_modulus, a, p.sliding_friction,
                          b.twisting_friction[s], fn0, p.tangential_damping_ratio, nd.eta, r.load);
    const ContactLoad load = t.load;
    damping += t.damping;
    const double compressive = compressive_record(normal, F_po, b.was_compressive[s]);
    const double slipping = slipping_record(m.spring.slipping != 0.0, b.was_slipping[s], m.spring.load_ratio);
    // the springs and the outputs
    b.sliding_x[s] = m.spring.force.x;
    b.sliding_y[s] = m.spring.force.y;
    b.sliding_z[s] = m.spring.force.z;
    b.stored_sliding[s] = m.spring.stored;
    b.rolling_x[s] = r.displacement.x;
    b.rolling_y[s] = r.displacement.y;
    b.rolling_z[s] = r.displacement.z;
    b.stored_rolling[s] = r.stored;
    b.twist[s] = t.angle;
    b.stored_twisting[s] = t.stored;
    b.normal_force[s] = normal;
    b.sliding_force[s] = m.sliding_force;
    b.fx[s] = load.force_on_i.x;
    b.fy[s] = load.force_on_i.y;
    b.fz[s] = load.force_on_i.z;
    b.tix[s] = load.torque_on_i.x;
    b.tiy[s] = load.torque_on_i.y;
    b.tiz[s] = load.torque_on_i.z;
    b.tjx[s] = load.torque_on_j.x;
    b.tjy[s] = load.torque_on_j.y;
    b.tjz[s] = load.torque_on_j.z;
    b.dissipated_sliding[s] = m.spring.dissipated;
    b.dissipated_rolling[s] = r.dissipated;
    b.dissipated_twisting[s] = t.dissipated;
    b.dissipated_damping[s] = damping;
    b.compressive[s] = compressive;
    b.slipping[s] = slipping;
  }
}

// Box::minimum_image as selects (one shift for wrapped positions, the rounding beyond that).
inline double minimum_image(double d, double L) {
  const double half = 0.5 * L;
  const double shifted = Box::minimum_image_one_shift(d, L);
  const bool far = shifted > half || shifted < -half;
  return far ? shifted - L * std::nearbyint(shifted / L) : shifted;
}

// `b`: per particle x, y, z, R (pack_bodies).
[[gnu::always_inline]] inline void geometry_lanes(const PairIndex* __restrict pairs, int size,
                                                  const double* __restrict b, double length_x, double length_y,
                                                  double range, PairGeometry& g) {
MADEM_IVDEP
  for (int s = 0; s < size; ++s) {  // (AVX-512: geometry_avx512)
    const std::uint32_t i = pairs[s].i, j = pairs[s].j;
    const double dx = minimum_image(b[4 * i] - b[4 * j], length_x);
    const double dy = minimum_image(b[4 * i + 1] - b[4 * j + 1], length_y);
    const double dz = b[4 * i + 2] - b[4 * j + 2];
    const double d2 = dx * dx + dy * dy + dz * dz;
    const double dist = std::sqrt(d2), inv = 1.0 / dist;
    g.nx[s] = dx * inv;
    g.ny[s] = dy * inv;
    g.nz[s] = dz * inv;
    const double Ri = b[4 * i + 3], Rj = b[4 * j + 3];
    g.approach[s] = Ri + Rj - dist;
    g.distance2[s] = d2;
    const double reach = Ri + Rj + range;
    g.reach2[s] = reach * reach;
  }
}

// geometry_lanes eight pairs at a time: each body's x, y, z, R as one 256-bit load (GCC's loop
// gathers them element by element), transposed; the same operations (minimum_image's rounding
// branch only for a group that needs it: the others' selects give what it would leave).
[[gnu::target("arch=x86-64-v4"), gnu::always_inline]] inline void bodies8(const double* b, __m256i index, __m512d out[4]) {
  alignas(32) std::uint32_t at[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(at), index);
  __m512d z[4];
  for (int k = 0; k < 4; ++k) {  // z[k]: body k in the low half, body k + 4 in the high half
    // (the masked forms with the full mask: GCC 12 warns of the plain forms' undefined source)
    const __m512d zero = _mm512_setzero_pd();
    const __m512d low = _mm512_mask_insertf64x4(zero, 0xFF, zero, _mm256_loadu_pd(b + 4 * std::size_t{at[k]}), 0);
    z[k] = _mm512_mask_insertf64x4(low, 0xFF, low, _mm256_loadu_pd(b + 4 * std::size_t{at[k + 4]}), 1);
  }
  const __m512d t0 = _mm512_mask_unpacklo_pd(z[0], 0xFF, z[0], z[1]);  // x0 x1 z0 z1 | x4 x5 z4 z5
  const __m512d t1 = _mm512_mask_unpackhi_pd(z[0], 0xFF, z[0], z[1]);  // y0 y1 R0 R1 | y4 y5 R4 R5
  const __m512d t2 = _mm512_mask_unpacklo_pd(z[2], 0xFF, z[2], z[3]);  // x2 x3 z2 z3 | x6 x7 z6 z7
  const __m512d t3 = _mm512_mask_unpackhi_pd(z[2], 0xFF, z[2], z[3]);
  const __m512i lo = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13), hi = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  out[0] = _mm512_permutex2var_pd(t0, lo, t2);  // x0 … x7
  out[1] = _mm512_permutex2var_pd(t1, lo, t3);  // y
  out[2] = _mm512_permutex2var_pd(t0, hi, t2);  // z
  out[3] = _mm512_permutex2var_pd(t1, hi, t3);  // R
}
[[gnu::target("arch=x86-64-v4"), gnu::always_inline]] inline __m512d minimum_image8(__m512d d, double L) {
  const __m512d half = _mm512_set1_pd(0.5 * L), length = _mm512_set1_pd(L);
  const __mmask8 above = _mm512_cmp_pd_mask(d, half, _CMP_GT_OQ);
  const __mmask8 below = _mm512_cmp_pd_mask(d, _mm512_sub_pd(_mm512_setzero_pd(), half), _CMP_LT_OQ);
  __m512d shifted = _mm512_mask_add_pd(d, below & ~above, d, length);  // (minimum_image_one_shift)
  shifted = _mm512_mask_sub_pd(shifted, above, d, length);
  const __mmask8 far = _mm512_cmp_pd_mask(shifted, half, _CMP_GT_OQ) |
                       _mm512_cmp_pd_mask(shifted, _mm512_sub_pd(_mm512_setzero_pd(), half), _CMP_LT_OQ);
  if (far == 0) return shifted;  // (rare otherwise: a position several periods out)
  const __m512d q =
      _mm512_maskz_roundscale_pd(0xFF, _mm512_div_pd(shifted, length), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  return _mm512_mask_sub_pd(shifted, far, shifted, _mm512_mul_pd(length, q));
}
// The line at slot s of each column of `p` fetched into L1 (a hint; into L2 only, _MM_HINT_T1,
// the geometry lanes' prefetches gained less than half as much).
[[gnu::always_inline]] inline void prefetch_slot(const BlockPrefetch& p, int s) {
  for (int f = 0; f < p.n; ++f) _mm_prefetch(reinterpret_cast<const char*>(p.column[f] + s), _MM_HINT_T0);
}
[[gnu::target("arch=x86-64-v4")]] void geometry_avx512(const PairIndex* pairs, int size, const double* b,
                                                       double length_x, double length_y, double range,
                                                       PairGeometry& g, const BlockPrefetch* prefetch) {
  static_assert(sizeof(PairIndex) == 8, "a pair is one 64-bit word (i low, j high)");
  for (int s = 0; s < size; s += 8) {
    if (prefetch) prefetch_slot(*prefetch, s);
    const __mmask8 valid = static_cast<__mmask8>(size - s >= 8 ? 0xFF : (1u << (size - s)) - 1u);
    // (the slots past the block's end: body 0 for both, their results not stored)
    const __m512i p = _mm512_maskz_loadu_epi64(valid, pairs + s);
    __m512d bi[4], bj[4];
    bodies8(b, _mm512_maskz_cvtepi64_epi32(0xFF, p), bi);
    bodies8(b, _mm512_maskz_cvtepi64_epi32(0xFF, _mm512_maskz_srli_epi64(0xFF, p, 32)), bj);
    const __m512d dx = minimum_image8(_mm512_sub_pd(bi[0], bj[0]), length_x);
    const __m512d dy = minimum_image8(_mm512_sub_pd(bi[1], bj[1]), length_y);
    const __m512d dz = _mm512_sub_pd(bi[2], bj[2]);
    const __m512d d2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
    const __m512d dist = _mm512_maskz_sqrt_pd(0xFF, d2), inv = _mm512_div_pd(_mm512_set1_pd(1.0), dist);
    const __m512d sum_r = _mm512_add_pd(bi[3], bj[3]);
    const __m512d reach = _mm512_add_pd(sum_r, _mm512_set1_pd(range));
    _mm512_mask_storeu_pd(g.nx + s, valid, _mm512_mul_pd(dx, inv));
    _mm512_mask_storeu_pd(g.ny + s, valid, _mm512_mul_pd(dy, inv));
    _mm512_mask_storeu_pd(g.nz + s, valid, _mm512_mul_pd(dz, inv));
    _mm512_mask_storeu_pd(g.approach + s, valid, _mm512_sub_pd(sum_r, dist));
    _mm512_mask_storeu_pd(g.distance2 + s, valid, d2);
    _mm512_mask_storeu_pd(g.reach2 + s, valid, _mm512_mul_pd(reach, reach));
  }
}

// TabulatedNormal::evaluate over columns: its hysteresis step (kernels::table_bond_step), the side
// of the jump and the piece test of PairInterpolator::evaluate, and the piece's cubics
// (PairInterpolator::piece_value) with the scales F_s/Δ_s and F_s·Δ_s recomputed as the context
// computes them (the piece's base from its lower end: table::BlendedPiece::base_of); every branch a
// select, but for the bond events' losses, read for the slots with an event only (27 of the 30
// columns read per slot: TableColumns::lane_fields).
// `Unbonded`: for a block none of whose pairs was bonded (the van der Waals tail blocks of the
// contacts-first list): the lanes as if none bonds this step either, without the columns only a
// bond reads (the contact-radius cubic and scale, the retraction jump, pull-off and the bond
// events' losses: 18 of the 30 columns read). Returns how many filled pairs bond (δ ≥ jump-in); if
// any did, the caller runs the full lanes (whose outputs are then the law's); if none, the outputs
// are the full lanes' (the same operations on the values they select for an unbonded pair).
template <bool Unbonded>
[[gnu::always_inline]] inline int table_lanes(const TableColumns& c, std::size_t first, int size,
                                              const double* __restrict was_bonded, const double* __restrict approach,
                                              NormalLanes& out) {
  using C = TableColumns;  // (a block's fields at `first`: the pair loop's blocks are the columns' blocks)
  const double *__restrict radius = c.block(C::radius, first), *__restrict as = c.block(C::approach_scale, first);
  const double *__restrict fs = c.block(C::force_scale, first), *__restrict rs = c.block(C::radius_scale, first);
  const double *__restrict xjl = c.block(C::x_jump_loading, first), *__restrict xjr = c.block(C::x_jump_retraction, first);
  const double *__restrict max = c.block(C::max_approach, first), *__restrict cutoff = c.block(C::cutoff, first);
  const double *__restrict jump_in = c.block(C::jump_in, first), *__restrict pull_off = c.block(C::pull_off, first);
  const double *__restrict pof = c.block(C::pull_off_force, first), *__restrict zl = c.block(C::zero_load_radius, first);
  const double *__restrict lo = c.block(C::lo, first), *__restrict hi = c.block(C::hi, first);
  const double* __restrict key = c.block(C::key, first);
  const double *__restrict y0 = c.block(C::y0, first), *__restrict y1 = c.block(C::y1, first);
  const double *__restrict y2 = c.block(C::y2, first), *__restrict y3 = c.block(C::y3, first);
  const double *__restrict e0 = c.block(C::e0, first), *__restrict e1 = c.block(C::e1, first);
  const double *__restrict e2 = c.block(C::e2, first), *__restrict e3 = c.block(C::e3, first);
  const double *__restrict a0 = c.block(C::a0, first), *__restrict a1 = c.block(C::a1, first);
  const double *__restrict a2 = c.block(C::a2, first), *__restrict a3 = c.block(C::a3, first);
  int bonding = 0;
MADEM_IVDEP
  for (int s = 0; s < size; ++s) {
    const double delta = approach[s];
    bool bonded;
    BondStep bond{};
    if constexpr (Unbonded) {
      // (table_bond_step's formed; an unfilled slot's columns are zeros, and the lanes mark it)
      bonding += ((radius[s] != 0.0) & (delta >= jump_in[s])) ? 1 : 0;
      bonded = false;
    } else {
      bond = table_bond_step(was_bonded[s] != 0.0, delta, pull_off[s], jump_in[s]);
      bonded = bond.bonded;
    }
    const bool separated = (delta < cutoff[s]) & !bonded;  // beyond the interaction range: nothing
    const double x = delta / as[s];
    const bool after_jump = !(x < (Unbonded ? xjl[s] : (bonded ? xjr[s] : xjl[s])));
    const double k = (bonded ? 2.0 : 0.0) + (after_jump ? 1.0 : 0.0);  // piece_key
    const bool in_piece = (k == key[s]) & (lo[s] <= x) & (x < hi[s]);
    const table::NormalResponse r = table::PairInterpolator::piece_value(
        x - table::BlendedPiece::base_of(lo[s]), y0[s], y1[s], y2[s], y3[s], e0[s], e1[s], e2[s], e3[s], Unbonded ? 0.0 : a0[s],
        Unbonded ? 0.0 : a1[s], Unbonded ? 0.0 : a2[s], Unbonded ? 0.0 : a3[s], fs[s], fs[s] / as[s], fs[s] * as[s],
        Unbonded ? 0.0 : rs[s]);
    out.force[s] = separated ? 0.0 : r.force_nN;
    out.stiffness[s] = separated ? 0.0 : r.stiffness_nN_per_nm;
    out.energy[s] = separated ? 0.0 : r.energy_aJ;
    if constexpr (Unbonded) {
      out.contact_radius[s] = out.pull_off_force[s] = out.zero_load_radius[s] = 0.0;
      out.loss[s] = out.event[s] = out.bonded[s] = out.in_contact[s] = 0.0;
    } else {
      out.contact_radius[s] = bonded ? r.contact_radius_nm : 0.0;  // (a bonded pair is never separated)
      out.pull_off_force[s] = bonded ? pof[s] : 0.0;
      out.zero_load_radius[s] = bonded ? zl[s] : 0.0;
      out.loss[s] = 0.0;  // (a bond event's: below)
      out.event[s] = bond.broken ? -1.0 : (bond.formed ? 1.0 : 0.0);
      out.bonded[s] = out.in_contact[s] = bonded ? 1.0 : 0.0;
    }
    const bool answered = (radius[s] != 0.0) & (separated | (in_piece & (delta <= max[s])));
    out.fixup[s] = answered ? 0.0 : 1.0;
  }
  if constexpr (!Unbonded) {
    // A bond event's loss, read for the slots with one only (a few per step, in a few blocks): as
    // selects in the loop above, the two loss columns were read for every slot, 16 of the ≈ 230
    // bytes per pair. (The events counted in a loop of their own: counted in the loop above, the
    // FE row's table lanes took twice as long.)
    int events = 0;
    for (int s = 0; s < size; ++s) events += out.event[s] != 0.0 ? 1 : 0;  // (not a lane loop: SSE2 keeps it scalar)
    if (events > 0) {
      const double *__restrict loss_in = c.block(C::jump_in_loss, first), *__restrict loss_off = c.block(C::pull_off_loss, first);
      for (int s = 0; s < size; ++s)  // (not a lane loop)
        if (out.event[s] != 0.0) out.loss[s] = out.event[s] < 0.0 ? loss_off[s] : loss_in[s];
    }
  }
  return bonding;
}

// Whether any of a block's pairs was bonded (1/0 lane values).
[[gnu::always_inline]] inline bool any_bonded(const double* __restrict was_bonded, int size) {
  int n = 0;
  for (int s = 0; s < size; ++s) n += was_bonded[s] != 0.0 ? 1 : 0;  // (not a lane loop: GCC 12's SSE2 keeps it scalar)
  return n > 0;
}

// JKRNormal::evaluate over columns: its hysteresis step (kernels::jkr_bond_step) and, in contact,
// Curve::contact_radius_from_approach_nm's Cardano case and the curve's force, stiffness (dF/da
// over dδ/da) and energy, from contact_theory::jkr::kernels; every branch a select.
[[gnu::always_inline]] inline void jkr_lanes(const JkrColumns& c, std::size_t first, int size,
                                             const double* __restrict was_bonded, const double* __restrict approach,
                                             NormalLanes& out) {
  namespace jk = contact_theory::jkr::kernels;
  using J = JkrColumns;
  const double *__restrict radius = c.block(J::radius, first), *__restrict c1 = c.block(J::c1, first);
  const double *__restrict c2 = c.block(J::c2, first), *__restrict d1 = c.block(J::d1, first);
  const double *__restrict d2 = c.block(J::d2, first), *__restrict e5 = c.block(J::e5, first);
  const double *__restrict e7 = c.block(J::e7, first), *__restrict e2 = c.block(J::e2, first);
  const double *__restrict x_c = c.block(J::x_c, first), *__restrict pq = c.block(J::pq, first);
  const double *__restrict qq = c.block(J::q, first), *__restrict delta_c = c.block(J::delta_c, first);
  const double *__restrict pod = c.block(J::pull_off_distance, first);
  const double *__restrict loss_off = c.block(J::pull_off_loss, first);
  const double *__restrict loss_in = c.block(J::jump_in_loss, first);
  const double *__restrict pof = c.block(J::pull_off_force, first), *__restrict zl = c.block(J::zero_load_radius, first);
MADEM_IVDEP
  for (int s = 0; s < size; ++s) {
    const double delta = approach[s];
    const BondStep bond = jkr_bond_step(was_bonded[s] != 0.0, delta, pod[s]);
    const bool bonded = bond.bonded;
    const contact_theory::jkr::CurveConstants k{c1[s], c2[s], d1[s], d2[s], e5[s], e7[s], e2[s], x_c[s], pq[s], qq[s]};
    const double disc = jk::resolvent_discriminant(k, delta);
    const bool cardano = (disc >= 0.0) & jk::cube_root_in_range(jk::resolvent_cube_argument(k, disc));
    const double m = jk::resolvent_root_cardano(k, delta, disc);
    const double a = jk::contact_radius_from_resolvent(k, m, delta);
    const double force = jk::force(k, a), stiffness = jk::dforce_da(k, a) / jk::dapproach_da(k, a);
    const double energy = jk::energy(k, a);
    const double f_po = pof[s], a0 = zl[s], l_off = loss_off[s], l_in = loss_in[s];
    out.force[s] = bonded ? force : 0.0;
    out.stiffness[s] = bonded ? stiffness : 0.0;
    out.energy[s] = bonded ? energy : 0.0;
    out.contact_radius[s] = bonded ? a : 0.0;
    out.pull_off_force[s] = bonded ? f_po : 0.0;
    out.zero_load_radius[s] = bonded ? a0 : 0.0;
    // (two-way selects only: nested ones made a PHI GCC 12 cannot if-convert; broken and formed
    // exclude each other, so the event's sum is exact)
    const double loss_if_formed = bond.formed ? l_in : 0.0;
    out.loss[s] = bond.broken ? l_off : loss_if_formed;
    out.event[s] = (bond.broken ? -1.0 : 0.0) + (bond.formed ? 1.0 : 0.0);
    out.bonded[s] = out.in_contact[s] = bonded ? 1.0 : 0.0;
    const bool answered = (radius[s] != 0.0) & ((!bonded) | (cardano & (delta >= delta_c[s])));
    out.fixup[s] = answered ? 0.0 : 1.0;
  }
}

// PairState::has_state and the reach test, with the flags as lane values (bytes and doubles in
// one loop: no vector type fits both, so two loops).
[[gnu::always_inline]] inline void live_lanes(const PairState& state, std::size_t first, int size,
                                              const PairGeometry& g, SlotLanes& out) {
  const std::uint8_t* __restrict flags = state.flags.data() + first;
  for (int s = 0; s < size; ++s) {
    const unsigned f = flags[s];
    out.was_bonded[s] = (f & PairState::bonded) != 0 ? 1.0 : 0.0;
    out.had_previous[s] = (f & PairState::has_previous) != 0 ? 1.0 : 0.0;
    out.was_compressive[s] = (f & PairState::compressive) != 0 ? 1.0 : 0.0;
    out.was_slipping[s] = (f & PairState::slipping) != 0 ? 1.0 : 0.0;
    out.springs_clear[s] = (f & PairState::springs_clear) != 0 ? 1.0 : 0.0;
  }
  using P = PairState;
  const double *__restrict ss = state.block(P::stored_sliding, first);
  const double *__restrict sr = state.block(P::stored_rolling, first), *__restrict st = state.block(P::stored_twisting, first);
MADEM_IVDEP
  for (int s = 0; s < size; ++s) {
    const bool has_state = (out.was_bonded[s] != 0.0) | (ss[s] != 0.0) | (sr[s] != 0.0) | (st[s] != 0.0);
    out.live[s] = ((g.distance2[s] < g.reach2[s]) | has_state) ? 1.0 : 0.0;
  }
}

// ContactModel::tail's test and bookkeeping, and for a lane contact the pair loop's
// bond_event_work and record (ContactModel::record_normal_state), as selects over the columns:
// a slot of another kind keeps every column as it was.
[[gnu::always_inline]] inline void booking_lanes(bool contact_lanes, PairState& state, std::size_t first, int size,
                                                 const PairGeometry& g, const NormalLanes& n, SlotLanes& out) {
  using P = PairState;
  double *__restrict ss = state.block(P::stored_sliding, first), *__restrict sr = state.block(P::stored_rolling, first);
  double *__restrict st = state.block(P::stored_twisting, first);
  double *__restrict pa = state.block(P::previous_approach, first), *__restrict pf = state.block(P::previous_force, first);
  double *__restrict pe = state.block(P::previous_energy, first);
  double *__restrict sx = state.block(P::sliding_x, first), *__restrict sy = state.block(P::sliding_y, first);
  double *__restrict sz = state.block(P::sliding_z, first), *__restrict rx = state.block(P::rolling_x, first);
  double *__restrict ry = state.block(P::rolling_y, first), *__restrict rz = state.block(P::rolling_z, first);
  double* __restrict tw = state.block(P::twist, first);
  const double lanes_on = contact_lanes ? 1.0 : 0.0;  // (a lane value: see PairBlock's switches)
MADEM_IVDEP
  for (int s = 0; s < size; ++s) {
    const bool live = out.live[s] != 0.0, in_contact = n.in_contact[s] != 0.0, event = n.event[s] != 0.0;
    const bool no_springs = (ss[s] == 0.0) & (sr[s] == 0.0) & (st[s] == 0.0);
    const bool tail = live & !in_contact & !event & no_springs;
    const bool lane = live & in_contact & (lanes_on != 0.0);
    const bool booked = tail | lane;
    out.kind[s] = tail ? 1.0 : (lane ? 2.0 : (live ? 3.0 : 0.0));
    const double delta = g.approach[s], F = n.force[s], E = n.energy[s];
    // bond_event_work: a tail slot has no event (0)
    const double work = 0.5 * (pf[s] + F) * (delta - pa[s]);
    const double dissipated = work - (E - pe[s]);
    out.hysteresis[s] = (lane & event & (out.had_previous[s] != 0.0)) ? dissipated : 0.0;
    pa[s] = booked ? delta : pa[s];
    pf[s] = booked ? F : pf[s];
    pe[s] = booked ? E : pe[s];
  }
  // A tail slot's springs are released (+0.0), stored only where one is not +0.0 already (its
  // bits): a tail has no stored spring energy, so its springs are zeros nearly always. As selects
  // in the loop above, every slot's seven spring fields were rewritten with their own values each
  // step: dirty lines for the cache to write back, from the van der Waals tail blocks too (≈ 40 %
  // of the FE table's pairs). Without them the 64 000-particle FE row runs ≈ 4 % faster; the
  // same bits (bench/RESULTS.md 2026-12-24, evening).
  // A tail slot flagged springs_clear (a tail last step too: its springs released then, and
  // nothing has written them since) is not read at all.
  double* spring[] = {sx, sy, sz, rx, ry, rz, tw};
  for (int s = 0; s < size; ++s) {
    if (out.kind[s] != SlotLanes::tail || out.springs_clear[s] != 0.0) continue;
    std::uint64_t bits = 0;
    for (const double* c : spring) {
      std::uint64_t b;
      std::memcpy(&b, c + s, sizeof b);
      bits |= b;
    }
    if (bits != 0)
      for (double* c : spring) c[s] = 0.0;
  }
}

// The springs' fields of the pair state at `q` (a block's first slot) and their lanes in a block,
// in one order (`Ptr`: double* or const double*, as the state and block are).
template <class State, class Ptr>
inline void spring_columns(State& state, std::size_t q, Ptr* out) {
  using P = PairState;
  Ptr c[] = {state.block(P::sliding_x, q),      state.block(P::sliding_y, q), state.block(P::sliding_z, q),
             state.block(P::stored_sliding, q), state.block(P::rolling_x, q), state.block(P::rolling_y, q),
             state.block(P::rolling_z, q),      state.block(P::stored_rolling, q), state.block(P::twist, q),
             state.block(P::stored_twisting, q)};
  std::copy(std::begin(c), std::end(c), out);
}
template <class Block, class Ptr>
inline void spring_lanes(Block& b, Ptr* out) {
  Ptr l[] = {b.sliding_x, b.sliding_y, b.sliding_z, b.stored_sliding, b.rolling_x,
             b.rolling_y, b.rolling_z, b.stored_rolling, b.twist,     b.stored_twisting};
  std::copy(std::begin(l), std::end(l), out);
}
// What pack_contact_lanes moves: slot arrays and the pair state's spring columns (at `first`)
// into the lanes of b, pairs of source and destination.
struct LaneMoves {
  static constexpr int slot_inputs = 9, springs = 10;
  const double* slot_in[slot_inputs];
  double* lane_in[slot_inputs];
  const double* column[springs];
  double* lane_spring[springs];
};
// The lanes of b filled from slot arrays, in lane_moves' order.
template <class Block, class Ptr>
inline void slot_input_lanes(Block& b, Ptr* out) {
  Ptr l[] = {b.nx, b.ny, b.nz, b.approach, b.force, b.contact_radius, b.pull_off_force, b.was_compressive,
             b.was_slipping};
  static_assert(std::size(l) == LaneMoves::slot_inputs, "LaneMoves::slot_inputs counts these lanes");
  std::copy(std::begin(l), std::end(l), out);
}
inline LaneMoves lane_moves(const PairState& state, std::size_t first, const PairGeometry& g, const NormalLanes& n,
                            const SlotLanes& sl, PairBlock& b) {
  LaneMoves m{{g.nx, g.ny, g.nz, g.approach, n.force, n.contact_radius, n.pull_off_force, sl.was_compressive,
               sl.was_slipping},
              {},
              {},
              {}};
  slot_input_lanes(b, m.lane_in);
  spring_columns(state, first, m.column);
  spring_lanes(b, m.lane_spring);
  return m;
}

// Slot by slot (the x86-64 baseline and AVX2, which have no compress).
void pack_one_by_one(const PairIndex* pairs, const double* known_radius, const LaneMoves& m, int size,
                     const SlotLanes& sl, PairBlock& b, int* lane_slot) {
  int k = 0;
  for (int s = 0; s < size; ++s) {  // (slot by slot: not a lane loop)
    if (sl.kind[s] != SlotLanes::lane) continue;
    b.i[k] = static_cast<std::int32_t>(pairs[s].i);
    b.j[k] = static_cast<std::int32_t>(pairs[s].j);
    for (int f = 0; f < LaneMoves::slot_inputs; ++f) m.lane_in[f][k] = m.slot_in[f][s];
    for (int f = 0; f < LaneMoves::springs; ++f) m.lane_spring[f][k] = m.column[f][s];
    if (known_radius) b.radius[k] = known_radius[s];
    lane_slot[k++] = s;
  }
  b.lanes = k;
}
void unpack_one_by_one(const SlotLanes& sl, int size, double* const column[], const double* const lane[]) {
  int k = 0;
  for (int s = 0; s < size; ++s) {  // (slot by slot: not a lane loop)
    if (sl.kind[s] != SlotLanes::lane) continue;
    for (int f = 0; f < LaneMoves::springs; ++f) column[f][s] = lane[f][k];
    ++k;
  }
}

// Slots [s, s + 8) of a block of `size`: which exist, which are contacts, how many, and the
// mask of as many consecutive lanes.
struct Group8 {
  __mmask8 valid, contacts, first_count;
  int count;
};
[[gnu::target("arch=x86-64-v4"), gnu::always_inline]] inline Group8 contact_group(const SlotLanes& sl, int s, int size) {
  const __mmask8 valid = static_cast<__mmask8>(size - s >= 8 ? 0xFF : (1u << (size - s)) - 1u);
  const __mmask8 contacts = _mm512_mask_cmp_pd_mask(valid, _mm512_maskz_loadu_pd(valid, sl.kind + s),
                                                    _mm512_set1_pd(SlotLanes::lane), _CMP_EQ_OQ);
  const int count = __builtin_popcount(contacts);
  return {valid, contacts, static_cast<__mmask8>((1u << count) - 1u), count};
}
// (eight contacts in a row, most of the JKR row's groups: a plain copy)
[[gnu::target("arch=x86-64-v4"), gnu::always_inline]] inline void compress8(__mmask8 valid, __mmask8 lane, __mmask8 out,
                                                                         const double* from, double* to) {
  if (lane == 0xFF) _mm512_storeu_pd(to, _mm512_loadu_pd(from));
  else _mm512_mask_storeu_pd(to, out, _mm512_maskz_compress_pd(lane, _mm512_maskz_loadu_pd(valid, from)));
}
// Eight slots at a time: the lane slots' values compressed into consecutive lanes (register
// compress and masked stores: vcompresspd to memory is slow on AMD Zen 4); masked loads, so
// that a block's last group reads no column past its end.
[[gnu::target("arch=x86-64-v4")]] void pack_avx512(const PairIndex* pairs, const double* known_radius,
                                                   const LaneMoves& m, int size, const SlotLanes& sl, PairBlock& b,
                                                   int* lane_slot) {
  static_assert(sizeof(PairIndex) == 8, "a pair is one 64-bit word (i low, j high)");
  const __m256i slot0 = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  int k = 0;
  for (int s = 0; s < size; s += 8) {
    const Group8 group = contact_group(sl, s, size);
    if (group.count == 0) continue;
    const __mmask8 valid = group.valid, lane = group.contacts, out = group.first_count;
    const int count = group.count;
    for (int f = 0; f < LaneMoves::slot_inputs; ++f) compress8(valid, lane, out, m.slot_in[f] + s, m.lane_in[f] + k);
    for (int f = 0; f < LaneMoves::springs; ++f) compress8(valid, lane, out, m.column[f] + s, m.lane_spring[f] + k);
    if (known_radius) compress8(valid, lane, out, known_radius + s, b.radius + k);
    const __m512i p = _mm512_maskz_compress_epi64(lane, _mm512_maskz_loadu_epi64(valid, pairs + s));
    _mm256_mask_storeu_epi32(b.i + k, out, _mm512_maskz_cvtepi64_epi32(0xFF, p));
    _mm256_mask_storeu_epi32(b.j + k, out, _mm512_maskz_cvtepi64_epi32(0xFF, _mm512_maskz_srli_epi64(0xFF, p, 32)));
    const __m256i slots = _mm256_add_epi32(_mm256_set1_epi32(s), slot0);
    _mm256_mask_storeu_epi32(lane_slot + k, out, _mm256_maskz_compress_epi32(lane, slots));
    k += count;
  }
  b.lanes = k;
}
// The inverse: consecutive lanes expanded into the lane slots' places (masked stores: the
// other slots' columns untouched).
[[gnu::target("arch=x86-64-v4")]] void unpack_avx512(const SlotLanes& sl, int size,
                                                     double* const column[], const double* const lane[]) {
  int k = 0;
  for (int s = 0; s < size; s += 8) {
    const Group8 group = contact_group(sl, s, size);
    if (group.count == 0) continue;
    const __mmask8 lanes = group.contacts, in = group.first_count;
    const int count = group.count;
    if (lanes == 0xFF)
      for (int f = 0; f < LaneMoves::springs; ++f) _mm512_storeu_pd(column[f] + s, _mm512_loadu_pd(lane[f] + k));
    else
      for (int f = 0; f < LaneMoves::springs; ++f)
        _mm512_mask_storeu_pd(column[f] + s, lanes, _mm512_maskz_expand_pd(lanes, _mm512_maskz_loadu_pd(in, lane[f] + k)));
    k += count;
  }
}

// Pass (c) slot by slot (the engine's per-slot pass; lane k is the k-th lane slot).
template <bool DirectSum>
[[gnu::always_inline]] inline void finish_one_by_one(const PairBlock& b, const PairGeometry& g, const NormalLanes& n,
                                                     const SlotLanes& sl, int size, ContactEnergy* sum,
                                                     ContactEnergy* per_slot, SlotResults& out) {
  ContactEnergy acc = DirectSum ? *sum : ContactEnergy{};
  int lanes = 0, n_events = 0, n_complete = 0;
  double* load = out.load;
  std::uint8_t* flags = out.flags;
  for (int s = 0; s < size; ++s) {  // (slot by slot: not a lane loop)
    const double kind = sl.kind[s];
    const bool tail = kind == SlotLanes::tail, lane = kind == SlotLanes::lane, booked = tail || lane;
    const int k = lane ? lanes : 0;
    lanes += lane ? 1 : 0;
    const double F = n.force[s];
    double* l = load + 9 * s;
    l[0] = lane ? b.fx[k] : (tail ? F * g.nx[s] : 0.0);
    l[1] = lane ? b.fy[k] : (tail ? F * g.ny[s] : 0.0);
    l[2] = lane ? b.fz[k] : (tail ? F * g.nz[s] : 0.0);
    l[3] = lane ? b.tix[k] : 0.0;
    l[4] = lane ? b.tiy[k] : 0.0;
    l[5] = lane ? b.tiz[k] : 0.0;
    l[6] = lane ? b.tjx[k] : 0.0;
    l[7] = lane ? b.tjy[k] : 0.0;
    l[8] = lane ? b.tjz[k] : 0.0;
    out.chain[s] = PairForce{lane ? b.normal_force[k] : (tail ? F : 0.0), lane ? b.sliding_force[k] : 0.0, lane};
    const ContactEnergy e{booked ? n.energy[s] : 0.0,
                          lane ? b.stored_sliding[k] : 0.0,
                          lane ? b.stored_rolling[k] : 0.0,
                          lane ? b.stored_twisting[k] : 0.0,
                          lane ? b.dissipated_sliding[k] : 0.0,
                          lane ? b.dissipated_rolling[k] : 0.0,
                          lane ? b.dissipated_twisting[k] : 0.0,
                          sl.hysteresis[s],
                          lane ? b.dissipated_damping[k] : 0.0};
    if constexpr (DirectSum) acc += e;
    else per_slot[s] = e;
    // a lane's records, f_n's sign and stick/slip, before and now; an event: a bond formed or
    // broken, or either record switched (any_event)
    const bool was_compressive = sl.was_compressive[s] != 0.0, was_slipping = sl.was_slipping[s] != 0.0;
    const bool compressive = lane && b.compressive[k] != 0.0, slipping = lane && b.slipping[k] != 0.0;
    if (lane && (n.event[s] != 0.0 || compressive != was_compressive || slipping != was_slipping))
      out.event_slot[n_events++] = s;
    // tail: has a record, f_n's sign, nothing else; lane: bonded as the law says, its records
    constexpr unsigned has_previous = PairState::has_previous, bonded = PairState::bonded;
    constexpr unsigned compressive_flag = PairState::compressive, slipping_flag = PairState::slipping;
    constexpr unsigned springs_clear = PairState::springs_clear;  // (booking released a tail's springs)
    if (tail) flags[s] = static_cast<std::uint8_t>(has_previous | springs_clear | (F > 0.0 ? compressive_flag : 0u));
    else if (lane)
      flags[s] = static_cast<std::uint8_t>(has_previous | (n.bonded[s] != 0.0 ? bonded : 0u) |
                                           (compressive ? compressive_flag : 0u) | (slipping ? slipping_flag : 0u));
    if (kind == SlotLanes::complete) out.complete_slot[n_complete++] = s;
  }
  if constexpr (DirectSum) *sum = acc;
  out.n_events = n_events;
  out.n_complete = n_complete;
}

// An 8 × 8 block of doubles transposed: row r of the result holds element r of each c[0..7].
[[gnu::target("arch=x86-64-v4"), gnu::always_inline]] inline void transpose8(const __m512d c[8], __m512d r[8]) {
  // (the masked forms with the full mask: GCC 12 warns of the plain forms' undefined source)
  __m512d t[8], u[8];
  for (int k = 0; k < 4; ++k) {
    t[2 * k] = _mm512_mask_unpacklo_pd(c[2 * k], 0xFF, c[2 * k], c[2 * k + 1]);  // c0[0] c1[0] c0[2] …
    t[2 * k + 1] = _mm512_mask_unpackhi_pd(c[2 * k], 0xFF, c[2 * k], c[2 * k + 1]);  // c0[1] c1[1] c0[3] …
  }
  for (int h = 0; h < 2; ++h) {  // (c0..c3 and c4..c7)
    __m512d* tt = t + 4 * h;
    __m512d* uu = u + 4 * h;
    uu[0] = _mm512_mask_shuffle_f64x2(tt[0], 0xFF, tt[0], tt[2], 0x88);  // elements 0, 4 of c0..c3
    uu[1] = _mm512_mask_shuffle_f64x2(tt[0], 0xFF, tt[0], tt[2], 0xDD);  // 2, 6
    uu[2] = _mm512_mask_shuffle_f64x2(tt[1], 0xFF, tt[1], tt[3], 0x88);  // 1, 5
    uu[3] = _mm512_mask_shuffle_f64x2(tt[1], 0xFF, tt[1], tt[3], 0xDD);  // 3, 7
  }
  r[0] = _mm512_mask_shuffle_f64x2(u[0], 0xFF, u[0], u[4], 0x88);
  r[4] = _mm512_mask_shuffle_f64x2(u[0], 0xFF, u[0], u[4], 0xDD);
  r[2] = _mm512_mask_shuffle_f64x2(u[1], 0xFF, u[1], u[5], 0x88);
  r[6] = _mm512_mask_shuffle_f64x2(u[1], 0xFF, u[1], u[5], 0xDD);
  r[1] = _mm512_mask_shuffle_f64x2(u[2], 0xFF, u[2], u[6], 0x88);
  r[5] = _mm512_mask_shuffle_f64x2(u[2], 0xFF, u[2], u[6], 0xDD);
  r[3] = _mm512_mask_shuffle_f64x2(u[3], 0xFF, u[3], u[7], 0x88);
  r[7] = _mm512_mask_shuffle_f64x2(u[3], 0xFF, u[3], u[7], 0xDD);
}

// The body lanes of run_contact_lanes (PairBlock::body_i, body_j) for lanes [0, size), `size` a
// multiple of eight: from the motion records eight bodies as eight 512-bit loads, transposed
// (the contact kernel's loop gathered its 14 to 16 fields element by element: a third of its
// instructions). The same values as body_lanes_one_by_one, which copies them one by one.
[[gnu::target("arch=x86-64-v4")]] void body_lanes_avx512(const double* motion, const std::int32_t* index, int size,
                                                         double (*out)[PairBlock::capacity]) {
  for (int s = 0; s < size; s += 8) {
    __m512d c[8], r[8];
    for (int k = 0; k < 8; ++k) c[k] = _mm512_load_pd(motion + 8 * static_cast<std::size_t>(index[s + k]));
    transpose8(c, r);
    for (int f = 0; f < PairBlock::body_fields; ++f) _mm512_storeu_pd(out[f] + s, r[f]);
  }
}
void body_lanes_one_by_one(const double* motion, const std::int32_t* index, int size,
                           double (*out)[PairBlock::capacity]) {
  for (int s = 0; s < size; ++s) {  // (not a lane loop: a copy, compiled once)
    const double* record = motion + PairBlock::body_fields * static_cast<std::size_t>(index[s]);
    for (int f = 0; f < PairBlock::body_fields; ++f) out[f][s] = record[f];
  }
}
static_assert(PairBlock::body_fields == 8, "a motion record is eight doubles, one 512-bit word");

// A vector into consecutive memory, its first `left` words if fewer than eight.
[[gnu::target("arch=x86-64-v4"), gnu::always_inline]] inline void store_words(double* to, int left, __m512i x,
                                                                           bool stream) {
  if (left >= 8 && stream) _mm512_stream_si512(reinterpret_cast<__m512i*>(to), x);
  else if (left >= 8) _mm512_storeu_si512(to, x);
  else if (left > 0) _mm512_mask_storeu_epi64(to, static_cast<__mmask8>((1u << left) - 1u), x);
}
// Eight slots' records of nine doubles (the first eight of slot r in row[r], the ninth in
// ninth[r]) stored one after the other, `slots` of them: as nine vectors of consecutive memory,
// each from two rows and one ninth by lane shifts (valignq). Output m holds doubles 8m … 8m + 7,
// i.e. the last m − 1 of row m − 1, ninth[m − 1], the first 8 − m of row m.
[[gnu::target("arch=x86-64-v4"), gnu::always_inline]] inline void store_nine_per_slot(const __m512d row_pd[8],
                                                                                   __m512d ninth_pd, int slots,
                                                                                   double* to, bool stream) {
  const __mmask8 all = 0xFF;
  __m512i row[8];
  for (int r = 0; r < 8; ++r) row[r] = _mm512_castpd_si512(row_pd[r]);
  const __m512i ninth = _mm512_castpd_si512(ninth_pd);
  const int n = 9 * slots;  // words to write
  store_words(to, n, row[0], stream);
  for (int m = 1; m < 8; ++m) {
    const __m512i t = _mm512_maskz_permutexvar_epi64(all, _mm512_set1_epi64(m - 1), ninth);  // ninth[m − 1] everywhere
    const __m512i lead = _mm512_maskz_alignr_epi64(all, row[m], t, 7);  // ninth[m − 1], row m's first seven
    // (valignq by 9 − m: the last m − 1 of row m − 1, then `lead`; m = 1: `lead` itself)
    __m512i x = lead;
    switch (m) {
      case 2: x = _mm512_maskz_alignr_epi64(all, lead, row[1], 7); break;
      case 3: x = _mm512_maskz_alignr_epi64(all, lead, row[2], 6); break;
      case 4: x = _mm512_maskz_alignr_epi64(all, lead, row[3], 5); break;
      case 5: x = _mm512_maskz_alignr_epi64(all, lead, row[4], 4); break;
      case 6: x = _mm512_maskz_alignr_epi64(all, lead, row[5], 3); break;
      case 7: x = _mm512_maskz_alignr_epi64(all, lead, row[6], 2); break;
      default: break;
    }
    store_words(to + 8 * m, n - 8 * m, x, stream);
  }
  // output 8: row 7's last seven, ninth[7]
  const __m512i last = _mm512_maskz_permutexvar_epi64(all, _mm512_set1_epi64(7), ninth);
  store_words(to + 64, n - 64, _mm512_maskz_alignr_epi64(all, last, row[7], 1), stream);
}
// Eight slots' records of three words (a, b, c per slot) one after the other, `slots` of them:
// three vectors of consecutive memory by two-source permutes.
[[gnu::target("arch=x86-64-v4"), gnu::always_inline]] inline void store_three_per_slot(__m512d a, __m512d b, __m512d c,
                                                                                    int slots, double* to,
                                                                                    bool stream) {
  // words 0–7: a0 b0 c0 a1 b1 c1 a2 b2; 8–15: c2 a3 b3 c3 a4 b4 c4 a5; 16–23: b5 c5 a6 b6 c6 a7 b7 c7
  // (index i < 8: a[i], i ≥ 8: b[i − 8]; the c places filled after)
  const __m512i ab0 = _mm512_setr_epi64(0, 8, 0, 1, 9, 0, 2, 10), c0 = _mm512_setr_epi64(0, 0, 0, 0, 0, 1, 0, 0);
  const __m512i ab1 = _mm512_setr_epi64(0, 3, 11, 0, 4, 12, 0, 5), c1 = _mm512_setr_epi64(2, 0, 0, 3, 0, 0, 4, 0);
  const __m512i ab2 = _mm512_setr_epi64(13, 0, 6, 14, 0, 7, 15, 0), c2 = _mm512_setr_epi64(0, 5, 0, 0, 6, 0, 0, 7);
  const __m512d out[3] = {
      _mm512_mask_permutexvar_pd(_mm512_permutex2var_pd(a, ab0, b), 0x24, c0, c),
      _mm512_mask_permutexvar_pd(_mm512_permutex2var_pd(a, ab1, b), 0x49, c1, c),
      _mm512_mask_permutexvar_pd(_mm512_permutex2var_pd(a, ab2, b), 0x92, c2, c)};
  for (int m = 0; m < 3; ++m) store_words(to + 8 * m, 3 * slots - 8 * m, _mm512_castpd_si512(out[m]), stream);
}

// Pass (c) eight slots at a time, the energies summed into *sum (a block without complete
// slots): each result as eight slots' values — a lane slot's expanded from the lanes, a tail's
// selected — then transposed into the slots' records (loads, energies) and stored as whole
// vectors (loads, force-chain records: four scatters per group had cost ≈ 3 % of the FE row);
// the energies added slot after slot, as slot by slot.
[[gnu::target("arch=x86-64-v4")]] void finish_direct_avx512(const PairBlock& b, const PairGeometry& g,
                                                            const NormalLanes& n, const SlotLanes& sl, int size,
                                                            ContactEnergy& sum, SlotResults& out) {
  static_assert(sizeof(ContactEnergy) == 9 * sizeof(double), "ContactEnergy is its nine fields");
  static_assert(sizeof(PairForce) == 3 * sizeof(double) && offsetof(PairForce, in_contact) == 2 * sizeof(double),
                "a force-chain record is three words: normal, sliding, in contact");
  // (streaming stores need the records 64-byte aligned: eight slots' are 9 cache lines from there)
  const bool stream = out.stream_loads && reinterpret_cast<std::uintptr_t>(out.load) % 64 == 0;
  const bool stream_chain = out.stream_loads && reinterpret_cast<std::uintptr_t>(out.chain) % 64 == 0;
  double acc_in[9];
  std::memcpy(acc_in, &sum, sizeof acc_in);
  __m512d acc = _mm512_loadu_pd(acc_in);  // the first eight fields; damping apart
  double damping = acc_in[8];
  const __m256i slot0 = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m512d zero = _mm512_setzero_pd();
  constexpr int has_previous = PairState::has_previous, bonded = PairState::bonded;
  constexpr int compressive_flag = PairState::compressive, slipping_flag = PairState::slipping;
  constexpr int springs_clear = PairState::springs_clear;
  int k = 0, n_events = 0;
  for (int s = 0; s < size; s += 8) {
    const Group8 group = contact_group(sl, s, size);
    const __mmask8 valid = group.valid, lane = group.contacts, in = group.first_count;
    const int slots = std::min(8, size - s);
    const __mmask8 tail = _mm512_mask_cmp_pd_mask(valid, _mm512_maskz_loadu_pd(valid, sl.kind + s),
                                                  _mm512_set1_pd(SlotLanes::tail), _CMP_EQ_OQ);
    const __mmask8 booked = tail | lane;
// (the slots' values of a column; the lane slots' from their lanes, the others' from `other`)
#define MADEM_AT(x) _mm512_maskz_loadu_pd(valid, (x) + s)
#define MADEM_FROM_LANES(other, x) _mm512_mask_expand_pd((other), lane, _mm512_maskz_loadu_pd(in, (x) + k))
    const __m512d F = MADEM_AT(n.force);
    __m512d load[8];
    load[0] = MADEM_FROM_LANES(_mm512_maskz_mul_pd(tail, F, MADEM_AT(g.nx)), b.fx);
    load[1] = MADEM_FROM_LANES(_mm512_maskz_mul_pd(tail, F, MADEM_AT(g.ny)), b.fy);
    load[2] = MADEM_FROM_LANES(_mm512_maskz_mul_pd(tail, F, MADEM_AT(g.nz)), b.fz);
    load[3] = MADEM_FROM_LANES(zero, b.tix);
    load[4] = MADEM_FROM_LANES(zero, b.tiy);
    load[5] = MADEM_FROM_LANES(zero, b.tiz);
    load[6] = MADEM_FROM_LANES(zero, b.tjx);
    load[7] = MADEM_FROM_LANES(zero, b.tjy);
    const __m512d tjz = MADEM_FROM_LANES(zero, b.tjz);
    __m512d row[8];
    transpose8(load, row);
    store_nine_per_slot(row, tjz, slots, out.load + 9 * s, stream);
    const __m512d normal = MADEM_FROM_LANES(_mm512_maskz_mov_pd(tail, F), b.normal_force);
    const __m512d contact = _mm512_castsi512_pd(_mm512_maskz_set1_epi64(lane, 1));  // (the bool, its padding zero)
    store_three_per_slot(normal, MADEM_FROM_LANES(zero, b.sliding_force), contact, slots,
                         reinterpret_cast<double*>(out.chain + s), stream_chain);
    __m512d energy[8];
    energy[0] = _mm512_maskz_mov_pd(booked, MADEM_AT(n.energy));
    energy[1] = MADEM_FROM_LANES(zero, b.stored_sliding);
    energy[2] = MADEM_FROM_LANES(zero, b.stored_rolling);
    energy[3] = MADEM_FROM_LANES(zero, b.stored_twisting);
    energy[4] = MADEM_FROM_LANES(zero, b.dissipated_sliding);
    energy[5] = MADEM_FROM_LANES(zero, b.dissipated_rolling);
    energy[6] = MADEM_FROM_LANES(zero, b.dissipated_twisting);
    energy[7] = MADEM_AT(sl.hysteresis);
    double damp[8];
    _mm512_storeu_pd(damp, MADEM_FROM_LANES(zero, b.dissipated_damping));
    transpose8(energy, row);
    for (int r = 0; r < slots; ++r) {
      acc = _mm512_add_pd(acc, row[r]);
      damping += damp[r];
    }
    // the records and flags (as above, per slot), the events listed
    const __mmask8 compressive = _mm512_mask_cmp_pd_mask(lane, MADEM_FROM_LANES(zero, b.compressive), zero, _CMP_NEQ_UQ);
    const __mmask8 slipping = _mm512_mask_cmp_pd_mask(lane, MADEM_FROM_LANES(zero, b.slipping), zero, _CMP_NEQ_UQ);
    const __mmask8 was_compressive = _mm512_cmp_pd_mask(MADEM_AT(sl.was_compressive), zero, _CMP_NEQ_UQ) & valid;
    const __mmask8 was_slipping = _mm512_cmp_pd_mask(MADEM_AT(sl.was_slipping), zero, _CMP_NEQ_UQ) & valid;
    const __mmask8 bond_event = _mm512_mask_cmp_pd_mask(lane, MADEM_AT(n.event), zero, _CMP_NEQ_UQ);
    const __mmask8 is_bonded = _mm512_mask_cmp_pd_mask(lane, MADEM_AT(n.bonded), zero, _CMP_NEQ_UQ);
    const __mmask8 pushing = _mm512_mask_cmp_pd_mask(tail, F, zero, _CMP_GT_OQ);
    const __mmask8 events = lane & (bond_event | (compressive ^ was_compressive) | (slipping ^ was_slipping));
    if (events != 0) {  // (rare)
      _mm256_mask_storeu_epi32(out.event_slot + n_events, static_cast<__mmask8>((1u << __builtin_popcount(events)) - 1u),
                               _mm256_maskz_compress_epi32(events, _mm256_add_epi32(_mm256_set1_epi32(s), slot0)));
      n_events += __builtin_popcount(events);
    }
    const __m128i flag = _mm_or_si128(
        _mm_or_si128(_mm_maskz_set1_epi8(booked, has_previous), _mm_maskz_set1_epi8(pushing | compressive, compressive_flag)),
        _mm_or_si128(_mm_or_si128(_mm_maskz_set1_epi8(is_bonded, bonded), _mm_maskz_set1_epi8(slipping, slipping_flag)),
                     _mm_maskz_set1_epi8(tail, springs_clear)));
    _mm_mask_storeu_epi8(out.flags + s, booked, flag);  // (the others' flags untouched)
    k += group.count;
  }
  if (stream || stream_chain) _mm_sfence();  // (the streamed loads ordered before whatever reads them)
  double acc_out[9];
  _mm512_storeu_pd(acc_out, acc);
  acc_out[8] = damping;
  std::memcpy(&sum, acc_out, sizeof acc_out);
  out.n_events = n_events;
  out.n_complete = 0;
}
#undef MADEM_AT
#undef MADEM_FROM_LANES

[[gnu::always_inline]] inline int left_by_lanes(const SlotLanes& sl, const NormalLanes& n, int size) {
  int left = 0;
  for (int s = 0; s < size; ++s) left += ((sl.live[s] != 0.0) & (n.fixup[s] != 0.0)) ? 1 : 0;
  return left;
}

[[gnu::always_inline]] inline int complete_slots(const SlotLanes& sl, int size) {
  int n = 0;
  // (a complete slot is live, so the second test changes no count; with it GCC 12 vectorises the
  // loop for the baseline's SSE2 too, bench/run.sh lanes)
  for (int s = 0; s < size; ++s) n += ((sl.kind[s] == SlotLanes::complete) & (sl.live[s] != 0.0)) ? 1 : 0;
  return n;
}

// Each kernel compiled once per instruction set; run_* picks the variant (lane_isa). The contact
// kernels are flattened: with four of them per set, GCC 12 stopped inlining the spring kernels
// into them (its unit growth limit) and vectorised none (the FE row 1.8× slower).
#define MADEM_CONTACT_VARIANT(NAME, SUFFIX, TARGET, MARSHALL, DAMPED, PLANE)                                   \
  TARGET [[gnu::flatten]] void NAME##_##SUFFIX(const LaneLaws& p, double dt, const LaneBodies& bodies,         \
                                               PairBlock& b) {                                                 \
    contact_lanes<MARSHALL, DAMPED, PLANE>(p, dt, bodies, b);                                                  \
  }
#define MADEM_LANE_VARIANTS(SUFFIX, TARGET)                                                                    \
  MADEM_CONTACT_VARIANT(sds_lanes, SUFFIX, TARGET, false, true, false)                                        \
  MADEM_CONTACT_VARIANT(marshall_lanes, SUFFIX, TARGET, true, true, false)                                     \
  MADEM_CONTACT_VARIANT(undamped_sds_lanes, SUFFIX, TARGET, false, false, false)                               \
  MADEM_CONTACT_VARIANT(undamped_marshall_lanes, SUFFIX, TARGET, true, false, false)                           \
  MADEM_CONTACT_VARIANT(plane_sds_lanes, SUFFIX, TARGET, false, true, true)                                    \
  MADEM_CONTACT_VARIANT(plane_marshall_lanes, SUFFIX, TARGET, true, true, true)                                \
  MADEM_CONTACT_VARIANT(undamped_plane_sds_lanes, SUFFIX, TARGET, false, false, true)                          \
  MADEM_CONTACT_VARIANT(undamped_plane_marshall_lanes, SUFFIX, TARGET, true, false, true)                      \
  TARGET void table_lanes_##SUFFIX(const TableColumns& c, std::size_t first, int size, const double* was_bonded,   \
                                   const double* approach, NormalLanes& out) {                                 \
    if (any_bonded(was_bonded, size) || table_lanes<true>(c, first, size, was_bonded, approach, out) > 0)       \
      table_lanes<false>(c, first, size, was_bonded, approach, out);                                           \
  }                                                                                                            \
  TARGET void jkr_lanes_##SUFFIX(const JkrColumns& c, std::size_t first, int size, const double* was_bonded,       \
                                 const double* approach, NormalLanes& out) {                                   \
    jkr_lanes(c, first, size, was_bonded, approach, out);                                                      \
  }                                                                                                            \
  TARGET void live_lanes_##SUFFIX(const PairState& state, std::size_t first, int size, const PairGeometry& g,   \
                                  SlotLanes& out) {                                                            \
    live_lanes(state, first, size, g, out);                                                                    \
  }                                                                                                            \
  TARGET void booking_lanes_##SUFFIX(bool contact_lanes, PairState& state, std::size_t first, int size,        \
                                     const PairGeometry& g, const NormalLanes& n, SlotLanes& out) {            \
    booking_lanes(contact_lanes, state, first, size, g, n, out);                                               \
  }                                                                                                            \
  TARGET int left_by_lanes_##SUFFIX(const SlotLanes& sl, const NormalLanes& n, int size) {                     \
    return left_by_lanes(sl, n, size);                                                                         \
  }                                                                                                            \
  TARGET int complete_slots_##SUFFIX(const SlotLanes& sl, int size) { return complete_slots(sl, size); }         \
  TARGET void finish_direct_##SUFFIX(const PairBlock& b, const PairGeometry& g, const NormalLanes& n,             \
                                     const SlotLanes& sl, int size, ContactEnergy* sum, SlotResults& out) {     \
    finish_one_by_one<true>(b, g, n, sl, size, sum, nullptr, out);                                             \
  }                                                                                                            \
  TARGET void finish_per_slot_##SUFFIX(const PairBlock& b, const PairGeometry& g, const NormalLanes& n,          \
                                       const SlotLanes& sl, int size, ContactEnergy* per_slot, SlotResults& out) { \
    finish_one_by_one<false>(b, g, n, sl, size, nullptr, per_slot, out);                                       \
  }                                                                                                            \
  TARGET void geometry_lanes_##SUFFIX(const PairIndex* pairs, int size, const double* bodies, double length_x,    \
                                      double length_y, double range, PairGeometry& g) {                        \
    geometry_lanes(pairs, size, bodies, length_x, length_y, range, g);                                         \
  }
MADEM_LANE_VARIANTS(baseline, )
MADEM_LANE_VARIANTS(avx2, [[gnu::target("arch=x86-64-v3")]])
MADEM_LANE_VARIANTS(avx512, [[gnu::target("arch=x86-64-v4")]])
#undef MADEM_LANE_VARIANTS
#undef MADEM_CONTACT_VARIANT

// A kernel's variant for an instruction set (the three are of one function type).
template <class F>
F variant(LaneIsa isa, F avx512, F avx2, F baseline) {
  switch (isa) {
    case LaneIsa::avx512:
      return avx512;
    case LaneIsa::avx2:
      return avx2;
    case LaneIsa::baseline:
      break;
  }
  return baseline;
}
#define MADEM_VARIANT(KERNEL) variant(isa, KERNEL##_avx512, KERNEL##_avx2, KERNEL##_baseline)

// The passes over a block's per-pair fields (BlockColumns) read them at the block's first slot:
// a range that is not one block's would read another block's fields.
void require_block(std::size_t first, int size) {
  if (first % PairBlock::capacity != 0 || size < 0 || size > PairBlock::capacity)
    throw std::logic_error("pair lanes: slots [" + std::to_string(first) + ", +" + std::to_string(size) +
                           ") are not one block of the pair state");
}

}  // namespace

LaneIsa best_lane_isa() {
  static const LaneIsa best = [] {
    __builtin_cpu_init();
#if defined(__clang__)  // (clang 14 knows features, not the levels' names, nor f16c and movbe: a CPU
                        // with AVX2, FMA and BMI2 has those)
    const bool v3 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi") &&
                    __builtin_cpu_supports("bmi2");
    const bool v4 = v3 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                    __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") &&
                    __builtin_cpu_supports("avx512vl");
#else
    const bool v4 = __builtin_cpu_supports("x86-64-v4"), v3 = __builtin_cpu_supports("x86-64-v3");
#endif
    if (v4) return LaneIsa::avx512;
    if (v3) return LaneIsa::avx2;
    return LaneIsa::baseline;
  }();
  return best;
}
bool lane_isa_available(LaneIsa isa) { return static_cast<int>(isa) <= static_cast<int>(best_lane_isa()); }
const char* lane_isa_name(LaneIsa isa) {
  switch (isa) {
    case LaneIsa::avx512:
      return "x86-64-v4 (AVX-512)";
    case LaneIsa::avx2:
      return "x86-64-v3 (AVX2)";
    case LaneIsa::baseline:
      break;
  }
  return "x86-64 baseline (SSE2)";
}

void run_geometry_lanes(const PairIndex* pairs, int size, const double* bodies, double length_x, double length_y,
                        double range, PairGeometry& g, const BlockPrefetch* prefetch, LaneIsa isa) {
  if (isa == LaneIsa::avx512) geometry_avx512(pairs, size, bodies, length_x, length_y, range, g, prefetch);
  else MADEM_VARIANT(geometry_lanes)(pairs, size, bodies, length_x, length_y, range, g);
}

void prefetch_columns(const BlockPrefetch& prefetch, int size) {
  for (int s = 0; s < size; s += 8) prefetch_slot(prefetch, s);
}

void pack_bodies(const double* position, const double* radius, std::size_t first, std::size_t end, double* bodies) {
  for (std::size_t k = first; k < end; ++k) {
    bodies[4 * k] = position[3 * k];
    bodies[4 * k + 1] = position[3 * k + 1];
    bodies[4 * k + 2] = position[3 * k + 2];
    bodies[4 * k + 3] = radius[k];
  }
}

void run_table_lanes(const TableColumns& c, std::size_t first, int size, const double* was_bonded,
                     const double* approach, NormalLanes& out, LaneIsa isa) {
  require_block(first, size);
  MADEM_VARIANT(table_lanes)(c, first, size, was_bonded, approach, out);
}

void run_jkr_lanes(const JkrColumns& c, std::size_t first, int size, const double* was_bonded, const double* approach,
                   NormalLanes& out, LaneIsa isa) {
  require_block(first, size);
  MADEM_VARIANT(jkr_lanes)(c, first, size, was_bonded, approach, out);
}

int count_left_by_lanes(const SlotLanes& sl, const NormalLanes& n, int size, LaneIsa isa) {
  return MADEM_VARIANT(left_by_lanes)(sl, n, size);
}

int count_complete_slots(const SlotLanes& sl, int size, LaneIsa isa) { return MADEM_VARIANT(complete_slots)(sl, size); }

void run_live_lanes(const PairState& state, std::size_t first, int size, const PairGeometry& g, SlotLanes& out,
                    LaneIsa isa) {
  require_block(first, size);
  MADEM_VARIANT(live_lanes)(state, first, size, g, out);
}

void run_booking_lanes(bool contact_lanes, PairState& state, std::size_t first, int size, const PairGeometry& g,
                       const NormalLanes& n, SlotLanes& out, LaneIsa isa) {
  require_block(first, size);
  MADEM_VARIANT(booking_lanes)(contact_lanes, state, first, size, g, n, out);
}

void pack_contact_lanes(const PairIndex* pairs, const double* known_radius, const PairState& state, std::size_t first,
                        int size, const PairGeometry& g, const NormalLanes& n, const SlotLanes& sl, PairBlock& b,
                        int* lane_slot, LaneIsa isa) {
  require_block(first, size);
  const LaneMoves m = lane_moves(state, first, g, n, sl, b);
  if (isa == LaneIsa::avx512) pack_avx512(pairs, known_radius, m, size, sl, b, lane_slot);
  else pack_one_by_one(pairs, known_radius, m, size, sl, b, lane_slot);
}

void unpack_contact_springs(const PairBlock& b, const SlotLanes& sl, std::size_t first, int size, PairState& state,
                            LaneIsa isa) {
  require_block(first, size);
  double* column[LaneMoves::springs];
  const double* lane[LaneMoves::springs];
  spring_columns(state, first, column);
  spring_lanes(b, lane);
  if (isa == LaneIsa::avx512) unpack_avx512(sl, size, column, lane);
  else unpack_one_by_one(sl, size, column, lane);
}

void finish_slots(const PairBlock& b, const PairGeometry& g, const NormalLanes& n, const SlotLanes& sl, int size,
                  ContactEnergy* sum, ContactEnergy* per_slot, SlotResults& out, LaneIsa isa) {
  if (!sum) MADEM_VARIANT(finish_per_slot)(b, g, n, sl, size, per_slot, out);
  else if (isa == LaneIsa::avx512) finish_direct_avx512(b, g, n, sl, size, *sum, out);
  else MADEM_VARIANT(finish_direct)(b, g, n, sl, size, sum, out);
}

void pack_motion(const double* velocity, const double* angular_velocity, const double* radius, const double* mass,
                 std::size_t first, std::size_t end, double* motion) {
  using Field = PairBlock::BodyField;
  for (std::size_t k = first; k < end; ++k) {
    double* m = motion + PairBlock::body_fields * k;
    for (std::size_t c = 0; c < 3; ++c) {
      m[Field::velocity_x + c] = velocity[3 * k + c];
      m[Field::spin_x + c] = angular_velocity[3 * k + c];
    }
    m[Field::body_radius] = radius[k];
    m[Field::body_mass] = mass[k];
  }
}

void set_uniform_lanes(const LaneLaws& laws, PairBlock& b) {
  double* const lane[] = {b.full_radius_slip, b.cohesive, b.normal_damping, b.rolling_damping, b.twisting_friction};
  const double value[] = {laws.full_radius_slip ? 1.0 : 0.0, laws.cohesive ? 1.0 : 0.0, laws.normal_damping,
                          laws.rolling_damping, laws.twisting_friction};
  bool same = b.uniform_set;  // (the lanes hold these values already)
  for (int k = 0; k < 5; ++k) same = same && lane[k][0] == value[k];
  if (same) return;
  for (int k = 0; k < 5; ++k) std::fill(lane[k], lane[k] + PairBlock::capacity, value[k]);
  b.uniform_set = true;
}

void run_contact_lanes(const LaneLaws& laws, double dt, const LaneBodies& bodies, PairBlock& b, LaneIsa isa) {
  // The lanes up to a multiple of eight: copies of the last contact's inputs (so every vector
  // of the kernel is full — its remainder ran slot by slot: the FE row's contact lanes went from
  // 26.9 to 23.2 % of the step — and the extra lanes compute what a real contact does); their
  // results are not read.
  const int n = b.lanes, padded = padded_lanes(n);
  if (n > 0 && padded > n) {
    for (int k = n; k < padded; ++k) b.i[k] = b.i[n - 1], b.j[k] = b.j[n - 1];
    // (the inputs packed from the slots, R* and k_R, the springs)
    constexpr int others = LaneMoves::slot_inputs + 2;
    double* input[others + LaneMoves::springs] = {};
    slot_input_lanes(b, input);
    input[LaneMoves::slot_inputs] = b.radius;
    input[LaneMoves::slot_inputs + 1] = b.rolling_stiffness;
    spring_lanes(b, input + others);
    for (double* x : input) std::fill(x + n, x + padded, x[n - 1]);
  }
  // the bodies' motion into lanes
  auto body_lanes = [&](const std::int32_t* index, double(*out)[PairBlock::capacity]) {
    if (isa == LaneIsa::avx512) body_lanes_avx512(bodies.motion, index, padded, out);
    else body_lanes_one_by_one(bodies.motion, index, padded, out);
  };
  body_lanes(b.i, b.body_i);
  if (!bodies.plane) body_lanes(b.j, b.body_j);
  using Kernel = void (*)(const LaneLaws&, double, const LaneBodies&, PairBlock&);
  // [plane][η0 ≠ 0][Marshall rolling] (η0 = 0: the variant without dashpots)
  const Kernel kernel[2][2][2] = {
      {{MADEM_VARIANT(undamped_sds_lanes), MADEM_VARIANT(undamped_marshall_lanes)},
       {MADEM_VARIANT(sds_lanes), MADEM_VARIANT(marshall_lanes)}},
      {{MADEM_VARIANT(undamped_plane_sds_lanes), MADEM_VARIANT(undamped_plane_marshall_lanes)},
       {MADEM_VARIANT(plane_sds_lanes), MADEM_VARIANT(plane_marshall_lanes)}}};
  kernel[bodies.plane ? 1 : 0][laws.normal_damping != 0.0 ? 1 : 0][laws.marshall_rolling ? 1 : 0](laws, dt, bodies, b);
}

#undef MADEM_VARIANT

}  // namespace madem::dem
