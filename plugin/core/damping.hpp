// adpack core: normal viscous damping (physics.md §4, D2). The tangential and twisting damping
// coefficients derive from the normal one: η_T = η_N (5.4), η_Q = η_T a²/2 (7.3).
#pragma once

#include <cmath>

namespace adpack {
namespace core {

// (4.2), D2: k_N = (4/3) E a, the Hertz secant stiffness, with a from the JKR inversion (also δ < 0).
inline double normal_stiffness(double E_eff, double contact_radius) { return (4.0 / 3.0) * E_eff * contact_radius; }

// (4.2): η_N = α sqrt(m* k_N) with α from the DampingRule (alpha_exact by default).
inline double normal_damping_coefficient(double alpha, double effective_mass, double normal_stiffness) {
  return alpha * std::sqrt(effective_mass * normal_stiffness);
}

// (4.1): F_nd = η_N δ̇, positive (repulsive) while approaching (δ̇ = v_R·n > 0, (1.8)).
inline double normal_damping_force(double eta_N, double overlap_rate) { return eta_N * overlap_rate; }

// (4.5), events exact: the damping at the rate of the force's own time t_n. The host gives δ̇ of the half step
// before (velocity Verlet), so δ̇_n = δ̇* - (Δt/2) F_N/m*, with δ̇* the host's rate plus the other forces'
// share of the second half kick (contact.hpp, from the history's rate); F_N = F_ne + η_N δ̇_n solved for F_N
// is (F_ne + η_N δ̇*)/(1 + κ), κ = η_N Δt/(2 m*), here with 1/(1 + κ) = 1 - κ + κ² to O(κ³) (κ = 0.02 at
// dt_factor 0.05, e = 0.7): no division.
inline double centred_damping_force(double F_ne, double eta_N, double rate, double kappa) {
  return (F_ne + eta_N * rate) * (1.0 - kappa * (1.0 - kappa));
}

// (5.4): η_T = η_N ("based on discussion in Marshall").
inline double tangential_damping_coefficient(double eta_N) { return eta_N; }

// (7.3): η_Q = η_T a²/2.
inline double twisting_damping_coefficient(double eta_T, double contact_radius) {
  return 0.5 * eta_T * contact_radius * contact_radius;
}

}  // namespace core
}  // namespace adpack
