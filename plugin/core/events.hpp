// adpack core: contact events inside a time step (physics.md (3.3)-(3.5)) — where in the host's last drift a
// pair touched or broke, and the weights of the contact's impulse over the part of the step it was alive.
//
// A host's velocity Verlet evaluates the forces of step n at x_n with the half-step velocities v_{n-1/2}: the
// overlap rate it gives is the exact rate of the last drift, so δ_{n-1} = δ_n - δ̇ Δt to second order. A
// force evaluated at x_n stands for the step's interval [t_n - Δt/2, t_n + Δt/2] (the midpoint rule of the
// kick); a force that jumps inside that interval (the snap-in at δ = 0, the release at δ_b, §3) is then
// applied for the whole interval or not at all, an error of order F Δt at every event whose sign follows
// where in the step the event fell. These weights apply the part of the interval the contact was alive.
#pragma once

#include <cmath>

#include "core/constants.hpp"
#include "core/material.hpp"

namespace adpack {
namespace core {

// (3.3): the quadrature point of the onset stretch, from the touch to t_n + Δt/2, as a fraction θ of the
// overlap δ_n + δ̇ Δt/2 it spans. JKR: the law is smooth at δ = 0 (x = 0.763 there, §2), so the midpoint,
// θ = 1/2. Hertz (D7): the damping force grows as δ^{1/4} from δ = 0 (η_N ∝ sqrt(a) ∝ δ^{1/4}, (4.2)),
// whose mean over [0, L] is its value at (4/5)^4 L; without damping the force is O((δ̇ Δt)^{3/2}) there
// and θ does not matter at second order.
constexpr double onset_point_jkr = 0.5;
constexpr double onset_point_hertz = 0.4096;  // (4/5)^4

// (3.4): the break overlap δ_b of D1 and the exponent p of the law's approach to it, F(δ) ≈ F_b + c (δ - δ_b)^p:
// neck: δ_b = -δ_C, the square-root end of the JKR branch (§2: x - x_min ∝ sqrt(δ + δ_C)), p = 1/2;
// pulloff: δ_b = -3^{-2/3} δ_C, where the law is smooth, p = 1; Hertz: δ_b = 0, where the damping vanishes
// as δ^{1/4} and everything else faster, p = 1/4 (F_b = 0).
struct BreakPoint {
  double overlap;   // δ_b
  double exponent;  // p
};

// δ_b as break_overlap (jkr.hpp) computes it, from the pair's δ_C³.
inline BreakPoint break_point(bool jkr, double delta_C_cubed, BreakRule rule) {
  if (!jkr) return {0.0, 0.25};
  const double delta_C = std::cbrt(delta_C_cubed);
  if (rule == BreakRule::neck) return {-delta_C, 0.5};
  return {-three_pow_minus_two_thirds * delta_C, 1.0};
}

// (3.5): the step's force at a break, F = w.at_break F(δ_b) + w.previous F(δ_prev), for a pair whose last step
// was `above` = D = δ_prev - δ_b > 0 above the break and which travelled u = |δ̇| Δt >= D since. With
// L = D + u/2 (the overlap span from t_prev - Δt/2, where the interval of the last step's kick began, to the
// break), λ = L/u and
// μ = λ (L/D)^p / (1 + p): w.at_break = λ - μ, w.previous = μ - 1. This is the integral of
// F_b + (F_prev - F_b) ((δ - δ_b)/D)^p over that stretch, less the F_prev Δt the last step applied for it.
struct BreakWeights {
  double at_break, previous;
};
inline BreakWeights break_weights(double above, double travel, double exponent) {
  const double span = above + 0.5 * travel;
  const double lambda = span / travel;
  // (L/D) is bounded for the weights to stay finite when the last step sat on the break point itself
  // (D/L < 1e-12: a measure-zero case whose weights need not be accurate, only finite)
  const double ratio = std::fmin(span / above, 1e12);
  const double power = exponent == 1.0 ? ratio : exponent == 0.5 ? std::sqrt(ratio) : std::sqrt(std::sqrt(ratio));
  const double mu = lambda * power / (1.0 + exponent);
  return {lambda - mu, mu - 1.0};
}

}  // namespace core
}  // namespace adpack
