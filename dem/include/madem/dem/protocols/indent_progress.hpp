#pragma once
// How far an indentation cycle's withdrawal has come, for the progress line (not a result).
// The indenter withdraws at constant speed, so the distance it has gone up since the turn
// measures time. The cycle ends when the indenter comes free, or at the withdrawal limit
// (max_withdrawal_nm above first contact; 0: none). Back to the first-contact height counts as
// 90 % of the withdrawal; the adhesive necks' stretch beyond it the last 10 %, linear up to the
// limit (or x / (x + depth at the turn) without one), so the estimate only ever grows and stays
// below 1 until the cycle has ended.
namespace madem::dem {

/// Fraction of the withdrawal done, in [0, 1): `depth_at_turn_nm` the depth where the
/// indenter turned, `depth_nm` its depth now (< 0 above first contact).
double withdrawal_fraction(double depth_at_turn_nm, double depth_nm, double limit_nm);

}  // namespace madem::dem
