// Invariants of the contact law for arbitrary contacts: spring rotation (D5, 12.2), Newton's third law,
// angular-momentum balance with the D6 lever arms, and frame invariance (objectivity).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/contact.hpp"
#include "test_support.hpp"

using namespace adpack::core;
using namespace adpack::core::testing;

namespace {
using All = Effects<true, true, true, true, true>;
constexpr int samples = 20000;

// Contacts that are alive after the call (the invariants are about forces).
struct Evaluated {
  RandomContact c;
  FullHistory after;
  ContactOutput out;
};

Evaluated evaluate(const RandomContact& c) {
  Evaluated ev{c, c.history, {}};
  ev.out = host_step<All>(c.input, c.pair, c.rules, ev.after);
  return ev;
}

double force_scale(const ContactOutput& o) { return std::fabs(o.normal_force) + o.tangential_force; }
double torque_scale(const RandomContact& c, const ContactOutput& o) {
  return (c.input.radius_i + c.input.radius_j) * o.tangential_force + o.rolling_torque + o.twisting_torque;
}
}  // namespace

TEST(SpringRotation, ProjectionKeepsLengthAndLandsInThePlane) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 10000; ++k) {
    const Vec3 n = random_unit_vector(rng);
    const Vec3 spring = random_vector(rng, std::exp(std::uniform_real_distribution<double>(-40, 0)(rng)));
    const Vec3 p = project_onto_tangent_plane(spring, n);
    EXPECT_NEAR(norm(p) / norm(spring), 1.0, 1e-14);
    EXPECT_LT(std::fabs(dot(p, n)), 1e-13 * norm(spring));
  }
}

TEST(SpringRotation, RotatedTangentPlaneCarriesTheSpringsAlong) {
  // A loaded contact whose normal turns by 0.4 rad with nothing else moving: both springs keep their
  // length, lie in the new plane, and the forces follow from them.
  const PairParameters p = same_material(worked_example_material(1.0, 5.0, 0.5), DampingRule::exact);
  const double R = 0.5 * worked_example_radius;
  const JkrScales s = jkr_scales(p.E_eff, p.w, R);
  const Vec3 n0{0.0, 0.0, 1.0};
  const Rotation turn = axis_angle_rotation(Vec3{1.0, 1.0, 0.0} / std::sqrt(2.0), 0.4);
  const Vec3 n1 = turn(n0);
  FullHistory full;
  full.touch = true;
  full.sliding = Vec3{3e-11, -1e-11, 0.0};
  full.rolling = Vec3{-2e-9, 5e-9, 0.0};
  const ContactInput in = resting_pair(n1, s.delta_C, worked_example_radius, 1e-14, 1e-9);
  FullHistory after = full;
  const ContactOutput o = host_step<All>(in, p, ContactRules{}, after);
  EXPECT_NEAR(norm(after.sliding) / norm(full.sliding), 1.0, 1e-14);
  EXPECT_NEAR(norm(after.rolling) / norm(full.rolling), 1.0, 1e-14);
  EXPECT_LT(std::fabs(dot(after.sliding, n1)), 1e-14 * norm(full.sliding));
  EXPECT_LT(std::fabs(dot(after.rolling, n1)), 1e-14 * norm(full.rolling));
  const double a = contact_radius_ratio(1.0) * s.a0;
  const Vec3 F_S = o.force_i - n1 * dot(o.force_i, n1);
  EXPECT_LT(norm(F_S + after.sliding * (8.0 * p.G_eff * a)) / norm(F_S), 1e-12);  // unclamped (5.3)
  EXPECT_GT(norm(F_S), 0.0);
}

TEST(Balance, NewtonsThirdLawUnderExchangeOfIAndJ) {
  // The law seen from j (n -> -n, v_R -> -v_R, i <-> j, ξ_S -> -ξ_S; ξ_R and ξ_Q are the same) must give
  // the opposite force and the exchanged torques.
  std::mt19937_64 rng(21);
  int alive = 0;
  for (int k = 0; k < samples; ++k) {
    const RandomContact c = random_contact(rng);
    const Evaluated a = evaluate(c);
    RandomContact swapped = c;
    swapped.input.normal = -c.input.normal;
    swapped.input.relative_velocity = -c.input.relative_velocity;
    swapped.input.radius_i = c.input.radius_j;
    swapped.input.radius_j = c.input.radius_i;
    swapped.input.omega_i = c.input.omega_j;
    swapped.input.omega_j = c.input.omega_i;
    swapped.history.sliding = -c.history.sliding;
    const Evaluated b = evaluate(swapped);
    ASSERT_EQ(a.out.touching, b.out.touching);
    if (!a.out.touching) continue;
    ++alive;
    const double fs = force_scale(a.out), ts = torque_scale(c, a.out);
    EXPECT_LE(norm(b.out.force_i + a.out.force_i), 1e-12 * fs) << k;
    EXPECT_LE(norm(b.out.torque_i - a.out.torque_j), 1e-12 * ts) << k;
    EXPECT_LE(norm(b.out.torque_j - a.out.torque_i), 1e-12 * ts) << k;
    EXPECT_EQ(b.out.normal_force, a.out.normal_force);
    EXPECT_LE(norm(b.after.sliding + a.after.sliding), 1e-12 * (norm(a.after.sliding) + norm(c.history.sliding)));
  }
  EXPECT_GT(alive, samples / 2);
}

TEST(Balance, AngularMomentumAboutACommonPoint) {
  // torque_i + torque_j + x_i × F_i + x_j × F_j = 0 with x_j = x_i + (r_i + r_j - δ) n: holds only with
  // the lever arms r - δ/2 of D6 (bare radii would leave δ n × F_S).
  std::mt19937_64 rng(31);
  int alive = 0;
  double worst = 0.0;
  for (int k = 0; k < samples; ++k) {
    const RandomContact c = random_contact(rng);
    const Evaluated ev = evaluate(c);
    if (!ev.out.touching) continue;
    ++alive;
    const ContactInput& in = c.input;
    const Vec3 x_i = random_vector(rng, 3.0 * in.radius_i);
    const Vec3 x_j = x_i + in.normal * (in.radius_i + in.radius_j - in.overlap);
    const Vec3 F_i = ev.out.force_i, F_j = -F_i;
    const Vec3 total = ev.out.torque_i + ev.out.torque_j + cross(x_i, F_i) + cross(x_j, F_j);
    const double scale = (norm(x_i) + norm(x_j)) * norm(F_i) + torque_scale(c, ev.out);
    const double r = norm(total) / scale;
    if (r > worst) worst = r;
    EXPECT_LE(r, 1e-12) << k;
  }
  std::cout << "[ measured ] worst relative angular-momentum imbalance: " << worst << "\n";
  EXPECT_GT(alive, samples / 2);
}

TEST(Balance, ForcePowerEqualsSpringWorkOfTheD6Arms) {
  // With the same arms in v_S (5.1) and in the torques, F_S·(v_i - v_j) + M_i·Ω_i + M_j·Ω_j = F_S·v_S
  // (sliding alone), i.e. the tangential force does work only through slip.
  using SlidingOnly = Effects<true, true, true, false, false>;
  std::mt19937_64 rng(41);
  for (int k = 0; k < 5000; ++k) {
    const RandomContact c = random_contact(rng);
    FullHistory h = c.history;
    const ContactOutput o = host_step<SlidingOnly>(c.input, c.pair, c.rules, h);
    if (!o.touching) continue;
    const ContactInput& in = c.input;
    const Vec3 n = in.normal;
    const Vec3 F_S = o.force_i - n * dot(o.force_i, n);
    const Vec3 v_S = sliding_velocity(in.relative_velocity, n, in.radius_i - 0.5 * in.overlap,
                                      in.radius_j - 0.5 * in.overlap, in.omega_i, in.omega_j);
    const double power = dot(F_S, in.relative_velocity - n * dot(in.relative_velocity, n)) +
                         dot(o.torque_i, in.omega_i) + dot(o.torque_j, in.omega_j);
    // F_S is recovered from the total force, so its rounding is that of the normal force.
    const double scale =
        force_scale(o) * (norm(in.relative_velocity) + in.radius_i * norm(in.omega_i) + in.radius_j * norm(in.omega_j));
    EXPECT_LE(std::fabs(power - dot(F_S, v_S)), 1e-12 * scale) << k;
  }
}

TEST(FrameInvariance, RigidRotationRotatesEveryOutput) {
  std::mt19937_64 rng(51);
  int alive = 0;
  for (int k = 0; k < samples; ++k) {
    const RandomContact c = random_contact(rng);
    const Rotation Q = random_rotation(rng);
    RandomContact r = c;
    r.input.normal = Q(c.input.normal);
    r.input.relative_velocity = Q(c.input.relative_velocity);
    r.input.omega_i = Q(c.input.omega_i);
    r.input.omega_j = Q(c.input.omega_j);
    r.history.sliding = Q(c.history.sliding);
    r.history.rolling = Q(c.history.rolling);
    const Evaluated a = evaluate(c), b = evaluate(r);
    ASSERT_EQ(a.out.touching, b.out.touching);
    if (!a.out.touching) continue;
    ++alive;
    const double fs = force_scale(a.out), ts = torque_scale(c, a.out);
    EXPECT_LE(norm(Q(a.out.force_i) - b.out.force_i), 1e-12 * fs) << k;
    EXPECT_LE(norm(Q(a.out.torque_i) - b.out.torque_i), 1e-12 * ts) << k;
    EXPECT_LE(norm(Q(a.out.torque_j) - b.out.torque_j), 1e-12 * ts) << k;
    EXPECT_NEAR(b.out.normal_force, a.out.normal_force, 1e-12 * fs) << k;
    EXPECT_NEAR(b.out.tangential_force, a.out.tangential_force, 1e-12 * fs) << k;
    EXPECT_NEAR(b.out.rolling_torque, a.out.rolling_torque, 1e-12 * ts) << k;
    EXPECT_NEAR(b.out.twisting_torque, a.out.twisting_torque, 1e-12 * ts) << k;
    EXPECT_EQ(b.out.contact_radius, a.out.contact_radius);
    const double s_scale = norm(c.history.sliding) + norm(a.after.sliding);
    const double r_scale = norm(c.history.rolling) + norm(a.after.rolling);
    EXPECT_LE(norm(Q(a.after.sliding) - b.after.sliding), 1e-12 * s_scale) << k;
    EXPECT_LE(norm(Q(a.after.rolling) - b.after.rolling), 1e-12 * r_scale) << k;
    EXPECT_NEAR(b.after.twisting, a.after.twisting,
                1e-12 * (std::fabs(c.history.twisting) + std::fabs(a.after.twisting)))
        << k;
  }
  EXPECT_GT(alive, samples / 2);
}
