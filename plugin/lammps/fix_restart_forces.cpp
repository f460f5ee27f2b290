/* adpack LAMMPS adapter: restart-exact continuation of runs with velocity-dependent forces
   (see fix_restart_forces.h). */
#include "fix_restart_forces.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;

namespace {
// record layout per atom
constexpr int saved_flag = 0;    // 1.0 when the slots below hold a saved state
constexpr int force_slot = 1, torque_slot = 4, position_slot = 7, velocity_slot = 10, spin_slot = 13;
constexpr int record_width = 16;
// Positions are compared unwrapped; wrapping across a periodic face (x - L + L) may change the last bits.
constexpr double position_tolerance_per_box_length = 1e-12;
}    // namespace

FixRestartForces::FixRestartForces(LAMMPS *lmp, int narg, char **arg) :
    FixPerAtomRecord(lmp, narg, arg, "adpack/restart_forces:record"), restored_pending(false)
{
  if (!atom->torque_flag || !atom->omega_flag)
    error->all(FLERR, "{} requires per-atom torque and omega (atom_style sphere)", style_name);
  allocate_records(record_width);
}

int FixRestartForces::setmask()
{
  return 0;    // no per-step work; setup() and post_run() are called for every fix
}

void FixRestartForces::save_state(int i)
{
  double *r = record[i];
  double unwrapped[3];
  domain->unmap(atom->x[i], atom->image[i], unwrapped);
  for (int k = 0; k < 3; k++) {
    r[force_slot + k] = atom->f[i][k];
    r[torque_slot + k] = atom->torque[i][k];
    r[position_slot + k] = unwrapped[k];
    r[velocity_slot + k] = atom->v[i][k];
    r[spin_slot + k] = atom->omega[i][k];
  }
  r[saved_flag] = 1.0;
}

// At the end of a run the forces of its last step are valid; a following write_restart command migrates
// atoms between ranks (atom->f does not travel with them, these records do).
void FixRestartForces::post_run()
{
  for (int i = 0; i < atom->nlocal; i++) save_state(i);
}

// Inside a run (periodic `restart` output at the end of a step) atom->f is valid and current; between
// runs (the write_restart command) the records saved by post_run() are written.
void FixRestartForces::before_restart_write(int i)
{
  if (update->whichflag != 0) save_state(i);
}

void FixRestartForces::unpack_restart(int nlocal, int nth)
{
  FixPerAtomRecord::unpack_restart(nlocal, nth);
  restored_pending = true;
}

bool FixRestartForces::state_matches(int i) const
{
  const double *r = record[i];
  if (r[saved_flag] != 1.0) return false;
  double unwrapped[3];
  domain->unmap(atom->x[i], atom->image[i], unwrapped);
  const double *prd = domain->prd;
  for (int k = 0; k < 3; k++) {
    if (atom->v[i][k] != r[velocity_slot + k] || atom->omega[i][k] != r[spin_slot + k]) return false;
    if (std::fabs(unwrapped[k] - r[position_slot + k]) > position_tolerance_per_box_length * prd[k]) return false;
  }
  return true;
}

void FixRestartForces::setup(int /*vflag*/)
{
  int pending = restored_pending ? 1 : 0, any_pending = 0;
  MPI_Allreduce(&pending, &any_pending, 1, MPI_INT, MPI_MAX, world);
  restored_pending = false;
  if (!any_pending) return;

  int matches = 1;
  for (int i = 0; i < atom->nlocal && matches; i++) matches = state_matches(i) ? 1 : 0;
  int all_match = 0;
  MPI_Allreduce(&matches, &all_match, 1, MPI_INT, MPI_MIN, world);
  if (all_match) {
    for (int i = 0; i < atom->nlocal; i++)
      for (int k = 0; k < 3; k++) {
        atom->f[i][k] = record[i][force_slot + k];
        atom->torque[i][k] = record[i][torque_slot + k];
      }
  }
  if (comm->me == 0)
    utils::logmesg(lmp, all_match ? "adpack: forces and torques of the last step restored from the restart file\n"
                                  : "adpack: atoms changed since the restart file was written: forces recomputed\n");
  for (int i = 0; i < atom->nlocal; i++) record[i][saved_flag] = 0.0;
}
