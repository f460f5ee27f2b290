// Each effect switched off gives exactly the law without it; the runtime -> compile-time dispatch.
#include <gtest/gtest.h>

#include <random>
#include <type_traits>

#include "core/contact.hpp"
#include "test_support.hpp"

using namespace adpack::core;
using namespace adpack::core::testing;

namespace {
constexpr int samples = 3000;

template <class Fx>
ContactOutput run(const RandomContact& c, FullHistory* after = nullptr) {
  FullHistory h = c.history;
  const ContactOutput o = host_step<Fx>(c.input, c.pair, c.rules, h);
  if (after) *after = h;
  return o;
}

void expect_identical(const Vec3& a, const Vec3& b, int k, const char* what) {
  EXPECT_EQ(a.x, b.x) << what << " sample " << k;
  EXPECT_EQ(a.y, b.y) << what << " sample " << k;
  EXPECT_EQ(a.z, b.z) << what << " sample " << k;
}

void expect_identical(const ContactOutput& a, const ContactOutput& b, int k) {
  EXPECT_EQ(a.touching, b.touching) << k;
  expect_identical(a.force_i, b.force_i, k, "force_i");
  expect_identical(a.torque_i, b.torque_i, k, "torque_i");
  expect_identical(a.torque_j, b.torque_j, k, "torque_j");
  EXPECT_EQ(a.normal_force, b.normal_force) << k;
  EXPECT_EQ(a.elastic_normal_force, b.elastic_normal_force) << k;
  EXPECT_EQ(a.tangential_force, b.tangential_force) << k;
  EXPECT_EQ(a.contact_radius, b.contact_radius) << k;
  EXPECT_EQ(a.state, b.state) << k;
}
}  // namespace

TEST(EffectsOff, DampingOffEqualsUnitRestitution) {
  std::mt19937_64 rng(1);
  for (int k = 0; k < samples; ++k) {
    RandomContact c = random_contact(rng);
    c.pair.e = 1.0;
    c.pair.alpha = alpha_exact(1.0);
    FullHistory h_on, h_off;
    const ContactOutput on = run<Effects<true, true, true, true, true>>(c, &h_on);
    const ContactOutput off = run<Effects<true, false, true, true, true>>(c, &h_off);
    expect_identical(on, off, k);
    expect_identical(h_on.sliding, h_off.sliding, k, "sliding spring");
    EXPECT_EQ(h_on.twisting, h_off.twisting) << k;
  }
}

TEST(EffectsOff, DampingOnActuallyDamps) {
  // The control for the test above: with e < 1 the normal force depends on δ̇.
  std::mt19937_64 rng(2);
  int differing = 0, alive = 0;
  for (int k = 0; k < samples; ++k) {
    RandomContact c = random_contact(rng);
    c.pair.e = 0.5;
    c.pair.alpha = alpha_exact(0.5);
    const ContactOutput on = run<Effects<true, true, false, false, false>>(c);
    const ContactOutput off = run<Effects<true, false, false, false, false>>(c);
    if (!on.touching) continue;
    ++alive;
    const double rate = dot(c.input.relative_velocity, c.input.normal);
    const double eta = c.pair.alpha * std::sqrt(c.input.effective_mass * 4.0 / 3.0 * c.pair.E_eff * on.contact_radius);
    EXPECT_NEAR(on.normal_force - off.normal_force, eta * rate,
                1e-12 * (std::fabs(eta * rate) + std::fabs(off.normal_force)))
        << k;
    if (on.normal_force != off.normal_force) ++differing;
  }
  EXPECT_EQ(differing, alive);
}

TEST(EffectsOff, AdhesionOffEqualsZeroWorkOfAdhesion) {
  std::mt19937_64 rng(3);
  for (int k = 0; k < samples; ++k) {
    RandomContact c = random_contact(rng);
    c.pair.w = 0.0;
    const ContactOutput on = run<Effects<true, true, true, true, true>>(c);
    const ContactOutput off = run<Effects<false, true, true, true, true>>(c);
    expect_identical(on, off, k);
  }
}

TEST(EffectsOff, RollingOffEqualsZeroCriticalAngle) {
  // θ_crit = 0 truncates the rolling spring to zero (6.5): no rolling torque whatever the spins.
  std::mt19937_64 rng(4);
  for (int k = 0; k < samples; ++k) {
    RandomContact c = random_contact(rng);
    c.pair.theta = 0.0;
    const ContactOutput on = run<Effects<true, true, true, true, true>>(c);
    const ContactOutput off = run<Effects<true, true, true, false, true>>(c);
    expect_identical(on, off, k);
    EXPECT_EQ(on.rolling_torque, 0.0);
  }
}

TEST(EffectsOff, RollingOffEqualsZeroRelativeSpin) {
  std::mt19937_64 rng(5);
  for (int k = 0; k < samples; ++k) {
    RandomContact c = random_contact(rng);
    c.input.omega_j = c.input.omega_i;  // no relative spin: v_L = 0 (6.1), Ω_T = 0 (7.1)
    c.history.rolling = {0.0, 0.0, 0.0};
    const ContactOutput on = run<Effects<true, true, true, true, true>>(c);
    const ContactOutput off = run<Effects<true, true, true, false, true>>(c);
    expect_identical(on, off, k);
  }
}

TEST(EffectsOff, TwistingOffEqualsNoTwist) {
  std::mt19937_64 rng(6);
  for (int k = 0; k < samples; ++k) {
    RandomContact c = random_contact(rng);
    // Remove the relative spin about n only.
    const Vec3 n = c.input.normal;
    c.input.omega_j = c.input.omega_j + n * dot(c.input.omega_i - c.input.omega_j, n);
    c.history.twisting = 0.0;
    const ContactOutput on = run<Effects<true, true, true, true, true>>(c);
    const ContactOutput off = run<Effects<true, true, true, true, false>>(c);
    // Ω_T is zero up to rounding, so compare to rounding of the twisting torque scale.
    EXPECT_EQ(on.touching, off.touching);
    EXPECT_LE(norm(on.torque_i - off.torque_i), 1e-12 * (norm(off.torque_i) + 1e-300)) << k;
    expect_identical(on.force_i, off.force_i, k, "force_i");
  }
}

TEST(EffectsOff, SlidingOffEqualsZeroFriction) {
  // μ = 0: F_crit = 0 (5.5), so F_S = 0 and no sliding torque; twisting off too (its limit is c_t a F_crit).
  std::mt19937_64 rng(7);
  for (int k = 0; k < samples; ++k) {
    RandomContact c = random_contact(rng);
    c.pair.mu = 0.0;
    const ContactOutput on = run<Effects<true, true, true, true, true>>(c);
    const ContactOutput off = run<Effects<true, true, false, true, false>>(c);
    expect_identical(on, off, k);
    EXPECT_EQ(on.tangential_force, 0.0);
  }
}

TEST(EffectsOff, OffEffectsHaveNoHistorySlot) {
  // The history holds the springs and, with adhesion, the JKR root u of (2.8); the touch flag is the
  // host's: the Hertz normal law keeps nothing.
  EXPECT_EQ((Effects<false, true, false, false, false>::history_size), 0);
  EXPECT_EQ((Effects<true, true, false, false, false>::history_size), 1);
  EXPECT_EQ((Effects<true, true, false, false, false>::root_slot), 0);
  EXPECT_EQ((Effects<false, true, true, false, false>::history_size), 3);
  EXPECT_EQ((Effects<true, true, true, false, false>::history_size), 4);
  EXPECT_EQ((Effects<true, true, true, false, false>::sliding_slot), 0);
  EXPECT_EQ((Effects<true, true, false, true, false>::rolling_slot), 0);
  EXPECT_EQ((Effects<true, true, false, false, true>::twisting_slot), 0);
  EXPECT_EQ((Effects<true, true, true, true, true>::rolling_slot), 3);
  EXPECT_EQ((Effects<true, true, true, true, true>::twisting_slot), 6);
  EXPECT_EQ((Effects<true, true, true, true, true>::root_slot), 7);
  EXPECT_EQ((Effects<true, true, true, true, true>::history_size), 8);
  EXPECT_EQ((Effects<false, true, true, true, true>::history_size), 7);
  for (int bits = 0; bits < 32; ++bits) {
    const EffectFlags f{(bits & 1) != 0, (bits & 2) != 0, (bits & 4) != 0, (bits & 8) != 0, (bits & 16) != 0};
    EXPECT_EQ(history_size(f), dispatch_effects(f, [](auto fx) { return decltype(fx)::history_size; })) << bits;
  }
}

TEST(Dispatch, PicksTheMatchingInstantiationForAll32Flags) {
  for (int bits = 0; bits < 32; ++bits) {
    const EffectFlags f{(bits & 1) != 0, (bits & 2) != 0, (bits & 4) != 0, (bits & 8) != 0, (bits & 16) != 0};
    const int got = dispatch_effects(f, [](auto fx) {
      using Fx = decltype(fx);
      return int(Fx::adhesion) | int(Fx::damping) << 1 | int(Fx::sliding) << 2 | int(Fx::rolling) << 3 |
             int(Fx::twisting) << 4 | Fx::history_size << 5;
    });
    EXPECT_EQ(got & 31, bits);
    EXPECT_EQ(got >> 5, history_size(f));
  }
  // The result of f is passed through, also by reference.
  int counter = 0;
  int& ref = dispatch_effects(EffectFlags{true, false, true, false, true}, [&](auto) -> int& { return counter; });
  EXPECT_EQ(&ref, &counter);
}
