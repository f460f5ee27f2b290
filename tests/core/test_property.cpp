// Property tests over the whole parameter space (issue 6): a million random contact states must give
// finite outputs that respect every limit of physics.md §5-7 after the update, obey Newton's third law
// exactly and never keep a contact beyond its break overlap (§3, D1); plus the exact edge values.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>

#include "core/contact.hpp"
#include "test_support.hpp"

using namespace adpack::core;
using namespace adpack::core::testing;

namespace {
using All = Effects<true, true, true, true, true>;
constexpr double limit_tolerance = 1e-12;  // relative slack on |F_S| <= F_crit etc. (rounding of the clamp)

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const ContactOutput& o) {
  return finite(o.force_i) && finite(o.torque_i) && finite(o.torque_j) && std::isfinite(o.normal_force) &&
         std::isfinite(o.elastic_normal_force) && std::isfinite(o.tangential_force) &&
         std::isfinite(o.rolling_torque) && std::isfinite(o.twisting_torque) && std::isfinite(o.contact_radius) &&
         std::isfinite(o.overlap);
}
bool finite(const FullHistory& h) { return finite(h.sliding) && finite(h.rolling) && std::isfinite(h.twisting); }

// The limits of §5-7 recomputed from the reported a and F_ne.
struct Limits {
  double F_crit, M_roll, M_twist, xi_crit, k_T, eta_T;
};
Limits limits_of(const RandomContact& c, const ContactOutput& o) {
  const PairParameters& p = c.pair;
  const double R = c.input.effective_radius, a = o.contact_radius;
  Limits l;
  double k_R = 0.0;
  if (p.w > 0.0) {
    const JkrScales s = jkr_scales(p.E_eff, p.w, R);
    l.F_crit = p.mu * std::fabs(o.elastic_normal_force + 2.0 * s.F_C);  // (5.5)
    k_R = 4.0 * s.F_C * std::pow(a / s.a0, 1.5);                        // (6.4)
  } else {
    l.F_crit = p.mu * o.elastic_normal_force;  // D7
  }
  l.xi_crit = p.theta * R;  // (6.5), D4
  l.M_roll = k_R * l.xi_crit;
  l.M_twist = c.rules.twist_coeff * a * l.F_crit;                                   // (7.4), D3
  l.k_T = 8.0 * p.G_eff * a;                                                        // (5.4)
  l.eta_T = p.alpha * std::sqrt(c.input.effective_mass * 4.0 / 3.0 * p.E_eff * a);  // D2, (5.4)
  return l;
}

// What the contact looks like from j: n -> -n, v_R -> -v_R, i <-> j, ξ_S -> -ξ_S.
RandomContact seen_from_j(const RandomContact& c) {
  RandomContact s = c;
  s.input.normal = -c.input.normal;
  s.input.relative_velocity = -c.input.relative_velocity;
  s.input.radius_i = c.input.radius_j;
  s.input.radius_j = c.input.radius_i;
  s.input.omega_i = c.input.omega_j;
  s.input.omega_j = c.input.omega_i;
  s.history.sliding = -c.history.sliding;
  return s;
}

struct Evaluation {
  ContactOutput out;
  FullHistory after;
};
// One call as a host makes it: was_touching from c.history.touch, and after an advancing call the host's
// flag is out.touching (r.after.touch).
Evaluation run(const RandomContact& c, bool update = true) {
  Evaluation r;
  r.after = c.history;
  r.out = host_step<All>(c.input, c.pair, c.rules, r.after, update);
  return r;
}

// Every check that holds for any state; returns false (with a message) on the first failure.
::testing::AssertionResult check_state(const RandomContact& c, const Evaluation& r) {
  const ContactOutput& o = r.out;
  if (!finite(o)) return ::testing::AssertionFailure() << "non-finite output";
  if (!finite(r.after)) return ::testing::AssertionFailure() << "non-finite history";
  const double delta = c.input.overlap;
  const double d_break = break_overlap(c.pair.E_eff, c.pair.w, c.input.effective_radius, c.rules.break_rule);
  // Beyond the break overlap by more than rounding (the host's δ_C and the core's may differ in the last
  // bits, e.g. when one of them is constant-folded): no contact.
  constexpr double rounding = 1e-14;
  if (o.touching && delta <= d_break * (1.0 + rounding))
    return ::testing::AssertionFailure() << "alive at δ = " << delta << " <= " << d_break;
  if (o.touching && c.delta_C > 0.0 && delta <= -c.delta_C * (1.0 + rounding))
    return ::testing::AssertionFailure() << "alive below -δ_C";
  if (!o.touching) {
    if (o.normal_force != 0.0 || norm2(o.force_i) != 0.0 || norm2(o.torque_i) != 0.0 || norm2(o.torque_j) != 0.0)
      return ::testing::AssertionFailure() << "force without contact";
    const bool zeroed =
        !r.after.touch && norm2(r.after.sliding) == 0.0 && norm2(r.after.rolling) == 0.0 && r.after.twisting == 0.0;
    if (c.history.touch && !zeroed) return ::testing::AssertionFailure() << "broken contact kept history";
    return ::testing::AssertionSuccess();
  }
  if (!r.after.touch) return ::testing::AssertionFailure() << "touch flag not set";
  if (o.state != (delta >= 0.0 ? 1 : 2)) return ::testing::AssertionFailure() << "state " << o.state;
  const Limits l = limits_of(c, o);
  if (o.tangential_force > l.F_crit * (1.0 + limit_tolerance))
    return ::testing::AssertionFailure() << "|F_S| = " << o.tangential_force << " > F_crit = " << l.F_crit;
  if (o.rolling_torque > l.M_roll * (1.0 + limit_tolerance) + 1e-300)
    return ::testing::AssertionFailure() << "|M_r| = " << o.rolling_torque << " > " << l.M_roll;
  if (norm(r.after.rolling) > l.xi_crit * (1.0 + limit_tolerance))
    return ::testing::AssertionFailure() << "|ξ_R| = " << norm(r.after.rolling) << " > ξ_crit = " << l.xi_crit;
  if (o.twisting_torque > l.M_twist * (1.0 + limit_tolerance))
    return ::testing::AssertionFailure() << "|M_t| = " << o.twisting_torque << " > " << l.M_twist;
  // The stored sliding spring reproduces the force it gave (5.3)/(5.6): F_S = -k_T ξ_S - η_T v_S.
  const ContactInput& in = c.input;
  const Vec3 v_S = sliding_velocity(in.relative_velocity, in.normal, in.radius_i - 0.5 * delta,
                                    in.radius_j - 0.5 * delta, in.omega_i, in.omega_j);
  const Vec3 spring_force = -(r.after.sliding * l.k_T) - v_S * l.eta_T;
  const double scale = norm(r.after.sliding) * l.k_T + norm(v_S) * l.eta_T + l.F_crit;
  if (std::fabs(norm(spring_force) - o.tangential_force) > 1e-9 * scale)
    return ::testing::AssertionFailure() << "stored spring gives " << norm(spring_force) << ", force was "
                                         << o.tangential_force;
  if (std::fabs(dot(r.after.sliding, in.normal)) > 1e-12 * norm(r.after.sliding) + 1e-300)
    return ::testing::AssertionFailure() << "sliding spring off the tangent plane";
  // The stored twisting spring reproduces the twisting torque (7.2)/(7.5): M_t = -k_Q ξ_Q - η_Q Ω_T.
  const double a = o.contact_radius;
  const double k_Q = 4.0 * c.pair.G_eff * a * a * a, eta_Q = 0.5 * l.eta_T * a * a;
  const double twist_rate = dot(in.omega_i - in.omega_j, in.normal);
  const double M_t = dot(o.torque_i, in.normal);
  const double twist_scale = k_Q * std::fabs(r.after.twisting) + eta_Q * std::fabs(twist_rate) + l.M_twist;
  if (std::fabs(-k_Q * r.after.twisting - eta_Q * twist_rate - M_t) > 1e-9 * twist_scale + 1e-12 * norm(o.torque_i))
    return ::testing::AssertionFailure() << "stored twisting spring gives "
                                         << -k_Q * r.after.twisting - eta_Q * twist_rate << ", torque was " << M_t;
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult check_newton(const RandomContact& c, const Evaluation& r) {
  const Evaluation s = run(seen_from_j(c));
  const ContactOutput &a = r.out, &b = s.out;
  if (a.touching != b.touching) return ::testing::AssertionFailure() << "touching differs";
  // Bitwise: every step of the law is exactly antisymmetric under the exchange.
  if (!(b.force_i.x == -a.force_i.x && b.force_i.y == -a.force_i.y && b.force_i.z == -a.force_i.z))
    return ::testing::AssertionFailure() << "force on j is not -force on i";
  if (!(b.torque_i.x == a.torque_j.x && b.torque_i.y == a.torque_j.y && b.torque_i.z == a.torque_j.z &&
        b.torque_j.x == a.torque_i.x && b.torque_j.y == a.torque_i.y && b.torque_j.z == a.torque_i.z))
    return ::testing::AssertionFailure() << "torques not exchanged";
  return ::testing::AssertionSuccess();
}

// Random contacts with the special values mixed in: w = 0 exactly, e = 1 exactly, zero velocities,
// zero spins, overlaps below -δ_C.
RandomContact random_state(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  RandomContact c = random_contact(rng);
  const double pick = u01(rng);
  if (pick < 0.05) {
    c.pair.w = 0.0;
    c.delta_C = 0.0;
    if (c.input.overlap < 0.0) c.input.overlap = -c.input.overlap;
  } else if (pick < 0.10) {
    c.pair.e = 1.0;
    c.pair.alpha = alpha_exact(1.0);
  } else if (pick < 0.13) {
    c.input.relative_velocity = {0.0, 0.0, 0.0};
  } else if (pick < 0.16) {
    c.input.omega_i = {0.0, 0.0, 0.0};
    c.input.omega_j = {0.0, 0.0, 0.0};
  } else if (pick < 0.20 && c.delta_C > 0.0) {
    c.input.overlap = -c.delta_C * (1.0 + u01(rng));  // beyond the break
    c.history.touch = true;
  }
  return c;
}
}  // namespace

TEST(Property, MillionRandomStates) {
  std::mt19937_64 rng(20260704);
  constexpr int samples = 1000000;
  int alive = 0, slipping = 0, rolling_at_limit = 0, twisting_at_limit = 0, failures = 0;
  for (int k = 0; k < samples && failures < 10; ++k) {
    const RandomContact c = random_state(rng);
    const Evaluation r = run(c);
    const ::testing::AssertionResult ok = check_state(c, r);
    if (!ok) {
      ++failures;
      ADD_FAILURE() << "sample " << k << ": " << ok.message() << " (δ = " << c.input.overlap << ", δ_C = " << c.delta_C
                    << ", w = " << c.pair.w << ", E = " << c.pair.E_eff << ")";
      continue;
    }
    const ::testing::AssertionResult newton = check_newton(c, r);
    if (!newton) {
      ++failures;
      ADD_FAILURE() << "sample " << k << ": " << newton.message();
    }
    if (!r.out.touching) continue;
    ++alive;
    const Limits l = limits_of(c, r.out);
    if (r.out.tangential_force >= l.F_crit * (1.0 - 1e-9)) ++slipping;
    if (l.M_roll > 0.0 && r.out.rolling_torque >= l.M_roll * (1.0 - 1e-9)) ++rolling_at_limit;
    if (r.out.twisting_torque >= l.M_twist * (1.0 - 1e-9)) ++twisting_at_limit;
  }
  std::cout << "[ measured ] alive " << alive << ", sliding at limit " << slipping << ", rolling at limit "
            << rolling_at_limit << ", twisting at limit " << twisting_at_limit << " of " << samples << "\n";
  EXPECT_EQ(failures, 0);
  // The sample must exercise both sides of every limit.
  EXPECT_GT(alive, samples / 2);
  EXPECT_GT(slipping, samples / 20);
  EXPECT_GT(rolling_at_limit, samples / 20);
  EXPECT_GT(twisting_at_limit, samples / 20);
  EXPECT_LT(slipping, alive - samples / 20);
}

TEST(Property, SingleLeavesHistoryAndGivesTheSameForces) {
  // Without update the springs are taken as stored: the forces of an updating step with dt = 0.
  std::mt19937_64 rng(7);
  for (int k = 0; k < 100000; ++k) {
    const RandomContact c = random_state(rng);
    RandomContact frozen = c;
    frozen.input.dt = 0.0;
    const Evaluation a = run(c, false), b = run(frozen, true);
    ASSERT_EQ(a.out.force_i.x, b.out.force_i.x) << k;
    ASSERT_EQ(a.out.torque_j.y, b.out.torque_j.y) << k;
    ASSERT_EQ(a.after.twisting, c.history.twisting) << k;
    ASSERT_EQ(a.after.sliding.z, c.history.sliding.z) << k;
  }
}

TEST(Property, SequencesOfStepsStayFiniteAndWithinLimits) {
  // A contact driven through many steps with random velocity changes (histories built by the law itself).
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    RandomContact c = random_state(rng);
    c.history = FullHistory{};
    double h[All::history_size] = {};  // a new pair: every slot zero (to_layout fills only the springs)
    to_layout<All>(c.history, h);
    bool touching = c.history.touch;  // the host's flag
    for (int step = 0; step < 50; ++step) {
      c.input.relative_velocity = c.input.relative_velocity * (0.5 + u01(rng)) + random_vector(rng, 1e-3);
      c.input.omega_i = c.input.omega_i * (2.0 * u01(rng) - 1.0);
      c.history = from_layout<All>(h, touching);
      const ContactOutput o = host_step<All>(c.input, c.pair, c.rules, h, touching);
      Evaluation r{o, from_layout<All>(h, touching)};
      const ::testing::AssertionResult ok = check_state(c, r);
      ASSERT_TRUE(ok) << "trial " << trial << " step " << step;
      if (!o.touching) break;
      c.input.normal = axis_angle_rotation(random_unit_vector(rng), 0.05 * u01(rng))(c.input.normal);
      c.input.normal = c.input.normal / norm(c.input.normal);
    }
  }
}

// ---- exact edge values ---------------------------------------------------------------------------

namespace {
RandomContact edge_contact(double w, double e) {
  RandomContact c;
  c.pair = same_material(Material{1e9, 0.3, w, e, 0.3, 0.01}, DampingRule::exact);
  c.rules = ContactRules{};
  const double r = 1e-6, m = sphere_mass(r, 2500.0);
  c.input = resting_pair(Vec3{0.0, 0.6, 0.8}, 0.0, r, m, 1e-10);
  c.input.relative_velocity = {0.3, -0.2, 0.1};
  c.input.omega_i = {1e5, 2e5, -1e5};
  c.input.omega_j = {-3e5, 1e5, 2e5};
  c.delta_C = w > 0.0 ? jkr_scales(c.pair.E_eff, w, c.input.effective_radius).delta_C : 0.0;
  return c;
}
// Springs well above every limit, in arbitrary (not tangent) directions.
FullHistory overloaded_history() {
  FullHistory h;
  h.touch = true;
  h.sliding = {3e-8, -1e-8, 2e-8};
  h.rolling = {-1e-7, 2e-7, 4e-8};
  h.twisting = 5.0;
  return h;
}
}  // namespace

TEST(EdgeValues, ZeroOverlap) {
  RandomContact c = edge_contact(0.03, 0.5);
  const JkrScales s = jkr_scales(c.pair.E_eff, c.pair.w, c.input.effective_radius);
  const Evaluation fresh = run(c);  // snap-in (3.1)
  ASSERT_TRUE(check_state(c, fresh));
  EXPECT_TRUE(fresh.out.touching);
  EXPECT_NEAR(fresh.out.elastic_normal_force / s.F_C, -8.0 / 9.0, 1e-12);
  c.history = overloaded_history();
  ASSERT_TRUE(check_state(c, run(c)));
  RandomContact hertz = edge_contact(0.0, 0.5);  // D7: δ = 0 is not a contact
  hertz.history = overloaded_history();
  const Evaluation h = run(hertz);
  ASSERT_TRUE(check_state(hertz, h));
  EXPECT_FALSE(h.out.touching);
  EXPECT_FALSE(h.after.touch);  // the host's flag, and the history zeroed (the pair was touching)
  EXPECT_EQ(norm2(h.after.sliding), 0.0);
  EXPECT_EQ(norm2(h.after.rolling), 0.0);
  EXPECT_EQ(h.after.twisting, 0.0);
}

TEST(EdgeValues, OverlapAtMinusDeltaC) {
  // At the break overlap to the last bit the outcome depends on the rounding of δ_C (the host's
  // break_overlap and the core's may differ by an ulp, e.g. when one is constant-folded): either the
  // contact breaks cleanly or it is alive with the separation force. 1e-14 beyond it always breaks.
  for (BreakRule rule : {BreakRule::neck, BreakRule::pulloff}) {
    RandomContact c = edge_contact(0.03, 0.5);
    c.rules.break_rule = rule;
    const double F_C = jkr_scales(c.pair.E_eff, c.pair.w, c.input.effective_radius).F_C;
    const double F_break = rule == BreakRule::neck ? -5.0 / 9.0 : -1.0;
    const double d_break = break_overlap(c.pair.E_eff, c.pair.w, c.input.effective_radius, rule);
    int alive = 0, broken = 0;
    double delta = d_break * (1.0 + 1.2e-15);  // about 5 ulps beyond, then 24 ulps inwards
    for (int k = 0; k < 24; ++k, delta = std::nextafter(delta, 0.0)) {
      c.history = overloaded_history();
      c.input.overlap = delta;
      const Evaluation r = run(c);
      ASSERT_TRUE(check_state(c, r)) << k;
      if (r.out.touching) {
        ++alive;
        EXPECT_NEAR(r.out.elastic_normal_force / F_C, F_break, 1e-6) << k;
      } else {
        ++broken;
        EXPECT_FALSE(r.after.touch);  // the host's flag, and the history zeroed
        EXPECT_EQ(norm2(r.after.sliding), 0.0);
        EXPECT_EQ(norm2(r.after.rolling), 0.0);
        EXPECT_EQ(r.after.twisting, 0.0);
      }
    }
    EXPECT_GT(alive, 0);
    EXPECT_GT(broken, 0);
    c.history = overloaded_history();
    c.input.overlap = d_break * (1.0 + 1e-14);
    EXPECT_FALSE(run(c).out.touching);
    c.history = FullHistory{};
    c.input.overlap = d_break * (1.0 - 1e-14);  // never touched: nothing, however close
    EXPECT_FALSE(run(c).out.touching);
  }
}

TEST(EdgeValues, RatioJustBelowMinusOneIsClamped) {
  // (2.7) in ov form and the loop's dimensional form, a few ulps beyond the separation point.
  RandomContact c = edge_contact(0.03, 0.5);
  const JkrScales s = jkr_scales(c.pair.E_eff, c.pair.w, c.input.effective_radius);
  const double dC3 = critical_overlap_cubed(c.pair.E_eff, c.pair.w, c.input.effective_radius);
  double ov = -1.0, delta = -s.delta_C;
  for (int k = 0; k < 8; ++k) {
    ov = std::nextafter(ov, -2.0);
    delta = std::nextafter(delta, -1.0);
    EXPECT_EQ(contact_radius_ratio(ov), contact_radius_ratio(-1.0));
    const double a = jkr_contact_radius(delta, dC3, c.input.effective_radius);
    ASSERT_TRUE(std::isfinite(a));
    EXPECT_NEAR(a / (std::pow(6.0, -2.0 / 3.0) * s.a0), 1.0, 1e-7);
  }
}

TEST(EdgeValues, StoppedContactWithLoadedSpringsKeepsItsTorques) {
  // v_S = 0 and v_L = 0 (everything at rest) with springs over their limits: the torques are the limits,
  // never NaN (12.1), and the twisting torque keeps the spring's sign at Ω_T = 0 (12.7).
  for (double e : {0.5, 1.0}) {
    RandomContact c = edge_contact(0.03, e);
    c.input.overlap = c.delta_C;
    c.input.relative_velocity = {0.0, 0.0, 0.0};
    c.input.omega_i = {0.0, 0.0, 0.0};
    c.input.omega_j = {0.0, 0.0, 0.0};
    c.history = overloaded_history();
    const Evaluation r = run(c);
    ASSERT_TRUE(check_state(c, r));
    const Limits l = limits_of(c, r.out);
    EXPECT_NEAR(r.out.tangential_force / l.F_crit, 1.0, 1e-12);
    EXPECT_NEAR(r.out.rolling_torque / l.M_roll, 1.0, 1e-12);
    EXPECT_NEAR(r.out.twisting_torque / l.M_twist, 1.0, 1e-12);
    EXPECT_LT(dot(r.out.torque_i, c.input.normal), 0.0);  // spring +5 -> torque -M_t,crit
    // Again at rest: nothing changes.
    c.history = r.after;
    const Evaluation again = run(c);
    EXPECT_NEAR(norm(again.out.torque_i - r.out.torque_i) / norm(r.out.torque_i), 0.0, 1e-12);
    EXPECT_NEAR(norm(again.out.force_i - r.out.force_i) / norm(r.out.force_i), 0.0, 1e-12);
  }
}

TEST(EdgeValues, GrazingContacts) {
  // Tiny overlaps (down to the smallest subnormal) with fast tangential motion and loaded springs, for
  // JKR and Hertz; then the same contact pressed in: still finite and within limits.
  for (double w : {0.0, 0.03}) {
    for (double delta : {std::numeric_limits<double>::denorm_min(), 1e-300, 1e-200, 1e-30, 1e-18}) {
      RandomContact c = edge_contact(w, 0.3);
      c.input.relative_velocity = {10.0, -3.0, 1e-3};  // mostly tangential
      c.history = overloaded_history();
      c.input.overlap = delta;
      Evaluation r = run(c);
      ASSERT_TRUE(check_state(c, r)) << "w = " << w << ", δ = " << delta;
      EXPECT_TRUE(r.out.touching);
      c.history = r.after;
      c.input.overlap = 1e-8;
      r = run(c);
      ASSERT_TRUE(check_state(c, r)) << "pressed after grazing, w = " << w << ", δ = " << delta;
      c.history = r.after;
      c.input.overlap = -delta;
      r = run(c);
      ASSERT_TRUE(check_state(c, r)) << "leaving, w = " << w << ", δ = " << delta;
      EXPECT_EQ(r.out.touching, w > 0.0);
    }
  }
}

TEST(EdgeValues, ZeroWorkOfAdhesionAndUnitRestitutionExactly) {
  for (double w : {0.0, 0.03}) {
    for (double e : {1.0, 0.05}) {
      RandomContact c = edge_contact(w, e);
      c.history = overloaded_history();
      for (double delta : {1e-9, 1e-7, 0.5e-6}) {
        c.input.overlap = delta;
        const Evaluation r = run(c);
        ASSERT_TRUE(check_state(c, r)) << "w = " << w << ", e = " << e << ", δ = " << delta;
        EXPECT_TRUE(r.out.touching);
        if (e == 1.0) { EXPECT_EQ(r.out.normal_force, r.out.elastic_normal_force); }
        if (w == 0.0) { EXPECT_EQ(r.out.elastic_normal_force, hertz_force(c.pair.E_eff, r.out.contact_radius, delta)); }
      }
    }
  }
}

TEST(EdgeValues, ExtremeStoredSpringsAreClampedNotLost) {
  // Springs whose squared lengths overflow (1e200) or underflow (1e-200): the clamps must still give
  // the limits in the spring's direction, not zero or NaN (norm_scaled path of the core).
  for (double size : {1e200, 1e-200}) {
    RandomContact c = edge_contact(0.03, 0.5);
    c.input.overlap = c.delta_C;
    c.input.relative_velocity = {0.0, 0.0, 0.0};
    c.input.omega_i = {0.0, 0.0, 0.0};
    c.input.omega_j = {0.0, 0.0, 0.0};
    const Vec3 t = Vec3{0.0, 0.8, -0.6};  // ⊥ n = (0, 0.6, 0.8)
    c.history.touch = true;
    c.history.sliding = t * size;
    c.history.rolling = t * size;
    c.history.twisting = size;
    const Evaluation r = run(c);
    ASSERT_TRUE(check_state(c, r)) << size;
    const Limits l = limits_of(c, r.out);
    if (size > 1.0) {
      EXPECT_NEAR(r.out.tangential_force / l.F_crit, 1.0, 1e-12);
      EXPECT_NEAR(r.out.rolling_torque / l.M_roll, 1.0, 1e-12);
      EXPECT_NEAR(r.out.twisting_torque / l.M_twist, 1.0, 1e-12);
      const Vec3 F_S = r.out.force_i - c.input.normal * dot(r.out.force_i, c.input.normal);
      EXPECT_LT(norm(F_S / l.F_crit + t), 1e-9);  // opposes the spring
      EXPECT_NEAR(norm(r.after.rolling) / (c.pair.theta * c.input.effective_radius), 1.0, 1e-12);
    } else {
      EXPECT_NEAR(norm(r.after.sliding / size), 1.0, 1e-12);  // tiny springs keep their length
      EXPECT_NEAR(norm(r.after.rolling / size), 1.0, 1e-12);
    }
  }
}

TEST(EdgeValues, VanishinglySmallAdhesionIsHertz) {
  // w > 0 but so small that δ_C³ underflows: no 0/0 at δ = 0, and the Hertz result (D7).
  for (double w : {1e-150, 1e-200, 1e-300}) {
    for (double delta : {0.0, 1e-12, 1e-9}) {
      RandomContact c = edge_contact(0.03, 0.5);
      c.pair.w = w;  // directly: mix() would square w and underflow to w = 0 itself
      derive_constants(c.pair);
      c.delta_C = 0.0;
      c.history = overloaded_history();
      c.input.overlap = delta;
      const Evaluation r = run(c);
      ASSERT_TRUE(finite(r.out)) << w << " " << delta;
      if (delta > 0.0) {
        RandomContact h = c;
        h.pair.w = 0.0;
        const Evaluation hertz = run(h);
        EXPECT_NEAR(r.out.elastic_normal_force / hertz.out.elastic_normal_force, 1.0, 1e-12) << w << " " << delta;
        EXPECT_NEAR(r.out.contact_radius / hertz.out.contact_radius, 1.0, 1e-12) << w << " " << delta;
      }
    }
  }
}
