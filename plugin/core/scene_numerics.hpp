// adpack core: the numbers a deck needs from the law for one scene, computed once by a host command
// (jkr/marshall/scales in LAMMPS and in LIGGGHTS, docs/jkr_marshall_scales.md) instead of by the deck's own
// arithmetic: stiffness_scale auto and the model material it implies (reduced_stiffness.hpp), the JKR scales
// (2.3) and the characteristic velocity and time (§9) of the scene's stiffest pair, its three time scales
// (9.5, 9.6, 12.5), dt_factor auto and the time step (timestep_advice.hpp), and what a deck scales by the
// reduced model's similarity (the body-force factor, the period a settling hold counts). The command's keywords
// are read here too, so that both hosts accept the same words and print the same messages.
//
//   material:  E <pressure> nu <-> w <energy/area> e <-> mu <-> theta <rad>   (the physical material, all six)
//   model:     the pair style's keywords (settings.hpp; stiffness_similarity among them),
//              stiffness_scale <lambda>|auto, impact_speed <V>
//   scene:     smallest_radius <r> density <rho>  the Rayleigh time (12.5)
//              [pair_radius <R> pair_mass <m*>]   R (1.3) and m* (1.6) of the stiffest pair: the time step
//                                                 (default: two spheres of smallest_radius)
//              [stick_radius <R> stick_mass <m*>] of the pair most prone to bounce: stiffness_scale auto
//              [largest_radius <r>]               or that pair as two spheres of radius r (default: the
//                                                 stiffest pair)
//              [dt_factor <f>|auto]               default 0.02, the advice of 12.5
// "-1" is accepted for auto (the decks' index variables spell auto so, because LAMMPS's `if` compares
// numbers only, and `adpack run --stiffness_scale auto` passes it so).
//
// Units are the host's (UnitConversion): masses and moduli converted where mass, force and time meet, the
// exported values in the host's units again (moduli in its pressure unit, masses not exported).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "core/guards.hpp"
#include "core/jkr.hpp"
#include "core/material.hpp"
#include "core/reduced_stiffness.hpp"
#include "core/settings.hpp"
#include "core/timescales.hpp"
#include "core/timestep_advice.hpp"
#include "core/units.hpp"

namespace adpack {
namespace core {

// What the command was given (the physical material, the model keywords, the scene's pairs).
struct SceneInput {
  PairStyleSettings style;  // effects and rules; stiffness_scale when given; impact_speed
  MaterialInput material;   // physical
  bool impact_speed_given = false;
  bool stiffness_auto = false;
  bool dt_factor_auto = false;
  double dt_factor = contact_time_fraction;
  double pair_radius = 0.0, pair_mass = 0.0;    // R and m* of the stiffest pair
  double stick_radius = 0.0, stick_mass = 0.0;  // of the pair most prone to bounce (0: the stiffest pair's)
  double smallest_radius = 0.0, density = 0.0;  // the Rayleigh time
  double largest_radius = 0.0;                  // the pair most prone to bounce as two such spheres (0: none)
};

// R (1.3) and m* (1.6) of a pair.
struct PairGeometry {
  double radius, mass;
};

// Two equal spheres of radius r and density rho: R = r/2, m* = m/2 with m = (4/3) pi r^3 rho.
inline PairGeometry equal_sphere_pair(double r, double rho) {
  return {0.5 * r, 0.5 * (4.0 / 3.0 * pi * std::pow(r, 3.0) * rho)};
}

// The stiffest pair (the time step): the given R and m*, else two of the smallest spheres.
inline PairGeometry stiffest_pair(const SceneInput& input) {
  if (input.pair_radius > 0.0) return {input.pair_radius, input.pair_mass};
  return equal_sphere_pair(input.smallest_radius, input.density);
}

// The pair most prone to bounce (stiffness_scale auto, the largest spheres' reach): the given R and m*, else
// two of the largest spheres, else the stiffest pair.
inline PairGeometry stick_pair(const SceneInput& input) {
  if (input.stick_radius > 0.0) return {input.stick_radius, input.stick_mass};
  if (input.largest_radius > 0.0) return equal_sphere_pair(input.largest_radius, input.density);
  return stiffest_pair(input);
}

namespace detail {
inline bool is_auto(const char* value) { return same(value, "auto") || same(value, "-1"); }

inline KeywordResult positive_number(const char* keyword, const char* value, const char* meaning, double& target) {
  const std::string name = keyword;
  if (value == nullptr) return bad_keyword("keyword " + name + " needs a value");
  double number = 0.0;
  if (!parse_number(value, number)) return bad_keyword("keyword " + name + " expects a number, not '" + value + "'");
  if (!(number > 0.0) || !std::isfinite(number))
    return bad_keyword(name + " = " + value + " must be > 0 (" + meaning + ")");
  target = number;
  return used_keyword();
}
}  // namespace detail

// Reads `keyword value` into `input`: the scene's own keywords, then the pair style's (model keywords and
// impact_speed), then the material's. KeywordResult protocol of settings.hpp.
inline KeywordResult parse_scene_keyword(const char* keyword, const char* value, SceneInput& input) {
  using detail::positive_number;
  using detail::same;
  struct Length {
    const char* keyword;
    const char* meaning;
    double SceneInput::*member;
  };
  static const Length scene_values[] = {
      {"pair_radius", "the effective radius R of the stiffest pair, 1/R = 1/r_i + 1/r_j", &SceneInput::pair_radius},
      {"pair_mass", "the reduced mass m* of the stiffest pair", &SceneInput::pair_mass},
      {"stick_radius", "the effective radius of the pair most prone to bounce", &SceneInput::stick_radius},
      {"stick_mass", "the reduced mass of the pair most prone to bounce", &SceneInput::stick_mass},
      {"smallest_radius", "the smallest particle radius, of the Rayleigh time", &SceneInput::smallest_radius},
      {"largest_radius", "the largest particle radius, of the pair most prone to bounce", &SceneInput::largest_radius},
      {"density", "the particle density", &SceneInput::density},
  };
  for (const Length& v : scene_values)
    if (same(keyword, v.keyword)) return positive_number(keyword, value, v.meaning, input.*v.member);
  if (same(keyword, "dt_factor")) {
    if (value != nullptr && detail::is_auto(value)) {
      input.dt_factor_auto = true;
      return detail::used_keyword();
    }
    input.dt_factor_auto = false;
    return positive_number(keyword, value, "the time step over min(t_c, T0, 10 T_R); or auto", input.dt_factor);
  }
  if (same(keyword, "stiffness_scale") && value != nullptr && detail::is_auto(value)) {
    input.stiffness_auto = true;
    return detail::used_keyword();
  }
  if (same(keyword, "stiffness_scale")) input.stiffness_auto = false;
  const KeywordResult style = parse_pair_style_keyword(keyword, value, input.style);
  if (style.used) {
    if (same(keyword, "impact_speed")) input.impact_speed_given = true;
    return style;
  }
  return parse_material_keyword(keyword, value, input.material);
}

// "" if the input is complete and consistent, else what is missing or wrong.
inline std::string check_scene(const SceneInput& input) {
  const std::string material = check_material(input.material);
  if (!material.empty()) return material;
  const struct {
    double value;
    const char* keyword;
  } required[] = {{input.smallest_radius, "smallest_radius"}, {input.density, "density"}};
  for (const auto& r : required)
    if (!(r.value > 0.0))
      return std::string("missing keyword ") + r.keyword +
             " (needs pair_radius, pair_mass, smallest_radius, density and impact_speed)";
  if ((input.pair_radius > 0.0) != (input.pair_mass > 0.0))
    return "pair_radius and pair_mass go together (the stiffest pair; both, or neither for two spheres of "
           "smallest_radius)";
  if (!input.impact_speed_given)
    return "missing keyword impact_speed (the relative normal speed of the scene's impacts, of the Hertz time)";
  if ((input.stick_radius > 0.0) != (input.stick_mass > 0.0))
    return "stick_radius and stick_mass go together (the pair most prone to bounce; both, or neither for the "
           "stiffest pair)";
  if (input.largest_radius > 0.0 && input.largest_radius < input.smallest_radius)
    return detail::format("largest_radius = %g is below smallest_radius = %g", input.largest_radius,
                          input.smallest_radius);
  const bool adhesive = input.style.model.effects.adhesion && input.material.values.w > 0.0;
  if (input.stiffness_auto && adhesive && input.style.model.rules.break_rule == BreakRule::pulloff)
    return "stiffness_scale auto decides by the critical sticking speed of physics.md 9.3, which is known for "
           "break neck only; give stiffness_scale a number with break pulloff";
  return {};
}

// A time scale that does not exist (T0 without adhesion) as the exported variables give it: a number a deck
// can compare and print (HUGE_VAL prints as "inf", which a LAMMPS variable cannot read back).
constexpr double absent_time = 1e300;

// What the command computes (times and lengths in the host's units; E_eff and E_model in its pressure unit).
struct SceneNumerics {
  PairGeometry pair{}, stick{};          // the stiffest pair and the one most prone to bounce (host units)
  double stiffness_scale = 1.0;          // lambda
  bool stiffness_auto = false;           // lambda chosen by auto_stiffness_scale
  double critical_sticking_speed = 0.0;  // V_cr of the physical material, stick pair (0 without adhesion)
  double dt_factor = contact_time_fraction;
  bool dt_factor_auto = false;
  Material model_material{};       // E, w, mu, theta of the reduced model (host units); nu, e kept
  double twist_limit_model = 0.0;  // c_t of the model (7.4)
  // what the model's contact forces are of the physical ones (reduced_stiffness.hpp, external_force): 1, or
  // lambda^(2/5) with stiffness_similarity impact, where a deck scales gravity alike to keep its balance
  // against adhesion and friction
  double external_force_factor = 1.0;
  double E_eff = 0.0;                                                     // (1.4) of the model material
  bool jkr = false;                                                       // adhesion on and w > 0: the JKR scales exist
  double F_C = 0.0, a0 = 0.0, delta_C = 0.0, t_star = 0.0, v_star = 0.0;  // (2.3), §9; stiffest pair
  double delta_C_stick = 0.0;            // delta_C of the pair most prone to bounce (the largest spheres' reach)
  double hertz_time = 0.0;               // t_c (9.5) at the impact speed
  double oscillation_period = HUGE_VAL;  // T0 (9.6)
  double rayleigh_time = 0.0;            // T_R (12.5) of the smallest particle
  double hertz_time_physical = 0.0, oscillation_period_physical = HUGE_VAL;  // of the physical material
  // The period of the rocking a settling hold averages out: T0 (without adhesion 2 t_c, the comparable Hertz
  // scale) of the material whose rolling springs the model runs: the physical one (quasistatic: lambda
  // stretches T0 by lambda^(-2/5) but keeps the rolling spring), the model's (impact: every contact time
  // stretches alike).
  double rocking_period = 0.0;
  double hertz_overlap = 0.0;         // largest overlap of an undamped Hertz impact at the impact speed (guards.hpp)
  double dt = 0.0, dt_advised = 0.0;  // dt_factor and 0.02 times min(t_c, T0, 10 T_R)
  double jump_ratio = 0.0;            // V dt / delta_C: the force jumps at formation and break (12.4)
};

// The scene's numbers; `input` must have passed check_scene.
inline SceneNumerics evaluate_scene(const SceneInput& input, const UnitConversion& units) {
  SceneNumerics out;
  const Material physical = input.material.material();
  ModelSettings settings = input.style.model;
  const double V = input.style.impact_speed;
  const bool adhesion = settings.effects.adhesion;
  const PairGeometry pair = stiffest_pair(input), stick = stick_pair(input);
  out.pair = pair, out.stick = stick;
  const double pair_mass = units.mass(pair.mass);

  // stiffness_scale auto, from the physical material of the pair most prone to bounce
  const PairParameters physical_pair = same_material(in_force_units(physical, units), settings.damping_rule);
  if (adhesion && physical.w > 0.0) {
    const double R_stick = stick.radius;
    const double m_stick = units.mass(stick.mass);
    // the table's e: that of the damping rule in force (undamped: the e = 1 of (9.4))
    const double e = settings.effects.damping ? physical.e : 1.0;
    out.critical_sticking_speed = critical_sticking_speed_ratio(e, settings.damping_rule) *
                                  characteristic_velocity(physical_pair.E_eff, physical_pair.w, R_stick, m_stick);
  }
  out.stiffness_auto = input.stiffness_auto;
  if (input.stiffness_auto)
    settings.stiffness_scale = out.critical_sticking_speed > 0.0 ? auto_stiffness_scale(V, out.critical_sticking_speed)
                                                                 : 1.0;  // no adhesion: nothing to reduce
  out.stiffness_scale = settings.stiffness_scale;

  // the model material the law runs
  out.model_material = settings.model_material(physical);
  out.twist_limit_model = settings.contact_rules().twist_coeff;
  out.external_force_factor = stiffness_scaling(out.stiffness_scale, settings.similarity).external_force;
  const PairParameters model = same_material(in_force_units(out.model_material, units), settings.damping_rule);
  out.E_eff = model.E_eff / units.modulus_factor;
  const double R = pair.radius;
  out.jkr = adhesion && model.w > 0.0;
  if (out.jkr) {
    const JkrScales s = jkr_scales(model.E_eff, model.w, R);
    out.F_C = s.F_C, out.a0 = s.a0, out.delta_C = s.delta_C;
    out.t_star = characteristic_time(model.E_eff, model.w, R, pair_mass);
    out.v_star = characteristic_velocity(model.E_eff, model.w, R, pair_mass);
    out.oscillation_period = jkr_oscillation_period(model.E_eff, model.w, R, pair_mass);
    out.oscillation_period_physical = jkr_oscillation_period(physical_pair.E_eff, physical_pair.w, R, pair_mass);
    out.delta_C_stick = jkr_scales(model.E_eff, model.w, stick.radius).delta_C;
  }
  out.hertz_time = hertz_contact_time(model.E_eff, R, pair_mass, V);
  out.hertz_time_physical = hertz_contact_time(physical_pair.E_eff, R, pair_mass, V);
  const bool physical_springs = settings.similarity == StiffnessSimilarity::quasistatic;
  out.rocking_period = out.jkr ? (physical_springs ? out.oscillation_period_physical : out.oscillation_period)
                               : 2.0 * (physical_springs ? out.hertz_time_physical : out.hertz_time);
  out.hertz_overlap = hertz_max_overlap(model.E_eff, R, pair_mass, V);
  const Material model_forces = in_force_units(out.model_material, units);
  out.rayleigh_time = rayleigh_time(input.smallest_radius, units.mass(input.density),
                                    shear_modulus(model_forces.E, model_forces.nu), model_forces.nu);

  out.dt_factor_auto = input.dt_factor_auto;
  out.dt_factor = input.dt_factor_auto ? auto_dt_factor(out.stiffness_scale) : input.dt_factor;
  out.dt = timestep_for_factor(out.dt_factor, out.hertz_time, out.oscillation_period, out.rayleigh_time);
  out.dt_advised =
      timestep_for_factor(contact_time_fraction, out.hertz_time, out.oscillation_period, out.rayleigh_time);
  out.jump_ratio = out.jkr ? V * out.dt / out.delta_C : 0.0;
  return out;
}

// The variables the command exports, in this order: numeric ones (equal-style variables of these names)
// and the two rules (string variables: "auto" or "given"). The decks and their params.json use these names.
struct SceneVariable {
  const char* name;
  double value;
  const char* meaning;
};

inline std::vector<SceneVariable> scene_variables(const SceneNumerics& n) {
  const auto time = [](double t) { return std::isfinite(t) ? t : absent_time; };
  return {
      {"R_eff", n.pair.radius, "effective radius (1.3) of the stiffest pair"},
      {"m_eff", n.pair.mass, "reduced mass (1.6) of the stiffest pair"},
      {"R_stick", n.stick.radius, "effective radius of the pair most prone to bounce"},
      {"m_stick", n.stick.mass, "reduced mass of the pair most prone to bounce"},
      {"stiffness_scale", n.stiffness_scale, "lambda of the reduced-stiffness model"},
      {"V_cr", n.critical_sticking_speed, "critical sticking speed of the physical material (9.3)"},
      {"E_m", n.model_material.E, "Young's modulus of the model material"},
      {"w_m", n.model_material.w, "work of adhesion of the model material"},
      {"mu_m", n.model_material.mu, "friction coefficient of the model material"},
      {"theta_m", n.model_material.theta, "critical rolling angle of the model material"},
      {"twist_limit_m", n.twist_limit_model, "c_t of the model"},
      {"E_eff", n.E_eff, "effective modulus (1.4) of the model material"},
      {"F_C", n.F_C, "critical force (2.3)"},
      {"a0", n.a0, "equilibrium contact radius (2.3)"},
      {"delta_C", n.delta_C, "critical overlap (2.3)"},
      {"delta_C_stick", n.delta_C_stick, "critical overlap of the pair most prone to bounce"},
      {"t_star", n.t_star, "characteristic time (9)"},
      {"v_star", n.v_star, "characteristic velocity (9)"},
      {"t_hertz", n.hertz_time, "Hertz contact time (9.5) at the impact speed"},
      {"T_jkr", time(n.oscillation_period), "JKR oscillation period T0 (9.6)"},
      {"T_rayleigh", n.rayleigh_time, "Rayleigh time (12.5)"},
      {"t_hertz_physical", n.hertz_time_physical, "t_c of the physical material"},
      {"T_jkr_physical", time(n.oscillation_period_physical), "T0 of the physical material"},
      {"T_rocking", n.rocking_period, "the period a settling hold counts"},
      {"force_scale", n.external_force_factor, "the model's contact forces over the physical ones (body forces alike)"},
      {"delta_hertz", n.hertz_overlap, "largest overlap of an undamped Hertz impact at the impact speed"},
      {"dt_factor", n.dt_factor, "time step over min(t_c, T0, 10 T_R)"},
      {"dt", n.dt, "the time step"},
      {"dt_advised", n.dt_advised, "the advice min(t_c/50, T0/50, T_R/5) (12.5)"},
      {"jump_ratio", n.jump_ratio, "V dt / delta_C (12.4)"},
  };
}

// "" if every exported number is usable, else why not: inputs that are each finite and positive can still
// overflow or underflow a product (E = 1e300 makes t_c 0). A host stops with this before it sets anything.
inline std::string check_scene_numbers(const SceneNumerics& n) {
  for (const SceneVariable& v : scene_variables(n))
    if (!std::isfinite(v.value))
      return detail::format("%s (%s) is not finite (%g) for these inputs", v.name, v.meaning, v.value);
  if (!(n.dt > 0.0))
    return detail::format(
        "the time step %g is not positive for these inputs (t_c = %g, T0 = %g, T_R = %g): a product of them "
        "overflows or underflows",
        n.dt, n.hertz_time, n.oscillation_period, n.rayleigh_time);
  return {};
}

struct SceneRule {
  const char* name;
  const char* value;
};

inline std::vector<SceneRule> scene_rules(const SceneNumerics& n) {
  return {{"stiffness_rule", n.stiffness_auto ? "auto" : "given"}, {"dt_rule", n.dt_factor_auto ? "auto" : "given"}};
}

// The report a host prints: the choice of lambda and dt_factor and the numbers behind the time step.
inline std::string describe(const SceneNumerics& n, const SceneInput& input, const char* style, const UnitNames& u) {
  using detail::format;
  std::string text;
  if (n.stiffness_auto && n.critical_sticking_speed > 0.0)
    text += format(
        "%s: stiffness_scale auto = %g: impact speed %.4g %s, critical sticking speed of the physical material "
        "%.4g %s (physics.md 9.3; 0.01 where the impact speed is not above it)\n",
        style, n.stiffness_scale, input.style.impact_speed, u.speed, n.critical_sticking_speed, u.speed);
  else if (n.stiffness_auto)
    text += format("%s: stiffness_scale auto = 1: no adhesion, nothing to reduce\n", style);
  else
    text += format("%s: stiffness_scale %g (given)\n", style, n.stiffness_scale);
  if (n.jkr)
    text +=
        format("%s: F_C = %.6g %s, delta_C = %.6g %s, v* = %.6g %s, t* = %.6g %s (R = %g %s)\n", style, n.F_C, u.force,
               n.delta_C, u.length, n.v_star, u.speed, n.t_star, u.time, stiffest_pair(input).radius, u.length);
  text += format("%s: t_c(V = %g %s) = %.6g %s, T0 = %s, T_R = %.6g %s\n", style, input.style.impact_speed, u.speed,
                 n.hertz_time, u.time,
                 std::isfinite(n.oscillation_period) ? format("%.6g %s", n.oscillation_period, u.time).c_str()
                                                     : "none (no adhesion)",
                 n.rayleigh_time, u.time);
  text += format(
      "%s: timestep %.6g %s = dt_factor %g (%s) * min(t_c, T0, 10 T_R); the advice of physics.md 12.5 "
      "is %.6g %s\n",
      style, n.dt, u.time, n.dt_factor, n.dt_factor_auto ? "auto" : "given", n.dt_advised, u.time);
  return text;
}

}  // namespace core
}  // namespace adpack
