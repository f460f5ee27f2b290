/* adpack LAMMPS adapter: the shared glue of the wall fixes (see fix_wall_jkr_marshall_base.h). */
#include "fix_wall_jkr_marshall_base.h"

#include "atom.h"
#include "error.h"
#include "update.h"

#include "core/guards.hpp"
#include "core/units.hpp"

using namespace LAMMPS_NS;
using namespace FixConst;
namespace core = adpack::core;
namespace adapter = adpack::lammps_adapter;

FixWallJkrMarshallBase::FixWallJkrMarshallBase(LAMMPS *lmp, int narg, char **arg, const char *array_name,
                                               const char *command) :
    FixPerAtomRecord(lmp, narg, arg, array_name),
    command(command)
{
  if (const char *why = core::unit_style_refusal(update->unit_style))
    error->all(FLERR, "{} does not support units {}: {}", command, update->unit_style, why);
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR,
               "{} requires atom_style sphere (per-atom radius, rmass, omega, torque); "
               "atom_style {} lacks them",
               command, atom->atom_style);
  vector_flag = 1;
  size_vector = adapter::WallTally::size;
  global_freq = 1;
  extvector = 1;
}

int FixWallJkrMarshallBase::setmask()
{
  return POST_FORCE;
}

void FixWallJkrMarshallBase::init()
{
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "{} does not support run_style respa", command);
}

void FixWallJkrMarshallBase::setup(int vflag)
{
  post_force(vflag);
}

double FixWallJkrMarshallBase::compute_vector(int n)
{
  return tally.value(n, world);
}

void FixWallJkrMarshallBase::stop_if_non_finite_state(int i) const
{
  const core::Vec3 x{atom->x[i][0], atom->x[i][1], atom->x[i][2]};
  const core::Vec3 v{atom->v[i][0], atom->v[i][1], atom->v[i][2]};
  if (!core::finite(x) || !core::finite(v))
    error->one(FLERR, core::wall_non_finite_state_message(command, atom->tag[i], x, v, update->ntimestep, update->dt,
                                                          core::unit_names(update->unit_style)));
}
