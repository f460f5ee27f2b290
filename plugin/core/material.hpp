// adpack core: material input of one atom type, pair mixing (physics.md (1.4), (1.5), D9) and the
// damping-ratio rules of D2 ((4.3) and (4.4)).
#pragma once

#include <cmath>

#include "core/constants.hpp"
#include "core/units.hpp"

namespace adpack {
namespace core {

// One type's user input (pair_coeff / wall keywords of the same names).
struct Material {
  double E;      // Young's modulus [Pa; the host's pressure unit]
  double nu;     // Poisson ratio [-]
  double w;      // work of adhesion w = 2 gamma [J/m^2; the host's energy per area] (1.7)
  double e;      // normal restitution coefficient of the non-adhesive collision, (0, 1]
  double mu;     // sliding friction coefficient mu_f (5.5)
  double theta;  // critical rolling angle theta_crit [rad] (6.5)
};

// A material as the law computes with it in a host's units: its modulus in force per area (units.hpp; the
// other five values need no conversion in any unit style).
inline Material in_force_units(Material m, const UnitConversion& units) {
  m.E = units.modulus(m.E);
  return m;
}

// D2: how the damping ratio alpha follows from e.
enum class DampingRule { exact, marshall };
// D1: where a necked contact breaks.
enum class BreakRule { neck, pulloff };

// The constants of one pair of types, after mixing (D9).
struct PairParameters {
  double E_eff;  // effective modulus E of (1.4): "E" in all JKR formulas
  double G_eff;  // effective shear modulus G of (1.5)
  double w;      // work of adhesion of the pair
  double e;      // restitution coefficient of the pair
  double alpha;  // damping ratio alpha(e) of (4.2), by the DampingRule
  double mu;     // sliding friction coefficient
  double theta;  // critical rolling angle
  // Derived by derive_constants() (mix() calls it): per-pair constants the contact loop would otherwise
  // compute per contact. Whoever changes E_eff or w afterwards calls it again.
  double root_2piwE;  // sqrt(2π w E): sqrt(8π w E a³) = 2 sqrt(2π w E) u³ in (2.4) with u = sqrt(a)
  double jkr_c;       // sqrt(2π w / E), the c of (2.8)
  double critical_overlap_cubed_per_radius;  // δ_C³ / R = (27π²/64) w² / E² of (2.5)
};

// (2.5) without its R: δ_C³ / R = (27π²/64) w² / E² (jkr.hpp's critical_overlap_cubed multiplies it by R).
inline double critical_overlap_cubed_per_radius(double E_eff, double w) {
  constexpr double prefactor = 27.0 * pi * pi / 64.0;
  return prefactor * w * w / (E_eff * E_eff);
}

inline PairParameters& derive_constants(PairParameters& p) {
  p.root_2piwE = std::sqrt(2.0 * pi * p.w * p.E_eff);
  p.jkr_c = p.root_2piwE / p.E_eff;
  p.critical_overlap_cubed_per_radius = critical_overlap_cubed_per_radius(p.E_eff, p.w);
  return p;
}

// (4.4), D2 default: the alpha for which a damped Hertz collision with m* returns exactly e.
// e == 1 gives exactly 0 (no damping).
inline double alpha_exact(double e) {
  if (e >= 1.0) return 0.0;
  const double log_e = std::log(e);
  return -std::sqrt(5.0) * log_e / std::sqrt(log_e * log_e + pi * pi);
}

// (4.3), D2 option `marshall`: Tsuji's polynomial fit as used with m* in the 2018 prototype.
// e == 1 gives exactly 0 (the polynomial itself leaves 3e-4 there).
inline double alpha_marshall(double e) {
  if (e >= 1.0) return 0.0;
  return 1.2728 + e * (-4.2783 + e * (11.087 + e * (-22.348 + e * (27.467 + e * (-18.022 + e * 4.8218)))));
}

inline double damping_ratio(double e, DampingRule rule) {
  return rule == DampingRule::exact ? alpha_exact(e) : alpha_marshall(e);
}

inline double shear_modulus(double E, double nu) { return E / (2.0 * (1.0 + nu)); }

// D9 mixing: E by (1.4), G by (1.5), every other constant by its geometric mean.
inline PairParameters mix(const Material& i, const Material& j, DampingRule rule) {
  PairParameters p;
  p.E_eff = 1.0 / ((1.0 - i.nu * i.nu) / i.E + (1.0 - j.nu * j.nu) / j.E);                              // (1.4)
  p.G_eff = 1.0 / ((2.0 - i.nu) / shear_modulus(i.E, i.nu) + (2.0 - j.nu) / shear_modulus(j.E, j.nu));  // (1.5)
  p.w = std::sqrt(i.w * j.w);
  p.e = std::sqrt(i.e * j.e);
  p.mu = std::sqrt(i.mu * j.mu);
  p.theta = std::sqrt(i.theta * j.theta);
  p.alpha = damping_ratio(p.e, rule);
  return derive_constants(p);
}

// A pair of one material (pair_coeff I J given explicitly, or a particle against a wall of its own material).
inline PairParameters same_material(const Material& m, DampingRule rule) { return mix(m, m, rule); }

}  // namespace core
}  // namespace adpack
