// Head-on collisions integrated with the core alone (physics.md §9.3, (9.4), (9.7)): restitution of the
// damped Hertz branch and critical sticking velocities of the adhesive law, by bisection on the impact
// speed. Everything is in the units v*, t* of §9, in which the result depends only on α and V/v*.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <iostream>

#include "core/contact.hpp"
#include "test_support.hpp"

using namespace adpack::core;
using namespace adpack::core::testing;

namespace {

struct ImpactResult {
  bool stuck;         // turned back towards compression while still in contact
  double exit_speed;  // separation speed after the contact broke (if not stuck)
  double contact_duration;
};

// Relative motion of a head-on pair: m* d(δ̇)/dt = -F_N (1.9). Velocity Verlet as LAMMPS does it: the
// force at the new position sees the half-step velocity. Starts at first touch δ = 0 with δ̇ = V.
template <class Fx>
ImpactResult integrate_impact(const PairParameters& p, const ContactRules& rules, double R, double m_eff, double V,
                              double dt, double max_time) {
  const Vec3 n{0.0, 0.0, 1.0};
  ContactInput in = resting_pair(n, 0.0, 2.0 * R, 2.0 * m_eff, dt);
  in.effective_radius = R;
  in.effective_mass = m_eff;
  HistoryBuffer<Fx> history{};
  bool touching = false;  // the host's flag
  double delta = 0.0, rate = V;
  in.relative_velocity = n * rate;
  ContactOutput out = host_step<Fx>(in, p, rules, history.data(), touching);
  double accel = -out.normal_force / m_eff;
  bool was_in_contact = out.touching, receding = false;
  double t = 0.0, t_touch = out.touching ? 0.0 : -1.0;
  while (t < max_time) {
    const double half_rate = rate + 0.5 * dt * accel;
    delta += dt * half_rate;
    t += dt;
    in.overlap = delta;
    in.relative_velocity = n * half_rate;
    out = host_step<Fx>(in, p, rules, history.data(), touching);
    accel = -out.normal_force / m_eff;
    rate = half_rate + 0.5 * dt * accel;
    if (out.touching) {
      if (!was_in_contact) t_touch = t;
      was_in_contact = true;
      if (rate < 0.0) receding = true;
      if (receding && rate > 0.0) return {true, 0.0, t - t_touch};
    } else if (was_in_contact) {
      return {false, -rate, t - t_touch};
    }
  }
  ADD_FAILURE() << "impact not finished after " << max_time << " s (V = " << V << ")";
  return {true, 0.0, max_time};
}

// Critical sticking velocity in units of v*: bisection between a speed that sticks and one that bounces.
template <class Fx>
double critical_velocity_ratio(const PairParameters& p, const ContactRules& rules, double lo, double hi) {
  const double R = 0.5 * worked_example_radius;
  const double m_eff = 0.5 * sphere_mass(worked_example_radius, worked_example_density);
  const double v_star = characteristic_velocity(p.E_eff, p.w, R, m_eff);
  const double t_star = characteristic_time(p.E_eff, p.w, R, m_eff);
  const double dt = 2e-4 * t_star;
  const double max_time = 2000.0 * t_star;
  EXPECT_TRUE((integrate_impact<Fx>(p, rules, R, m_eff, lo * v_star, dt, max_time).stuck)) << lo;
  EXPECT_FALSE((integrate_impact<Fx>(p, rules, R, m_eff, hi * v_star, dt, max_time).stuck)) << hi;
  while (hi - lo > 1e-5 * hi) {
    const double mid = 0.5 * (lo + hi);
    if (integrate_impact<Fx>(p, rules, R, m_eff, mid * v_star, dt, max_time).stuck)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

using NormalJkr = Effects<true, true, false, false, false>;
using NormalHertz = Effects<false, true, false, false, false>;

}  // namespace

TEST(Restitution, DampedHertzReturnsTheRequestedE) {
  const double R = 0.5 * worked_example_radius;
  const double m_eff = 0.5 * sphere_mass(worked_example_radius, worked_example_density);
  for (double e : {0.3, 0.5, 0.9}) {
    for (double V : {0.01, 1.0}) {  // (9.7): independent of V
      const PairParameters p = same_material(worked_example_material(e), DampingRule::exact);
      const double t_c = hertz_contact_time(p.E_eff, R, m_eff, V);
      const ImpactResult r = integrate_impact<NormalHertz>(p, ContactRules{}, R, m_eff, V, 2e-5 * t_c, 10 * t_c);
      ASSERT_FALSE(r.stuck);
      const double e_measured = r.exit_speed / V;
      std::cout << std::setprecision(8) << "[ measured ] e = " << e << ", V = " << V << " m/s: restitution "
                << e_measured << "\n";
      EXPECT_NEAR(e_measured / e, 1.0, 2e-3) << "e = " << e << ", V = " << V;
    }
  }
}

TEST(Restitution, MarshallPolynomialUnderDampsAsTabulated) {
  // physics.md §4 table, last column: poly (4.3) used with m* gives e = 0.616 for a requested 0.5.
  const double R = 0.5 * worked_example_radius;
  const double m_eff = 0.5 * sphere_mass(worked_example_radius, worked_example_density);
  const PairParameters p = same_material(worked_example_material(0.5), DampingRule::marshall);
  const double V = 0.1, t_c = hertz_contact_time(p.E_eff, R, m_eff, V);
  const ImpactResult r = integrate_impact<NormalHertz>(p, ContactRules{}, R, m_eff, V, 2e-5 * t_c, 10 * t_c);
  EXPECT_NEAR(r.exit_speed / V, 0.616, 1.5e-3);
}

TEST(Restitution, UndampedHertzContactTimeMatches95) {
  const double R = 0.5 * worked_example_radius;
  const double m_eff = 0.5 * sphere_mass(worked_example_radius, worked_example_density);
  const PairParameters p = same_material(worked_example_material(1.0), DampingRule::exact);
  const double V = 0.5, t_c = hertz_contact_time(p.E_eff, R, m_eff, V);
  const ImpactResult r = integrate_impact<NormalHertz>(p, ContactRules{}, R, m_eff, V, 1e-5 * t_c, 10 * t_c);
  EXPECT_NEAR(r.exit_speed / V, 1.0, 1e-6);
  EXPECT_NEAR(r.contact_duration / t_c, 1.0, 1e-4);
}

TEST(StickingVelocity, UndampedNeckRule) {
  const PairParameters p = same_material(worked_example_material(1.0), DampingRule::exact);
  const double v = critical_velocity_ratio<NormalJkr>(p, ContactRules{}, 1.2, 1.5);
  std::cout << std::setprecision(8) << "[ measured ] V_s/v* (e = 1, neck) = " << v << "\n";
  EXPECT_NEAR(v / 1.367847, 1.0, 5e-3);
  EXPECT_NEAR(v / 1.367847, 1.0, 1e-4);  // exact energy oracle (9.4): the integrator does better than 0.5 %
}

TEST(StickingVelocity, UndampedPulloffRule) {
  const PairParameters p = same_material(worked_example_material(1.0), DampingRule::exact);
  ContactRules rules;
  rules.break_rule = BreakRule::pulloff;
  const double v = critical_velocity_ratio<NormalJkr>(p, rules, 0.8, 1.1);
  std::cout << std::setprecision(8) << "[ measured ] V_s/v* (e = 1, pulloff) = " << v << "\n";
  EXPECT_NEAR(v / 0.961264, 1.0, 5e-3);
}

TEST(StickingVelocity, DampedExactAlphaE09) {
  const PairParameters p = same_material(worked_example_material(0.9), DampingRule::exact);
  const double v = critical_velocity_ratio<NormalJkr>(p, ContactRules{}, 1.6, 2.2);
  std::cout << std::setprecision(8) << "[ measured ] V_cr/v* (e = 0.9, alpha_exact) = " << v << "\n";
  EXPECT_NEAR(v / 1.9040, 1.0, 5e-3);
}

TEST(StickingVelocity, DampedExactAlphaE05) {
  const PairParameters p = same_material(worked_example_material(0.5), DampingRule::exact);
  const double v = critical_velocity_ratio<NormalJkr>(p, ContactRules{}, 5.0, 7.0);
  std::cout << std::setprecision(8) << "[ measured ] V_cr/v* (e = 0.5, alpha_exact) = " << v << "\n";
  EXPECT_NEAR(v / 6.0572, 1.0, 5e-3);
}

TEST(StickingVelocity, DampedMarshallPolynomialE09) {
  // Same table, column "α = poly(e)": 1.7438.
  const PairParameters p = same_material(worked_example_material(0.9), DampingRule::marshall);
  const double v = critical_velocity_ratio<NormalJkr>(p, ContactRules{}, 1.5, 2.0);
  std::cout << std::setprecision(8) << "[ measured ] V_cr/v* (e = 0.9, alpha_marshall) = " << v << "\n";
  EXPECT_NEAR(v / 1.7438, 1.0, 5e-3);
}

TEST(StickingVelocity, WorkedExampleInSIUnits) {
  // §9.3: v* = 0.15751 m/s, V_s(undamped) = 0.21545 m/s.
  const PairParameters p = same_material(worked_example_material(1.0), DampingRule::exact);
  const double R = 0.5 * worked_example_radius;
  const double m_eff = 0.5 * sphere_mass(worked_example_radius, worked_example_density);
  EXPECT_NEAR(m_eff, 5.2360e-15, 1e-19);
  const double v_star = characteristic_velocity(p.E_eff, p.w, R, m_eff);
  EXPECT_NEAR(v_star, 0.15751, 1e-5);
  const double t_star = characteristic_time(p.E_eff, p.w, R, m_eff);
  // Just below and above 0.21545 m/s (±0.3 %).
  EXPECT_TRUE(
      (integrate_impact<NormalJkr>(p, ContactRules{}, R, m_eff, 0.21545 * 0.997, 2e-4 * t_star, 2000 * t_star).stuck));
  EXPECT_FALSE(
      (integrate_impact<NormalJkr>(p, ContactRules{}, R, m_eff, 0.21545 * 1.003, 2e-4 * t_star, 2000 * t_star).stuck));
}
