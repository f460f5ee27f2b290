// The mobilisation of a contact (physics.md (8.1)): how close its springs are to their limits, 1 at a
// limit. Each value is checked against the spring's own closed form after one step from rest.
#include <gtest/gtest.h>

#include <cmath>

#include "core/contact.hpp"
#include "test_support.hpp"

using namespace adpack::core;
using namespace adpack::core::testing;

namespace {

struct Scene {
  PairParameters p;
  JkrScales s;
  ContactInput in;
};

// Two undamped worked-example spheres at the JKR equilibrium (F_ne = 0, a = a0): there F_crit = 2 μ F_C
// (9.9), k_R = 4 F_C (6.4) and k_T = 8 G a0 (5.4).
Scene equilibrium_scene() {
  Scene sc;
  sc.p = same_material(worked_example_material(1.0), DampingRule::exact);
  sc.s = jkr_scales(sc.p.E_eff, sc.p.w, 0.5 * worked_example_radius);
  sc.in = resting_pair(n_ref, equilibrium_overlap_ratio * sc.s.delta_C, worked_example_radius,
                       sphere_mass(worked_example_radius, worked_example_density), 1e-9);
  return sc;
}

using Full = Effects<true, true, true, true, true>;
using FullDamped = Effects<true, true, true, true, true, true>;
using NoSprings = Effects<true, true, false, false, false>;

// Opposite spins Ω_i = -Ω_j ⊥ n: no slip at the contact point (5.1, equal arms), v_L = -2 R Ω_i × n
// (6.1); the spins are chosen so that one step stretches the rolling spring to `fraction` ξ_crit.
void set_pure_rolling(Scene& sc, double fraction) {
  const double spin = fraction * sc.p.theta / (2.0 * sc.in.dt);  // |ξ| = 2 R spin dt = fraction θ R
  sc.in.omega_i = b_ref * spin;
  sc.in.omega_j = b_ref * -spin;
}

template <class Fx>
double one_step_mobilisation(const Scene& sc, const ContactRules& rules = ContactRules{}) {
  HistoryBuffer<Fx> h{};
  bool touching = false;
  return mobilisation(host_step<Fx>(sc.in, sc.p, rules, h.data(), touching));
}

}  // namespace

TEST(Mobilisation, ElasticSlipIsTheSpringOverTheSlidingLimit) {
  Scene sc = equilibrium_scene();
  const double k_T = 8.0 * sc.p.G_eff * sc.s.a0;
  const double F_crit = 2.0 * sc.p.mu * sc.s.F_C;
  const double v = 0.3 * F_crit / (k_T * sc.in.dt);  // one step stretches the spring to 30 % of the limit
  sc.in.relative_velocity = t_ref * v;
  EXPECT_NEAR(one_step_mobilisation<Full>(sc), 0.3, 1e-10);
}

TEST(Mobilisation, OneAtEachLimit) {
  Scene sc = equilibrium_scene();
  sc.in.relative_velocity = t_ref * 10.0;  // slides in one step (k_T v dt ≈ 12 F_crit)
  EXPECT_DOUBLE_EQ(one_step_mobilisation<Full>(sc), 1.0);

  Scene roll = equilibrium_scene();
  set_pure_rolling(roll, 3.0);  // rolls past ξ_crit in one step
  EXPECT_DOUBLE_EQ(one_step_mobilisation<Full>(roll), 1.0);

  Scene twist = equilibrium_scene();
  twist.in.omega_i = n_ref * 1e8;  // k_Q Ω dt far above M_t,crit
  EXPECT_DOUBLE_EQ(one_step_mobilisation<Full>(twist), 1.0);
}

TEST(Mobilisation, RollingCountsTheSpringNotTheDampedTorque) {
  // The spring is at 40 % of its limit after one step whatever the damping, while the damped torque
  // k_R ξ + η_R v_L is larger.
  Scene sc = equilibrium_scene();
  set_pure_rolling(sc, 0.4);
  sc.in.effective_inertia = 0.5 * 0.4 * sphere_mass(worked_example_radius, worked_example_density) *
                            worked_example_radius * worked_example_radius;
  ContactRules damped;
  damped.rolling_damping_ratio = 1.0;
  EXPECT_NEAR(one_step_mobilisation<Full>(sc), 0.4, 1e-10);
  EXPECT_NEAR(one_step_mobilisation<FullDamped>(sc, damped), 0.4, 1e-10);
  HistoryBuffer<FullDamped> h{};
  bool touching = false;
  const ContactOutput out = host_step<FullDamped>(sc.in, sc.p, damped, h.data(), touching);
  EXPECT_GT(out.rolling_torque, 1.2 * out.rolling_spring_torque);  // the test has a damped part to ignore
}

TEST(Mobilisation, ZeroWithoutContactOrSprings) {
  Scene sc = equilibrium_scene();
  sc.in.relative_velocity = t_ref * 10.0;
  EXPECT_EQ(one_step_mobilisation<NoSprings>(sc), 0.0);  // nothing to mobilise
  Scene apart = equilibrium_scene();
  apart.in.overlap = -0.1 * apart.s.delta_C;  // a new pair not yet touching
  EXPECT_EQ(one_step_mobilisation<Full>(apart), 0.0);
}

TEST(ContactQuantities, TheHostsColumnsInTheirOrder) {
  // What LAMMPS's single() gives compute pair/local as p1..p8 and LIGGGHTS's models keep as diagnostics.
  const char* names[] = {"fn", "ft", "m_roll", "m_twist", "a", "delta", "state", "mobilisation"};
  ASSERT_EQ(contact_quantity_count, 8);
  for (int k = 0; k < contact_quantity_count; ++k) EXPECT_STREQ(contact_quantity_names[k], names[k]) << k;
  ContactOutput out{};
  out.touching = true;
  out.normal_force = -2.5, out.tangential_force = 1.5, out.rolling_torque = 0.25, out.twisting_torque = 0.125;
  out.contact_radius = 3e-8, out.overlap = -1e-9, out.state = 2;
  out.sliding_limit = 3.0;  // mobilisation 0.5
  const auto q = contact_quantities(out);
  const double expected[] = {-2.5, 1.5, 0.25, 0.125, 3e-8, -1e-9, 2.0, 0.5};
  for (int k = 0; k < contact_quantity_count; ++k) EXPECT_EQ(q[k], expected[k]) << names[k];
  out.touching = false;  // a contact that broke: all zero
  for (double v : contact_quantities(out)) EXPECT_EQ(v, 0.0);
}
