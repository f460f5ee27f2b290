// adpack core: the divergence guards (physics.md 12.5) — when a contact's state means the integration
// has diverged — and the messages a host stops with. An overlap beyond the smaller radius puts a centre
// inside the other body, where no contact law holds; a non-finite input or output cannot come from a
// sound step. The host finds the atoms (its data) and turns the message into its own error.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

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

// The messages. `style` names the command ("jkr/marshall", "fix wall/jkr/marshall"); tags and steps are
// the host's numbers.
inline std::string non_finite_atom_message(const char* style, long long tag, const char* quantity, const Vec3& value,
                                           long long step, double dt, double advised, const UnitNames& u) {
  return detail::format(
      "%s: atom %lld has a non-finite %s (%g, %g, %g) at step %lld: the integration diverged "
      "before this step (timestep %.6g %s; advised timestep <= %.6g %s)",
      style, tag, quantity, value.x, value.y, value.z, step, dt, u.time, advised, u.time);
}

inline std::string non_finite_contact_message(const char* style, long long tag_i, long long tag_j, const char* quantity,
                                              const Vec3& force, double overlap, double distance, double radius_i,
                                              double radius_j, double speed, long long step, double dt, double advised,
                                              const UnitNames& u) {
  return detail::format(
      "%s: the contact of atoms %lld and %lld gives a non-finite %s at step %lld (force (%g, %g, "
      "%g) %s, overlap %g %s, centre distance %g %s, radii %g %g %s, relative speed %g %s; "
      "timestep %.6g %s, advised timestep <= %.6g %s)",
      style, tag_i, tag_j, quantity, step, force.x, force.y, force.z, u.force, overlap, u.length, distance, u.length,
      radius_i, radius_j, u.length, speed, u.speed, dt, u.time, advised, u.time);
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
                                            double advised, const UnitNames& u) {
  return detail::format(
      "%s: atoms %lld and %lld overlap by %.6g %s, more than the smaller radius %.6g %s, at step "
      "%lld: the integration has diverged, or the spheres were placed that way (relative speed "
      "%.6g %s; timestep %.6g %s, advised timestep <= %.6g %s)",
      style, tag_i, tag_j, overlap, u.length, smaller_radius, u.length, step, speed, u.speed, dt, u.time, advised,
      u.time);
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
