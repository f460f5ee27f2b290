/* adpack LAMMPS adapter: fix wall/jkr/marshall/region, the surface of any LAMMPS region (block, cylinder,
   cone, sphere, prism, plane, union, intersect; moving, rotating) as a wall with the Marshall–Li contact
   law of plugin/core. Each face a sphere touches is one contact: R from the face's curvature
   (core/walls.hpp; r_i on a flat face), m* = m_i, the wall's material paired with itself; the wall's
   velocity at the contact point and its angular velocity enter the relative motion
   (core::moving_wall_input).

   fix ID group wall/jkr/marshall/region <region-ID> <material> [keywords]
       material: E <Pa> nu <-> w <J/m^2> e <-> mu <-> theta <rad>
       keywords: [adhesion on|off] [damping on|off|marshall] [sliding on|off] [rolling on|off]
                 [twisting on|off] [break neck|pulloff] [twist_limit c_t] [stiffness_scale lambda]
                 [rolling_damping zeta_R]
                 [curvature on|off]

   Each atom carries a fixed number of contact slots (the region's most touching contacts, Region::tmax),
   each with its touch flag, the face's id (Contact::iwall) and the core's history; the record migrates
   with the atom and is written to restart files. The region's motion state (its last displacement and
   angle, from which LAMMPS differences the wall velocity) is written to the restart file too, as fix
   wall/gran/region does. Global vector: live contacts, necked contacts, total force of the wall on the
   atoms (x, y, z). */
#pragma once

#include "fix_wall_jkr_marshall_base.h"

#include <string>

namespace LAMMPS_NS {

class FixWallJkrMarshallRegion : public FixWallJkrMarshallBase {
 public:
  FixWallJkrMarshallRegion(class LAMMPS *, int, char **);
  ~FixWallJkrMarshallRegion() override;
  void init() override;
  void post_force(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 private:
  std::string restart_width_causes() const override;
  std::string region_id;
  class Region *region;
  bool motion_reset;    // the restart file's region motion did not match the region: reset it at init
  // The per-atom record: `slots` contact slots of `slot_width` doubles each, a slot being
  // [touch flag, face id, core history]; a free slot is all zero.
  int slots;
  int slot_width;
  static constexpr int touch_offset = 0;
  static constexpr int face_offset = 1;
  static constexpr int history_offset = 2;
  int *slot_of_contact;    // per contact of the region's list: the atom's slot, or -1 (scratch, size cmax)
  int contact_capacity;
  double *fresh_history;    // a new contact's history at setup, which never claims a slot

  template <class Fx> [[gnu::flatten]] void apply_wall();    // the law inlined into the loop (see the pair style)
  std::string wall_name(int face) const;
  [[noreturn, gnu::noinline, gnu::cold]] void stop_outside(int i) const;
  [[noreturn, gnu::noinline, gnu::cold]] void stop_beyond_wall(int i, double overlap, int face) const;
  [[noreturn, gnu::noinline, gnu::cold]] void stop_non_finite_result(int i, double overlap, int face) const;
  [[noreturn, gnu::noinline, gnu::cold]] void stop_bad_curvature(int i, double curvature_radius, int face) const;
};

}    // namespace LAMMPS_NS
