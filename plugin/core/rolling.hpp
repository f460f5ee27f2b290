// adpack core: rolling resistance, physics.md §6 with D4, D5, D8 (vector form (6.7)).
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
  Vec3 torque_i;     // M_R,i; the torque on j is -M_R,i
  double magnitude;  // |M_R|
};

// One step of the rolling spring: rotate ξ_R into the current tangent plane (D5), add v_L dt (6.2),
// truncate to |ξ_R| <= ξ_crit along itself (6.5 in the form of 6.7), and return the torque on i,
// M_R,i = k_R n × ξ_R (6.7). No rolling damping (6.6, D4). The static torque of a loaded spring
// survives v_L = 0 (12.1). `spring` is updated in place.
inline RollingTorque rolling_torque(Vec3& spring, const Vec3& rolling_vel, const Vec3& normal, double k_R,
                                    double xi_crit, double dt) {
  spring = project_onto_tangent_plane(spring, normal) + rolling_vel * dt;
  double length = norm_scaled(spring);
  if (length > xi_crit) {
    spring = spring * (xi_crit / length);
    length = xi_crit;
  }
  return {cross(normal, spring) * k_R, k_R * length};
}

}  // namespace core
}  // namespace adpack
