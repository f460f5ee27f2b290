// adpack core: characteristic velocity, time and the time scales a host checks its time step against
// (physics.md §9, (9.5), (9.6), 12.5).
#pragma once

#include <cmath>

#include "core/constants.hpp"
#include "core/jkr.hpp"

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

// 12.5: Rayleigh time T_R = π r sqrt(ρ/G) / (0.1631 ν + 0.8766) of a particle of radius r, density rho,
// shear modulus G_particle = E/(2(1+ν)).
inline double rayleigh_time(double r, double rho, double G_particle, double nu) {
  return pi * r * std::sqrt(rho / G_particle) / (0.1631 * nu + 0.8766);
}

}  // namespace core
}  // namespace adpack
