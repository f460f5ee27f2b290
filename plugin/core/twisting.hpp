// adpack core: twisting resistance, physics.md §7 with D3 and the clamp of 12.7.
#pragma once

#include <cmath>

#include "core/vec3.hpp"

namespace adpack {
namespace core {

// (7.1): Ω_T = (Ω_i - Ω_j)·n.
inline double twisting_rate(const Vec3& omega_i, const Vec3& omega_j, const Vec3& normal) {
  return dot(omega_i - omega_j, normal);
}

// (7.3): k_Q = k_T a²/2 = 4 G a³.
inline double twisting_stiffness(double G_eff, double contact_radius) {
  return 4.0 * G_eff * contact_radius * contact_radius * contact_radius;
}

// (7.4), D3: M_t,crit = c_t a F_crit (c_t = 3π/16 by default, 2/3 for LAMMPS / M2009 eq 44).
inline double critical_twisting_torque(double twist_coeff, double contact_radius, double F_crit) {
  return twist_coeff * contact_radius * F_crit;
}

// One step of the twisting spring (7.2)-(7.5): ξ_Q += Ω_T dt, trial M_t = -k_Q ξ_Q - η_Q Ω_T, and if
// |M_t| > M_t,crit clamp it to the limit with the sign of the spring part -k_Q ξ_Q (12.7, D5; the sign of
// Ω_T would zero a loaded spring at Ω_T = 0), resetting ξ_Q so that it reproduces the clamped torque
// (7.5). Falls back to the trial's sign when the spring part is zero. Returns M_t (torque on i = M_t n).
inline double twisting_torque(double& spring, double twist_rate, double k_Q, double eta_Q, double M_crit, double dt) {
  spring += twist_rate * dt;
  const double spring_part = -k_Q * spring;
  const double trial = spring_part - eta_Q * twist_rate;
  if (std::fabs(trial) <= M_crit) return trial;
  const double sign_reference = spring_part != 0.0 ? spring_part : trial;
  const double torque = sign_reference > 0.0 ? M_crit : -M_crit;
  spring = k_Q > 0.0 ? -(torque + eta_Q * twist_rate) / k_Q : 0.0;
  return torque;
}

}  // namespace core
}  // namespace adpack
