// adpack core: sliding (tangential) resistance, physics.md §5 with D5 and D6.
#pragma once

#include <cmath>

#include "core/tangent_plane.hpp"
#include "core/vec3.hpp"

namespace adpack {
namespace core {

// (5.1): slip velocity of i relative to j at the contact point, with the D6 lever arms
// l_i = r_i - δ/2, l_j = r_j - δ/2 (the same arms as the torques, so force power = work of torques).
inline Vec3 sliding_velocity(const Vec3& relative_velocity, const Vec3& normal, double lever_i, double lever_j,
                             const Vec3& omega_i, const Vec3& omega_j) {
  const Vec3 tangential = relative_velocity - normal * dot(relative_velocity, normal);
  return tangential + cross(omega_i * lever_i + omega_j * lever_j, normal);
}

// (5.4): Mindlin stiffness k_T = 8 G a.
inline double tangential_stiffness(double G_eff, double contact_radius) { return 8.0 * G_eff * contact_radius; }

// (5.5): F_crit = μ |F_ne + 2 F_C| (JKR; Thornton 1991) — elastic part only.
inline double critical_sliding_force(double mu, double elastic_normal_force, double F_C) {
  return mu * std::fabs(elastic_normal_force + 2.0 * F_C);
}
// D7: F_crit = μ F_ne in the Hertz branch.
inline double critical_sliding_force_hertz(double mu, double elastic_normal_force) { return mu * elastic_normal_force; }

struct SlidingForce {
  Vec3 force;        // F_S on i (on j: -F_S)
  double magnitude;  // |F_S|
};

// One step of the sliding spring (5.2)-(5.6): rotate ξ_S into the current tangent plane (D5), add
// v_S dt, form the trial force (5.3) and cap it at F_crit with the spring reset of (5.6) so that the
// stored spring reproduces the capped force. `spring` is updated in place.
inline SlidingForce sliding_force(Vec3& spring, const Vec3& slip_velocity, const Vec3& normal, double k_T, double eta_T,
                                  double F_crit, double dt) {
  spring = project_onto_tangent_plane(spring, normal) + slip_velocity * dt;  // (5.2), 12.2
  const Vec3 trial = -(spring * k_T) - slip_velocity * eta_T;                // (5.3)
  // stick is decided on squares (vec3.hpp): a sticking contact needs no square root unless its |F_S| is
  // asked for (single(); the force loop drops it)
  const double trial_length2 = norm2(trial);
  if (length_at_most(trial, trial_length2, F_crit)) return {trial, length_from_squared(trial, trial_length2)};
  const double trial_length = length_from_squared(trial, trial_length2);
  // (5.6): F_S = F_crit t̂ with t̂ along the trial force (vector form, 12.1: no division by |v_S|);
  // trial_length > F_crit >= 0 here, so t̂ is defined.
  const Vec3 force = trial * (F_crit / trial_length);
  spring = k_T > 0.0 ? (force + slip_velocity * eta_T) * (-1.0 / k_T) : Vec3{0.0, 0.0, 0.0};
  return {force, F_crit};
}

}  // namespace core
}  // namespace adpack
