/* adpack LAMMPS adapter: a fix that owns a fixed-width record of doubles per atom which migrates with
   its atom between ranks and is written to and read from restart files. The wall fix keeps its contact
   histories in it, the restart-forces fix its saved forces. */
#pragma once

#include "fix.h"

#include <string>

namespace LAMMPS_NS {

class FixPerAtomRecord : public Fix {
 public:
  FixPerAtomRecord(class LAMMPS *, int, char **, const char *array_name);
  ~FixPerAtomRecord() override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

 protected:
  double **record;    // record[i][0 .. width-1] of local atom i
  int width;          // doubles per atom

  // Allocates `width` doubles per atom (zero) and registers the GROW and RESTART callbacks: the derived
  // constructor calls it once `width` is known.
  void allocate_records(int record_width);
  // Called by pack_restart just before atom i's record is written (e.g. to fill it from the atom's state).
  virtual void before_restart_write(int /*i*/) {}
  // What may differ from the run that wrote a restart whose records have another width (for the error).
  virtual std::string restart_width_causes() const
  {
    return "it was written with other effect keywords or by another adpack version";
  }

 private:
  const char *array_name;
  bool callbacks_registered;
};

}    // namespace LAMMPS_NS
