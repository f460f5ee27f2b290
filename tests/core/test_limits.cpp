// Sliding, rolling and twisting limits (physics.md (5.5)-(5.6), (6.4)-(6.7), (7.3)-(7.5), (9.9), D3, D4,
// D7, 12.7) and the spring resets that keep a stopped contact on its limit.
#include <gtest/gtest.h>

#include <cmath>

#include "core/contact.hpp"
#include "test_support.hpp"

using namespace adpack::core;
using namespace adpack::core::testing;

namespace {

double rel_diff(const Vec3& a, const Vec3& b) { return norm(a - b) / norm(b); }

struct Scene {
  PairParameters p;
  JkrScales s;
  ContactInput in;
  double R;
};

// Two worked-example spheres at the JKR equilibrium overlap (F_ne = 0, x = 1, a = a0).
Scene equilibrium_scene(double e, double ov = equilibrium_overlap_ratio) {
  Scene sc;
  sc.p = same_material(worked_example_material(e), DampingRule::exact);
  sc.R = 0.5 * worked_example_radius;
  sc.s = jkr_scales(sc.p.E_eff, sc.p.w, sc.R);
  sc.in = resting_pair(n_ref, ov * sc.s.delta_C, worked_example_radius,
                       sphere_mass(worked_example_radius, worked_example_density), 1e-9);
  return sc;
}

using SlidingOnly = Effects<true, true, true, false, false>;
using RollingOnly = Effects<true, true, false, true, false>;
using TwistingOnly = Effects<true, true, false, false, true>;

}  // namespace

TEST(SlidingLimit, TwiceMuFcAtEquilibriumAndKeptWhenStopped) {
  Scene sc = equilibrium_scene(1.0);
  const double F_limit = 2.0 * sc.p.mu * sc.s.F_C;  // (9.9)
  double h[SlidingOnly::history_size] = {};
  bool touching = false;                   // the host's flag: a new pair
  sc.in.relative_velocity = t_ref * 10.0;  // k_T |v| dt ≈ 12 F_limit: slides in one step
  const ContactOutput slide = host_step<SlidingOnly>(sc.in, sc.p, ContactRules{}, h, touching);
  EXPECT_NEAR(slide.elastic_normal_force / sc.s.F_C, 0.0, 1e-13);
  EXPECT_NEAR(slide.tangential_force / F_limit, 1.0, 1e-12);
  EXPECT_LT(rel_diff(slide.force_i, t_ref * (-F_limit)), 1e-12);  // opposes the slip
  // Torques with the D6 arms r - δ/2 on both spheres.
  const double arm = worked_example_radius - 0.5 * sc.in.overlap;
  EXPECT_LT(rel_diff(slide.torque_i, cross(n_ref, t_ref * (-F_limit)) * arm), 1e-12);
  EXPECT_LT(rel_diff(slide.torque_j, slide.torque_i), 1e-15);
  // (5.6) reset: the stopped contact keeps exactly the limit force.
  sc.in.relative_velocity = {0.0, 0.0, 0.0};
  const ContactOutput stopped = host_step<SlidingOnly>(sc.in, sc.p, ContactRules{}, h, touching);
  EXPECT_LT(rel_diff(stopped.force_i, slide.force_i), 1e-12);
  // Reversing the slip unloads elastically from the limit at once: ΔF = k_T v dt.
  const double k_T = 8.0 * sc.p.G_eff * sc.s.a0;
  sc.in.relative_velocity = t_ref * -0.1;
  const ContactOutput back = host_step<SlidingOnly>(sc.in, sc.p, ContactRules{}, h, touching);
  EXPECT_LT(rel_diff(back.force_i, t_ref * (-F_limit + k_T * 0.1 * sc.in.dt)), 1e-12);
}

TEST(SlidingLimit, DampedResetReproducesTheSlider) {
  // With damping the stored spring is -(F_crit t̂ + η_T v_S)/k_T (5.6): stopping leaves F_crit t̂ + η_T v_S.
  Scene sc = equilibrium_scene(0.5);
  const double F_limit = 2.0 * sc.p.mu * sc.s.F_C;
  double h[SlidingOnly::history_size] = {};
  bool touching = false;  // the host's flag: a new pair
  const double v = 10.0;
  sc.in.relative_velocity = t_ref * v;
  const ContactOutput slide = host_step<SlidingOnly>(sc.in, sc.p, ContactRules{}, h, touching);
  EXPECT_NEAR(slide.tangential_force / F_limit, 1.0, 1e-12);
  const double eta = sc.p.alpha * std::sqrt(sc.in.effective_mass * 4.0 / 3.0 * sc.p.E_eff * sc.s.a0);  // D2
  sc.in.relative_velocity = {0.0, 0.0, 0.0};
  const ContactOutput stopped = host_step<SlidingOnly>(sc.in, sc.p, ContactRules{}, h, touching);
  const Vec3 expected = t_ref * (-F_limit) + t_ref * (eta * v);
  const double expected_magnitude = std::fabs(eta * v - F_limit);
  if (expected_magnitude <= F_limit) {
    EXPECT_LT(rel_diff(stopped.force_i, expected), 1e-12);
  } else {
    EXPECT_NEAR(stopped.tangential_force / F_limit, 1.0, 1e-12);
  }
}

TEST(SlidingLimit, HertzBranchUsesMuFne) {
  Scene sc = equilibrium_scene(1.0);
  sc.p.w = 0.0;  // D7
  sc.in.overlap = 1e-9;
  double h[SlidingOnly::history_size] = {};
  bool touching = false;  // the host's flag: a new pair
  sc.in.relative_velocity = b_ref * 10.0;
  const ContactOutput o = host_step<SlidingOnly>(sc.in, sc.p, ContactRules{}, h, touching);
  const double F_ne = 4.0 / 3.0 * sc.p.E_eff * std::sqrt(sc.R) * std::pow(1e-9, 1.5);
  EXPECT_NEAR(o.tangential_force / (sc.p.mu * F_ne), 1.0, 1e-12);
}

TEST(RollingLimit, TorqueIsKrThetaR) {
  for (double ov : {equilibrium_overlap_ratio, 0.0, -0.9}) {
    Scene sc = equilibrium_scene(1.0, ov);
    const double x = contact_radius_ratio(ov);
    const double M_limit = 4.0 * sc.s.F_C * std::pow(x, 1.5) * sc.p.theta * sc.R;  // (6.4), (6.5), D4
    double h[RollingOnly::history_size] = {};
    bool touching = true;         // touching (necked for ov < 0)
    sc.in.omega_i = b_ref * 1e6;  // R |Ω| dt = 0.1 R >> θ R: rolls in one step
    sc.in.dt = 1e-7;
    const ContactOutput roll = host_step<RollingOnly>(sc.in, sc.p, ContactRules{}, h, touching);
    EXPECT_NEAR(roll.rolling_torque / M_limit, 1.0, 1e-12) << "ov = " << ov;
    EXPECT_LT(rel_diff(roll.torque_i, b_ref * (-M_limit)), 1e-12) << "opposes the rolling, ov = " << ov;
    EXPECT_LT(rel_diff(roll.torque_j, -roll.torque_i), 1e-15);
    EXPECT_EQ(roll.tangential_force, 0.0);
    // v_L = 0 with a loaded spring: the static torque stays (12.1, (6.7)).
    sc.in.omega_i = {0.0, 0.0, 0.0};
    const ContactOutput stopped = host_step<RollingOnly>(sc.in, sc.p, ContactRules{}, h, touching);
    EXPECT_LT(rel_diff(stopped.torque_i, roll.torque_i), 1e-12) << "ov = " << ov;
    if (ov == equilibrium_overlap_ratio) {
      EXPECT_NEAR(M_limit / (4.0 * sc.s.F_C * sc.p.theta * sc.R), 1.0, 1e-12);  // (9.9)
    }
  }
}

TEST(RollingLimit, RelativeSpinOfJCountsWithOppositeSign) {
  Scene sc = equilibrium_scene(1.0);
  double h1[RollingOnly::history_size] = {}, h2[RollingOnly::history_size] = {};
  bool touching1 = false, touching2 = false;
  sc.in.dt = 1e-10;
  sc.in.omega_i = b_ref * 3e4;
  const ContactOutput a = host_step<RollingOnly>(sc.in, sc.p, ContactRules{}, h1, touching1);
  sc.in.omega_i = {0.0, 0.0, 0.0};
  sc.in.omega_j = b_ref * -3e4;
  const ContactOutput b = host_step<RollingOnly>(sc.in, sc.p, ContactRules{}, h2, touching2);
  EXPECT_LT(rel_diff(b.torque_i, a.torque_i), 1e-15);
  // Below the limit the torque is elastic: k_R R |Ω| dt (6.7).
  EXPECT_NEAR(a.rolling_torque / (4.0 * sc.s.F_C * sc.R * 3e4 * 1e-10), 1.0, 1e-12);
}

TEST(TwistingLimit, TorqueIsCtAFcritAndKeptWhenStopped) {
  for (double c_t : {3.0 * pi / 16.0, 2.0 / 3.0}) {
    Scene sc = equilibrium_scene(1.0);
    ContactRules rules;
    rules.twist_coeff = c_t;
    const double M_limit = c_t * sc.s.a0 * 2.0 * sc.p.mu * sc.s.F_C;  // (7.4), D3
    double h[TwistingOnly::history_size] = {};
    bool touching = false;
    sc.in.omega_i = n_ref * 1e6;
    sc.in.dt = 1e-7;
    const ContactOutput twist = host_step<TwistingOnly>(sc.in, sc.p, rules, h, touching);
    EXPECT_NEAR(twist.twisting_torque / M_limit, 1.0, 1e-12);
    EXPECT_LT(rel_diff(twist.torque_i, n_ref * -M_limit), 1e-12);  // opposes Ω_T
    EXPECT_LT(rel_diff(twist.torque_j, n_ref * M_limit), 1e-12);
    sc.in.omega_i = {0.0, 0.0, 0.0};
    const ContactOutput stopped = host_step<TwistingOnly>(sc.in, sc.p, rules, h, touching);
    EXPECT_LT(rel_diff(stopped.torque_i, twist.torque_i), 1e-12);
  }
  EXPECT_EQ(ContactRules{}.twist_coeff, 3.0 * pi / 16.0);
}

TEST(TwistingLimit, LoadedSpringAtZeroTwistRateIsClampedNotZeroed) {
  // 12.7: with Ω_T = 0 and |k_Q ξ_Q| > M_t,crit the torque is the limit with the spring's sign.
  Scene sc = equilibrium_scene(0.5);  // damping on: the sign of Ω_T would be 0 here
  const double k_Q = 4.0 * sc.p.G_eff * std::pow(sc.s.a0, 3);
  const double M_limit = 3.0 * pi / 16.0 * sc.s.a0 * 2.0 * sc.p.mu * sc.s.F_C;
  for (double sign : {1.0, -1.0}) {
    FullHistory full;
    full.touch = true;
    full.twisting = sign * 5.0 * M_limit / k_Q;
    const ContactOutput o = host_step<TwistingOnly>(sc.in, sc.p, ContactRules{}, full);
    EXPECT_NEAR(o.twisting_torque / M_limit, 1.0, 1e-12);
    EXPECT_NEAR(dot(o.torque_i, n_ref) / M_limit, -sign, 1e-12);
    EXPECT_NEAR(full.twisting * k_Q / M_limit, sign, 1e-12);  // (7.5) reset
  }
}

TEST(TwistingLimit, HertzBranchUsesMuFne) {
  Scene sc = equilibrium_scene(1.0);
  sc.p.w = 0.0;
  sc.in.overlap = 1e-9;
  sc.in.omega_i = n_ref * 1e7;
  sc.in.dt = 1e-7;
  double h[TwistingOnly::history_size] = {};
  bool touching = false;
  const ContactOutput o = host_step<TwistingOnly>(sc.in, sc.p, ContactRules{}, h, touching);
  const double a = std::sqrt(sc.R * 1e-9);
  const double F_ne = 4.0 / 3.0 * sc.p.E_eff * a * 1e-9;
  EXPECT_NEAR(o.twisting_torque / (3.0 * pi / 16.0 * a * sc.p.mu * F_ne), 1.0, 1e-12);
}
