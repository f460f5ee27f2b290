// adpack core: the divergence guards (physics.md 12.5) — when a contact's state means the integration
// has diverged — and the messages a host stops with. An overlap beyond the smaller radius puts a centre
// inside the other body, where no contact law holds; a non-finite input or output cannot come from a
// sound step. The host finds the atoms (its data) and turns the message into its own error.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "core/material.hpp"
#include "core/timestep_advice.hpp"
#include "core/units.hpp"
#include "core/vec3.hpp"

namespace adpack {
namespace core {

// > 0 when the overlap of two spheres passes the smaller radius (tracked without a branch in a host's
// contact loop, then tested once).
inline double overlap_beyond_smaller_radius(double overlap, double radius_i, double radius_j) {
  return overlap - std::min(radius_i, radius_j);
}

// A sphere whose centre reached the wall, or whose overlap is not a number (NaN fails the comparison).
inline bool wall_overlap_diverged(double overlap, double radius) { return !(overlap < radius); }

// Sum of n contiguous doubles (a host's per-atom array): non-finite if any value is (inf and NaN propagate),
// so one pass over all atoms tells whether any of them needs looking at. Four partial sums keep the adds
// independent. Finite values large enough to overflow the sum (> 1e300) are flagged too; the host's exact
// per-atom search then finds nothing and the run goes on.
inline double checksum(const double* values, int n) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int k = 0;
  for (; k + 4 <= n; k += 4) s0 += values[k], s1 += values[k + 1], s2 += values[k + 2], s3 += values[k + 3];
  for (; k < n; k++) s0 += values[k];
  return (s0 + s1) + (s2 + s3);
}

inline bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// "advised timestep <= X s", or what is known when no advice could be made yet.
inline std::string advised_words(double advised, const UnitNames& u) {
  if (!std::isfinite(advised) || !(advised > 0.0)) return "no timestep advice yet: no particles when it was last made";
  return detail::format("advised timestep <= %.6g %s", advised, u.time);
}

// Hertz estimate of the largest overlap of an impact at relative normal speed v (w = 0, no damping):
// (1/2) m* v^2 = (8/15) E sqrt(R) delta^(5/2), physics.md (9.5)'s energy balance.
inline double hertz_max_overlap(double E_eff, double R, double m_eff, double v) {
  return std::pow(15.0 * m_eff * v * v / (16.0 * E_eff * std::sqrt(R)), 0.4);
}

// Why two spheres ended up overlapping by more than the smaller radius, and what to change: the timestep
// beyond the advice, the material too soft for the impact (the Hertz estimate of the largest overlap at the
// pair's relative speed passes the smaller radius — a soft pair passes through nearly undecelerated, so its
// present speed is close to its impact speed), both, or neither (placed that way, or moved by another
// command). The E factor brings the estimate down to a tenth of the radius (delta_max scales as E^(-2/5)).
inline std::string deep_overlap_cause(const PairParameters& p, double R, double m_eff, double smaller_radius,
                                      double speed, double dt, double advised, const UnitNames& u) {
  const double delta_max = hertz_max_overlap(p.E_eff, R, m_eff, speed);
  const bool too_soft = delta_max > smaller_radius;
  const bool timestep_too_large = std::isfinite(advised) && dt > advised * (1.0 + advice_rounding_allowance);
  const std::string estimate = detail::format(
      "the Hertz estimate of the largest overlap at the relative speed %.4g %s, "
      "(15 m* v^2 / (16 E* R^(1/2)))^(2/5), is %.4g %s",
      speed, u.speed, delta_max, u.length);
  const std::string soft = detail::format(
      "the material is too soft for this impact: %s, beyond the smaller radius; raise Young's "
      "modulus about %.3g-fold (the pair's E* = %.4g %s) to keep it near a tenth of the radius, or "
      "lower the impact speed",
      estimate.c_str(), std::pow(delta_max / (0.1 * smaller_radius), 2.5), p.E_eff, u.pressure);
  const std::string timestep = detail::format("the timestep %.4g %s is %.3g times the advised %.4g %s; lower it", dt,
                                              u.time, dt / advised, advised, u.time);
  if (timestep_too_large && too_soft) return "cause: " + timestep + "; and " + soft;
  if (timestep_too_large) return "cause: " + timestep + " (" + estimate + ")";
  if (too_soft) return "cause: " + soft;
  return "cause: neither the material nor the timestep (" + estimate +
         ", and the timestep is within the advice): the spheres were placed overlapping, or another command "
         "moved them";
}

// The messages. `style` names the command ("jkr/marshall", "fix wall/jkr/marshall"); tags and steps are
// the host's numbers.
inline std::string non_finite_atom_message(const char* style, long long tag, const char* quantity, const Vec3& value,
                                           long long step, double dt, double advised, const UnitNames& u) {
  return detail::format(
      "%s: atom %lld has a non-finite %s (%g, %g, %g) at step %lld: the integration diverged "
      "before this step (timestep %.6g %s; %s)",
      style, tag, quantity, value.x, value.y, value.z, step, dt, u.time, advised_words(advised, u).c_str());
}

inline std::string non_finite_contact_message(const char* style, long long tag_i, long long tag_j, const char* quantity,
                                              const Vec3& force, double overlap, double distance, double radius_i,
                                              double radius_j, double speed, long long step, double dt, double advised,
                                              const UnitNames& u) {
  return detail::format(
      "%s: the contact of atoms %lld and %lld gives a non-finite %s at step %lld (force (%g, %g, "
      "%g) %s, overlap %g %s, centre distance %g %s, radii %g %g %s, relative speed %g %s; "
      "timestep %.6g %s, %s)",
      style, tag_i, tag_j, quantity, step, force.x, force.y, force.z, u.force, overlap, u.length, distance, u.length,
      radius_i, radius_j, u.length, speed, u.speed, dt, u.time, advised_words(advised, u).c_str());
}

inline std::string non_finite_sum_message(const char* style, long long tag, const Vec3& force, const Vec3& torque,
                                          long long step, const UnitNames& u) {
  return detail::format(
      "%s: atom %lld has a non-finite force or torque after the contact forces at step %lld "
      "(force (%g, %g, %g) %s, torque (%g, %g, %g) %s)",
      style, tag, step, force.x, force.y, force.z, u.force, torque.x, torque.y, torque.z, u.torque);
}

inline std::string diverged_overlap_message(const char* style, long long tag_i, long long tag_j, double overlap,
                                            double smaller_radius, double speed, long long step, double dt,
                                            double advised, const std::string& cause, const UnitNames& u) {
  return detail::format(
      "%s: atoms %lld and %lld overlap by %.6g %s, more than the smaller radius %.6g %s, at step "
      "%lld: the integration has diverged, or the spheres were placed that way (relative speed "
      "%.6g %s; timestep %.6g %s, %s); %s",
      style, tag_i, tag_j, overlap, u.length, smaller_radius, u.length, step, speed, u.speed, dt, u.time,
      advised_words(advised, u).c_str(), cause.c_str());
}

inline std::string wall_non_finite_state_message(const char* style, long long tag, const Vec3& x, const Vec3& v,
                                                 long long step, double dt, const UnitNames& u) {
  return detail::format(
      "%s: atom %lld has a non-finite position or velocity (x = (%g, %g, %g), v = (%g, %g, %g)) at "
      "step %lld: the integration diverged before this step (timestep %.6g %s)",
      style, tag, x.x, x.y, x.z, v.x, v.y, v.z, step, dt, u.time);
}

inline std::string wall_overlap_message(const char* style, long long tag, const char* wall, double overlap,
                                        double radius, const char* where, long long step, double dt,
                                        const UnitNames& u) {
  return detail::format(
      "%s: atom %lld overlaps the %s wall by %.6g %s, more than its radius %.6g %s (%s), at step "
      "%lld: the integration has diverged, or the atom was placed beyond the wall (timestep %.6g %s)",
      style, tag, wall, overlap, u.length, radius, u.length, where, step, dt, u.time);
}

inline std::string wall_non_finite_result_message(const char* style, long long tag, const char* wall, double overlap,
                                                  double radius, long long step, double dt, const UnitNames& u) {
  return detail::format(
      "%s: the contact of atom %lld with the %s wall gives a non-finite force or torque at step "
      "%lld (overlap %.6g %s, radius %.6g %s; timestep %.6g %s)",
      style, tag, wall, step, overlap, u.length, radius, u.length, dt, u.time);
}

}  // namespace core
}  // namespace adpack
