// adpack core: how a host builds the input of compute_contact from its per-atom data — for two spheres
// and for a sphere against a wall — and how a pair's history reads when the host swaps i and j.
#pragma once

#include "core/contact.hpp"
#include "core/effects.hpp"
#include "core/vec3.hpp"

namespace adpack {
namespace core {

// The state of one sphere as a host stores it.
struct SphereState {
  Vec3 position, velocity, omega;
  double radius, mass;
};

// (6.8): the moment of inertia of a solid sphere about its centre, (2/5) m r^2, and the reduced inertia
// of two. Hosts that integrate spheres (LAMMPS's fix nve/sphere, LIGGGHTS) use the same (2/5).
inline double solid_sphere_inertia(const SphereState& s) { return 0.4 * s.mass * s.radius * s.radius; }
inline double reduced_inertia(double I_i, double I_j) { return I_i * I_j / (I_i + I_j); }

// Sphere i against sphere j; `was_touching` is the host's flag of this pair from the last step.
inline ContactInput sphere_pair_input(const SphereState& i, const SphereState& j, bool was_touching, double dt) {
  ContactInput in;
  const Vec3 centre_line = j.position - i.position;
  const double distance = norm(centre_line);
  in.normal = centre_line * (1.0 / distance);   // (1.1): one division for the three components
  in.overlap = i.radius + j.radius - distance;  // (1.2)
  in.radius_i = i.radius;
  in.radius_j = j.radius;
  in.effective_radius = i.radius * j.radius / (i.radius + j.radius);                         // (1.3)
  in.effective_mass = i.mass * j.mass / (i.mass + j.mass);                                   // (1.6)
  in.effective_inertia = reduced_inertia(solid_sphere_inertia(i), solid_sphere_inertia(j));  // (6.8)
  in.relative_velocity = i.velocity - j.velocity;
  in.omega_i = i.omega;
  in.omega_j = j.omega;
  in.was_touching = was_touching;
  in.dt = dt;
  return in;
}

// Sphere i against a wall: the wall is a sphere of infinite radius and mass that does not rotate, so
// R = r_i (1.3), m* = m_i (1.6), Omega_j = 0. `normal` is the unit vector from the sphere's centre into
// the wall, `overlap` = r_i minus the centre's distance to the wall, `wall_velocity` the velocity of the
// wall's contact point.
inline ContactInput wall_input(const SphereState& i, const Vec3& normal, double overlap, const Vec3& wall_velocity,
                               bool was_touching, double dt) {
  ContactInput in;
  in.normal = normal;
  in.overlap = overlap;
  in.radius_i = i.radius;
  in.radius_j = i.radius;  // any finite value: with Omega_j = 0 the wall's lever arm multiplies nothing
  in.effective_radius = i.radius;
  in.effective_mass = i.mass;
  in.effective_inertia = solid_sphere_inertia(i);  // the wall does not rotate
  in.relative_velocity = i.velocity - wall_velocity;
  in.omega_i = i.omega;
  in.omega_j = Vec3{0.0, 0.0, 0.0};
  in.was_touching = was_touching;
  in.dt = dt;
  return in;
}

// The history of pair i-j as pair j-i stores it (a host that swaps the roles, e.g. LAMMPS's fix
// NEIGH_HISTORY across ranks): each value flips as history_layout says (only the sliding spring does, 5.1).
template <class Fx>
void history_seen_from_partner(const double* source, double* target) {
  constexpr HistoryLayout layout = history_layout(effect_flags<Fx>(), Fx::events);
  static_assert(layout.size == Fx::history_size, "the history table follows Effects' slots");
  for (int k = 0; k < Fx::history_size; ++k) target[k] = layout.slots[k].flips_for_partner ? -source[k] : source[k];
}

}  // namespace core
}  // namespace adpack
