// adpack core: walls that move, rotate or are curved — the input of compute_contact for a sphere against
// a rigid surface given by its contact point (a LAMMPS region, a cylinder), the curvature rule, the
// largest distance a wall contact can live at, the wall keywords and the wall fixes' messages.
//
// The wall is the r_j, m_j -> inf limit of a sphere pair (contact_inputs.hpp, wall_input), extended in two
// ways:
// - Motion. The relative velocity is v_i minus the velocity of the wall's surface point (translation and
//   rotation of the wall), and the wall's angular velocity Omega_w enters the rolling (6.1) and twisting
//   (7.1) rates as Omega_j. Its lever arm is l_j = r_j - delta/2 with r_j = 0: the wall's point at the D6
//   contact point (delta/2 inside the wall from its surface) moves at v_surface + Omega_w x (delta/2) n,
//   which is exactly what the -delta/2 arm adds to the sliding velocity (5.1). So a sphere and a wall in
//   rigid motion together (translation and rotation of the whole system) have zero sliding, rolling and
//   twisting rates: the law is frame-indifferent, as between two spheres.
// - Curvature. A surface with a radius of curvature r_c at the contact (positive convex, negative
//   concave; 0 = flat) gives R = r_i r_c / (r_i + r_c) (1.3 with r_j = r_c), so a concave wall holds a
//   sphere more strongly than a flat one (F_C = 3/2 pi w R grows) and a convex one less. LAMMPS's regions
//   give r_c = -2 r_cyl inside a cylinder or cone (the mean of the two principal curvatures 0 and
//   -1/r_cyl, since the contact of a sphere with a cylinder is not axisymmetric), -r_s inside a sphere,
//   +r_s / +2 r_cyl outside. m* stays m_i.
#pragma once

#include <cmath>
#include <string>

#include "core/contact.hpp"
#include "core/contact_inputs.hpp"
#include "core/jkr.hpp"
#include "core/settings.hpp"
#include "core/timestep_advice.hpp"
#include "core/units.hpp"
#include "core/vec3.hpp"

namespace adpack {
namespace core {

// The wall's settings that are geometry, not law: whether a curved surface's radius enters R.
struct WallSettings {
  bool curvature = true;
};

// `curvature on|off` (the one wall-only keyword); the same KeywordResult protocol as settings.hpp.
inline KeywordResult parse_wall_keyword(const char* keyword, const char* value, WallSettings& settings) {
  if (!detail::same(keyword, "curvature")) return KeywordResult{};
  if (value == nullptr) return detail::bad_keyword("keyword curvature needs a value");
  if (!parse_on_off(value, settings.curvature))
    return detail::bad_keyword("keyword curvature expects on or off, not '" + std::string(value) + "'");
  return detail::used_keyword();
}

// Largest R / r_i a curved wall may give. A host finds wall contacts within r_i + max_separation(R) of
// the surface before it knows the contact's curvature, so it uses this bound; R = 4 r_i is reached
// inside a sphere of radius 4/3 r_i (inside any cylinder or cone R < 2 r_i). A tighter concave surface is
// a conformal contact the JKR law of two spheres does not describe: the host stops.
constexpr double max_wall_radius_ratio = 4.0;

// R of a sphere of radius r_i against a surface of curvature radius r_c (0 = flat): r_i r_c / (r_i + r_c).
// NaN when the surface is concave and not larger than the sphere (r_c <= -r_i): no such contact exists.
inline double curved_wall_radius(double radius_i, double curvature_radius) {
  if (curvature_radius == 0.0) return radius_i;
  const double sum = radius_i + curvature_radius;
  if (curvature_radius < 0.0 && !(sum < 0.0)) return std::nan("");
  return radius_i * curvature_radius / sum;
}

// True if R is one the host's search distance covers and the law describes (see max_wall_radius_ratio).
inline bool wall_radius_supported(double R, double radius_i) {
  return R > 0.0 && R <= max_wall_radius_ratio * radius_i;
}

// The distance from a wall's surface within which a sphere of radius r_i can have a live contact with it:
// r_i plus the break distance (§3, D1) at the largest supported R. With adhesion off (or w = 0) just r_i.
inline double wall_search_distance(double radius_i, const PairParameters& wall, bool adhesion, BreakRule rule) {
  if (!adhesion) return radius_i;
  return radius_i + max_separation(wall.E_eff, wall.w, max_wall_radius_ratio * radius_i, rule);
}

// Sphere i against a moving, possibly curved wall. `normal`: unit, from the sphere's centre into the wall;
// `overlap`: r_i minus the centre's distance to the surface; `surface_velocity`: the velocity of the
// wall's surface point nearest the centre; `wall_omega`: the wall's angular velocity; `R`: the effective
// radius (curved_wall_radius, or r_i for a flat wall). With wall_omega = 0 and R = r_i this is wall_input.
inline ContactInput moving_wall_input(const SphereState& i, const Vec3& normal, double overlap,
                                      const Vec3& surface_velocity, const Vec3& wall_omega, double R, bool was_touching,
                                      double dt) {
  ContactInput in = wall_input(i, normal, overlap, surface_velocity, was_touching, dt);
  in.radius_j = 0.0;  // lever arm -delta/2: the wall's point at the D6 contact point (see the top)
  in.omega_j = wall_omega;
  in.effective_radius = R;
  return in;
}

// The angular velocity of a rigid motion from its velocity at a point p and at p + h e_x and p + h e_y
// (what a host without direct access to a wall's rotation can measure): v(p + h e) - v(p) = Omega x h e.
inline Vec3 angular_velocity_from_samples(const Vec3& v0, const Vec3& vx, const Vec3& vy, double h) {
  const Vec3 dx = (vx - v0) / h;  // (0, Omega_z, -Omega_y)
  const Vec3 dy = (vy - v0) / h;  // (-Omega_z, 0, Omega_x)
  return Vec3{dy.z, -dx.z, 0.5 * (dx.y - dy.x)};
}

// Messages of the wall fixes beyond those of guards.hpp.
inline std::string wall_centre_outside_message(const char* style, long long tag, const char* wall, const Vec3& x,
                                               const Vec3& v, long long step, double dt, const UnitNames& u) {
  return detail::format(
      "%s: atom %lld was in contact with %s and its centre is now outside it (x = (%g, %g, %g) %s, v = (%g, "
      "%g, %g) %s) at step %lld: the integration has diverged (the overlap passed the radius within one step) "
      "or the wall moved through the atom faster than the contact can push it (timestep %.6g %s)",
      style, tag, wall, x.x, x.y, x.z, u.length, v.x, v.y, v.z, u.speed, step, dt, u.time);
}

inline std::string wall_curvature_message(const char* style, long long tag, const char* wall, double curvature_radius,
                                          double radius, const UnitNames& u) {
  return detail::format(
      "%s: atom %lld (radius %g %s) touches %s where its surface is concave with radius %g %s: a sphere "
      "in a cavity less than %g times its own radius is a conformal contact the JKR law of two spheres does "
      "not describe (R = r r_c / (r + r_c) would exceed %g r); use a larger cavity or curvature off",
      style, tag, radius, u.length, wall, std::fabs(curvature_radius), u.length,
      max_wall_radius_ratio / (max_wall_radius_ratio - 1.0), max_wall_radius_ratio);
}

inline std::string wall_slots_message(const char* style, long long tag, const char* wall, int slots) {
  return detail::format(
      "%s: atom %lld has more than %d live contacts with %s (the most the region reports as touching): "
      "the region's faces are closer to each other than the atom's diameter plus the break distance",
      style, tag, slots, wall);
}

}  // namespace core
}  // namespace adpack
