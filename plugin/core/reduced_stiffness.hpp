// adpack core: reduced-stiffness adhesive DEM (docs/reduced_stiffness.md; the idea of Chen, Liu & Li,
// arXiv 1805.03025). The normal law runs a softer model material, E lowered by lambda and w raised to keep
// w^5/E^2, and the tangential, rolling and twisting laws are rescaled so that the two-sphere quantities
// that shape a packing keep their physical values:
//   - v* = sqrt(F_C delta_C / m*) (§9), and with it the whole head-on impact at any alpha (sticking velocity,
//     restitution against V), since in the units of §9 that problem depends only on alpha and V/v*;
//   - the stick/pull-off loss 0.935503 F_C delta_C (9.1), because F_C delta_C ∝ (w^5 R^4 / E^2)^(1/3);
//   - the limits at equal x = a/a0: sliding mu |F_ne + 2 F_C| (5.5), rolling 4 F_C x^(3/2) theta R (6.4, 6.5),
//     twisting c_t a F_crit (7.4);
//   - the rolling and twisting springs themselves (torque against angle): they are slow modes
//     (physics.md 12.5), so their physical stiffness costs no time step. The sliding spring is a fast mode
//     and stays the model's (k_T = 8 G a), which is what lets the time step grow.
// With E -> lambda E, keeping w^5/E^2 fixed needs w -> lambda^(2/5) w; then F_C -> lambda^(2/5) F_C,
// delta_C -> lambda^(-2/5) delta_C, a0 -> lambda^(-1/5) a0 and t* -> lambda^(-2/5) t*.
#pragma once

#include <cmath>

#include "core/contact.hpp"
#include "core/material.hpp"

namespace adpack {
namespace core {

// Which two-sphere quantities the reduced model keeps at their physical values (docs/reduced_stiffness.md).
// - quasistatic (the default): the head-on impact (v*, so every e(V) and V_cr), and the limits and the
//   rolling and twisting springs at equal x, in physical force units: a resting or sticking contact holds
//   exactly as the physical one. An oblique impact's friction and rolling impulses are not kept: the limits
//   act for the model's longer contact time, lambda^(-2/5) times the physical one.
// - impact: the whole contact's dynamics, similar to the physical one with every contact force lambda^(2/5)
//   of it and every contact time lambda^(-2/5) of it (velocities and spins kept): the head-on impact, the
//   oblique impact's tangential and spin outcome, the rolling and twisting springs' dynamics; the limits
//   are then lambda^(2/5) of the physical ones at equal x, so a resting contact holds as the physical one
//   only if the external forces scale alike (external_force factor below: a deck multiplies its gravity by
//   it). What it cannot keep is the geometry of the contact's displacements: overlaps, the elastic sliding
//   range and the elastic rolling angle (theta -> lambda^(-2/5) theta) grow by lambda^(-2/5) relative to
//   the sphere, as the motion during the longer contact does.
enum class StiffnessSimilarity { quasistatic, impact };

// The factors by which the reduced model's inputs differ from the physical material's.
struct StiffnessScaling {
  double modulus;             // E_m / E = lambda
  double adhesion;            // w_m / w = lambda^(2/5)             (keeps v* and F_C delta_C)
  double friction;            // mu_m / mu: lambda^(-2/5) (quasistatic: keeps mu F_C) or 1 (impact)
  double twist_coeff;         // c_t,m / c_t = lambda^(1/5)           (c_t a F_crit: kept, or lambda^(2/5) of it)
  double rolling_stiffness;   // k_R,m / (4 F_C,m x^(3/2)): lambda^(-2/5) (physical k_R) or lambda^(2/5)
  double twisting_stiffness;  // k_Q,m / (4 G_m a_m^3): lambda^(-2/5) (physical k_Q) or lambda^(2/5)
  double rolling_angle;       // theta_m / theta: 1, or lambda^(-2/5) (impact: limit torque lambda^(2/5))
  double twisting_damping;    // eta_Q,m / (eta_T,m a_m^2 / 2): 1, or lambda^(2/5) (impact)
  double external_force;      // what the model's forces are of the physical ones: 1, or lambda^(2/5) (impact)
};
// (Time scales and the usable time step follow as t*_m / t* = lambda^(-2/5); tests check it through t*.)

// lambda in (0, 1]; lambda = 1 gives factors of exactly 1 for both similarities.
inline StiffnessScaling stiffness_scaling(double lambda,
                                          StiffnessSimilarity similarity = StiffnessSimilarity::quasistatic) {
  const double force = std::pow(lambda, 0.4);  // F_C,m / F_C at equal x
  const double inverse = 1.0 / force;
  if (similarity == StiffnessSimilarity::impact)
    return {lambda, force, 1.0, std::pow(lambda, 0.2), force, force, inverse, force, force};
  return {lambda, force, inverse, std::pow(lambda, 0.2), inverse, inverse, 1.0, 1.0, 1.0};
}

// nullptr if lambda is acceptable, else the name of the keyword. Negated comparison rejects NaN.
inline const char* validate_stiffness_scale(double lambda) {
  return (lambda > 0.0 && lambda <= 1.0) ? nullptr : "stiffness_scale";
}

// stiffness_scale auto (docs/accuracy_cost.md): the reduced model keeps an impact's outcome and the limits at
// pull-off, but a fast impact's compressive forces are lambda^(2/5) weaker against friction and rolling limits
// that stay physical, so where spheres bounce the packing comes out looser (measured, N = 300: phi -0.024 at
// Ad = 0.96, U = 6.7 V_cr, even at lambda = 0.1), while where they stick at first contact lambda = 0.01 is
// inside the seed-to-seed spread (Ad = 48, U = 0.94 V_cr). So lambda = 0.01 where the impact speed is at most
// the critical sticking speed V_cr of the physical material (of the pair most prone to bounce), else 1.
constexpr double auto_reduced_stiffness = 0.01;

inline double auto_stiffness_scale(double impact_speed, double critical_sticking_speed) {
  return impact_speed <= critical_sticking_speed ? auto_reduced_stiffness : 1.0;
}

// The model material for a physical one (nu and e are kept: the impact depends on alpha(e) only, G/E on nu
// only; theta is kept (quasistatic: the rolling_stiffness factor keeps the rolling law) or widened (impact)).
inline Material reduced_stiffness_material(const Material& physical, double lambda,
                                           StiffnessSimilarity similarity = StiffnessSimilarity::quasistatic) {
  const StiffnessScaling s = stiffness_scaling(lambda, similarity);
  Material m = physical;
  m.E = physical.E * s.modulus;
  m.w = physical.w * s.adhesion;
  m.mu = physical.mu * s.friction;
  m.theta = physical.theta * s.rolling_angle;
  return m;
}

// The contact rules of the model: the user's c_t scaled, and the spring and damping factors.
inline ContactRules reduced_stiffness_rules(const ContactRules& physical, double lambda,
                                            StiffnessSimilarity similarity = StiffnessSimilarity::quasistatic) {
  const StiffnessScaling s = stiffness_scaling(lambda, similarity);
  ContactRules r = physical;
  r.twist_coeff = physical.twist_coeff * s.twist_coeff;
  r.rolling_stiffness_factor = physical.rolling_stiffness_factor * s.rolling_stiffness;
  r.twisting_stiffness_factor = physical.twisting_stiffness_factor * s.twisting_stiffness;
  r.twisting_damping_factor = physical.twisting_damping_factor * s.twisting_damping;
  return r;
}

}  // namespace core
}  // namespace adpack
