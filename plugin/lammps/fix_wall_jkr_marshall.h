/* adpack LAMMPS adapter: fix wall/jkr/marshall, flat walls normal to z with the Marshall–Li contact law
   of plugin/core. A sphere i meets the wall as a pair with R = r_i and m* = m_i (the limit r_j, m_j -> inf),
   the wall's material paired with itself (core::same_material of the fix's keywords).

   fix ID group wall/jkr/marshall zplane <lo|NULL> <hi|NULL> E <Pa> nu <-> w <J/m^2> e <-> mu <-> theta <rad>
       [adhesion on|off] [damping on|off|marshall] [sliding on|off] [rolling on|off] [twisting on|off]
       [break neck|pulloff] [twist_limit c_t]

   Each atom carries its touch flag and the history of its one wall contact; it migrates with the atom and is written to
   restart files (restart_peratom). */
#pragma once

#include "fix_per_atom_record.h"

#include "core/contact.hpp"
#include "core/settings.hpp"

namespace LAMMPS_NS {

class FixWallJkrMarshall : public FixPerAtomRecord {
 public:
  FixWallJkrMarshall(class LAMMPS *, int, char **);
  ~FixWallJkrMarshall() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;

 private:
  adpack::core::ModelSettings model;
  adpack::core::ContactRules contact_rules;    // the model's rules (model.contact_rules())
  adpack::core::PairParameters wall_parameters;
  bool has_lo, has_hi;
  double lo, hi;    // wall positions along z
  // The per-atom record: the touch flag of the atom's wall contact (this host's one copy of it), then the
  // core's history of that contact.
  static constexpr int touch_slot = 0;
  static constexpr int history_slot = 1;

  template <class Fx> void apply_walls();
  // divergence guards (physics.md 12.5), cold paths: each stops with error->one naming the atom
  [[noreturn]] void stop_beyond_wall(int i, double overlap, bool lower) const;
  [[noreturn]] void stop_non_finite_result(int i, bool lower) const;
};

}    // namespace LAMMPS_NS
