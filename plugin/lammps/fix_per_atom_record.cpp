/* adpack LAMMPS adapter: per-atom records that migrate and restart (see fix_per_atom_record.h). */
#include "fix_per_atom_record.h"

#include "atom.h"
#include "error.h"
#include "memory.h"

using namespace LAMMPS_NS;

FixPerAtomRecord::FixPerAtomRecord(LAMMPS *lmp, int narg, char **arg, const char *array_name_) :
    Fix(lmp, narg, arg), record(nullptr), width(0), array_name(array_name_), callbacks_registered(false)
{
  restart_peratom = 1;
  create_attribute = 1;
}

void FixPerAtomRecord::allocate_records(int record_width)
{
  width = record_width;
  FixPerAtomRecord::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  callbacks_registered = true;
  for (int i = 0; i < atom->nlocal; i++) FixPerAtomRecord::set_arrays(i);
}

FixPerAtomRecord::~FixPerAtomRecord()
{
  if (copymode) return;
  if (callbacks_registered) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
  }
  memory->destroy(record);
}

double FixPerAtomRecord::memory_usage()
{
  return static_cast<double>(atom->nmax) * width * sizeof(double);
}

void FixPerAtomRecord::grow_arrays(int nmax)
{
  memory->grow(record, nmax, width, array_name);
}

void FixPerAtomRecord::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < width; k++) record[j][k] = record[i][k];
}

void FixPerAtomRecord::set_arrays(int i)
{
  for (int k = 0; k < width; k++) record[i][k] = 0.0;
}

int FixPerAtomRecord::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < width; k++) buf[k] = record[i][k];
  return width;
}

int FixPerAtomRecord::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < width; k++) record[nlocal][k] = buf[k];
  return width;
}

// Restart record of one atom: its length (read by Modify to step over other fixes' records), then the data.
int FixPerAtomRecord::pack_restart(int i, double *buf)
{
  before_restart_write(i);
  buf[0] = width + 1;
  for (int k = 0; k < width; k++) buf[k + 1] = record[i][k];
  return width + 1;
}

void FixPerAtomRecord::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const int stored = static_cast<int>(extra[nlocal][m]) - 1;
  if (stored != width)
    error->one(FLERR, "fix {} {}: the restart file holds {} values per atom, this fix needs {}: {}", style, id, stored,
               width, restart_width_causes());
  m++;
  for (int k = 0; k < width; k++) record[nlocal][k] = extra[nlocal][m++];
}

int FixPerAtomRecord::size_restart(int /*nlocal*/)
{
  return width + 1;
}

int FixPerAtomRecord::maxsize_restart()
{
  return width + 1;
}
