// adpack core: one contact, one time step — the assembly of physics.md §8 (everything an adapter needs), and
// with Fx::events the onset and break inside the step (events.hpp).
// Pure function of the contact's geometry, velocities, pair constants and history; no heap, no virtuals.
#pragma once

#include <array>
#include <cmath>

#include "core/constants.hpp"
#include "core/damping.hpp"
#include "core/effects.hpp"
#include "core/events.hpp"
#include "core/jkr.hpp"
#include "core/material.hpp"
#include "core/rolling.hpp"
#include "core/sliding.hpp"
#include "core/twisting.hpp"
#include "core/vec3.hpp"

namespace adpack {
namespace core {

// The rules of D1 and D3 that are not material constants.
struct ContactRules {
  BreakRule break_rule = BreakRule::neck;  // D1
  double twist_coeff = 3.0 * pi / 16.0;    // D3: c_t of M_t,crit = c_t a F_crit
  // Reduced-stiffness model (reduced_stiffness.hpp): factors on k_R (6.4) and k_Q (7.3) that give the
  // rolling and twisting springs back their physical stiffness; exactly 1 for the physical material.
  double rolling_stiffness_factor = 1.0;
  double twisting_stiffness_factor = 1.0;
  // and on eta_Q (7.3), which the impact-similar reduced model needs at lambda^(2/5); 1 otherwise.
  double twisting_damping_factor = 1.0;
  // (6.8): damping ratio ζ_R of the rolling spring (keyword rolling_damping); 0 = none, D4's default.
  // Read only where Fx::rolling_damping is compiled in.
  double rolling_damping_ratio = 0.0;
};

struct ContactInput {
  Vec3 normal;                     // unit, from i to j (1.1)
  double overlap;                  // δ (1.2), > 0 compressed
  double radius_i, radius_j;       // lever arms are radius - δ/2 (D6); wall: radius_j any finite value (Ω_j = 0)
  double effective_radius;         // R (1.3); wall: r_i
  double effective_mass;           // m* (1.6); wall: m_i
  double effective_inertia = 0.0;  // I* = I_i I_j / (I_i + I_j), I = (2/5) m r^2 (6.8); wall: I_i
  Vec3 relative_velocity;          // v_i - v_j
  Vec3 omega_i, omega_j;           // wall: omega_j = 0
  bool was_touching = false;       // the host's flag: the contact was alive after the last step (§3)
  double dt;
};

struct ContactOutput {
  bool touching;                // contact alive after this call: the host stores it as its flag
                                // (false after a break: the history was zeroed)
  Vec3 force_i;                 // total force on i; force on j is -force_i
  Vec3 torque_i, torque_j;      // torques on i and on j (j's includes the D6 lever arm)
  double normal_force;          // F_N = F_ne + F_nd, positive = repulsive (D10)
  double elastic_normal_force;  // F_ne
  double tangential_force;      // |F_S|
  double rolling_torque;        // |M_R|
  double twisting_torque;       // |M_t|
  double contact_radius;        // a (0 if not touching)
  double overlap;               // δ
  int state;                    // 0 no contact, 1 compressed (δ >= 0), 2 necked (δ < 0)
  // The limits of the three springs this step, for mobilisation() (0 where an effect is off): F_crit
  // (5.5), k_R ξ_crit (6.5) with the rolling spring's own torque k_R |ξ_R|, and M_t,crit (7.4).
  double sliding_limit;
  double rolling_limit;
  double rolling_spring_torque;
  double twisting_limit;
};

namespace detail {
inline Vec3 load_vec3(const double* h) { return {h[0], h[1], h[2]}; }
inline void store_vec3(double* h, const Vec3& v) {
  h[0] = v.x;
  h[1] = v.y;
  h[2] = v.z;
}

// Where one evaluation of the law stands. Between events it is the host's own state; on the step of an
// onset or a break (physics.md (3.3)-(3.5)) the law is evaluated at a quadrature point of the step while the
// geometry (normal, lever arms of D6) stays the host's, so that Newton's third law and the angular momentum
// of the pair hold as they do on every other step.
struct LawPoint {
  double overlap;        // δ of (2.1)-(2.9), (4.2) and (5.5)
  double spring_dt;      // the springs' increment v dt; 0: the stored springs as they are
  bool advancing;        // inside a step (the host gives half-step velocities): (4.5) and the stores apply
  bool rate_known;       // the history holds (4.5)'s rate of the last step (not for a new contact)
  double impulse_scale;  // the applied force and torques are this times the law's: (3.3)
};

// The law of a contact that is alive at `at` (§8 items 2-5): JKR or Hertz (D7), damping, sliding, rolling,
// twisting, and the output. The JKR root starts from the stored one ((2.8); (2.7) for a zero start).
template <class Fx>
[[gnu::always_inline]] inline ContactOutput live_contact(const ContactInput& in, const PairParameters& p,
                                                         const ContactRules& rules, double* history, bool jkr,
                                                         double delta_C_cubed, const LawPoint& at) {
  const double delta = at.overlap;
  const double dt = at.spring_dt;
  const double R = in.effective_radius;
  // §2 / D7: contact radius a, elastic normal force F_ne, sliding limit F_crit (5.5), and the
  // adhesive part 4 F_C x^{3/2} of F_ne, which is the rolling stiffness (6.4) (0 in the Hertz branch).
  double a = 0.0, F_ne = 0.0, F_crit = 0.0, F_C = 0.0, F_adhesive = 0.0;
  if (Fx::adhesion && jkr) {  // (jkr is false without Fx::adhesion; said so for the compiler, which sees no root slot)
    // u = sqrt(a) by (2.8) from last step's root, else (2.7); the adhesive term in u is
    // 2 sqrt(2π w E) u³ (no square root; both constants are the pair's, derive_constants)
    double u = jkr_root_from_previous(delta, p.jkr_c, R, history[Fx::root_slot]);
    if (!(u > 0.0)) u = std::sqrt(jkr_contact_radius(delta, delta_C_cubed, R));
    if (at.advancing) history[Fx::root_slot] = u;
    a = u * u;
    F_adhesive = 2.0 * p.root_2piwE * a * u;                         // sqrt(8π w E a³) = 4 F_C x^{3/2}
    F_ne = (4.0 / 3.0) * p.E_eff * a * (delta - 0.5 * p.jkr_c * u);  // (2.1) as (2.9): no division by R
    F_C = 1.5 * pi * p.w * R;                                        // (2.3)
    F_crit = critical_sliding_force(p.mu, F_ne, F_C);                // (5.5)
  } else {
    a = hertz_contact_radius(R, delta);
    F_ne = hertz_force(p.E_eff, a, delta);
    F_crit = critical_sliding_force_hertz(p.mu, F_ne);
  }

  const Vec3& n = in.normal;
  const double scale = at.impulse_scale;
  // §4: η_N = α sqrt(m* k_N), k_N = (4/3) E a (D2); η = 0 everywhere when damping is off.
  double eta_N = 0.0;
  double F_N = F_ne;
  if constexpr (Fx::damping) {
    eta_N = normal_damping_coefficient(p.alpha, in.effective_mass, normal_stiffness(p.E_eff, a));
    const double rate = dot(in.relative_velocity, n);  // δ̇ (1.8)
    if constexpr (Fx::events) {
      if (at.advancing) {  // (4.5): the rate at the force's time, not half a step behind it
        const double inverse_mass = 1.0 / in.effective_mass;
        const double kappa = 0.5 * eta_N * in.dt * inverse_mass;
        const double others = at.rate_known ? 0.5 * (rate - history[Fx::rate_slot]) : 0.0;
        F_N = centred_damping_force(F_ne, eta_N, rate + others, kappa);
        history[Fx::rate_slot] = rate - in.dt * scale * F_N * inverse_mass;
      } else {
        F_N += normal_damping_force(eta_N, rate);  // setup, single(): the host's velocities are the step's
      }
    } else {
      F_N += normal_damping_force(eta_N, rate);  // (1.9), (4.1)
    }
  }
  Vec3 force = n * (-F_N);  // (1.9): force on i = -F_N n
  Vec3 torque_i{0.0, 0.0, 0.0}, torque_j{0.0, 0.0, 0.0};
  // the springs' magnitudes and limits for single() and mobilisation(); 0 where an effect is off
  double tangential_force = 0.0, sliding_limit = 0.0;
  double rolling_torque_magnitude = 0.0, rolling_limit = 0.0, rolling_spring_torque = 0.0;
  double twisting_torque_magnitude = 0.0, twisting_limit = 0.0;

  if constexpr (Fx::sliding) {
    const double lever_i = in.radius_i - 0.5 * in.overlap;  // D6, of the host's geometry
    const double lever_j = in.radius_j - 0.5 * in.overlap;
    const Vec3 slip = sliding_velocity(in.relative_velocity, n, lever_i, lever_j, in.omega_i, in.omega_j);
    Vec3 spring = detail::load_vec3(history + Fx::sliding_slot);
    const SlidingForce sliding = sliding_force(spring, slip, n, tangential_stiffness(p.G_eff, a),
                                               tangential_damping_coefficient(eta_N), F_crit, dt);
    const Vec3& F_S = sliding.force;
    if (at.advancing) detail::store_vec3(history + Fx::sliding_slot, spring);
    force += F_S;
    const Vec3 n_cross_F = cross(n, F_S);  // §5: M_i = l_i n × F_S, M_j = l_j n × F_S (force on j is -F_S)
    torque_i += n_cross_F * lever_i;
    torque_j += n_cross_F * lever_j;
    tangential_force = sliding.magnitude;
    sliding_limit = F_crit;
  }

  // Rolling resistance exists only in the JKR branch: k_R = 4 F_C x^{3/2} (6.4) is 0 in the Hertz branch (D7),
  // where the spring would carry no torque, no damping (6.8) and no limit. Skipping it there (w = 0 pairs of a
  // mixed scene, adhesion off) leaves every force and torque as it was; the spring's slots are held at 0.
  if constexpr (Fx::rolling) {
    if (Fx::adhesion && jkr) {
      const double k_R = F_adhesive * rules.rolling_stiffness_factor;  // (6.4): 4 F_C x^{3/2}
      Vec3 spring = detail::load_vec3(history + Fx::rolling_slot);
      const Vec3 v_L = rolling_velocity(R, in.omega_i, in.omega_j, n);
      const double xi_crit = critical_rolling_displacement(p.theta, R);
      RollingTorque rolling;
      if constexpr (Fx::rolling_damping) {
        const double eta_R = rolling_damping_coefficient(rules.rolling_damping_ratio, k_R, in.effective_inertia, R);
        rolling = damped_rolling_torque(spring, v_L, n, k_R, eta_R, xi_crit, dt);
      } else {
        rolling = rolling_torque(spring, v_L, n, k_R, xi_crit, dt);
      }
      const Vec3& M_R = rolling.torque_i;
      if (at.advancing) detail::store_vec3(history + Fx::rolling_slot, spring);
      torque_i += M_R;  // (6.7): M_R,j = -M_R,i
      torque_j -= M_R;
      rolling_torque_magnitude = rolling.magnitude;
      rolling_limit = k_R * xi_crit;
      rolling_spring_torque = rolling.spring_torque;
    } else if (at.advancing) {
      detail::store_vec3(history + Fx::rolling_slot, Vec3{0.0, 0.0, 0.0});  // a Hertz contact has no spring
    }
  }

  if constexpr (Fx::twisting) {
    const double eta_Q = twisting_damping_coefficient(tangential_damping_coefficient(eta_N), a) *
                         rules.twisting_damping_factor;  // (7.3)
    double spring = history[Fx::twisting_slot];
    const double M_t_crit = critical_twisting_torque(rules.twist_coeff, a, F_crit);
    const double M_t =
        twisting_torque(spring, twisting_rate(in.omega_i, in.omega_j, n),
                        twisting_stiffness(p.G_eff, a) * rules.twisting_stiffness_factor, eta_Q, M_t_crit, dt);
    if (at.advancing) history[Fx::twisting_slot] = spring;
    torque_i += n * M_t;  // (7.2): torque on i = M_t n, on j = -M_t n
    torque_j -= n * M_t;
    twisting_torque_magnitude = std::fabs(M_t);
    twisting_limit = M_t_crit;
  }

  ContactOutput out;
  out.touching = true;
  out.force_i = force * scale;  // scale is 1 (and folded away) except on the step of an onset (3.3)
  out.torque_i = torque_i * scale;
  out.torque_j = torque_j * scale;
  out.normal_force = F_N;
  out.elastic_normal_force = F_ne;
  out.tangential_force = tangential_force;
  out.rolling_torque = rolling_torque_magnitude;
  out.twisting_torque = twisting_torque_magnitude;
  out.contact_radius = a;
  out.overlap = in.overlap;
  out.state = in.overlap >= 0.0 ? 1 : 2;
  out.sliding_limit = sliding_limit;
  out.rolling_limit = rolling_limit;
  out.rolling_spring_torque = rolling_spring_torque;
  out.twisting_limit = twisting_limit;
  return out;
}

// (3.3): a pair that was not in contact and is now at 0 <= δ < δ̇ Δt touched at the fraction
// φ = δ / (δ̇ Δt) of the last drift before now (the host's δ̇ is that drift's rate). The step applies the
// contact's impulse from the touch to the end of the step's half (t + Δt/2): (φ + 1/2) Δt times the law at
// the quadrature point θ (δ + δ̇ Δt/2) of that stretch, and the springs start with φ Δt of motion.
// A point for the one live_contact of compute_contact (no second copy of the law in the contact loop, and
// its output stays in registers: a call returning a ContactOutput would put every contact's output in memory).
inline LawPoint onset_point(const ContactInput& in, bool jkr, double rate_dt) {
  const double phi = in.overlap / rate_dt;
  const double theta = jkr ? onset_point_jkr : onset_point_hertz;
  return LawPoint{theta * (in.overlap + 0.5 * rate_dt), phi * in.dt, true, false, phi + 0.5};
}

// The force and torques a step applies (what a break step returns; its other outputs are 0).
struct AppliedLoad {
  Vec3 force_i, torque_i, torque_j;
};

// The output of no contact, assembled field by field: with events exact the host reads a broken contact's
// force, so this output reaches the force loop's additions, and a value-initialised ContactOutput{} there
// compiled to a `rep stos` of its 176 bytes and kept every contact's output in memory (the Hertz-only wall
// loop 4x slower). `load` is the applied force and torques (zero except at a break of events exact).
inline ContactOutput no_contact(const AppliedLoad& load, double overlap) {
  ContactOutput out;
  out.touching = false;
  out.force_i = load.force_i;
  out.torque_i = load.torque_i;
  out.torque_j = load.torque_j;
  out.normal_force = 0.0;
  out.elastic_normal_force = 0.0;
  out.tangential_force = 0.0;
  out.rolling_torque = 0.0;
  out.twisting_torque = 0.0;
  out.contact_radius = 0.0;
  out.overlap = overlap;
  out.state = 0;
  out.sliding_limit = 0.0;
  out.rolling_limit = 0.0;
  out.rolling_spring_torque = 0.0;
  out.twisting_limit = 0.0;
  return out;
}

// (3.4), (3.5): a live contact that is now at or beyond its break overlap δ_b while the last step's overlap
// δ - δ̇ Δt was above it broke inside the step. The contact's impulse from the start of the interval the
// last step's kick stood for (t - 3Δt/2) to the break is integrated under the force law's local shape (3.4)
// and what the last step applied for that interval is taken back: F = (λ - μ) F(δ_b) + (μ - 1) F(δ_prev), two evaluations of the
// law on copies of the history (the springs of the last step, advanced to the break for F(δ_b)). The
// history is then zeroed as at any break (3.2). Returns false (nothing applied) where the linear estimate
// puts the last step beyond δ_b too (no crossing in this step).
// `in` is taken by value: a reference to the contact loop's input would make the compiler build every
// contact's input in memory for this rare call.
template <class Fx>
[[gnu::noinline]] bool contact_break(const ContactInput in, const PairParameters& p, const ContactRules& rules,
                                     const double* history, bool jkr, double delta_C_cubed, AppliedLoad& load) {
  const double travel = -dot(in.relative_velocity, in.normal) * in.dt;  // |δ̇| Δt of a separating pair
  const BreakPoint point = break_point(jkr, delta_C_cubed, rules.break_rule);
  const double previous = in.overlap + travel;    // δ of the last step
  const double above = previous - point.overlap;  // D of (3.4)
  if (!(travel > 0.0) || !(above > 0.0)) return false;
  const BreakWeights w = break_weights(above, travel, point.exponent);
  double h_prev[max_history_size] = {}, h_break[max_history_size] = {};
  for (int k = 0; k < Fx::history_size; ++k) h_prev[k] = h_break[k] = history[k];
  if constexpr (Fx::adhesion) h_break[Fx::root_slot] = 0.0;  // (2.7) at δ_b: Newton has no slope at -δ_C
  const ContactOutput before =
      live_contact<Fx>(in, p, rules, h_prev, jkr, delta_C_cubed, LawPoint{previous, 0.0, true, true, 1.0});
  load.force_i = before.force_i * w.previous;
  load.torque_i = before.torque_i * w.previous;
  load.torque_j = before.torque_j * w.previous;
  if (jkr) {  // the Hertz law vanishes at its break point δ_b = 0 (a = 0)
    const LawPoint at_break{point.overlap, in.dt * above / travel, true, true, 1.0};
    const ContactOutput broken = live_contact<Fx>(in, p, rules, h_break, jkr, delta_C_cubed, at_break);
    load.force_i += broken.force_i * w.at_break;
    load.torque_i += broken.torque_i * w.at_break;
    load.torque_j += broken.torque_j * w.at_break;
  }
  return true;
}
}  // namespace detail

// One contact, one step (§8). `history` holds Fx::history_size doubles, all zero for a new pair;
// in.was_touching is the host's flag of the pair, which it sets to out.touching when it advances.
// - not touching and δ < 0: all-zero output, history untouched (the cheap early out, (3.1));
// - touching and δ <= break_overlap: history zeroed, touching = false ((3.2), D1); with Fx::events the
//   step's share of the contact's impulse up to the break (3.4) is still returned as force and torques
//   (the host adds them as for a live contact), else zero force;
// - Fx::adhesion false or w == 0: Hertz branch D7, contact only for δ > 0;
// - Fx::events: an onset inside the step applies its share (3.3), and the normal damping takes the rate at the
//   force's time (4.5); the applied force and torques of an event step are its impulse over Δt, the other
//   outputs the law's at the event's quadrature point;
// - update_history = false: the force of the stored springs (no v dt increment) and the history left
//   as it was — what a host needs for single() (the force applied last step) and for the force
//   evaluation at the start of a run, which must not advance the springs (LAMMPS setup, restarts). The
//   velocities are then the step's own (full-step), and no event is resolved (there is no last drift).
template <class Fx>
ContactOutput compute_contact(const ContactInput& in, const PairParameters& p, const ContactRules& rules,
                              double* history, bool update_history = true) {
  // The output is assembled once at the end, from scalars: a zero-filled ContactOutput at the start compiled
  // to a `rep stos` of its 176 bytes for every contact of the force loop; assembling it here instead cut the
  // full law's pair time by about a fifth (docs/notes/performance-2026-12.md, "Phase 3").
  const double delta = in.overlap;
  const double dt = update_history ? in.dt : 0.0;  // spring increments v dt only when advancing
  const bool was_touching = in.was_touching;
  // (3.1): no force before first touch
  if (!was_touching && delta < 0.0) {
    if constexpr (Fx::events) return detail::no_contact(detail::AppliedLoad{}, 0.0);
    return ContactOutput{};
  }

  const double R = in.effective_radius;
  // JKR unless adhesion is off or w = 0 (D7); a w so small that δ_C³ underflows (w < ~1e-140 J/m²)
  // is w = 0 too, so that the JKR formulas never see δ_C = 0.
  bool jkr = false;
  double delta_C_cubed = 0.0;
  if constexpr (Fx::adhesion) {
    if (p.w > 0.0) {
      delta_C_cubed = p.critical_overlap_cubed_per_radius * R;  // (2.5), = critical_overlap_cubed(E, w, R)
      jkr = delta_C_cubed > 0.0;
    }
  }

  bool alive;
  if (jkr) {
    // No cube root for a contact that was alive last step ((2.8)), one for a new one ((2.7) in its
    // dimensional form). The break test of a necked contact (§3, D1) compares cubes, δ³ > -δ_C³ (neck) or
    // δ³ > -δ_C³/9 (pulloff, (3^{-2/3})³ = 1/9), which orders like δ > -δ_C without δ_C's cube root.
    alive = true;
    if (delta < 0.0) {
      const double delta_cubed = delta * delta * delta;
      constexpr double pulloff_cubed = 1.0 / 9.0;  // (3^{-2/3})³ of D1's pulloff overlap
      alive = delta_cubed > -delta_C_cubed * (rules.break_rule == BreakRule::neck ? 1.0 : pulloff_cubed);
    }
  } else {
    alive = delta > 0.0;  // D7
  }
  if (!alive) {  // (3.2): the contact is deleted with all its history
    if constexpr (Fx::events) {
      detail::AppliedLoad load{};  // the break step's share of the impulse (3.5), through scalars
      const bool applied =
          was_touching && update_history && detail::contact_break<Fx>(in, p, rules, history, jkr, delta_C_cubed, load);
      if (was_touching && update_history)
        for (int k = 0; k < Fx::history_size; ++k) history[k] = 0.0;
      return detail::no_contact(load, applied ? delta : 0.0);
    }
    if (was_touching && update_history)
      for (int k = 0; k < Fx::history_size; ++k) history[k] = 0.0;
    return ContactOutput{};
  }
  // here δ > -δ_C (JKR: the clamp ov >= -1 of (2.7) holds) or δ > 0 (Hertz)
  detail::LawPoint at{delta, dt, update_history, was_touching, 1.0};
  if constexpr (Fx::events) {
    if (!was_touching && update_history) {
      const double rate_dt = dot(in.relative_velocity, in.normal) * in.dt;  // δ̇ Δt of the last drift
      if (delta < rate_dt) at = detail::onset_point(in, jkr, rate_dt);      // (3.3)
    }
  }
  return detail::live_contact<Fx>(in, p, rules, history, jkr, delta_C_cubed, at);
}

// How close a contact is to slipping (physics.md (8.1)): the largest of |F_S| / F_crit (5.5),
// k_R |ξ_R| / (k_R ξ_crit) (6.5) and |M_t| / M_t,crit (7.4) over the springs that are on and have a
// non-zero limit; 1 = at least one spring is at its limit, i.e. the contact slides, rolls or twists
// plastically; 0 for no contact. Granular physics calls this the mobilisation of friction. Not used
// by the force loop (the stores above are dead there and the compiler drops them); for single().
inline double mobilisation(const ContactOutput& out) {
  if (!out.touching) return 0.0;
  double m = 0.0;
  if (out.sliding_limit > 0.0) m = std::fmax(m, out.tangential_force / out.sliding_limit);
  if (out.rolling_limit > 0.0) m = std::fmax(m, out.rolling_spring_torque / out.rolling_limit);
  if (out.twisting_limit > 0.0) m = std::fmax(m, out.twisting_torque / out.twisting_limit);
  return std::fmin(m, 1.0);
}

// The per-contact quantities a host reports for contact networks, Z and P(f), in this order: LAMMPS's
// compute pair/local p1..p8 (pair_style jkr/marshall single()) and LIGGGHTS's contact diagnostics (history
// values of pair_style gran model jkr/marshall, read by compute pair/gran/local). The names are the column
// names of the decks' contact dumps. fn is positive when repulsive, negative when attractive (D10); delta is
// negative while necked; state 0 none, 1 compressed, 2 necked; mobilisation (8.1), 1 = a spring at its limit.
constexpr int contact_quantity_count = 8;
inline constexpr std::array<const char*, contact_quantity_count> contact_quantity_names = {
    "fn", "ft", "m_roll", "m_twist", "a", "delta", "state", "mobilisation"};

inline std::array<double, contact_quantity_count> contact_quantities(const ContactOutput& out) {
  if (!out.touching) return {};
  return {out.normal_force, out.tangential_force,           out.rolling_torque, out.twisting_torque, out.contact_radius,
          out.overlap,      static_cast<double>(out.state), mobilisation(out)};
}

}  // namespace core
}  // namespace adpack
