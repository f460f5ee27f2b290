// Contact events inside a step (physics.md (3.3)-(3.5)) and the damping at the force's time (4.5): the order
// of the integrator measured on two spheres integrated as LAMMPS's fix nve/sphere does, the energy of an
// undamped stick/bounce cycle against (9.1), and the properties every event step must keep (Newton's third
// law bitwise, the pair's angular momentum, the history of a setup evaluation, a static contact's force).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "core/contact.hpp"
#include "core/contact_inputs.hpp"
#include "core/events.hpp"
#include "core/timescales.hpp"
#include "test_support.hpp"

using namespace adpack::core;
using namespace adpack::core::testing;

namespace {

using StepFx = Effects<true, true, true, true, true, false, false>;
using ExactFx = Effects<true, true, true, true, true, false, true>;
using ExactHertzFx = Effects<false, true, true, false, false, false, true>;

constexpr double golden_fraction = 0.6180339887498949;  // (sqrt 5 - 1)/2: phases spread over a step

// Two equal spheres of the §9.3 worked example, head-on along x in their centre-of-mass frame.
struct Scene {
  Material material;
  double r = worked_example_radius;
  double m = sphere_mass(worked_example_radius, worked_example_density);
  double R() const { return 0.5 * r; }
  double m_eff() const { return 0.5 * m; }
  PairParameters pair() const { return same_material(material, DampingRule::exact); }
  double v_star() const { return characteristic_velocity(pair().E_eff, material.w, R(), m_eff()); }
  JkrScales scales() const { return jkr_scales(pair().E_eff, material.w, R()); }
  // the decks' time step at impact speed V: dt_factor * min(t_c, T0, 10 T_R) (inputs/model.lmp); for these
  // spheres t_c(V) is the smallest at the speeds used here
  double dt(double dt_factor, double V) const { return dt_factor * hertz_contact_time(pair().E_eff, R(), m_eff(), V); }
};

struct Impact {
  bool broke = false;
  double exit_speed = 0.0;  // relative normal speed after the break, after the break step's last half kick
};

// fix nve/sphere on the pair (the order of tests/core/golden.hpp): setup forces without advancing, then per
// step half kick and drift, forces, half kick. The first touch falls `phase` of a step before a step's end.
template <class Fx>
Impact head_on(const Scene& s, double V, double dt, double phase) {
  const PairParameters p = s.pair();
  const ContactRules rules{};
  SphereState a{{0.0, 0.0, 0.0}, {0.5 * V, 0.0, 0.0}, {0.0, 0.0, 0.0}, s.r, s.m};
  const double gap = V * dt * (3.0 + phase);  // touches 3 + phase steps after the start
  SphereState b{{2.0 * s.r + gap, 0.0, 0.0}, {-0.5 * V, 0.0, 0.0}, {0.0, 0.0, 0.0}, s.r, s.m};
  double history[max_history_size] = {};
  bool touching = false, was_in_contact = false;
  Vec3 f{0.0, 0.0, 0.0};
  const auto forces = [&](bool update) {
    const ContactInput in = sphere_pair_input(a, b, touching, dt);
    const ContactOutput out = compute_contact<Fx>(in, p, rules, history, update);
    if (update) touching = out.touching;
    return out;
  };
  f = forces(false).force_i;
  const double dtfm = 0.5 * dt / s.m;
  const int max_steps = static_cast<int>(2000.0 * s.scales().delta_C / (V * dt)) + 100000;
  for (int step = 0; step < max_steps; ++step) {
    a.velocity += f * dtfm;
    b.velocity -= f * dtfm;
    a.position += a.velocity * dt;
    b.position += b.velocity * dt;
    f = forces(true).force_i;
    a.velocity += f * dtfm;
    b.velocity -= f * dtfm;
    if (touching) was_in_contact = true;
    if (was_in_contact && !touching) {
      // the break step's force has one half kick left, applied at the next step's start; nothing after it
      const Vec3 va = a.velocity + f * dtfm, vb = b.velocity - f * dtfm;
      return {true, vb.x - va.x};
    }
  }
  return {};
}

// The mean over `phases` first-touch phases of |q(phase) - reference| / reference, with q the exit speed
// over V (the restitution e_n), or the energy the cycle lost in units of F_C δ_C.
enum class Observable { restitution, energy_loss };

template <class Fx>
double observable(const Scene& s, double V, double dt, double phase, Observable what) {
  const Impact hit = head_on<Fx>(s, V, dt, phase);
  EXPECT_TRUE(hit.broke) << "V = " << V << ", dt = " << dt;
  if (what == Observable::restitution) return hit.exit_speed / V;
  const JkrScales sc = s.scales();
  return 0.5 * s.m_eff() * (V * V - hit.exit_speed * hit.exit_speed) / (sc.F_C * sc.delta_C);
}

template <class Fx>
double mean_error(const Scene& s, double V, double dt, double reference, Observable what, int phases = 12) {
  double sum = 0.0;
  for (int k = 0; k < phases; ++k) {
    const double phase = std::fmod(k * golden_fraction, 1.0);
    sum += std::fabs(observable<Fx>(s, V, dt, phase, what) - reference) / reference;
  }
  return sum / phases;
}

template <class Fx>
double mean_value(const Scene& s, double V, double dt, Observable what, int phases) {
  double sum = 0.0;
  for (int k = 0; k < phases; ++k) sum += observable<Fx>(s, V, dt, std::fmod(k * golden_fraction, 1.0), what);
  return sum / phases;
}

double order(double error_fine, double error_coarse, double ratio) {
  return std::log(error_coarse / error_fine) / std::log(ratio);
}

}  // namespace

// The measurement in the core alone: the restitution of an adhesive head-on impact at 4 v* (e = 0.7),
// averaged over where in a step the touch falls. The plain step is first order (the damping's half-step
// lag biases it by about -0.9 dt_factor; the events scatter it); events exact is second order.
TEST(EventsOrder, AdhesiveRestitutionErrorIsSecondOrder) {
  Scene s;
  s.material = worked_example_material(0.7);
  const double V = 4.0 * s.v_star();
  const double reference = mean_value<ExactFx>(s, V, s.dt(0.00125, V), Observable::restitution, 4);
  const double step_fine = mean_error<StepFx>(s, V, s.dt(0.01, V), reference, Observable::restitution);
  const double step_coarse = mean_error<StepFx>(s, V, s.dt(0.04, V), reference, Observable::restitution);
  const double exact_fine = mean_error<ExactFx>(s, V, s.dt(0.01, V), reference, Observable::restitution);
  const double exact_coarse = mean_error<ExactFx>(s, V, s.dt(0.04, V), reference, Observable::restitution);
  const double exact_at_005 = mean_error<ExactFx>(s, V, s.dt(0.05, V), reference, Observable::restitution);
  std::cout << "[ measured ] e_n(4 v*) = " << reference << "; mean error at dt_factor 0.01 / 0.04: step " << step_fine
            << " / " << step_coarse << " (order " << order(step_fine, step_coarse, 4.0) << "), exact " << exact_fine
            << " / " << exact_coarse << " (order " << order(exact_fine, exact_coarse, 4.0)
            << "); exact at 0.05: " << exact_at_005 << "\n";
  EXPECT_LT(order(step_fine, step_coarse, 4.0), 1.3);
  EXPECT_GT(order(exact_fine, exact_coarse, 4.0), 1.6);
  EXPECT_LT(exact_coarse, 0.1 * step_coarse);
  // the target: at 0.05 no worse than the plain step at 0.005 (4.3e-3, bench/results_accuracy.json)
  EXPECT_LT(exact_at_005, 4.3e-3);
}

// (9.1): without damping a stick/bounce cycle loses 0.935503 F_C δ_C (the JKR hysteresis), whatever the speed;
// what a step adds or takes at the snap-in and the release is the whole error of the cycle's energy.
TEST(EventsOrder, UndampedCycleEnergyConvergesToTheHysteresisLoss) {
  Scene s;
  s.material = worked_example_material(1.0);
  const double V = 2.0 * s.v_star();
  constexpr double hysteresis = 0.935503;  // (9.1), in F_C δ_C
  const double step_fine = mean_error<StepFx>(s, V, s.dt(0.01, V), hysteresis, Observable::energy_loss);
  const double step_coarse = mean_error<StepFx>(s, V, s.dt(0.04, V), hysteresis, Observable::energy_loss);
  const double exact_fine = mean_error<ExactFx>(s, V, s.dt(0.01, V), hysteresis, Observable::energy_loss);
  const double exact_coarse = mean_error<ExactFx>(s, V, s.dt(0.04, V), hysteresis, Observable::energy_loss);
  const double exact_finest = mean_error<ExactFx>(s, V, s.dt(0.0025, V), hysteresis, Observable::energy_loss);
  std::cout << "[ measured ] cycle loss / (9.1) - 1 at dt_factor 0.01 / 0.04: step " << step_fine << " / "
            << step_coarse << " (order " << order(step_fine, step_coarse, 4.0) << "), exact " << exact_fine << " / "
            << exact_coarse << " (order " << order(exact_fine, exact_coarse, 4.0) << "); exact at 0.0025 "
            << exact_finest << "\n";
  EXPECT_LT(order(step_fine, step_coarse, 4.0), 1.45);
  EXPECT_GT(order(exact_fine, exact_coarse, 4.0), 1.45);
  EXPECT_LT(exact_coarse, 0.1 * step_coarse);
  EXPECT_LT(exact_finest, 1e-4);  // converges to (9.1) itself, not to a step-dependent value
}

// The Hertz branch (w = 0): no force jump, but the damping grows as δ^{1/4} from the touch (a singular slope
// that limits a step to an order near 5/4 there) and the half-step rate lags. The restitution must come
// closer to e (9.7) than the plain step's by an order of magnitude where both are small.
TEST(EventsOrder, HertzRestitutionConvergesToE) {
  Scene s;
  s.material = worked_example_material(0.7);
  s.material.w = 0.0;
  const double V = 0.5;
  const double step_fine = mean_error<StepFx>(s, V, s.dt(0.0025, V), 0.7, Observable::restitution);
  const double step_coarse = mean_error<StepFx>(s, V, s.dt(0.02, V), 0.7, Observable::restitution);
  const double exact_fine = mean_error<ExactFx>(s, V, s.dt(0.0025, V), 0.7, Observable::restitution);
  const double exact_coarse = mean_error<ExactFx>(s, V, s.dt(0.02, V), 0.7, Observable::restitution);
  const double hertz_only = mean_error<ExactHertzFx>(s, V, s.dt(0.0025, V), 0.7, Observable::restitution);
  std::cout << "[ measured ] w = 0: |e_n/e - 1| at dt_factor 0.0025 / 0.02: step " << step_fine << " / " << step_coarse
            << ", exact " << exact_fine << " / " << exact_coarse << "\n";
  EXPECT_LT(exact_fine, 0.1 * step_fine);
  EXPECT_LT(exact_coarse, 0.1 * step_coarse);
  EXPECT_EQ(hertz_only, exact_fine);  // adhesion off is the same Hertz branch as w = 0 (D7)
}

namespace {

// An oblique impact with every effect (b = impact parameter over r1 + r2, no initial spin), integrated with
// the rotations (inertia 2/5 m r^2) as fix nve/sphere does; returns sphere 1's spin about z after the break.
template <class Fx>
double oblique_spin(const Scene& s, double V, double b, double dt, double phase) {
  const PairParameters p = s.pair();
  const ContactRules rules{};
  const double normal_speed = V * std::sqrt(1.0 - b * b);
  const double gap = normal_speed * dt * (3.0 + phase);
  SphereState a{{0.0, 0.0, 0.0}, {0.5 * V, 0.0, 0.0}, {0.0, 0.0, 0.0}, s.r, s.m};
  SphereState c{
      {2.0 * s.r * std::sqrt(1.0 - b * b) + gap, 2.0 * s.r * b, 0.0}, {-0.5 * V, 0.0, 0.0}, {0.0, 0.0, 0.0}, s.r, s.m};
  double history[max_history_size] = {};
  bool touching = false, was_in_contact = false;
  ContactOutput out{};
  const auto forces = [&](bool update) {
    out = compute_contact<Fx>(sphere_pair_input(a, c, touching, dt), p, rules, history, update);
    if (update) touching = out.touching;
  };
  forces(false);
  const double dtfm = 0.5 * dt / s.m, dtirotate = 0.5 * dt / (0.4 * s.m * s.r * s.r);
  const auto kick = [&]() {
    a.velocity += out.force_i * dtfm;
    c.velocity -= out.force_i * dtfm;
    a.omega += out.torque_i * dtirotate;
    c.omega += out.torque_j * dtirotate;
  };
  for (int step = 0; step < 1000000; ++step) {
    kick();
    a.position += a.velocity * dt;
    c.position += c.velocity * dt;
    forces(true);
    kick();
    if (touching) was_in_contact = true;
    if (was_in_contact && !touching) return (a.omega + out.torque_i * dtirotate).z;  // with the last half kick
  }
  ADD_FAILURE() << "oblique impact not finished";
  return 0.0;
}

}  // namespace

// The springs need the events' fraction too: without damping (e = 1) an oblique impact's spin, which the
// sliding, rolling and twisting springs give, converges at second order with events exact and at first order
// with the plain step. (With damping both stay first order: the sliding and twisting dampers keep the
// half-step rates, physics.md (4.5), "Not done".)
TEST(EventsOrder, UndampedObliqueSpinIsSecondOrder) {
  Scene s;
  s.material = worked_example_material(1.0);
  const double V = 6.0 * s.v_star(), b = 0.5;
  const double t_c = hertz_contact_time(s.pair().E_eff, s.R(), s.m_eff(), V * std::sqrt(1.0 - b * b));
  double reference = 0.0;
  for (int k = 0; k < 8; ++k)
    reference += oblique_spin<ExactFx>(s, V, b, 0.0005 * t_c, std::fmod(k * golden_fraction, 1.0));
  reference /= 8.0;
  const auto error = [&](auto fx, double dt_factor) {
    using Fx = decltype(fx);
    double sum = 0.0;
    for (int k = 0; k < 12; ++k)
      sum +=
          std::fabs(oblique_spin<Fx>(s, V, b, dt_factor * t_c, std::fmod(k * golden_fraction, 1.0)) / reference - 1.0);
    return sum / 12.0;
  };
  const double step_fine = error(StepFx{}, 0.0025), step_coarse = error(StepFx{}, 0.01);
  const double exact_fine = error(ExactFx{}, 0.0025), exact_coarse = error(ExactFx{}, 0.01);
  std::cout << "[ measured ] oblique spin " << reference << " rad/s; error at dt_factor 0.0025 / 0.01: step "
            << step_fine << " / " << step_coarse << " (order " << order(step_fine, step_coarse, 4.0) << "), exact "
            << exact_fine << " / " << exact_coarse << " (order " << order(exact_fine, exact_coarse, 4.0) << ")\n";
  EXPECT_GT(std::fabs(reference), 1e4);  // the impact spins the spheres
  EXPECT_LT(order(step_fine, step_coarse, 4.0), 1.4);
  EXPECT_GT(order(exact_fine, exact_coarse, 4.0), 1.8);
  EXPECT_LT(exact_coarse, 0.2 * step_coarse);
}

namespace {

// The balance of one contact's output about the pair: the host adds force_i to i and -force_i to j at
// positions whose difference is d n (d = r_i + r_j - δ), so the pair's angular momentum changes by
// -d n × F_i + τ_i + τ_j, which must vanish.
double angular_momentum_residual(const ContactInput& in, const ContactOutput& out) {
  const double d = in.radius_i + in.radius_j - in.overlap;
  const Vec3 change = -(cross(in.normal, out.force_i) * d) + out.torque_i + out.torque_j;
  const double scale = d * norm(out.force_i) + norm(out.torque_i) + norm(out.torque_j);
  return scale > 0.0 ? norm(change) / scale : 0.0;
}

ContactInput mirrored(const ContactInput& in) {
  ContactInput s = in;
  s.normal = -in.normal;
  s.relative_velocity = -in.relative_velocity;
  s.radius_i = in.radius_j;
  s.radius_j = in.radius_i;
  s.omega_i = in.omega_j;
  s.omega_j = in.omega_i;
  return s;
}

template <class Fx>
void mirror_history(const double* h, double* m) {
  history_seen_from_partner<Fx>(h, m);
}

}  // namespace

// Random contacts of the property test, each put on an onset or a break inside its step: the event's force
// must keep Newton's third law bitwise (the pair seen from j gives -F and swapped torques), the pair's angular
// momentum, finite values, and a broken contact's history must be zeroed.
TEST(EventsProperty, EventStepsKeepNewtonAndAngularMomentum) {
  std::mt19937_64 rng(28);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int onsets = 0, breaks = 0, failures = 0;
  for (int k = 0; k < 200000 && failures < 10; ++k) {
    RandomContact c = random_contact(rng);
    ContactInput& in = c.input;
    const double rate = dot(in.relative_velocity, in.normal);
    const bool jkr = c.pair.w > 0.0;
    const double d_break = break_overlap(c.pair.E_eff, c.pair.w, in.effective_radius, c.rules.break_rule);
    bool onset = false, broke = false;
    if (u01(rng) < 0.5) {  // a new contact that touched within the last drift
      if (!(rate > 0.0)) in.relative_velocity = -in.relative_velocity;
      in.overlap = u01(rng) * dot(in.relative_velocity, in.normal) * in.dt;
      if (!jkr && in.overlap == 0.0) continue;
      c.history = FullHistory{};
      onset = true;
    } else {  // a live contact that passed its break point within the last drift
      if (rate > 0.0) in.relative_velocity = -in.relative_velocity;
      const double travel = -dot(in.relative_velocity, in.normal) * in.dt;
      in.overlap = d_break - u01(rng) * travel;
      if (!(in.overlap < d_break) || in.overlap + travel <= d_break) continue;
      if (in.overlap <= -std::min(in.radius_i, in.radius_j)) continue;  // not a contact a host would keep
      c.history.touch = true;
      broke = true;
    }
    double h[max_history_size] = {}, hm[max_history_size] = {};
    to_layout<ExactFx>(c.history, h);
    if (broke)
      h[ExactFx::root_slot] = std::sqrt(jkr ? jkr_scales(c.pair.E_eff, c.pair.w, in.effective_radius).a0 : 0.0);
    h[ExactFx::rate_slot] = rate * (0.5 + u01(rng));
    mirror_history<ExactFx>(h, hm);
    in.was_touching = c.history.touch;
    const ContactOutput out = compute_contact<ExactFx>(in, c.pair, c.rules, h, true);
    ContactInput im = mirrored(in);
    const ContactOutput outm = compute_contact<ExactFx>(im, c.pair, c.rules, hm, true);
    const bool finite_out = std::isfinite(norm2(out.force_i) + norm2(out.torque_i) + norm2(out.torque_j));
    const bool newton =
        outm.force_i.x == -out.force_i.x && outm.force_i.y == -out.force_i.y && outm.force_i.z == -out.force_i.z &&
        outm.torque_i.x == out.torque_j.x && outm.torque_i.y == out.torque_j.y && outm.torque_i.z == out.torque_j.z &&
        outm.torque_j.x == out.torque_i.x && outm.torque_j.y == out.torque_i.y && outm.torque_j.z == out.torque_i.z;
    const double residual = angular_momentum_residual(in, out);
    bool zeroed = true;
    if (broke)
      for (int m = 0; m < ExactFx::history_size; ++m) zeroed = zeroed && h[m] == 0.0;
    const bool state_ok = onset ? out.touching : !out.touching;
    // (the tolerance allows for the cancellation of (3.5)'s two weights when the last step sat next to the
    // break point; lever arms of the law's overlap instead of the host's would leave ~δ_C/r ~ 1e-3)
    if (!finite_out || !newton || residual > 1e-10 || !zeroed || !state_ok) {
      ++failures;
      ADD_FAILURE() << "sample " << k << (onset ? " (onset)" : " (break)") << ": finite " << finite_out << ", newton "
                    << newton << ", angular momentum residual " << residual << ", history zeroed " << zeroed
                    << ", touching " << out.touching;
    }
    onsets += onset;
    breaks += broke && norm2(out.force_i) > 0.0;
  }
  std::cout << "[ measured ] onset steps " << onsets << ", break steps with a force " << breaks << "\n";
  EXPECT_EQ(failures, 0);
  EXPECT_GT(onsets, 50000);
  EXPECT_GT(breaks, 30000);
}

namespace {
// A JKR contact of the worked example, sliding tangentially, at overlap `delta`, normal approach `rate`.
ContactInput sliding_contact(double delta, double rate, double slip, double dt) {
  const double r = worked_example_radius, m = sphere_mass(r, worked_example_density);
  ContactInput in = resting_pair(n_ref, delta, r, m, dt);
  in.relative_velocity = n_ref * rate + t_ref * slip;
  return in;
}
}  // namespace

// (3.3): a contact that touched at φ of the last drift starts its sliding spring with v_S φ Δt (the time since
// the touch), applies (φ + 1/2) times the law at the onset stretch's midpoint, and stores the root and the
// rate of (4.5); the step integrator starts the spring with the whole step's v_S Δt.
TEST(EventsOnset, SpringsStartWithTheTimeSinceTouch) {
  const Scene s{worked_example_material(0.7)};
  const PairParameters p = s.pair();
  const double dt = 1e-10, rate = 0.5, slip = 0.2, phi = 0.3;
  const ContactInput in = sliding_contact(phi * rate * dt, rate, slip, dt);
  double h_exact[max_history_size] = {}, h_step[max_history_size] = {};
  const ContactOutput exact = compute_contact<ExactFx>(in, p, ContactRules{}, h_exact, true);
  const ContactOutput step = compute_contact<StepFx>(in, p, ContactRules{}, h_step, true);
  ASSERT_TRUE(exact.touching);
  const Vec3 spring_exact{h_exact[0], h_exact[1], h_exact[2]}, spring_step{h_step[0], h_step[1], h_step[2]};
  EXPECT_NEAR(dot(spring_exact, t_ref), slip * phi * dt, 1e-12 * slip * dt);
  EXPECT_NEAR(dot(spring_step, t_ref), slip * dt, 1e-12 * slip * dt);
  // the applied normal force is (φ + 1/2) times the law at δ_e = (δ + δ̇ Δt/2)/2, with the rate as given
  ContactInput at_midpoint = in;
  at_midpoint.overlap = 0.5 * (phi * rate * dt + 0.5 * rate * dt);
  const double a = exact.contact_radius;
  EXPECT_NEAR(a, jkr_contact_radius(at_midpoint.overlap, critical_overlap_cubed(p.E_eff, p.w, s.R()), s.R()),
              1e-15 * a);
  const double F_N = -dot(exact.force_i, n_ref) / (phi + 0.5);
  EXPECT_NEAR(F_N, exact.normal_force, 1e-12 * std::fabs(F_N));
  EXPECT_NE(exact.normal_force, step.normal_force);
  // (4.5)'s rate for the next step: the pair's own prediction δ̇ - Δt F_applied / m*
  EXPECT_NEAR(h_exact[ExactFx::rate_slot], rate - dt * (phi + 0.5) * exact.normal_force / s.m_eff(), 1e-12 * rate);
  // a pair already overlapping by more than the last drift's travel did not touch in this step: no event
  const ContactInput deep = sliding_contact(1.5 * rate * dt, rate, slip, dt);
  double h_deep[max_history_size] = {};
  const ContactOutput no_event = compute_contact<ExactFx>(deep, p, ContactRules{}, h_deep, true);
  EXPECT_NEAR(dot(Vec3{h_deep[0], h_deep[1], h_deep[2]}, t_ref), slip * dt, 1e-12 * slip * dt);
  EXPECT_EQ(no_event.overlap, deep.overlap);
}

// update_history = false (a host's setup and single()): no last drift, so no event; the history is left as it
// was, and the damping takes the velocities as given (the step's own at setup and in single()).
TEST(EventsOnset, EvaluationsThatDoNotAdvanceResolveNoEvent) {
  const Scene s{worked_example_material(0.7)};
  const PairParameters p = s.pair();
  const double dt = 1e-10, rate = 0.5;
  ContactInput in = sliding_contact(0.3 * rate * dt, rate, 0.2, dt);
  double h[max_history_size] = {}, h_step[max_history_size] = {};
  for (int k = 0; k < ExactFx::history_size; ++k) h[k] = h_step[k] = 0.0;
  const ContactOutput exact = compute_contact<ExactFx>(in, p, ContactRules{}, h, false);
  const ContactOutput step = compute_contact<StepFx>(in, p, ContactRules{}, h_step, false);
  EXPECT_EQ(exact.force_i.x, step.force_i.x);
  EXPECT_EQ(exact.force_i.y, step.force_i.y);
  EXPECT_EQ(exact.force_i.z, step.force_i.z);
  for (int k = 0; k < ExactFx::history_size; ++k) EXPECT_EQ(h[k], 0.0) << k;
  // a live contact beyond its break point: zero output, history kept (the host does not advance it)
  const double delta_C = s.scales().delta_C;
  in = sliding_contact(-1.01 * delta_C, -rate, 0.2, dt);
  in.was_touching = true;
  double kept[max_history_size] = {1e-12, 2e-12, 0.0, 0.0, 0.0, 0.0, 0.0, 3e-4, -0.1};
  const ContactOutput broken = compute_contact<ExactFx>(in, p, ContactRules{}, kept, false);
  EXPECT_FALSE(broken.touching);
  EXPECT_EQ(norm2(broken.force_i), 0.0);
  EXPECT_EQ(kept[0], 1e-12);
  EXPECT_EQ(kept[ExactFx::rate_slot], -0.1);
}

// (4.5) must not bias a contact at rest: held still by other forces (the host's rate stays 0 each step), its
// normal force converges to F_ne itself, to O(κ³). The pair's own implicit damping alone,
// (F_ne + η δ̇)/(1 + κ), would leave it at F_ne/(1 + κ), a force 2 % off at dt_factor 0.05.
TEST(EventsDamping, ContactAtRestKeepsItsElasticForce) {
  Scene s{worked_example_material(0.7)};
  const PairParameters p = s.pair();
  const double delta = 0.5 * s.scales().delta_C;
  const double dt = s.dt(0.05, 4.0 * s.v_star());
  ContactInput in = sliding_contact(delta, 0.0, 0.0, dt);
  in.was_touching = true;
  double h[max_history_size] = {};
  ContactOutput out{};
  for (int step = 0; step < 40; ++step) out = compute_contact<ExactFx>(in, p, ContactRules{}, h, true);
  const double eta = normal_damping_coefficient(p.alpha, s.m_eff(), normal_stiffness(p.E_eff, out.contact_radius));
  const double kappa = 0.5 * eta * dt / s.m_eff();
  std::cout << "[ measured ] at rest, dt_factor 0.05, e = 0.7: kappa = " << kappa
            << ", F_N / F_ne - 1 = " << out.normal_force / out.elastic_normal_force - 1.0 << "\n";
  EXPECT_GT(kappa, 0.01);
  EXPECT_LT(std::fabs(out.normal_force / out.elastic_normal_force - 1.0), 2.0 * kappa * kappa * kappa);
}

// (3.5) against a direct quadrature of the model it integrates: F_b + (F_prev - F_b) ((δ - δ_b)/D)^p over the
// stretch from the start of the last step's second half to the break, less the F_prev Δt applied for it.
TEST(EventsBreak, WeightsIntegrateTheLocalShapeOfTheLaw) {
  const double F_b = -5.0 / 9.0, F_prev = -0.7;
  for (double p : {0.25, 0.5, 1.0})
    for (double above_over_travel : {1e-3, 0.2, 0.5, 0.999}) {
      const double travel = 0.3, above = above_over_travel * travel;
      const double span = above + 0.5 * travel;
      // midpoint rule in s = ((δ - δ_b)/span)^(1/(1+p))... simply a fine midpoint rule in δ
      const int n = 200000;
      double integral = 0.0;
      for (int k = 0; k < n; ++k) {
        const double d = (k + 0.5) * span / n;
        integral += (F_b + (F_prev - F_b) * std::pow(d / above, p)) * span / n;
      }
      const double wanted = integral / travel - F_prev;
      const BreakWeights w = break_weights(above, travel, p);
      EXPECT_NEAR(w.at_break * F_b + w.previous * F_prev, wanted, 2e-5 * std::fabs(wanted) + 1e-9)
          << "p = " << p << ", D/u = " << above_over_travel;
    }
  // finite when the last step sat on the break point itself
  const BreakWeights edge = break_weights(1e-300, 1.0, 0.5);
  EXPECT_TRUE(std::isfinite(edge.at_break) && std::isfinite(edge.previous));
}
