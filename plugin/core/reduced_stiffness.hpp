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

// The factors by which the reduced model's inputs differ from the physical material's.
struct StiffnessScaling {
  double modulus;             // E_m / E = lambda
  double adhesion;            // w_m / w = lambda^(2/5)             (keeps v* and F_C delta_C)
  double friction;            // mu_m / mu = lambda^(-2/5)           (keeps mu F_C)
  double twist_coeff;         // c_t,m / c_t = lambda^(1/5)           (keeps c_t a F_crit, a ∝ lambda^(-1/5))
  double rolling_stiffness;   // k_R,m / (4 F_C,m x^(3/2)) = lambda^(-2/5) (keeps k_R, so theta is kept)
  double twisting_stiffness;  // k_Q,m / (4 G_m a_m^3) = lambda^(-2/5)  (keeps k_Q = 4 G a^3)
};
// (Time scales and the usable time step follow as t*_m / t* = lambda^(-2/5); tests check it through t*.)

// lambda in (0, 1]; lambda = 1 gives factors of exactly 1.
inline StiffnessScaling stiffness_scaling(double lambda) {
  const double adhesion = std::pow(lambda, 0.4);
  const double inverse = 1.0 / adhesion;
  return {lambda, adhesion, inverse, std::pow(lambda, 0.2), inverse, inverse};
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

// The model material for a physical one (ν, e and θ are kept: the impact depends on α(e) only, G/E on ν
// only, and θ with the rolling_stiffness factor of the rules keeps the rolling law).
inline Material reduced_stiffness_material(const Material& physical, double lambda) {
  const StiffnessScaling s = stiffness_scaling(lambda);
  Material m = physical;
  m.E = physical.E * s.modulus;
  m.w = physical.w * s.adhesion;
  m.mu = physical.mu * s.friction;
  return m;
}

// The contact rules of the model: the user's c_t scaled, and the spring factors.
inline ContactRules reduced_stiffness_rules(const ContactRules& physical, double lambda) {
  const StiffnessScaling s = stiffness_scaling(lambda);
  ContactRules r = physical;
  r.twist_coeff = physical.twist_coeff * s.twist_coeff;
  r.rolling_stiffness_factor = physical.rolling_stiffness_factor * s.rolling_stiffness;
  r.twisting_stiffness_factor = physical.twisting_stiffness_factor * s.twisting_stiffness;
  return r;
}

}  // namespace core
}  // namespace adpack
