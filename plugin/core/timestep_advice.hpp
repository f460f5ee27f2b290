// adpack core: the time-step rule (physics.md 12.5): dt <= min(t_c/50, T0/50, T_R/5), with t_c the Hertz
// contact time (9.5) at the scene's impact speed, T0 the JKR oscillation period (9.6) and T_R the Rayleigh
// time; a scene's time step dt_factor min(t_c, T0, 10 T_R), which is the advice at dt_factor 0.02, and
// dt_factor auto; the advice of a run from the smallest particles of each type a host has, its report and
// its warning.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "core/material.hpp"
#include "core/settings.hpp"
#include "core/timescales.hpp"
#include "core/type_pairs.hpp"
#include "core/units.hpp"

namespace adpack {
namespace core {

constexpr double contact_time_fraction = 1.0 / 50.0;  // of the Hertz contact time and of T0
constexpr double rayleigh_time_fraction = 1.0 / 5.0;  // of the Rayleigh time
// a timestep within 0.1 % of the advice is not warned about: a deck may round the step it is given
constexpr double advice_rounding_allowance = 1e-3;

// The time step at dt_factor f: f min(t_c, T0, 10 T_R). One knob scales all three: at f = 1/50 it is the
// advice min(t_c/50, T0/50, T_R/5), the factor 10 turning the Rayleigh bound into the same fraction. T0 =
// HUGE_VAL where there is no adhesion (it drops out). The tangential mode is ~1.7x faster than the normal one
// (12.5), so t_c/50 still resolves it with ~30 steps per period.
inline double timestep_for_factor(double dt_factor, double hertz_time, double oscillation_period, double rayleigh) {
  constexpr double rayleigh_in_contact_units = rayleigh_time_fraction / contact_time_fraction;  // 10
  return dt_factor * std::fmin(std::fmin(hertz_time, oscillation_period), rayleigh_in_contact_units * rayleigh);
}

// dt_factor auto (docs/accuracy_cost.md): one approximation per scene, each measured alone against the
// physical model at the scale of a packing. Where impacts stick the reduced model (stiffness_scale < 1)
// already lengthens the step and keeps the rule's 0.02; where they bounce (stiffness_scale 1) the reduced
// model is not safe and 0.05 is: phi and Z inside the physical model's seed-to-seed spread at N = 300
// (Ad = 48 and 0.96) and N = 1000 (Table I rows b and c), 2.5x fewer steps. Both at once were not adopted
// (their biases add).
constexpr double bouncing_dt_factor = 0.05;
inline double auto_dt_factor(double stiffness_scale) {
  return stiffness_scale < 1.0 ? contact_time_fraction : bouncing_dt_factor;
}

// Smallest radius and mass present of each type 1..n (index 0 unused), in the host's units; +infinity
// (HUGE_VAL) for a type with no particle.
struct TypeSizes {
  std::vector<double> min_radius, min_mass;
  bool present(int type) const { return std::isfinite(min_radius[type]); }
};

struct TimestepAdvice {
  bool available = false;  // false while no particle exists (nothing to advise on)
  double hertz_time = HUGE_VAL, oscillation_period = HUGE_VAL, rayleigh_time = HUGE_VAL;
  int hertz_types[2] = {0, 0}, oscillation_types[2] = {0, 0}, rayleigh_type = 0;
  double advised = HUGE_VAL;  // min(t_c/50, T0/50, T_R/5)
  bool exceeded_by(double dt) const { return available && dt > advised * (1.0 + advice_rounding_allowance); }
};

inline TimestepAdvice advise_timestep(const TypePairTable& pairs, const ModelSettings& settings, double impact_speed,
                                      const TypeSizes& sizes) {
  TimestepAdvice a;
  const int n = pairs.ntypes();
  for (int i = 1; i <= n; ++i) {
    if (!sizes.present(i)) continue;
    const Material m = pairs.law_material(pairs.given(i, i), settings);
    const double r = sizes.min_radius[i];
    const double density = pairs.units().mass(sizes.min_mass[i]) / (4.0 / 3.0 * pi * r * r * r);
    const double t_r = rayleigh_time(r, density, shear_modulus(m.E, m.nu), m.nu);
    if (t_r < a.rayleigh_time) a.rayleigh_time = t_r, a.rayleigh_type = i;
    for (int j = i; j <= n; ++j) {
      if (!sizes.present(j)) continue;
      const PairParameters& p = pairs.parameters(i, j);
      const double ri = sizes.min_radius[i], rj = sizes.min_radius[j];
      const double mi = pairs.units().mass(sizes.min_mass[i]), mj = pairs.units().mass(sizes.min_mass[j]);
      const double R = ri * rj / (ri + rj);      // (1.3)
      const double m_eff = mi * mj / (mi + mj);  // (1.6)
      const double t_c = hertz_contact_time(p.E_eff, R, m_eff, impact_speed);
      if (t_c < a.hertz_time) a.hertz_time = t_c, a.hertz_types[0] = i, a.hertz_types[1] = j;
      if (settings.effects.adhesion && p.w > 0.0) {
        const double t0 = jkr_oscillation_period(p.E_eff, p.w, R, m_eff);
        if (t0 < a.oscillation_period)
          a.oscillation_period = t0, a.oscillation_types[0] = i, a.oscillation_types[1] = j;
      }
    }
  }
  a.available = std::isfinite(a.hertz_time);
  if (a.available)
    a.advised = timestep_for_factor(contact_time_fraction, a.hertz_time, a.oscillation_period, a.rayleigh_time);
  return a;
}

namespace detail {
// printf into a std::string (messages only; never on a hot path)
template <class... Args>
std::string format(const char* pattern, Args... args) {
  const int size = std::snprintf(nullptr, 0, pattern, args...);
  std::string text(size > 0 ? size : 0, '\0');
  if (size > 0) std::snprintf(&text[0], size + 1, pattern, args...);
  return text;
}
}  // namespace detail

// The report a host prints at init: the three times, the advice and the run's timestep against it.
inline std::string describe(const TimestepAdvice& a, double impact_speed, double dt, const char* style,
                            const UnitNames& u) {
  using detail::format;
  if (!a.available) return std::string(style) + ": no particles yet, characteristic times not reported\n";
  std::string text = std::string(style) + ": characteristic times of the smallest particles present:\n";
  text += format("  Hertz contact time at impact speed %g %s (types %d %d): %.6g %s\n", impact_speed, u.speed,
                 a.hertz_types[0], a.hertz_types[1], a.hertz_time, u.time);
  if (std::isfinite(a.oscillation_period))
    text += format("  JKR oscillation period 6.313 t* (types %d %d):        %.6g %s\n", a.oscillation_types[0],
                   a.oscillation_types[1], a.oscillation_period, u.time);
  text += format("  Rayleigh time (type %d):                             %.6g %s\n", a.rayleigh_type, a.rayleigh_time,
                 u.time);
  text += format("  advised timestep min(t_c/50, T0/50, T_R/5) (physics.md 12.5): %.6g %s\n", a.advised, u.time);
  text += format("  timestep %.6g %s = %.4g of the advised\n", dt, u.time, dt / a.advised);
  return text;
}

// The warning of a timestep beyond the advice ("" if it is within).
inline std::string timestep_warning(const TimestepAdvice& a, double dt, const char* style, const UnitNames& u) {
  if (!a.exceeded_by(dt)) return {};
  return detail::format(
      "%s: timestep %.6g %s exceeds the advised min(t_c/50, T0/50, T_R/5) (physics.md 12.5); "
      "use timestep <= %.6g",
      style, dt, u.time, a.advised);
}

}  // namespace core
}  // namespace adpack
