// adpack core: keeping a tangential spring (sliding ξ_S, rolling ξ_R) in the current tangent plane
// (physics.md 12.2, D5).
#pragma once

#include "core/vec3.hpp"

namespace adpack {
namespace core {

// Remove the normal component of `spring` and rescale it to its old length (12.2; Luding 2008 eq 17),
// so that a rigid rotation of the contact carries the spring along without changing its length.
// A spring lying exactly along n has no tangential direction left and becomes zero.
inline Vec3 project_onto_tangent_plane(const Vec3& spring, const Vec3& normal) {
  const Vec3 projected = spring - normal * dot(spring, normal);
  const double old_length2 = norm2(spring), new_length2 = norm2(projected);
  if (squared_length_in_range(old_length2) && squared_length_in_range(new_length2))
    return new_length2 == old_length2 ? projected : projected * std::sqrt(old_length2 / new_length2);
  // Rare: zero springs, or lengths whose squares under- or overflow.
  const double new_length = norm_scaled(projected);
  if (new_length == 0.0) return Vec3{0.0, 0.0, 0.0};
  return projected * (norm_scaled(spring) / new_length);
}

}  // namespace core
}  // namespace adpack
