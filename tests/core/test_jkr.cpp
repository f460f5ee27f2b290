// JKR normal force (physics.md §2), the closed-form inversion (2.7), the Hertz branch (D7) and the
// formation/break hysteresis (§3, D1).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/contact.hpp"
#include "test_support.hpp"

using namespace adpack::core;
using namespace adpack::core::testing;

namespace {
using NormalOnly = Effects<true, false, false, false, false>;

// Residual of (2.2) relative to the size of its two terms (the scale on which x is determined).
double relative_residual(double ov) {
  const double x = contact_radius_ratio(ov);
  const double t1 = cbrt_6 * 2.0 * x * x, t2 = cbrt_6 * (4.0 / 3.0) * std::sqrt(x);
  return std::fabs(t1 - t2 - ov) / (t1 + t2);
}
}  // namespace

TEST(JkrCharacteristicPoints, TableOfSection2) {
  struct Point {
    const char* name;
    double ov, x, force_ratio;
  };
  const Point points[] = {
      {"separation", -1.0, std::pow(6.0, -2.0 / 3.0), -5.0 / 9.0},
      {"max tension", -std::pow(3.0, -2.0 / 3.0), std::pow(2.0, -2.0 / 3.0), -1.0},
      {"first touch", 0.0, std::pow(2.0 / 3.0, 2.0 / 3.0), -8.0 / 9.0},
      {"equilibrium", 2.0 / 3.0 * std::cbrt(6.0), 1.0, 0.0},
  };
  for (const Point& p : points) {
    const double x = contact_radius_ratio(p.ov);
    EXPECT_NEAR(x, p.x, 1e-12) << p.name;
    EXPECT_NEAR(jkr_force_ratio(x), p.force_ratio, 1e-12) << p.name;
    EXPECT_NEAR(overlap_ratio(p.x), p.ov, 1e-12) << p.name;
  }
  EXPECT_NEAR(-std::pow(3.0, -2.0 / 3.0), -0.480750, 1e-6);
  EXPECT_NEAR(2.0 / 3.0 * std::cbrt(6.0), 1.211414, 1e-6);
}

TEST(JkrInversion, ResidualBelow1e12OverTheWholeRange) {
  std::vector<double> ovs;
  for (int k = 0; k <= 4000; ++k) ovs.push_back(std::pow(10.0, -6.0 + 12.0 * k / 4000.0));          // 1e-6 .. 1e6
  for (int k = 0; k <= 4000; ++k) ovs.push_back(-std::pow(10.0, -6.0 * k / 4000.0));                // -1 .. -1e-6
  for (int k = 0; k <= 4000; ++k) ovs.push_back(-1.0 + std::pow(10.0, -15.0 + 15.0 * k / 4000.0));  // dense near -1
  for (int k = 0; k <= 4000; ++k) ovs.push_back(-1.0 + 2.0 * k / 4000.0);                           // uniform -1 .. 1
  ovs.push_back(0.0);
  ovs.push_back(1e6);
  double worst = 0.0, worst_ov = 0.0;
  for (double ov : ovs) {
    const double r = relative_residual(ov);
    ASSERT_TRUE(std::isfinite(r)) << "ov = " << ov;
    if (r > worst) {
      worst = r;
      worst_ov = ov;
    }
  }
  std::cout << "[ measured ] worst relative residual of (2.2): " << worst << " at ov = " << worst_ov << "\n";
  EXPECT_LT(worst, 1e-12);
}

TEST(JkrInversion, PhysicalBranchAndMonotone) {
  double previous = contact_radius_ratio(-1.0);
  EXPECT_GE(previous, std::pow(6.0, -2.0 / 3.0) * (1.0 - 1e-15));
  for (int k = 1; k <= 20000; ++k) {
    const double ov = -1.0 + 1e-3 * k;  // up to 19
    const double x = contact_radius_ratio(ov);
    EXPECT_GT(x, previous) << "ov = " << ov;
    previous = x;
  }
}

TEST(JkrInversion, ClampAtAndBelowMinusOne) {
  const double at = contact_radius_ratio(-1.0);
  EXPECT_TRUE(std::isfinite(at));
  EXPECT_EQ(contact_radius_ratio(std::nextafter(-1.0, -2.0)), at);
  EXPECT_EQ(contact_radius_ratio(-1.5), at);
  EXPECT_EQ(contact_radius_ratio(-1e300), at);
  EXPECT_EQ(contact_radius_ratio(-std::numeric_limits<double>::infinity()), at);
  // Just above -1 the root is close to 6^{-2/3} (square-root singularity, 12.3) and finite.
  const double above = contact_radius_ratio(std::nextafter(-1.0, 0.0));
  EXPECT_TRUE(std::isfinite(above));
  EXPECT_NEAR(above, at, 1e-7);
}

TEST(JkrInversion, DimensionalFormUsedByTheContactLoopAgrees) {
  // jkr_contact_radius (one cube root, δ_C³ only) against (2.7) in ov form times a0, over the range.
  for (double w : {1e-6, 0.03, 0.5}) {
    const double E = 5.4945e8, R = 5e-7;
    const JkrScales s = jkr_scales(E, w, R);
    const double dC3 = critical_overlap_cubed(E, w, R);
    EXPECT_NEAR(std::cbrt(dC3) / s.delta_C, 1.0, 1e-15);
    EXPECT_NEAR(dC3 / (std::pow(s.a0, 6) / (48.0 * R * R * R)), 1.0, 1e-14);  // δ_C = a0²/(2·6^{1/3} R)
    double worst = 0.0;
    for (int k = 0; k <= 3000; ++k) {
      const double ov = k < 1000 ? -1.0 + std::pow(10.0, -15.0 + 15.0 * k / 1000.0)
                                 : std::pow(10.0, -6.0 + 12.0 * (k - 1000) / 2000.0);
      const double a_loop = jkr_contact_radius(ov * s.delta_C, dC3, R);
      const double a_ref = contact_radius_ratio(ov) * s.a0;
      worst = std::max(worst, std::fabs(a_loop / a_ref - 1.0));
      // F_ne from (2.4) with the loop's a against F_C (2.1) with x = a/a0 of the same a.
      const double x = a_loop / s.a0;
      const double F_loop = 4.0 / 3.0 * E * std::pow(a_loop, 3) / R - jkr_adhesive_force(E, w, a_loop);
      EXPECT_NEAR(F_loop / s.F_C, jkr_force_ratio(x), 1e-12 * (4 * x * x * x + 4 * std::pow(x, 1.5))) << ov;
      EXPECT_NEAR(jkr_adhesive_force(E, w, a_loop) / (4.0 * s.F_C * std::pow(x, 1.5)), 1.0, 1e-13);  // = k_R (6.4)
    }
    // Away from the square-root point ov = -1 (where a is ill-conditioned in δ) the two agree to rounding.
    EXPECT_LT(worst, 2e-7) << "w = " << w;
    for (int k = 1000; k <= 3000; k += 7) {
      const double ov = std::pow(10.0, -6.0 + 12.0 * (k - 1000) / 2000.0);
      EXPECT_NEAR(jkr_contact_radius(ov * s.delta_C, dC3, R) / (contact_radius_ratio(ov) * s.a0), 1.0, 1e-13) << ov;
    }
    // Clamp: at and beyond -δ_C the loop's radius is the separation radius 6^{-2/3} a0, finite.
    for (double ov : {-1.0, -1.0 - 1e-12, -2.0, -1e6}) {
      const double a = jkr_contact_radius(ov * s.delta_C, dC3, R);
      ASSERT_TRUE(std::isfinite(a)) << ov;
      EXPECT_NEAR(a / (std::pow(6.0, -2.0 / 3.0) * s.a0), 1.0, 1e-7) << ov;
    }
  }
  // δ_C³ -> 0 (w underflowing) is the Hertz radius.
  EXPECT_NEAR(jkr_contact_radius(1e-9, 0.0, 5e-7) / std::sqrt(5e-7 * 1e-9), 1.0, 1e-15);
}

TEST(JkrNewton, AgreesWithTheClosedFormFromStartsOnTheBranch) {
  // (2.8) from a start u0 = (1 + eps) u* (u* = sqrt of (2.7)) over the whole range of δ: it returns the
  // root to rounding, or 0 (then the loop uses (2.7)); it may give up only next to the break point or from
  // a start far from the root.
  for (double w : {1e-6, 0.03, 0.5}) {
    const double E = 5.4945e8, R = 5e-7;
    const JkrScales s = jkr_scales(E, w, R);
    const double dC3 = critical_overlap_cubed(E, w, R);
    const double c = std::sqrt(2.0 * pi * w / E);
    double worst = 0.0;
    int gave_up_near = 0;
    for (int k = 0; k <= 2000; ++k) {
      const double ov =
          k < 500 ? -1.0 + std::pow(10.0, -12.0 + 12.0 * k / 500.0) : std::pow(10.0, -6.0 + 12.0 * (k - 500) / 1500.0);
      const double delta = ov * s.delta_C;
      const double u_star = std::sqrt(jkr_contact_radius(delta, dC3, R));
      for (double eps : {0.0, 1e-12, -1e-8, 1e-5, -1e-3, 3e-2, 0.3, 2.0}) {
        const double u = jkr_root_from_previous(delta, c, R, u_star * (1.0 + eps));
        if (u == 0.0) {
          EXPECT_TRUE(ov < -0.99 || std::fabs(eps) > 1e-2) << "ov " << ov << " eps " << eps;
          gave_up_near += ov < -0.99;
          continue;
        }
        // the closed form itself is accurate to ~3e-15 in a; in u that is half
        worst = std::max(worst, std::fabs(u / u_star - 1.0));
        ASSERT_LT(std::fabs(u / u_star - 1.0), ov > -0.9 ? 4e-15 : 1e-9) << "ov " << ov << " eps " << eps;
      }
    }
    EXPECT_GT(worst, 0.0);  // not the same arithmetic as (2.7): this test compares two methods
    EXPECT_GT(gave_up_near, 0) << "next to ov = -1 the slope test or the step limit must hand over to (2.7)";
  }
}

TEST(JkrNewton, ResidualOfTheQuarticAtRounding) {
  // (2.4) at the returned root: δ - (a²/R - sqrt(2π w a/E)) against the size of the terms, at most a few
  // ulps, and never worse than the closed form's.
  const double E = 5.4945e8, w = 0.03, R = 5e-7;
  const JkrScales s = jkr_scales(E, w, R);
  const double dC3 = critical_overlap_cubed(E, w, R);
  const double c = std::sqrt(2.0 * pi * w / E);
  auto residual = [&](double delta, double u) {
    const double t1 = u * u * u * u / R, t2 = c * u;
    return std::fabs(delta - (t1 - t2)) / (t1 + t2 + std::fabs(delta));
  };
  double worst_newton = 0.0, worst_closed = 0.0;
  for (int k = 0; k <= 1000; ++k) {
    const double delta = s.delta_C * (-0.9 + 1e3 * std::pow(k / 1000.0, 3));
    const double u_closed = std::sqrt(jkr_contact_radius(delta, dC3, R));
    const double u = jkr_root_from_previous(delta, c, R, u_closed * (1.0 + 1e-3));
    ASSERT_GT(u, 0.0) << delta / s.delta_C;
    worst_newton = std::max(worst_newton, residual(delta, u));
    worst_closed = std::max(worst_closed, residual(delta, u_closed));
  }
  EXPECT_LT(worst_newton, 1e-15);
  EXPECT_LE(worst_newton, worst_closed);
}

TEST(JkrNewton, HandsOverToTheClosedFormWhenItCannotVouch) {
  const double E = 5.4945e8, w = 0.03, R = 5e-7;
  const JkrScales s = jkr_scales(E, w, R);
  const double c = std::sqrt(2.0 * pi * w / E);
  const double delta = 0.5 * s.delta_C;
  EXPECT_EQ(jkr_root_from_previous(delta, c, R, 0.0), 0.0);  // a new contact
  EXPECT_EQ(jkr_root_from_previous(delta, c, R, -1e-4), 0.0);
  EXPECT_EQ(jkr_root_from_previous(delta, c, R, std::numeric_limits<double>::quiet_NaN()), 0.0);
  // a start on the unstable branch (g' = 4u³ - cR < 0): u³ < cR/4
  EXPECT_EQ(jkr_root_from_previous(delta, c, R, 0.5 * std::cbrt(c * R / 4.0)), 0.0);
  // a start a million times too large needs more than the step limit
  const double u_star = std::sqrt(jkr_contact_radius(delta, critical_overlap_cubed(E, w, R), R));
  EXPECT_EQ(jkr_root_from_previous(delta, c, R, 1e6 * u_star), 0.0);
}

TEST(JkrNewton, ContactLoopFollowsTheClosedFormThroughACollision) {
  // An adhesive head-on collision with damping, in the loop: the history's root (2.8) against the same
  // run with the root slot cleared before every step (so that each step uses (2.7)); forces agree to
  // rounding and the stored root is sqrt(a).
  using Fx = Effects<true, true, false, false, false>;
  const PairParameters p = same_material(worked_example_material(0.5), DampingRule::exact);
  const double R = 0.5 * worked_example_radius;
  const JkrScales s = jkr_scales(p.E_eff, p.w, R);
  double h_newton[Fx::history_size] = {}, h_closed[Fx::history_size] = {};
  bool touching = false;
  const double v = 0.05, dt = 2e-10;
  double worst = 0.0, F_scale = 0.0;
  int steps_alive = 0;
  for (int k = 0; k < 4000; ++k) {
    // δ(t): in at v, out at v after 2000 steps (a triangle through compression to the neck)
    const double t = k * dt;
    const double delta = -0.2 * s.delta_C + v * (k < 2000 ? t : (4000 - k) * dt) -
                         (k >= 2000 ? 0.5 * s.delta_C * (k - 2000) / 2000.0 : 0.0);
    ContactInput in = resting_pair({0, 0, 1}, delta, worked_example_radius, 1e-14, dt);
    in.relative_velocity = {0.0, 0.0, k < 2000 ? v : -v};
    in.was_touching = touching;
    h_closed[Fx::root_slot] = 0.0;
    const ContactOutput a = compute_contact<Fx>(in, p, ContactRules{}, h_newton);
    const ContactOutput b = compute_contact<Fx>(in, p, ContactRules{}, h_closed);
    ASSERT_EQ(a.touching, b.touching) << k;
    touching = a.touching;
    if (!a.touching) continue;
    ++steps_alive;
    F_scale = std::max(F_scale, std::fabs(b.normal_force));
    worst = std::max(worst, std::fabs(a.normal_force - b.normal_force));
    EXPECT_NEAR(a.contact_radius / b.contact_radius, 1.0, 1e-14) << k;
    EXPECT_EQ(h_newton[Fx::root_slot] * h_newton[Fx::root_slot], a.contact_radius) << k;
  }
  EXPECT_GT(steps_alive, 3000);
  EXPECT_LT(worst, 1e-13 * F_scale);
  EXPECT_GT(F_scale, 0.5 * s.F_C);
}

TEST(JkrForms, ContactLoopForceIsTheJkrForceOfItsRadius) {
  // compute_contact forms F_ne by (2.9), (4/3) E a (δ - c u/2), which is (2.4) only at the root of (2.8):
  // against F_C (2.1) of x = a/a0 over the physical branch, for a new contact (the root by (2.7)) and for a
  // continuing one (the root by (2.8) from a previous root 1e-4 and 1e-9 off).
  using Fx = Effects<true, false, false, false, false>;
  const PairParameters p = same_material(worked_example_material(), DampingRule::exact);
  const double R = 0.5 * worked_example_radius;
  const JkrScales s = jkr_scales(p.E_eff, p.w, R);
  for (int k = 0; k <= 600; ++k) {
    const double ov =
        k < 200 ? -1.0 + std::pow(10.0, -6.0 + 6.0 * k / 200.0) : std::pow(10.0, -3.0 + 7.0 * (k - 200) / 400.0);
    ContactInput in = resting_pair({0, 0, 1}, ov * s.delta_C, worked_example_radius, 1e-14, 1e-10);
    in.was_touching = true;
    const double u_root = std::sqrt(jkr_contact_radius(in.overlap, critical_overlap_cubed(p.E_eff, p.w, R), R));
    for (double start : {0.0, 1.0 + 1e-4, 1.0 - 1e-9}) {
      double history[Fx::history_size] = {};
      history[Fx::root_slot] = start * u_root;
      const ContactOutput out = compute_contact<Fx>(in, p, ContactRules{}, history);
      ASSERT_TRUE(out.touching) << ov;
      const double x = out.contact_radius / s.a0;
      EXPECT_NEAR(out.elastic_normal_force / s.F_C, jkr_force_ratio(x), 1e-12 * (4 * x * x * x + 4 * std::pow(x, 1.5)))
          << "ov " << ov << " start " << start;
      EXPECT_NEAR(x, contact_radius_ratio(ov), 1e-9 * contact_radius_ratio(ov)) << ov;
    }
  }
}

TEST(JkrInversion, LargeOverlapsReachTheHertzLimit) {
  // For ov -> infinity (2.2) becomes δ/δ_C = 6^{1/3} 2 x²; x must stay finite up to the overflow region.
  for (double ov : {1e8, 1e12, 1e20, 1e29, 1e31, 1e100, 1e200, 1e300}) {
    const double x = contact_radius_ratio(ov);
    ASSERT_TRUE(std::isfinite(x)) << ov;
    EXPECT_NEAR(x / std::sqrt(ov / (2.0 * cbrt_6)), 1.0, 2.0 * std::pow(ov, -0.75) + 1e-15) << ov;
  }
}

TEST(JkrForms, DimensionalFormsEqualScaledForms) {
  // (2.4) against (2.1)-(2.3) for physical parameters and x across the physical branch.
  const double E = 5.4945e8, w = 0.03, R = 5e-7;
  const JkrScales s = jkr_scales(E, w, R);
  EXPECT_NEAR(s.a0 * s.a0 * s.a0 / (3.0 * s.F_C * R / E), 1.0, 1e-14);                          // (2.5)
  EXPECT_NEAR(s.delta_C / std::cbrt(27.0 * pi * pi / 64.0 * w * w * R / (E * E)), 1.0, 1e-14);  // (2.5)
  for (int k = 0; k <= 200; ++k) {
    const double x = std::pow(6.0, -2.0 / 3.0) * std::pow(1e3, k / 200.0);
    const double a = x * s.a0;
    const double F_dim_1 = 4.0 * E * a * a * a / (3.0 * R), F_dim_2 = std::sqrt(8.0 * pi * w * E * a * a * a);
    const double d_dim_1 = a * a / R, d_dim_2 = std::sqrt(2.0 * pi * w * a / E);
    EXPECT_NEAR(s.F_C * jkr_force_ratio(x), F_dim_1 - F_dim_2, 1e-13 * (F_dim_1 + F_dim_2)) << x;
    EXPECT_NEAR(s.delta_C * overlap_ratio(x), d_dim_1 - d_dim_2, 1e-13 * (d_dim_1 + d_dim_2)) << x;
    // (2.6): the load-controlled inverse gives back a from F.
    const double F = s.F_C * jkr_force_ratio(x);
    if (x >= std::pow(2.0, -2.0 / 3.0)) {
      const double a3 = 3.0 * R / (4.0 * E) *
                        (F + 3.0 * pi * w * R + std::sqrt(6.0 * pi * w * R * F + std::pow(3.0 * pi * w * R, 2)));
      EXPECT_NEAR(std::cbrt(a3) / a, 1.0, 1e-9) << x;
    }
  }
}

TEST(JkrForms, WorkedExampleScales) {
  // physics.md §9.3 worked example.
  const PairParameters p = same_material(worked_example_material(), DampingRule::exact);
  const JkrScales s = jkr_scales(p.E_eff, p.w, 0.5 * worked_example_radius);
  EXPECT_NEAR(s.F_C, 7.0686e-8, 1e-12);
  EXPECT_NEAR(s.a0, 5.7787e-8, 1e-12);
  EXPECT_NEAR(s.delta_C, 1.8377e-9, 1e-13);
}

TEST(HertzLimit, VanishingAdhesionApproachesTheHertzBranch) {
  const double R = 5e-7, m = 5.236e-15, delta = 1e-8;
  const ContactInput in = resting_pair({0, 0, 1}, delta, 2 * R, 2 * m, 1e-10);
  PairParameters p = same_material(worked_example_material(), DampingRule::exact);
  const double E = p.E_eff;
  p.w = 0.0;
  HistoryBuffer<NormalOnly> h0{};
  bool touching0 = false;
  const ContactOutput hertz = host_step<NormalOnly>(in, p, ContactRules{}, h0.data(), touching0);
  ASSERT_TRUE(hertz.touching);
  EXPECT_NEAR(hertz.elastic_normal_force, 4.0 / 3.0 * E * std::sqrt(R) * std::pow(delta, 1.5),
              1e-14 * hertz.elastic_normal_force);
  EXPECT_NEAR(hertz.contact_radius, std::sqrt(R * delta), 1e-15 * hertz.contact_radius);
  // Expanding (2.4) in ε = sqrt(2π w/E) at fixed δ: the O(ε) terms of F cancel, leaving
  // F_JKR - F_Hertz = -π w R + O(ε³), and a - sqrt(Rδ) = R ε / (2 (Rδ)^{1/4}) + O(ε³).
  const double a_H = hertz.contact_radius;
  for (double w : {1e-6, 1e-8, 1e-10, 1e-12}) {
    p.w = w;
    derive_constants(p);
    HistoryBuffer<NormalOnly> h{};
    bool touching = false;
    const ContactOutput jkr = host_step<NormalOnly>(in, p, ContactRules{}, h.data(), touching);
    const double eps = std::sqrt(2.0 * pi * w / E);
    EXPECT_NEAR((hertz.elastic_normal_force - jkr.elastic_normal_force) / (pi * w * R), 1.0, 1e-2) << "w = " << w;
    EXPECT_NEAR((jkr.contact_radius - a_H) / (R * eps / (2.0 * std::sqrt(a_H))), 1.0, 1e-2) << "w = " << w;
  }
}

TEST(HertzLimit, ZeroAdhesionTouchesOnlyUnderCompression) {
  PairParameters p = same_material(worked_example_material(), DampingRule::exact);
  p.w = 0.0;
  HistoryBuffer<NormalOnly> h{};
  bool touching = true;  // even a touching pair
  ContactInput in = resting_pair({1, 0, 0}, 0.0, 1e-6, 1e-14, 1e-10);
  EXPECT_FALSE((host_step<NormalOnly>(in, p, ContactRules{}, h.data(), touching).touching));
  EXPECT_FALSE(touching);
  in.overlap = -1e-12;
  EXPECT_FALSE((host_step<NormalOnly>(in, p, ContactRules{}, h.data(), touching).touching));
  EXPECT_EQ(break_overlap(p.E_eff, 0.0, 5e-7, BreakRule::neck), 0.0);
}

TEST(Hysteresis, FormationNeckingAndBreakNeckRule) {
  const PairParameters p = same_material(worked_example_material(), DampingRule::exact);
  const double R = 0.5 * worked_example_radius;
  const JkrScales s = jkr_scales(p.E_eff, p.w, R);
  HistoryBuffer<NormalOnly> h{};
  bool touching = false;  // the host's flag
  ContactInput in = resting_pair({0, 1, 0}, -0.5 * s.delta_C, worked_example_radius, 1e-14, 1e-10);
  // (3.1) approach: no force at δ < 0.
  ContactOutput o = host_step<NormalOnly>(in, p, ContactRules{}, h.data(), touching);
  EXPECT_FALSE(o.touching);
  EXPECT_EQ(o.normal_force, 0.0);
  EXPECT_FALSE(touching);
  // Snap-in at δ = 0: -8/9 F_C.
  in.overlap = 0.0;
  o = host_step<NormalOnly>(in, p, ContactRules{}, h.data(), touching);
  EXPECT_TRUE(o.touching);
  EXPECT_EQ(o.state, 1);
  EXPECT_NEAR(o.normal_force / s.F_C, -8.0 / 9.0, 1e-12);
  EXPECT_NEAR(o.force_i.y / s.F_C, 8.0 / 9.0, 1e-12);  // attraction pulls i towards j (+n)
  EXPECT_TRUE(touching);
  // (3.2) necking: alive down to just above -δ_C, F -> -5/9 F_C.
  in.overlap = -0.5 * s.delta_C;
  o = host_step<NormalOnly>(in, p, ContactRules{}, h.data(), touching);
  EXPECT_TRUE(o.touching);
  EXPECT_EQ(o.state, 2);
  in.overlap = -s.delta_C * (1.0 - 1e-12);
  o = host_step<NormalOnly>(in, p, ContactRules{}, h.data(), touching);
  EXPECT_TRUE(o.touching);
  EXPECT_NEAR(o.normal_force / s.F_C, -5.0 / 9.0, 1e-5);
  // Break at δ = -δ_C (here 1e-14 beyond it: whether δ = -δ_C to the last bit breaks depends on how
  // δ_C was rounded by the caller, see EdgeValues in test_property): zero force, history zeroed.
  in.overlap = -s.delta_C * (1.0 + 1e-14);
  o = host_step<NormalOnly>(in, p, ContactRules{}, h.data(), touching);
  EXPECT_FALSE(o.touching);
  EXPECT_EQ(o.normal_force, 0.0);
  EXPECT_FALSE(touching);
  EXPECT_NEAR(break_overlap(p.E_eff, p.w, R, BreakRule::neck), -s.delta_C, 1e-15 * s.delta_C);
}

TEST(Hysteresis, PulloffRuleBreaksAtMaximumTension) {
  const PairParameters p = same_material(worked_example_material(), DampingRule::exact);
  const double R = 0.5 * worked_example_radius;
  const JkrScales s = jkr_scales(p.E_eff, p.w, R);
  ContactRules rules;
  rules.break_rule = BreakRule::pulloff;
  const double d_break = break_overlap(p.E_eff, p.w, R, BreakRule::pulloff);
  EXPECT_NEAR(d_break / s.delta_C, -0.480750, 1e-6);
  HistoryBuffer<NormalOnly> h{};
  bool touching = true;  // a touching pair
  ContactInput in = resting_pair({0, 0, 1}, d_break * (1.0 - 1e-9), worked_example_radius, 1e-14, 1e-10);
  ContactOutput o = host_step<NormalOnly>(in, p, rules, h.data(), touching);
  EXPECT_TRUE(o.touching);
  EXPECT_NEAR(o.normal_force / s.F_C, -1.0, 1e-9);  // (9.8): F = -F_C at the pull-off point
  in.overlap = d_break * (1.0 + 1e-14);
  o = host_step<NormalOnly>(in, p, rules, h.data(), touching);
  EXPECT_FALSE(o.touching);
  EXPECT_FALSE(touching);
}

TEST(Hysteresis, MaxSeparationIsTheBreakDistance) {
  // What a host adds to its neighbour cutoff (§3, 12.9): δ_C (neck), 0.480750 δ_C (pulloff), 0 for w = 0.
  const PairParameters p = same_material(worked_example_material(), DampingRule::exact);
  const double R = 0.5 * worked_example_radius;
  const JkrScales s = jkr_scales(p.E_eff, p.w, R);
  EXPECT_NEAR(max_separation(p.E_eff, p.w, R, BreakRule::neck) / s.delta_C, 1.0, 1e-15);
  EXPECT_NEAR(max_separation(p.E_eff, p.w, R, BreakRule::pulloff) / s.delta_C, 0.480750, 1e-6);
  EXPECT_EQ(max_separation(p.E_eff, 0.0, R, BreakRule::neck), 0.0);
  EXPECT_NEAR(s.delta_C, 1.8377e-9, 1e-13);
}

TEST(Hysteresis, SingleDoesNotModifyHistory) {
  using All = Effects<true, true, true, true, true>;
  const PairParameters p = same_material(worked_example_material(0.5), DampingRule::exact);
  const JkrScales s = jkr_scales(p.E_eff, p.w, 5e-7);
  ContactInput in = resting_pair({0, 0, 1}, 0.3 * s.delta_C, 1e-6, 1e-14, 1e-9);
  in.relative_velocity = {0.01, 0.02, 0.03};
  in.omega_i = {1e3, -2e3, 5e2};
  in.was_touching = true;  // the host's flag: a touching pair
  double h[All::history_size] = {1e-10, -2e-10, 0.0, 3e-9, 1e-9, 0.0, 1e-2};
  double before[All::history_size];
  std::copy(h, h + All::history_size, before);
  const ContactOutput single = compute_contact<All>(in, p, ContactRules{}, h, false);
  for (int k = 0; k < All::history_size; ++k) EXPECT_EQ(h[k], before[k]) << k;
  // Without update the springs are not advanced: the force is that of an updating step with dt = 0,
  // i.e. of the stored springs, and it differs from a step that adds v dt.
  ContactInput frozen = in;
  frozen.dt = 0.0;
  double h_frozen[All::history_size];
  std::copy(before, before + All::history_size, h_frozen);
  const ContactOutput step0 = compute_contact<All>(frozen, p, ContactRules{}, h_frozen, true);
  EXPECT_EQ(single.force_i.x, step0.force_i.x);
  EXPECT_EQ(single.force_i.y, step0.force_i.y);
  EXPECT_EQ(single.torque_i.z, step0.torque_i.z);
  EXPECT_EQ(single.tangential_force, step0.tangential_force);
  const ContactOutput step = compute_contact<All>(in, p, ContactRules{}, h, true);
  EXPECT_NE(single.force_i.x, step.force_i.x);
  EXPECT_NE(single.torque_i.z, step.torque_i.z);
  // Breaking under single() does not delete the history either.
  in.overlap = -2.0 * s.delta_C;
  std::copy(before, before + All::history_size, h);
  EXPECT_FALSE((compute_contact<All>(in, p, ContactRules{}, h, false).touching));
  for (int k = 0; k < All::history_size; ++k) EXPECT_EQ(h[k], before[k]) << k;
}
