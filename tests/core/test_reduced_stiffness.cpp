// Reduced-stiffness adhesive DEM (plugin/core/reduced_stiffness.hpp, docs/reduced_stiffness.md): a model
// material with E lowered by lambda keeps, within 1 % (the derivation says exactly), the two-sphere
// quantities that shape a packing — the damped critical sticking velocity, the energy of one stick and
// pull-off cycle, the sliding limit at pull-off, the rolling and twisting limit torques and springs — while its
// contact time grows as lambda^(-2/5).
#include <gtest/gtest.h>

#include <cmath>

#include "core/contact.hpp"
#include "core/contact_inputs.hpp"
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

// ---- bouncing impacts: what each similarity keeps (docs/reduced_stiffness.md, "Impacts that bounce") ----

namespace {

using All = Effects<true, true, true, true, true>;

struct ImpactOutcome {
  Vec3 velocity_i, omega_i;  // of the moving sphere after the impact (the other starts at rest)
};

// An oblique impact of two worked-example spheres integrated like LAMMPS's velocity Verlet (fix nve/sphere):
// sphere i approaches j along -z with normal speed Vn, slides along x at Vt and spins about y at Omega; the
// run ends once the pair has separated. Every effect on.
ImpactOutcome oblique_impact(const PairParameters& p, const ContactRules& rules, double Vn, double Vt, double Omega) {
  const double r = worked_example_radius, m = sphere_mass(r, worked_example_density), I = 0.4 * m * r * r;
  const double t_star = characteristic_time(p.E_eff, p.w, R, m_eff);
  const double dt = 2e-3 * t_star;
  SphereState si{{0.0, 0.0, 2.0 * r + 1e-3 * r}, {Vt, 0.0, -Vn}, {0.0, Omega, 0.0}, r, m};
  SphereState sj{{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, r, m};
  HistoryBuffer<All> history{};
  bool touching = false, touched = false;
  Vec3 fi{0, 0, 0}, ti{0, 0, 0}, tj{0, 0, 0};
  for (int step = 0; step < 20000000; ++step) {
    // half kick, drift (as nve/sphere: forces of the last step)
    si.velocity = si.velocity + fi * (0.5 * dt / m);
    sj.velocity = sj.velocity - fi * (0.5 * dt / m);
    si.omega = si.omega + ti * (0.5 * dt / I);
    sj.omega = sj.omega + tj * (0.5 * dt / I);
    si.position = si.position + si.velocity * dt;
    sj.position = sj.position + sj.velocity * dt;
    ContactInput in = sphere_pair_input(si, sj, touching, dt);
    fi = ti = tj = Vec3{0, 0, 0};
    if (touching || in.overlap >= 0.0) {
      const ContactOutput out = host_step<All>(in, p, rules, history.data(), touching);
      if (out.touching) fi = out.force_i, ti = out.torque_i, tj = out.torque_j, touched = true;
    }
    si.velocity = si.velocity + fi * (0.5 * dt / m);
    sj.velocity = sj.velocity - fi * (0.5 * dt / m);
    si.omega = si.omega + ti * (0.5 * dt / I);
    sj.omega = sj.omega + tj * (0.5 * dt / I);
    if (touched && !touching) return {si.velocity - sj.velocity, si.omega};
  }
  ADD_FAILURE() << "the impact did not end";
  return {};
}

PairParameters reduced(double lambda, StiffnessSimilarity similarity, double theta) {
  return same_material(reduced_stiffness_material(worked_example_material(0.7, 0.3, theta), lambda, similarity),
                       DampingRule::exact);
}

}  // namespace

TEST(ReducedStiffness, FactorsOfTheImpactSimilarity) {
  const double lambda = 0.01, force = std::pow(lambda, 0.4);
  const StiffnessScaling s = stiffness_scaling(lambda, StiffnessSimilarity::impact);
  EXPECT_EQ(s.modulus, lambda);
  EXPECT_DOUBLE_EQ(s.adhesion, force);
  EXPECT_EQ(s.friction, 1.0);  // mu kept: the friction impulse of an impact scales with its normal impulse
  EXPECT_DOUBLE_EQ(s.rolling_stiffness, force);  // k_R,m = lambda^(4/5) k_R, as every contact spring
  EXPECT_DOUBLE_EQ(s.twisting_stiffness, force);
  EXPECT_DOUBLE_EQ(s.rolling_angle, 1.0 / force);
  EXPECT_DOUBLE_EQ(s.twisting_damping, force);
  EXPECT_DOUBLE_EQ(s.external_force, force);
  const StiffnessScaling one = stiffness_scaling(1.0, StiffnessSimilarity::impact);
  for (double f : {one.modulus, one.adhesion, one.friction, one.twist_coeff, one.rolling_stiffness,
                   one.twisting_stiffness, one.rolling_angle, one.twisting_damping, one.external_force})
    EXPECT_EQ(f, 1.0);
}

// A bouncing oblique impact with spin (4 V_cr normal, as fast along the plane, 2e5 rad/s): the impact
// similarity keeps its outcome — normal restitution, tangential velocity and spin — to within the geometry
// of the longer contact (the pair moves lambda^(-2/5) farther while in contact); the quasistatic one keeps
// the normal restitution but not the tangential outcome, because its limits, kept in physical force units,
// act for the lambda^(-2/5) times longer contact. So no similarity of this law keeps both an oblique impact
// and the physical limits at equal x: a resting contact and a bouncing impact ask for different mu, k_R, theta.
TEST(ReducedStiffness, ImpactSimilarityKeepsABouncingObliqueImpactAndQuasistaticDoesNot) {
  const double v_star = characteristic_velocity(physical().E_eff, physical().w, R, m_eff);
  const double Vn = 4.0 * 3.3628 * v_star, Vt = Vn, Omega = 2e5;
  for (double theta : {0.01, 0.1}) {
    const ImpactOutcome phys = oblique_impact(
        same_material(worked_example_material(0.7, 0.3, theta), DampingRule::exact), ContactRules{}, Vn, Vt, Omega);
    ASSERT_GT(phys.velocity_i.z, 0.05 * Vn) << "the physical impact must bounce";
    const double lambda = 0.1;
    double error[2] = {0.0, 0.0};
    for (int k = 0; k < 2; ++k) {
      const StiffnessSimilarity similarity = k == 0 ? StiffnessSimilarity::impact : StiffnessSimilarity::quasistatic;
      const ImpactOutcome red =
          oblique_impact(reduced(lambda, similarity, theta),
                         reduced_stiffness_rules(ContactRules{}, lambda, similarity), Vn, Vt, Omega);
      // the normal restitution: kept by both (v* kept; head-on to 1 %, DampedStickingVelocityKept), here to the
      // geometry: the pair slides Vt t_c ~ 0.06 r while in contact physically, 2.5 times that at lambda = 0.1,
      // and the normal turns with it (measured: 0.95 of the physical rebound for both)
      EXPECT_NEAR(red.velocity_i.z / phys.velocity_i.z, 1.0, 0.06) << "theta " << theta << ", similarity " << k;
      error[k] = std::fmax(std::fabs(red.velocity_i.x - phys.velocity_i.x) / Vt,
                           std::fabs(red.omega_i.y - phys.omega_i.y) * worked_example_radius / Vt);
    }
    // measured: 0.015 of Vt (impact) against 0.075 (quasistatic), at both theta
    EXPECT_LT(error[0], 0.025) << "impact similarity, theta " << theta;
    EXPECT_GT(error[1], 3.0 * error[0]) << "quasistatic similarity, theta " << theta;
  }
}
