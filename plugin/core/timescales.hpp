// adpack core: characteristic velocity, time and the time scales a host checks its time step against
// (physics.md §9, (9.5), (9.6), 12.5).
#pragma once

#include <cmath>

#include "core/constants.hpp"
#include "core/jkr.hpp"
#include "core/material.hpp"

namespace adpack {
namespace core {

// §9: v* = sqrt(F_C δ_C / m*). 0 for w = 0 (no adhesion scale).
inline double characteristic_velocity(double E_eff, double w, double R, double m_eff) {
  if (!(w > 0.0)) return 0.0;
  const JkrScales s = jkr_scales(E_eff, w, R);
  return std::sqrt(s.F_C * s.delta_C / m_eff);
}

// §9: t* = sqrt(m* δ_C / F_C). 0 for w = 0.
inline double characteristic_time(double E_eff, double w, double R, double m_eff) {
  if (!(w > 0.0)) return 0.0;
  const JkrScales s = jkr_scales(E_eff, w, R);
  return std::sqrt(m_eff * s.delta_C / s.F_C);
}

// (9.5): duration of an undamped Hertz impact at relative speed V,
// t_c = 2 (15/16)^{2/5} I (m*²/(R E² V))^{1/5}, I = ∫_0^1 (1 - u^{5/2})^{-1/2} du = √π Γ(7/5)/Γ(9/10),
// i.e. 2.86827 (m*²/(R E² V))^{1/5}.
inline double hertz_contact_time(double E_eff, double R, double m_eff, double V) {
  constexpr double prefactor = 2.868265699195333;
  return prefactor * std::pow(m_eff * m_eff / (R * E_eff * E_eff * V), 0.2);
}

// (9.6): small-oscillation period about the JKR equilibrium x = 1, k_eq = (1.8/6^{1/3}) F_C/δ_C,
// T0 = 2π sqrt(6^{1/3}/1.8) t* = 6.31300 t*. 0 for w = 0.
inline double jkr_oscillation_period(double E_eff, double w, double R, double m_eff) {
  return 2.0 * pi * std::sqrt(cbrt_6 / 1.8) * characteristic_time(E_eff, w, R, m_eff);
}

// §9.3: the critical sticking speed of a head-on impact in units of v*, V_cr/v*, as a function of the
// restitution coefficient e of the damping rule: the table of physics.md 9.3 (break at -delta_C, damping
// active while necked, m = m*; ODE and bisection), interpolated linearly in e between its points, e below
// the table's 0.3 taken as 0.3 (V_cr grows fast there: a lower bound). e = 1 (no damping) is exact:
// 1.367847 v* (9.4). The impact problem depends on alpha and V/v* only (§9), so this is universal.
struct StickingTablePoint {
  double e, exact, marshall;  // V_cr/v* with alpha_exact(e) (4.4) and with Tsuji's polynomial (4.3)
};
inline constexpr StickingTablePoint sticking_table[] = {
    {0.30, 13.0107, 7.4149}, {0.50, 6.0572, 4.2626}, {0.70, 3.3628, 2.7099}, {0.80, 2.5457, 2.1863},
    {0.90, 1.9040, 1.7438},  {0.95, 1.6264, 1.5463}, {0.99, 1.4184, 1.4031}, {1.00, 1.3678, 1.3678}};

inline double critical_sticking_speed_ratio(double e, DampingRule rule) {
  constexpr int n = sizeof(sticking_table) / sizeof(sticking_table[0]);
  const auto value = [rule](const StickingTablePoint& p) { return rule == DampingRule::exact ? p.exact : p.marshall; };
  if (!(e > sticking_table[0].e)) return value(sticking_table[0]);
  for (int k = 0; k + 1 < n; ++k) {
    const StickingTablePoint &lo = sticking_table[k], &hi = sticking_table[k + 1];
    if (e < hi.e) return value(lo) + (e - lo.e) / (hi.e - lo.e) * (value(hi) - value(lo));
  }
  return value(sticking_table[n - 1]);
}

// 12.5: Rayleigh time T_R = π r sqrt(ρ/G) / (0.1631 ν + 0.8766) of a particle of radius r, density rho,
// shear modulus G_particle = E/(2(1+ν)).
inline double rayleigh_time(double r, double rho, double G_particle, double nu) {
  return pi * r * std::sqrt(rho / G_particle) / (0.1631 * nu + 0.8766);
}

}  // namespace core
}  // namespace adpack
