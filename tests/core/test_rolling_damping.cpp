// Core tests of the rolling damping (6.8): keyword rolling_damping, off by default (D4).
// The rolling spring alone, on two spheres whose centres are held, is an oscillator of the relative
// rotation; ζ_R must be its damping ratio (log decrement), 1 must be critical, 0 must be the undamped
// spring of (6.7) bit for bit, and the limit (6.5) must bound the whole torque.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/contact.hpp"
#include "core/contact_inputs.hpp"
#include "core/effects.hpp"
#include "core/material.hpp"
#include "core/rolling.hpp"
#include "test_support.hpp"

namespace adpack {
namespace core {
namespace {

using testing::sphere_mass;
using testing::worked_example_density;
using testing::worked_example_material;
using testing::worked_example_radius;

// JKR and the rolling spring, with and without its damping; no sliding, so the held centres see no
// tangential force and the relative rotation is the only motion.
using Undamped = Effects<true, false, false, true, false, false>;
using Damped = Effects<true, false, false, true, false, true>;

struct Rocking {
  std::vector<double> omega;  // the relative rotation (Ω_i - Ω_j) · axis, every step
  double period;              // 2π / sqrt(R k_R / I*) at the held overlap
};

// Two equal worked-example spheres held at the JKR equilibrium overlap, i spinning about an axis in the
// tangent plane and j at rest, both free to rotate (fix nve/sphere's kick). θ_crit is large enough that
// the spring never reaches its limit unless `theta` says otherwise.
template <class Fx>
Rocking rock(double zeta, double periods, double theta = 10.0, double omega0 = 1e4) {
  const double r = worked_example_radius;
  const double m = sphere_mass(r, worked_example_density);
  const Material material = worked_example_material(1.0, 0.3, theta);
  const PairParameters p = same_material(material, DampingRule::exact);
  ContactRules rules;
  rules.rolling_damping_ratio = zeta;
  const double R = 0.5 * r;
  const double delta = testing::equilibrium_overlap_ratio * std::cbrt(critical_overlap_cubed(p.E_eff, p.w, R));

  const double I = 0.4 * m * r * r;
  const double I_star = 0.5 * I;
  const double F_C = 1.5 * pi * p.w * R;
  const double k_R = 4.0 * F_C;  // x = 1 at the equilibrium overlap
  const double period = 2.0 * pi / std::sqrt(R * k_R / I_star);
  const double dt = period / 4000.0;

  Vec3 omega_i{omega0, 0.0, 0.0}, omega_j{0.0, 0.0, 0.0};
  std::array<double, Fx::history_size + 1> history{};
  bool touching = true;
  Rocking out{{}, period};
  const int steps = static_cast<int>(periods * 4000.0);
  for (int step = 0; step < steps; ++step) {
    const SphereState si{{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, omega_i, r, m};
    const SphereState sj{{0.0, 0.0, 2.0 * r - delta}, {0.0, 0.0, 0.0}, omega_j, r, m};
    const ContactInput in = sphere_pair_input(si, sj, touching, dt);
    const ContactOutput c = compute_contact<Fx>(in, p, rules, history.data());
    touching = c.touching;
    omega_i += c.torque_i * (dt / I);
    omega_j += c.torque_j * (dt / I);
    out.omega.push_back(omega_i.x - omega_j.x);
  }
  return out;
}

// Successive maxima of a sampled signal, by three-point peaks.
std::vector<double> maxima(const std::vector<double>& s) {
  std::vector<double> peaks;
  for (std::size_t k = 1; k + 1 < s.size(); ++k)
    if (s[k] > s[k - 1] && s[k] >= s[k + 1] && s[k] > 0.0) peaks.push_back(s[k]);
  return peaks;
}

TEST(RollingDamping, CoefficientIsTwoZetaRootOfStiffnessTimesInertiaOverRadius) {
  EXPECT_DOUBLE_EQ(rolling_damping_coefficient(0.5, 4.0, 9.0, 1.0), 2.0 * 0.5 * 6.0);
  EXPECT_EQ(rolling_damping_coefficient(1.0, 0.0, 9.0, 1.0), 0.0);  // Hertz branch: k_R = 0
  EXPECT_EQ(rolling_damping_coefficient(0.0, 4.0, 9.0, 1.0), 0.0);
  // The hosts' inertia: (2/5) m r^2, and the reduced inertia of two.
  const SphereState a{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, 2.0, 3.0};
  const SphereState b{{0, 0, 5}, {0, 0, 0}, {0, 0, 0}, 1.0, 6.0};
  const ContactInput pair = sphere_pair_input(a, b, false, 1.0);
  const double I_a = 0.4 * 3.0 * 4.0, I_b = 0.4 * 6.0 * 1.0;
  EXPECT_DOUBLE_EQ(pair.effective_inertia, I_a * I_b / (I_a + I_b));
  const ContactInput wall = wall_input(a, Vec3{0, 0, -1}, 0.1, Vec3{0, 0, 0}, false, 1.0);
  EXPECT_DOUBLE_EQ(wall.effective_inertia, I_a);  // the wall does not rotate
}

TEST(RollingDamping, ZeroRatioIsTheUndampedSpringBitForBit) {
  Vec3 a{1e-9, -2e-9, 3e-10}, b = a;
  const Vec3 tilted{0.3, -0.2, 0.9};
  const Vec3 n = tilted / norm(tilted);
  const Vec3 v_L = cross(n, Vec3{0.01, 0.02, -0.005});  // in the tangent plane, as (6.1) gives it
  const RollingTorque plain = rolling_torque(a, v_L, n, 3e-7, 5e-9, 1e-9);
  const RollingTorque damped = damped_rolling_torque(b, v_L, n, 3e-7, 0.0, 5e-9, 1e-9);
  EXPECT_EQ(plain.torque_i.x, damped.torque_i.x);
  EXPECT_EQ(plain.torque_i.y, damped.torque_i.y);
  EXPECT_EQ(plain.torque_i.z, damped.torque_i.z);
  EXPECT_DOUBLE_EQ(plain.magnitude, damped.magnitude);  // |k_R ξ| summed in another order
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
  // and a whole rocking run with ζ = 0 compiled in equals the run without the term
  const Rocking with = rock<Damped>(0.0, 3.0), without = rock<Undamped>(0.0, 3.0);
  ASSERT_EQ(with.omega.size(), without.omega.size());
  for (std::size_t k = 0; k < with.omega.size(); ++k) ASSERT_EQ(with.omega[k], without.omega[k]) << k;
}

TEST(RollingDamping, UndampedSpringKeepsItsAmplitude) {
  // D4's spring: the rocking of finding 7 in docs/notes/reproduction-findings.md (no decay over 5 periods)
  const std::vector<double> peaks = maxima(rock<Undamped>(0.0, 5.5).omega);
  ASSERT_GE(peaks.size(), 5u);
  EXPECT_NEAR(peaks.back() / peaks.front(), 1.0, 1e-3);
}

TEST(RollingDamping, RatioIsTheLogarithmicDecrementOfTheRockingMode) {
  for (double zeta : {0.05, 0.1, 0.3}) {
    const Rocking run = rock<Damped>(zeta, 4.5);
    const std::vector<double> peaks = maxima(run.omega);
    ASSERT_GE(peaks.size(), 3u) << zeta;
    // x(t) ∝ e^{-ζω0 t}: successive maxima of the same sign differ by exp(-2πζ/sqrt(1-ζ²))
    const double expected = std::exp(-2.0 * pi * zeta / std::sqrt(1.0 - zeta * zeta));
    EXPECT_NEAR(peaks[2] / peaks[1], expected, 0.01 * expected) << "zeta " << zeta;
  }
}

// Sign changes of a signal, ignoring values within `floor` of zero.
int sign_changes(const std::vector<double>& s, double floor) {
  int changes = 0, last = 0;
  for (double v : s) {
    const int sign = v > floor ? 1 : (v < -floor ? -1 : 0);
    if (sign != 0 && last != 0 && sign != last) ++changes;
    if (sign != 0) last = sign;
  }
  return changes;
}

TEST(RollingDamping, CriticalRatioStopsTheRockingWithoutOscillation) {
  // Started with Ω_rel = Ω0 and an unloaded spring, ξ(t) = v0 t e^{-ω0 t} at ζ = 1: ξ' = v_L (so Ω_rel)
  // reverses once, when the spring pulls back, and never again, and decays as e^{-ω0 t}.
  // ζ = 0.9 still swings through more than once.
  const double omega0 = 1e4;
  const Rocking critical = rock<Damped>(1.0, 4.0, 10.0, omega0);
  EXPECT_EQ(sign_changes(critical.omega, 1e-12 * omega0), 1);
  EXPECT_LT(std::fabs(critical.omega.back()), 1e-6 * omega0);
  const Rocking under = rock<Damped>(0.9, 4.0, 10.0, omega0);
  EXPECT_GE(sign_changes(under.omega, 1e-12 * omega0), 2);
  const Rocking undamped = rock<Damped>(0.0, 4.0, 10.0, omega0);
  EXPECT_GT(std::fabs(undamped.omega.back()), 1e-3 * omega0);
}

TEST(RollingDamping, LimitBoundsTheWholeTorqueAndLeavesTheSpringToItsOwnLimit) {
  const Vec3 n{0.0, 0.0, 1.0};
  const double k_R = 2e-7, xi_crit = 1e-8, eta_R = 1e-12, dt = 1e-9;
  const Vec3 start{0.9e-8, 0.0, 0.0};
  const Vec3 v_L{5.0, 0.0, 0.0};  // η v_L alone is 2500 times the limit k_R ξ_crit
  Vec3 spring = start, undamped_spring = start;
  const RollingTorque t = damped_rolling_torque(spring, v_L, n, k_R, eta_R, xi_crit, dt);
  rolling_torque(undamped_spring, v_L, n, k_R, xi_crit, dt);
  EXPECT_DOUBLE_EQ(t.magnitude, k_R * xi_crit);
  EXPECT_DOUBLE_EQ(norm(t.torque_i), k_R * xi_crit);
  EXPECT_GT(t.torque_i.y, 0.0);  // M_R,i = n × (k_R ξ + η v_L) with both along v_L: it opposes the rolling
  // the spring is the undamped one, at its limit (6.5), not pushed past it by the viscous part
  EXPECT_EQ(spring.x, undamped_spring.x);
  EXPECT_DOUBLE_EQ(spring.x, xi_crit);
  // so when the rolling stops, the static torque keeps its direction and stays at the limit
  const RollingTorque rest = damped_rolling_torque(spring, Vec3{0, 0, 0}, n, k_R, eta_R, xi_crit, dt);
  EXPECT_GT(rest.torque_i.y, 0.0);
  EXPECT_DOUBLE_EQ(rest.magnitude, k_R * xi_crit);
  // below the limit the viscous part adds to the spring's torque
  Vec3 slow = Vec3{0.1e-8, 0.0, 0.0};
  const Vec3 v_slow{1e-4, 0.0, 0.0};
  const RollingTorque below = damped_rolling_torque(slow, v_slow, n, k_R, eta_R, xi_crit, dt);
  EXPECT_NEAR(below.torque_i.y, k_R * (0.1e-8 + 1e-4 * dt) + eta_R * 1e-4, 1e-12 * k_R * xi_crit);
}

TEST(RollingDamping, DispatchCompilesTheTermOnlyWithRolling) {
  EffectFlags flags{true, true, true, true, true};
  EXPECT_TRUE(dispatch_effects(flags, true, [](auto fx) { return decltype(fx)::rolling_damping; }));
  flags.rolling = false;  // damping of a spring that is not there: not compiled in
  EXPECT_FALSE(dispatch_effects(flags, true, [](auto fx) { return decltype(fx)::rolling_damping; }));
  flags = EffectFlags{true, true, true, true, true};
  EXPECT_FALSE(dispatch_effects(flags, false, [](auto fx) { return decltype(fx)::rolling_damping; }));
  EXPECT_FALSE(dispatch_effects(flags, [](auto fx) { return decltype(fx)::rolling_damping; }));  // D4
  // no history of its own
  EXPECT_EQ(Damped::history_size, Undamped::history_size);
}

}  // namespace
}  // namespace core
}  // namespace adpack
