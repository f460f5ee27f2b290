/* adpack LAMMPS adapter: the LAMMPS glue the two wall fixes (wall/jkr/marshall, wall/jkr/marshall/region)
   share — the atom_style check, the global vector (WallTally), POST_FORCE with the setup call, the
   run_style respa check, adding a contact's force and torque to its atom, and the stop on a non-finite
   position or velocity. The host-free rules stay in plugin/core (core/walls.hpp, core/guards.hpp). */
#pragma once

#include "fix_per_atom_record.h"
#include "wall_common.h"

#include "atom.h"

#include "core/contact_inputs.hpp"

namespace LAMMPS_NS {

class FixWallJkrMarshallBase : public FixPerAtomRecord {
 public:
  // Stops with error->all naming `command` unless the atoms carry radius, rmass, omega and torque.
  FixWallJkrMarshallBase(class LAMMPS *, int, char **, const char *array_name, const char *command);
  int setmask() override;
  void init() override;    // stops on run_style respa
  void setup(int) override;
  double compute_vector(int) override;

 protected:
  const char *const command;
  adpack::lammps_adapter::WallLaw law;
  adpack::lammps_adapter::WallTally tally;

  // Local atom i as the core takes it: position, velocity, spin, radius, mass (in force units, core/units.hpp).
  adpack::core::SphereState sphere_state(int i) const
  {
    const double *x = atom->x[i], *v = atom->v[i], *omega = atom->omega[i];
    return adpack::core::SphereState{adpack::core::Vec3{x[0], x[1], x[2]}, adpack::core::Vec3{v[0], v[1], v[2]},
                                     adpack::core::Vec3{omega[0], omega[1], omega[2]}, atom->radius[i],
                                     law.units.mass(atom->rmass[i])};
  }
  // A contact of local atom i: counted in the tally if alive, its force and torque added to the atom's (a
  // contact that broke in this step has a force under events exact, physics.md (3.5)).
  void add_contact(int i, const adpack::core::ContactOutput &out)
  {
    tally.add(out);
    double *f = atom->f[i], *torque = atom->torque[i];
    f[0] += out.force_i.x;
    f[1] += out.force_i.y;
    f[2] += out.force_i.z;
    torque[0] += out.torque_i.x;
    torque[1] += out.torque_i.y;
    torque[2] += out.torque_i.z;
  }
  // Stops with error->one naming atom i if its position or velocity is not finite; returns otherwise.
  void stop_if_non_finite_state(int i) const;
};

}    // namespace LAMMPS_NS
