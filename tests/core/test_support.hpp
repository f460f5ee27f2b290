// Shared helpers of the core tests: reference materials, random contacts, rotations, history layout.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "core/contact.hpp"
#include "core/timescales.hpp"

namespace adpack {
namespace core {
namespace testing {

// physics.md §9.3 worked example: r = 1 µm equal spheres, ρ = 2500 kg/m³, w = 30 mJ/m², E = 1 GPa,
// ν = 0.3; e, μ, θ as given.
inline Material worked_example_material(double e = 1.0, double mu = 0.3, double theta = 0.01) {
  return Material{1e9, 0.3, 0.03, e, mu, theta};
}
constexpr double worked_example_radius = 1e-6;
constexpr double worked_example_density = 2500.0;
inline double sphere_mass(double r, double rho) { return 4.0 / 3.0 * pi * r * r * r * rho; }

// Overlap of the JKR equilibrium F_ne = 0 (x = 1): δ/δ_C = (2/3) 6^{1/3}, table of §2.
constexpr double equilibrium_overlap_ratio = 2.0 / 3.0 * cbrt_6;

// An oblique orthonormal frame (no component zero, so that no axis is special): a contact normal and two
// tangents.
const Vec3 n_ref = Vec3{1.0, 2.0, 2.0} / 3.0;   // unit
const Vec3 t_ref = Vec3{2.0, 1.0, -2.0} / 3.0;  // unit, ⊥ n_ref
const Vec3 b_ref = cross(n_ref, t_ref);         // unit, ⊥ both

// A contact of two equal spheres along n with everything else at rest.
inline ContactInput resting_pair(const Vec3& n, double overlap, double r, double m, double dt) {
  ContactInput in;
  in.normal = n;
  in.overlap = overlap;
  in.radius_i = r;
  in.radius_j = r;
  in.effective_radius = 0.5 * r;
  in.effective_mass = 0.5 * m;
  in.relative_velocity = {0.0, 0.0, 0.0};
  in.omega_i = {0.0, 0.0, 0.0};
  in.omega_j = {0.0, 0.0, 0.0};
  in.dt = dt;
  return in;
}

// All history values of a contact independent of which effects are compiled in, and the host's flag
// of whether the contact was alive (ContactInput::was_touching in, ContactOutput::touching out).
struct FullHistory {
  bool touch = false;
  Vec3 sliding{0.0, 0.0, 0.0};
  Vec3 rolling{0.0, 0.0, 0.0};
  double twisting = 0.0;
};

// A zeroed history buffer of Fx (a new pair), with one spare double so that effects without springs
// (history_size 0) still have an array to point to.
template <class Fx>
using HistoryBuffer = std::array<double, Fx::history_size + 1>;

// The springs of `full` in Fx's layout (the flag is not part of the history: see host_step).
template <class Fx>
void to_layout(const FullHistory& full, double* h) {
  if constexpr (Fx::sliding) {
    h[Fx::sliding_slot] = full.sliding.x;
    h[Fx::sliding_slot + 1] = full.sliding.y;
    h[Fx::sliding_slot + 2] = full.sliding.z;
  }
  if constexpr (Fx::rolling) {
    h[Fx::rolling_slot] = full.rolling.x;
    h[Fx::rolling_slot + 1] = full.rolling.y;
    h[Fx::rolling_slot + 2] = full.rolling.z;
  }
  if constexpr (Fx::twisting) h[Fx::twisting_slot] = full.twisting;
}

// The springs of Fx's layout, with the host's flag `touch`.
template <class Fx>
FullHistory from_layout(const double* h, bool touch) {
  FullHistory full;
  full.touch = touch;
  if constexpr (Fx::sliding) full.sliding = {h[Fx::sliding_slot], h[Fx::sliding_slot + 1], h[Fx::sliding_slot + 2]};
  if constexpr (Fx::rolling) full.rolling = {h[Fx::rolling_slot], h[Fx::rolling_slot + 1], h[Fx::rolling_slot + 2]};
  if constexpr (Fx::twisting) full.twisting = h[Fx::twisting_slot];
  return full;
}

// One call of compute_contact as a host makes it: in.was_touching from the host's flag, and the flag
// set to out.touching when the call advances (update_history = true).
template <class Fx>
ContactOutput host_step(ContactInput in, const PairParameters& p, const ContactRules& rules, double* history,
                        bool& touching, bool update_history = true) {
  in.was_touching = touching;
  const ContactOutput out = compute_contact<Fx>(in, p, rules, history, update_history);
  if (update_history) touching = out.touching;
  return out;
}

// The same for a FullHistory: its springs in Fx's layout, one call, and `full` replaced by what the host
// keeps afterwards (springs and flag).
template <class Fx>
ContactOutput host_step(const ContactInput& in, const PairParameters& p, const ContactRules& rules, FullHistory& full,
                        bool update_history = true) {
  HistoryBuffer<Fx> h{};
  to_layout<Fx>(full, h.data());
  bool touching = full.touch;
  const ContactOutput out = host_step<Fx>(in, p, rules, h.data(), touching, update_history);
  full = from_layout<Fx>(h.data(), touching);
  return out;
}

// A proper rotation as a 3x3 matrix.
struct Rotation {
  double m[3][3];
  Vec3 operator()(const Vec3& v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
};

// Rotation by `angle` about the unit `axis` (Rodrigues).
inline Rotation axis_angle_rotation(const Vec3& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  const double x = axis.x, y = axis.y, z = axis.z;
  return Rotation{{{t * x * x + c, t * x * y - s * z, t * x * z + s * y},
                   {t * x * y + s * z, t * y * y + c, t * y * z - s * x},
                   {t * x * z - s * y, t * y * z + s * x, t * z * z + c}}};
}

inline Vec3 random_unit_vector(std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (;;) {
    const Vec3 v{gauss(rng), gauss(rng), gauss(rng)};
    const double l = norm(v);
    if (l > 1e-3) return v / l;
  }
}

inline Rotation random_rotation(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-pi, pi);
  return axis_angle_rotation(random_unit_vector(rng), angle(rng));
}

inline Vec3 random_vector(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return Vec3{u(rng), u(rng), u(rng)} * scale;
}

inline double log_uniform(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(std::log(lo), std::log(hi));
  return std::exp(u(rng));
}

// A random contact state with everything that compute_contact reads: material, geometry, velocities,
// spins and a history whose springs lie around (0 to 2x) their limits, in arbitrary directions.
struct RandomContact {
  PairParameters pair;
  ContactRules rules;
  ContactInput input;
  FullHistory history;
  double delta_C;  // 0 for w = 0
};

struct RandomContactRanges {
  double E_lo = 1e6, E_hi = 1e11;
  double w_hi = 0.5;
  double r_lo = 1e-7, r_hi = 1e-4;
  double radius_ratio_max = 10.0;
  double e_lo = 0.05;
};

inline RandomContact random_contact(std::mt19937_64& rng, const RandomContactRanges& ranges = {}) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  RandomContact c;
  const auto random_material = [&]() {
    Material m;
    m.E = log_uniform(rng, ranges.E_lo, ranges.E_hi);
    m.nu = -0.9 + 1.39 * u01(rng);
    m.w = ranges.w_hi * u01(rng);
    m.e = ranges.e_lo + (1.0 - ranges.e_lo) * u01(rng);
    m.mu = u01(rng);
    m.theta = 0.05 * u01(rng);
    return m;
  };
  const Material mi = random_material(), mj = random_material();
  c.pair = mix(mi, mj, u01(rng) < 0.5 ? DampingRule::exact : DampingRule::marshall);
  c.rules.break_rule = u01(rng) < 0.5 ? BreakRule::neck : BreakRule::pulloff;
  c.rules.twist_coeff = u01(rng) < 0.5 ? 3.0 * pi / 16.0 : 2.0 / 3.0;

  const double r_i = log_uniform(rng, ranges.r_lo, ranges.r_hi);
  const double r_j =
      std::min(ranges.r_hi,
               std::max(ranges.r_lo, r_i * log_uniform(rng, 1.0 / ranges.radius_ratio_max, ranges.radius_ratio_max)));
  const double R = r_i * r_j / (r_i + r_j);
  const double rho = 500.0 + 9500.0 * u01(rng);
  const double m_i = sphere_mass(r_i, rho), m_j = sphere_mass(r_j, rho);
  const double m_eff = m_i * m_j / (m_i + m_j);

  c.delta_C = c.pair.w > 0.0 ? jkr_scales(c.pair.E_eff, c.pair.w, R).delta_C : 0.0;
  const double r_min = std::min(r_i, r_j);
  const double delta = -c.delta_C + (0.5 * r_min + c.delta_C) * std::pow(u01(rng), 3.0);  // dense near -δ_C

  // Velocity scale: up to a few m/s, spins up to that over the radius.
  const double v = log_uniform(rng, 1e-4, 10.0);
  ContactInput& in = c.input;
  in.normal = random_unit_vector(rng);
  in.overlap = delta;
  in.radius_i = r_i;
  in.radius_j = r_j;
  in.effective_radius = R;
  in.effective_mass = m_eff;
  in.relative_velocity = random_vector(rng, v);
  in.omega_i = random_vector(rng, v / r_i);
  in.omega_j = random_vector(rng, v / r_j);
  // A time step somewhere between tiny and far too large, relative to the Hertz time at v.
  in.dt = hertz_contact_time(c.pair.E_eff, R, m_eff, v) * log_uniform(rng, 1e-5, 1.0);

  // Springs of the order of their limits (computed at a = a representative contact radius).
  const double a_scale =
      c.pair.w > 0.0 ? jkr_scales(c.pair.E_eff, c.pair.w, R).a0 : std::sqrt(R * std::max(delta, 1e-3 * r_min));
  const double F_scale = c.pair.w > 0.0
                             ? 2.0 * c.pair.mu * jkr_scales(c.pair.E_eff, c.pair.w, R).F_C
                             : c.pair.mu * (4.0 / 3.0) * c.pair.E_eff * a_scale * std::max(delta, 1e-3 * r_min);
  const double k_T = tangential_stiffness(c.pair.G_eff, a_scale);
  c.history.touch = u01(rng) < 0.8;
  if (c.history.touch) {
    c.history.sliding = random_vector(rng, 2.0 * F_scale / k_T);
    c.history.rolling = random_vector(rng, 2.0 * c.pair.theta * R);
    c.history.twisting = (2.0 * u01(rng) - 1.0) * 2.0 * F_scale * a_scale / twisting_stiffness(c.pair.G_eff, a_scale);
  }
  return c;
}

}  // namespace testing
}  // namespace core
}  // namespace adpack
