/* adpack LAMMPS adapter: what the two wall fixes (wall/jkr/marshall, wall/jkr/marshall/region) share —
   reading the wall's material, effect, rule and curvature keywords, and the tally behind their global
   vector (live contacts, necked contacts, total force of the wall on the atoms). */
#pragma once

#include "core/contact.hpp"
#include "core/settings.hpp"
#include "core/units.hpp"
#include "core/walls.hpp"

#include <mpi.h>
#include <string>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace adpack {
namespace lammps_adapter {

// The wall's law: the model (effects, rules, stiffness_scale), the wall's material paired with itself
// (core::same_material), and the geometry settings.
struct WallLaw {
  core::ModelSettings model;
  core::WallSettings geometry;
  core::PairParameters parameters;    // in force units (core/units.hpp)
  core::ContactRules rules;
  core::UnitConversion units;    // of the run's unit style: atom masses go to the core through it
};

// Reads arg[first .. narg-1]: the six material keywords (all required) and any model or curvature
// keyword; stops with error->all naming `command` on anything else.
WallLaw read_wall_law(LAMMPS_NS::LAMMPS *lmp, const std::string &command, int narg, char **arg, int first);

// Global vector of a wall fix: [0] live wall contacts, [1] of them necked (delta < 0), [2..4] total force
// of the wall on the fix's atoms (the force on the wall is its negative). Summed over ranks on demand.
class WallTally {
 public:
  static constexpr int size = 5;
  void clear()
  {
    for (double &value : local) value = 0.0;
    reduced = false;
  }
  void add(const core::ContactOutput &out)
  {
    if (out.touching) local[0] += 1.0;
    if (out.state == 2) local[1] += 1.0;
    local[2] += out.force_i.x;
    local[3] += out.force_i.y;
    local[4] += out.force_i.z;
  }
  double value(int n, MPI_Comm world)
  {
    if (!reduced) MPI_Allreduce(local, total, size, MPI_DOUBLE, MPI_SUM, world);
    reduced = true;
    return total[n];
  }

 private:
  double local[size] = {0.0, 0.0, 0.0, 0.0, 0.0};
  double total[size] = {0.0, 0.0, 0.0, 0.0, 0.0};
  bool reduced = false;
};

}    // namespace lammps_adapter
}    // namespace adpack
