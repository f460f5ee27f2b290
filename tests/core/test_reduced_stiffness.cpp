// Reduced-stiffness adhesive DEM (plugin/core/reduced_stiffness.hpp, docs/reduced_stiffness.md): a model
// material with E lowered by lambda keeps, within 1 % (the derivation says exactly), the two-sphere
// quantities that shape a packing — the damped critical sticking velocity, the energy of one stick and
// pull-off cycle, the sliding limit at pull-off, the rolling and twisting limit torques and springs — while its
// contact time grows as lambda^(-2/5).
#include <gtest/gtest.h>

#include <cmath>

#include "core/contact.hpp"
#include "core/reduced_stiffness.hpp"
#include "test_support.hpp"

using namespace adpack::core;
using namespace adpack::core::testing;

namespace {

using NormalJkr = Effects<true, true, false, false, false>;
using NormalUndamped = Effects<true, false, false, false, false>;
using SlidingOnly = Effects<true, true, true, false, false>;
using RollingOnly = Effects<true, true, false, true, false>;
using TwistingOnly = Effects<true, true, false, false, true>;

const double R = 0.5 * worked_example_radius;
const double m_eff = 0.5 * sphere_mass(worked_example_radius, worked_example_density);
const Vec3 z_normal{0.0, 0.0, 1.0};
const Vec3 x_tangent{1.0, 0.0, 0.0};

// Head-on impact at speed V from first touch; true if the pair ends up stuck. Velocity Verlet.
bool sticks(const PairParameters& p, double V) {
  const double t_star = characteristic_time(p.E_eff, p.w, R, m_eff);
  const double dt = 2e-4 * t_star;
  ContactInput in = resting_pair(z_normal, 0.0, worked_example_radius, 2.0 * m_eff, dt);
  HistoryBuffer<NormalJkr> history{};
  bool touching = false;  // the host's flag
  double delta = 0.0, rate = V;
  in.relative_velocity = z_normal * rate;
  ContactOutput out = host_step<NormalJkr>(in, p, ContactRules{}, history.data(), touching);
  double accel = -out.normal_force / m_eff;
  bool receding = false;
  for (double t = 0.0; t < 2000.0 * t_star; t += dt) {
    const double half_rate = rate + 0.5 * dt * accel;
    delta += dt * half_rate;
    in.overlap = delta;
    in.relative_velocity = z_normal * half_rate;
    out = host_step<NormalJkr>(in, p, ContactRules{}, history.data(), touching);
    accel = -out.normal_force / m_eff;
    rate = half_rate + 0.5 * dt * accel;
    if (!out.touching) return false;
    if (rate < 0.0) receding = true;
    if (receding && rate > 0.0) return true;
  }
  ADD_FAILURE() << "impact at V = " << V << " not finished";
  return true;
}

// Critical sticking velocity [m/s] by bisection.
double critical_velocity(const PairParameters& p) {
  double lo = 0.05, hi = 5.0;  // m/s: sticks / bounces for the worked example at e = 0.7
  EXPECT_TRUE(sticks(p, lo));
  EXPECT_FALSE(sticks(p, hi));
  while (hi - lo > 1e-5 * hi) {
    const double mid = 0.5 * (lo + hi);
    (sticks(p, mid) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Work done on the pair by the elastic normal force from first touch (δ = 0) out to the break, quasi-
// statically through the core: the energy one stick and pull-off cycle takes from the motion (9.1).
double stick_pulloff_loss(const PairParameters& p) {
  const JkrScales s = jkr_scales(p.E_eff, p.w, R);
  HistoryBuffer<NormalUndamped> history{};
  bool touching = false;  // the host's flag
  ContactInput in = resting_pair(z_normal, 1e-3 * s.delta_C, worked_example_radius, 2.0 * m_eff, 1e-12);
  host_step<NormalUndamped>(in, p, ContactRules{}, history.data(), touching);  // forms the contact
  const int steps = 200000;
  const double d_delta = s.delta_C / steps;
  double work = 0.0, previous = 0.0;
  bool first = true;
  for (int k = 0; k <= steps; ++k) {
    in.overlap = -k * d_delta * (1.0 - 1e-9);
    const ContactOutput out = host_step<NormalUndamped>(in, p, ContactRules{}, history.data(), touching);
    EXPECT_TRUE(out.touching) << k;
    if (!first) work += 0.5 * (out.elastic_normal_force + previous) * d_delta;
    previous = out.elastic_normal_force;
    first = false;
  }
  return -work;  // the attractive force does negative work on the separating pair
}

PairParameters physical(double e = 0.7) { return same_material(worked_example_material(e), DampingRule::exact); }
PairParameters reduced(double lambda, double e = 0.7) {
  return same_material(reduced_stiffness_material(worked_example_material(e), lambda), DampingRule::exact);
}

const double lambdas[] = {0.1, 0.01, 0.001};

}  // namespace

TEST(ReducedStiffness, FactorsAreExactlyOneAtLambdaOneAndValidated) {
  const StiffnessScaling s = stiffness_scaling(1.0);
  EXPECT_EQ(s.modulus, 1.0);
  EXPECT_EQ(s.adhesion, 1.0);
  EXPECT_EQ(s.friction, 1.0);
  EXPECT_EQ(s.twist_coeff, 1.0);
  EXPECT_EQ(s.rolling_stiffness, 1.0);
  EXPECT_EQ(s.twisting_stiffness, 1.0);
  EXPECT_EQ(validate_stiffness_scale(1.0), nullptr);
  EXPECT_EQ(validate_stiffness_scale(1e-3), nullptr);
  EXPECT_STREQ(validate_stiffness_scale(0.0), "stiffness_scale");
  EXPECT_STREQ(validate_stiffness_scale(1.5), "stiffness_scale");
  EXPECT_STREQ(validate_stiffness_scale(std::nan("")), "stiffness_scale");
}

TEST(ReducedStiffness, CharacteristicVelocityKeptAndTimeStretched) {
  const PairParameters p = physical();
  const double v_star = characteristic_velocity(p.E_eff, p.w, R, m_eff);
  const double t_star = characteristic_time(p.E_eff, p.w, R, m_eff);
  for (double lambda : lambdas) {
    const PairParameters q = reduced(lambda);
    EXPECT_NEAR(characteristic_velocity(q.E_eff, q.w, R, m_eff) / v_star, 1.0, 1e-12) << lambda;
    EXPECT_NEAR(characteristic_time(q.E_eff, q.w, R, m_eff) / t_star, std::pow(lambda, -0.4), 1e-12) << lambda;
  }
}

TEST(ReducedStiffness, DampedStickingVelocityKept) {
  const double physical_v = critical_velocity(physical(0.7));
  EXPECT_NEAR(physical_v / characteristic_velocity(physical().E_eff, physical().w, R, m_eff), 3.3628, 2e-3);
  for (double lambda : lambdas) {
    EXPECT_NEAR(critical_velocity(reduced(lambda, 0.7)) / physical_v, 1.0, 1e-2) << "lambda = " << lambda;
  }
}

TEST(ReducedStiffness, StickPulloffEnergyKept) {
  const PairParameters p = physical(1.0);
  const double loss = stick_pulloff_loss(p);
  const JkrScales s = jkr_scales(p.E_eff, p.w, R);
  EXPECT_NEAR(loss / (s.F_C * s.delta_C), 0.935503, 1e-4);  // (9.1)
  for (double lambda : lambdas) {
    EXPECT_NEAR(stick_pulloff_loss(reduced(lambda, 1.0)) / loss, 1.0, 1e-2) << "lambda = " << lambda;
  }
}

TEST(ReducedStiffness, SlidingLimitAtPulloffKept) {
  // At the load-controlled pull-off point F_ne = -F_C, so F_crit = mu F_C (5.5).
  auto limit = [](const PairParameters& p) {
    const JkrScales s = jkr_scales(p.E_eff, p.w, R);
    ContactInput in =
        resting_pair(z_normal, -three_pow_minus_two_thirds * s.delta_C, worked_example_radius, 2.0 * m_eff, 1e-9);
    in.relative_velocity = x_tangent * 100.0;  // slides in one step
    in.was_touching = true;                    // a necked contact
    double h[SlidingOnly::history_size] = {};
    return compute_contact<SlidingOnly>(in, p, ContactRules{}, h).tangential_force;
  };
  const PairParameters p = physical();
  const double F_phys = limit(p);
  EXPECT_NEAR(F_phys / (p.mu * jkr_scales(p.E_eff, p.w, R).F_C), 1.0, 1e-9);
  for (double lambda : lambdas) EXPECT_NEAR(limit(reduced(lambda)) / F_phys, 1.0, 1e-2) << lambda;
}

TEST(ReducedStiffness, RollingAndTwistingSpringsAndLimitsKept) {
  // At equal x = a/a0 (the equilibrium x = 1 and a necked x): the limit torques, rolling 4 F_C x^(3/2)
  // theta R and twisting c_t a F_crit, and the elastic torques of a small rotation (the springs k_R and
  // k_Q, which the reduced model keeps physical).
  for (double ov : {equilibrium_overlap_ratio, -0.9}) {
    auto torques = [ov](const PairParameters& p, const ContactRules& rules, double omega, double dt) {
      const JkrScales s = jkr_scales(p.E_eff, p.w, R);
      ContactInput in = resting_pair(z_normal, ov * s.delta_C, worked_example_radius, 2.0 * m_eff, dt);
      in.omega_i = x_tangent * omega;
      in.was_touching = true;  // the host's flag: a touching (for ov < 0 necked) pair
      double hr[RollingOnly::history_size] = {};
      const double rolling = compute_contact<RollingOnly>(in, p, rules, hr).rolling_torque;
      in.omega_i = z_normal * omega;
      double ht[TwistingOnly::history_size] = {};
      const double twisting = compute_contact<TwistingOnly>(in, p, rules, ht).twisting_torque;
      return std::make_pair(rolling, twisting);
    };
    const PairParameters p = physical();
    const JkrScales s = jkr_scales(p.E_eff, p.w, R);
    const double x = contact_radius_ratio(ov);
    // Undamped spring increments: e = 1 leaves eta_Q = 0, so the elastic twisting torque is k_Q Omega dt.
    const PairParameters p_elastic = physical(1.0);
    const auto limit_phys = torques(p, ContactRules{}, 1e9, 1e-7);           // past both limits in one step
    const auto spring_phys = torques(p_elastic, ContactRules{}, 1e2, 1e-9);  // 1e-7 rad: elastic
    EXPECT_NEAR(limit_phys.first / (4.0 * s.F_C * std::pow(x, 1.5) * p.theta * R), 1.0, 1e-9);
    EXPECT_NEAR(spring_phys.first / (4.0 * s.F_C * std::pow(x, 1.5) * R * 1e-7), 1.0, 1e-9);
    EXPECT_LT(spring_phys.first, 1e-3 * limit_phys.first);
    for (double lambda : lambdas) {
      const ContactRules rules = reduced_stiffness_rules(ContactRules{}, lambda);
      const auto limit_red = torques(reduced(lambda), rules, 1e9, 1e-7);
      const auto spring_red = torques(reduced(lambda, 1.0), rules, 1e2, 1e-9);
      EXPECT_NEAR(limit_red.first / limit_phys.first, 1.0, 1e-2) << "rolling limit, lambda = " << lambda;
      EXPECT_NEAR(limit_red.second / limit_phys.second, 1.0, 1e-2) << "twisting limit, lambda = " << lambda;
      EXPECT_NEAR(spring_red.first / spring_phys.first, 1.0, 1e-2) << "rolling spring, lambda = " << lambda;
      EXPECT_NEAR(spring_red.second / spring_phys.second, 1.0, 1e-2) << "twisting spring, lambda = " << lambda;
    }
  }
}

TEST(ReducedStiffness, PhysicalRulesAreBitwiseUnchangedAtLambdaOne) {
  const ContactRules r = reduced_stiffness_rules(ContactRules{}, 1.0);
  EXPECT_EQ(r.twist_coeff, ContactRules{}.twist_coeff);
  EXPECT_EQ(r.rolling_stiffness_factor, 1.0);
  EXPECT_EQ(r.twisting_stiffness_factor, 1.0);
  const Material m = reduced_stiffness_material(worked_example_material(0.7), 1.0);
  const Material w = worked_example_material(0.7);
  EXPECT_EQ(m.E, w.E);
  EXPECT_EQ(m.w, w.w);
  EXPECT_EQ(m.mu, w.mu);
  EXPECT_EQ(m.theta, w.theta);
}
