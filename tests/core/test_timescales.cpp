// Characteristic velocity and times (physics.md §9, (9.5), (9.6), 12.5), the oscillation period checked
// against the core's own dynamics.
#include <gtest/gtest.h>

#include <cmath>

#include "core/contact.hpp"
#include "core/timescales.hpp"
#include "test_support.hpp"

using namespace adpack::core;
using namespace adpack::core::testing;

TEST(Timescales, CharacteristicScalesOfTheWorkedExample) {
  const PairParameters p = same_material(worked_example_material(), DampingRule::exact);
  const double R = 0.5 * worked_example_radius;
  const double m = 0.5 * sphere_mass(worked_example_radius, worked_example_density);
  const JkrScales s = jkr_scales(p.E_eff, p.w, R);
  const double v_star = characteristic_velocity(p.E_eff, p.w, R, m);
  const double t_star = characteristic_time(p.E_eff, p.w, R, m);
  EXPECT_NEAR(v_star, 0.15751, 1e-5);
  EXPECT_NEAR(v_star * t_star / s.delta_C, 1.0, 1e-14);
  // §9 identity F_C δ_C = 7.58116 (w⁵R⁴/E²)^{1/3}.
  EXPECT_NEAR(s.F_C * s.delta_C / std::cbrt(std::pow(p.w, 5) * std::pow(R, 4) / (p.E_eff * p.E_eff)), 7.58116, 1e-5);
  EXPECT_NEAR(jkr_oscillation_period(p.E_eff, p.w, R, m) / t_star, 6.31300, 1e-5);
  EXPECT_EQ(characteristic_velocity(p.E_eff, 0.0, R, m), 0.0);
  EXPECT_EQ(jkr_oscillation_period(p.E_eff, 0.0, R, m), 0.0);
}

TEST(Timescales, RayleighTimeOfTheWorkedExample) {
  // 12.5: T_R = 8.7e-9 s for r = 1 µm, ρ = 2500, E = 1 GPa, ν = 0.3.
  const double G = 1e9 / (2.0 * 1.3);
  EXPECT_NEAR(rayleigh_time(1e-6, 2500.0, G, 0.3), 8.7e-9, 0.05e-9);
}

TEST(Timescales, HertzContactTimeScaling) {
  const double t1 = hertz_contact_time(1e9, 1e-6, 1e-14, 1.0);
  EXPECT_NEAR(t1 / std::pow(1e-28 / (1e-6 * 1e18), 0.2), 2.86827, 1e-5);  // (9.5)
  EXPECT_NEAR(hertz_contact_time(1e9, 1e-6, 1e-14, 32.0) / t1, 0.5, 1e-14);
}

TEST(Timescales, JkrOscillationPeriodMatchesTheIntegratedMotion) {
  // Undamped small oscillation about x = 1 integrated with the core: the period is T0 (9.6).
  using NormalJkr = Effects<true, false, false, false, false>;
  const PairParameters p = same_material(worked_example_material(1.0), DampingRule::exact);
  const double R = 0.5 * worked_example_radius;
  const double m = 0.5 * sphere_mass(worked_example_radius, worked_example_density);
  const JkrScales s = jkr_scales(p.E_eff, p.w, R);
  const double T0 = jkr_oscillation_period(p.E_eff, p.w, R, m);
  const double dt = T0 / 20000.0;
  const double d_eq = equilibrium_overlap_ratio * s.delta_C;
  ContactInput in = resting_pair({0, 0, 1}, d_eq + 1e-4 * s.delta_C, 2 * R, 2 * m, dt);
  in.effective_radius = R;
  in.effective_mass = m;
  HistoryBuffer<NormalJkr> h{};
  bool touching = true;  // the host's flag: a touching pair
  double delta = in.overlap, rate = 0.0;
  double accel = -host_step<NormalJkr>(in, p, ContactRules{}, h.data(), touching).normal_force / m;
  double t = 0.0, first_crossing = -1.0, last_crossing = -1.0;
  int crossings = 0;
  double previous = delta - d_eq;
  while (crossings < 11) {
    rate += 0.5 * dt * accel;
    delta += dt * rate;
    t += dt;
    in.overlap = delta;
    accel = -host_step<NormalJkr>(in, p, ContactRules{}, h.data(), touching).normal_force / m;
    rate += 0.5 * dt * accel;
    const double now = delta - d_eq;
    if ((previous > 0.0) != (now > 0.0)) {
      const double t_cross = t - dt * now / (now - previous);
      if (first_crossing < 0.0) first_crossing = t_cross;
      last_crossing = t_cross;
      ++crossings;
    }
    previous = now;
  }
  const double period = (last_crossing - first_crossing) / 5.0;
  EXPECT_NEAR(period / T0, 1.0, 2e-4);
}
