/* adpack LAMMPS adapter: fix wall/jkr/marshall, fixed flat walls normal to x, y or z, or the inside of a
   cylinder about the z axis, with the Marshall–Li contact law of plugin/core. A sphere i meets the wall as
   a pair with R = r_i and m* = m_i (the limit r_j, m_j -> inf; inside the cylinder R also has the
   cylinder's curvature, core/walls.hpp), the wall's material paired with itself (core::same_material of
   the fix's keywords).

   fix ID group wall/jkr/marshall xplane|yplane|zplane <lo|NULL> <hi|NULL> <material> [keywords]
   fix ID group wall/jkr/marshall zcylinder <radius> <material> [keywords]
       material: E <Pa> nu <-> w <J/m^2> e <-> mu <-> theta <rad>
       keywords: [adhesion on|off] [damping on|off|marshall] [sliding on|off] [rolling on|off]
                 [twisting on|off] [break neck|pulloff] [twist_limit c_t] [stiffness_scale lambda]
                 [rolling_damping zeta_R]
                 [curvature on|off]

   Each atom carries its touch flag and the history of its one wall contact (with the nearer plane); it
   migrates with the atom and is written to restart files (restart_peratom). Global vector: live contacts,
   necked contacts, total force of the wall on the atoms (x, y, z). */
#pragma once

#include "fix_wall_jkr_marshall_base.h"

namespace LAMMPS_NS {

class FixWallJkrMarshall : public FixWallJkrMarshallBase {
 public:
  FixWallJkrMarshall(class LAMMPS *, int, char **);
  ~FixWallJkrMarshall() override;
  void post_force(int) override;

 private:
  enum class Shape { plane, zcylinder };
  Shape shape;
  int axis;    // plane: 0, 1, 2 for x, y, z
  bool has_lo, has_hi;
  double lo, hi;              // plane positions along the axis
  double cylinder_radius;     // zcylinder: about the z axis through x = y = 0
  double curvature_radius;    // zcylinder: the surface's r_c (core/walls.hpp): -2 radius, or 0 with curvature off
  // The per-atom record: the touch flag of the atom's wall contact (this host's one copy of it), then the
  // core's history of that contact.
  static constexpr int touch_slot = 0;
  static constexpr int history_slot = 1;

  template <class Fx> [[gnu::flatten]] void apply_walls();    // the law inlined into the loop (see the pair style)
  const char *wall_name(bool lower) const;
  // divergence guards (physics.md 12.5), cold paths: each stops with error->one naming the atom
  [[noreturn, gnu::noinline, gnu::cold]] void stop_beyond_wall(int i, double overlap, bool lower) const;
  [[noreturn, gnu::noinline, gnu::cold]] void stop_non_finite_result(int i, double overlap, bool lower) const;
  [[noreturn, gnu::noinline, gnu::cold]] void stop_bad_curvature(int i) const;
};

}    // namespace LAMMPS_NS
