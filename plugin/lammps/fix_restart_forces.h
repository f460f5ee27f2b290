/* adpack LAMMPS adapter: internal fix ADPACK/RESTART_FORCES, created by pair_style jkr/marshall, that
   makes a run continued from a restart file follow the uninterrupted trajectory.

   Why: velocity Verlet evaluates the forces of step n with the half-step velocities v(n - 1/2). A run
   that starts (setup) recomputes them with the full-step v(n), so every velocity-dependent force — the
   contact damping of physics.md §4 — differs by O(dt) for that one step, and the difference then grows
   in a chaotic packing. This fix writes each atom's last total force and torque into the restart file,
   together with the state they belong to (unwrapped position, velocity, spin). At the first setup after
   read_restart it puts them back in place of the recomputed ones — but only if every atom's state is
   still exactly the saved one (otherwise, e.g. after a `velocity` or `displace_atoms` command, the
   recomputed forces are kept). It does nothing per time step. It must be the last fix (so that its setup
   follows all fixes that add forces): the pair style appends it at its first init. */
#pragma once

#include "fix_per_atom_record.h"

namespace LAMMPS_NS {

class FixRestartForces : public FixPerAtomRecord {
 public:
  FixRestartForces(class LAMMPS *, int, char **);
  int setmask() override;
  void setup(int) override;
  void post_run() override;
  void unpack_restart(int, int) override;

  static constexpr const char *style_name = "ADPACK/RESTART_FORCES";

 protected:
  void before_restart_write(int i) override;

 private:
  bool restored_pending;    // records were read from a restart file and not yet used
  void save_state(int i);
  bool state_matches(int i) const;
};

}    // namespace LAMMPS_NS
