// adpack core: rolling resistance, physics.md §6 with D4, D5, D8 (vector form (6.7)); the optional damping (6.8).
#pragma once

#include <cmath>

#include "core/tangent_plane.hpp"
#include "core/vec3.hpp"

namespace adpack {
namespace core {

// (6.1), D8: v_L = -R (Ω_i - Ω_j) × n with R the effective radius (no Bagi-Kuhn term).
inline Vec3 rolling_velocity(double R, const Vec3& omega_i, const Vec3& omega_j, const Vec3& normal) {
  return -(cross(omega_i - omega_j, normal) * R);
}

// (6.4): k_R = 4 F_C x^{3/2} [N] (Dominik & Tielens); x^{3/2} is passed in (already known from F_ne).
inline double rolling_stiffness(double F_C, double x_pow_three_halves) { return 4.0 * F_C * x_pow_three_halves; }

// (6.5), D4: ξ_crit = θ_crit R.
inline double critical_rolling_displacement(double theta, double R) { return theta * R; }

struct RollingTorque {
  Vec3 torque_i;         // M_R,i; the torque on j is -M_R,i
  double magnitude;      // |M_R|
  double spring_torque;  // k_R |ξ_R|, the spring's part alone (= magnitude without damping); k_R ξ_crit
                         // when the spring sits at its limit (6.5), i.e. the contact rolls plastically
};

// One step of the rolling spring: rotate ξ_R into the current tangent plane (D5), add v_L dt (6.2),
// truncate to |ξ_R| <= ξ_crit along itself (6.5 in the form of 6.7), and return the torque on i,
// M_R,i = k_R n × ξ_R (6.7). No rolling damping (6.6, D4). The static torque of a loaded spring
// survives v_L = 0 (12.1). `spring` is updated in place.
inline RollingTorque rolling_torque(Vec3& spring, const Vec3& rolling_vel, const Vec3& normal, double k_R,
                                    double xi_crit, double dt) {
  spring = project_onto_tangent_plane(spring, normal) + rolling_vel * dt;
  // the limit is tested on squares (vec3.hpp), as sliding's stick: a spring inside it needs no square root
  // unless its torque k_R |ξ_R| is asked for (single(); the force loop drops it)
  const double length2 = norm2(spring);
  double length;
  if (length_at_most(spring, length2, xi_crit)) {
    length = length_from_squared(spring, length2);
  } else {
    spring = spring * (xi_crit / length_from_squared(spring, length2));
    length = xi_crit;
  }
  const double spring_torque = k_R * length;
  return {cross(normal, spring) * k_R, spring_torque, spring_torque};
}

// (6.8): η_R = 2 ζ_R sqrt(k_R I* / R) [N s]. The rolling spring alone, acting on the relative rotation
// of two spheres whose centres are held, is an oscillator ξ'' = -(R/I*)(k_R ξ + η_R ξ') (from (6.1),
// (6.7) and I* dΩ_rel/dt = M_R,i), of angular frequency sqrt(R k_R / I*); ζ_R is its damping ratio,
// 1 = critical. 0 in the Hertz branch, where k_R = 0.
inline double rolling_damping_coefficient(double zeta, double k_R, double effective_inertia, double R) {
  return 2.0 * zeta * std::sqrt(k_R * effective_inertia / R);
}

// One step of the damped rolling spring (6.8): the spring exactly as rolling_torque (rotated, v_L dt
// added, truncated to ξ_crit by (6.5)), then the torque n × (k_R ξ_R + η_R v_L) capped at the limit
// k_R ξ_crit of (6.5). The spring is not reset by the cap (unlike sliding's (5.6)): a viscous part
// larger than the limit would otherwise push the stored spring past ξ_crit against its own direction
// and reverse the static torque once the rolling stops. So the spring obeys (6.5) whatever the damping,
// a contact rolling at its limit dissipates k_R ξ_crit |v_L| as without damping, and η_R = 0 gives
// rolling_torque's torque and spring.
inline RollingTorque damped_rolling_torque(Vec3& spring, const Vec3& rolling_vel, const Vec3& normal, double k_R,
                                           double eta_R, double xi_crit, double dt) {
  const RollingTorque elastic = rolling_torque(spring, rolling_vel, normal, k_R, xi_crit, dt);
  const Vec3 torque = elastic.torque_i + cross(normal, rolling_vel) * eta_R;
  const double length = norm_scaled(torque);
  const double limit = k_R * xi_crit;
  if (length <= limit) return {torque, length, elastic.spring_torque};
  return {torque * (limit / length), limit, elastic.spring_torque};  // length > limit >= 0: direction defined
}

}  // namespace core
}  // namespace adpack
