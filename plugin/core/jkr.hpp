// adpack core: the JKR normal elastic-adhesive force (physics.md §2), its closed-form inversion (2.7),
// the Hertz branch for w = 0 (D7) and the break overlap of the contact hysteresis (§3, D1).
#pragma once

#include <cmath>

#include "core/constants.hpp"
#include "core/material.hpp"

namespace adpack {
namespace core {

// (2.3): critical force, equilibrium contact radius and critical (separation) overlap.
struct JkrScales {
  double F_C;      // (3/2) pi w R
  double a0;       // (9 pi w R^2 / (2E))^{1/3}
  double delta_C;  // a0^2 / (2 6^{1/3} R)
};

// (2.5): δ_C³ = (27π²/64) w² R / E², the critical overlap without a cube root, as the pair constant
// δ_C³/R (material.hpp) times R: the contact loop multiplies the stored constant by R
// (PairParameters::critical_overlap_cubed_per_radius), and every other caller gets the same bits.
inline double critical_overlap_cubed(double E_eff, double w, double R) {
  return critical_overlap_cubed_per_radius(E_eff, w) * R;
}

inline JkrScales jkr_scales(double E_eff, double w, double R) {
  JkrScales s;
  s.F_C = 1.5 * pi * w * R;
  s.a0 = std::cbrt(4.5 * pi * w * R * R / E_eff);
  // = a0² / (2 6^{1/3} R), computed as compute_contact does, so that both agree to the last bit on
  // where a contact breaks.
  s.delta_C = std::cbrt(critical_overlap_cubed(E_eff, w, R));
  return s;
}

// Beyond this ov = δ/δ_C the adhesive correction to x is below double precision (relative size
// ov^{-3/4} < 1e-22), and ov³ in (2.7) would overflow for ov > 5e102: use the Hertz limit of (2.2).
constexpr double jkr_asymptotic_overlap_ratio = 1e30;

// x = a/a0 as a function of ov = δ/δ_C: the physical root of (2.2), closed form (2.7) (M2009 eq 41).
// ov is clamped to >= -1 (the minimum of (2.2); below it (2.7) has no real root).
// One cancellation of (2.7) is removed algebraically: 2 ov - K2 - K = -(K - ov)²/K with
// K - ov = 2(1 + s)/(K² + K ov + ov²) (from K³ - ov³ = 2 + 2s), so the result keeps full relative
// precision for large ov, where the literal form loses ~ov^{1/2} ulps and can even take sqrt(<0).
inline double contact_radius_ratio(double ov) {
  if (ov < -1.0) ov = -1.0;
  if (ov > jkr_asymptotic_overlap_ratio) return std::sqrt(ov / (2.0 * cbrt_6));
  const double ov2 = ov * ov;
  const double ov3 = ov2 * ov;
  const double s = std::sqrt(1.0 + ov3);
  const double K = std::cbrt(2.0 + ov3 + 2.0 * s);
  const double K2 = ov2 / K;
  const double K3 = std::sqrt(ov + K2 + K);
  const double K_minus_ov = 2.0 * (1.0 + s) / (K * K + K * ov + ov2);
  const double inner = 4.0 / K3 - K_minus_ov * K_minus_ov / K;  // = 2 ov - K2 - K + 4/K3
  return six_pow_minus_two_thirds * (K3 + std::sqrt(inner > 0.0 ? inner : 0.0));
}

// a(δ) for the contact loop: (2.7) with every term multiplied by the power of δ_C that makes it
// dimensional (K̃ = δ_C K, K̃2 = δ_C K2, s̃ = δ_C³ s, and a0 = sqrt(2 6^{1/3} R δ_C) taken into the
// square roots), so that only δ_C³ of (2.5) appears: one cube root instead of two (no a0, no δ_C).
// Same root and the same cancellation-free rewriting of K - ov as contact_radius_ratio, i.e.
// a = contact_radius_ratio(δ/δ_C) a0 to rounding. Clamps δ >= -δ_C (ov >= -1) like (2.7), and the
// square-root arguments at 0 against rounding next to it.
// For δ_C³ -> 0 it tends to the Hertz radius sqrt(R δ) without dividing by δ_C.
inline double jkr_contact_radius(double delta, double delta_C_cubed, double R) {
  double d2 = delta * delta, d3 = d2 * delta;
  if (d3 < -delta_C_cubed) {  // beyond the separation point: clamp to δ = -δ_C
    delta = -std::cbrt(delta_C_cubed);
    d2 = delta * delta;
    d3 = -delta_C_cubed;
  }
  const double s2 = delta_C_cubed * (delta_C_cubed + d3);
  const double s = std::sqrt(s2 > 0.0 ? s2 : 0.0);                                    // δ_C³ s
  const double K = std::cbrt(2.0 * delta_C_cubed + d3 + 2.0 * s);                     // δ_C K
  const double K2 = d2 / K;                                                           // δ_C K2
  const double cR = 2.0 * cbrt_6 * R;                                                 // a0² / δ_C
  const double A = std::sqrt(cR * (delta + K2 + K));                                  // a0 K3
  const double K_minus_delta = 2.0 * (delta_C_cubed + s) / (K * K + K * delta + d2);  // δ_C (K - ov)
  const double inner = cR * (4.0 * std::sqrt(delta_C_cubed * cR) / A - K_minus_delta * K_minus_delta / K);
  return six_pow_minus_two_thirds * (A + std::sqrt(inner > 0.0 ? inner : 0.0));  // a0 x
}

// (2.8), the contact loop's inversion of (2.4) for a contact that was alive last step. In u = sqrt(a),
// δ = a²/R - sqrt(2π w a / E) is the quartic g(u) = u⁴ - cR u - Rδ = 0 with c = sqrt(2π w / E).
// g is convex for u > 0 and increasing where g'(u) = 4u³ - cR > 0, which is exactly the physical branch
// (dδ/dx > 0, §2): it has one root there, the root (2.7) gives, and Newton's method started anywhere on
// that branch stays on it and converges to it (from the left the first step lands right of the root, from
// the right it descends monotonically).
// The first step from the previous step's root u0 is Chebyshev's third-order step
// u1 = u0 - s - A s², s = g(u0)/g'(u0), A = g''/(2g') = 6u0²/g'(u0): its only division, 1/g'(u0), needs
// the stored root alone, not δ, so the CPU forms it while the contact's distance is still being computed
// and nothing waits for a division until the Newton steps. Its error is (2A² - B) s³ to leading order,
// B = g'''/(6g') = 4u0/g'(u0); below 1e-16 u (a settled contact) it is the answer. Otherwise Newton's
// steps follow, each stopping when the error it predicts after itself, A s² = 6u² s² / g', is below
// 1e-16 u, i.e. at rounding: one step after the Chebyshev step where the overlap moves by 1e-3 of itself
// per time step. Together they replace the cube root, four square roots and two divisions of (2.7).
// Returns 0, and the caller uses (2.7), for a start u <= 0 (a new contact), a slope that is not positive
// (only next to the break point δ = -δ_C, where g' -> 0, or after a step that left the branch) or no
// convergence within the step limit (the Chebyshev step counts as one).
constexpr int jkr_newton_max_steps = 6;
inline double jkr_root_from_previous(double delta, double c, double R, double u) {
  if (!(u > 0.0)) return 0.0;
  const double cR = c * R;
  const double dR = delta * R;
  {
    const double u2 = u * u;
    const double slope = 4.0 * u2 * u - cR;
    if (!(slope > 0.0)) return 0.0;
    const double inverse_slope = 1.0 / slope;  // independent of δ
    const double step = (u2 * u2 - cR * u - dR) * inverse_slope;
    const double A = 6.0 * u2 * inverse_slope;
    const double predicted_error = (2.0 * A * A - 4.0 * u * inverse_slope) * step * step * step;
    u -= step * (1.0 + A * step);
    if (std::fabs(predicted_error) <= 1e-16 * u) return u;
  }
  for (int k = 1; k < jkr_newton_max_steps; ++k) {
    const double u2 = u * u;
    const double slope = 4.0 * u2 * u - cR;
    if (!(slope > 0.0)) return 0.0;
    const double step = (u2 * u2 - cR * u - dR) / slope;
    u -= step;
    if (6.0 * u2 * step * step <= 1e-16 * u * slope) return u;
  }
  return 0.0;
}

// (2.1) in the dimensional form (2.4): F_ne = 4E a³/(3R) - sqrt(8π w E a³). The adhesive term equals
// 4 F_C x^{3/2}, which is also the rolling stiffness k_R of (6.4).
inline double jkr_adhesive_force(double E_eff, double w, double contact_radius) {
  return std::sqrt(8.0 * pi * w * E_eff * contact_radius * contact_radius * contact_radius);
}

// (2.2): δ/δ_C as a function of x (the forward relation the inversion solves).
inline double overlap_ratio(double x) { return cbrt_6 * (2.0 * x * x - (4.0 / 3.0) * std::sqrt(x)); }

// (2.1): F_ne / F_C as a function of x.
inline double jkr_force_ratio(double x) { return 4.0 * x * x * x - 4.0 * x * std::sqrt(x); }

// D7 Hertz branch (w = 0 or adhesion off), only for δ > 0; no a0 or δ_C involved.
inline double hertz_contact_radius(double R, double overlap) { return std::sqrt(R * overlap); }
// F = (4/3) E R^{1/2} δ^{3/2} written as (4/3) E a δ with a = sqrt(R δ).
inline double hertz_force(double E_eff, double contact_radius, double overlap) {
  return (4.0 / 3.0) * E_eff * contact_radius * overlap;
}

// δ at and below which a touching contact breaks (§3, D1): -δ_C (neck, F = -5/9 F_C),
// -3^{-2/3} δ_C (pulloff, F = -F_C), 0 for w == 0 (Hertz: contact only for δ > 0).
inline double break_overlap(double E_eff, double w, double R, BreakRule rule) {
  if (!(w > 0.0)) return 0.0;
  const double delta_C = std::cbrt(critical_overlap_cubed(E_eff, w, R));
  return rule == BreakRule::neck ? -delta_C : -three_pow_minus_two_thirds * delta_C;
}

// Largest distance beyond contact (r_i + r_j) at which a contact can still be alive: what a host must
// add to its neighbour cutoff (§3, 12.9). Non-negative.
inline double max_separation(double E_eff, double w, double R, BreakRule rule) {
  return -break_overlap(E_eff, w, R, rule);
}

}  // namespace core
}  // namespace adpack
