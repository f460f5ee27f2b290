/* adpack LAMMPS adapter: shared parts of the wall fixes (see wall_common.h). */
#include "wall_common.h"

#include "jkr_marshall_keywords.h"

#include "force.h"
#include "lammps.h"

namespace adpack {
namespace lammps_adapter {

WallLaw read_wall_law(LAMMPS_NS::LAMMPS *lmp, const std::string &command, int narg, char **arg, int first)
{
  WallLaw law;
  core::MaterialInput input;
  for (int iarg = first; iarg < narg;) {
    const char *value = value_of(narg, arg, iarg);
    int used = accept(lmp, command, core::parse_model_keyword(arg[iarg], value, law.model));
    if (!used) used = accept(lmp, command, core::parse_material_keyword(arg[iarg], value, input));
    if (!used) used = accept(lmp, command, core::parse_wall_keyword(arg[iarg], value, law.geometry));
    if (!used) stop_unknown_keyword(lmp, command, arg[iarg]);
    iarg += used;
  }
  require_valid_material(lmp, command, input);
  // the modulus in the style's pressure unit, as for the pair style (the units are fixed once a box exists)
  law.units = core::unit_conversion(lmp->force->ftm2v, lmp->force->nktv2p);
  law.parameters = core::same_material(core::in_force_units(law.model.model_material(input.material()), law.units),
                                       law.model.damping_rule);
  law.rules = law.model.contact_rules();
  return law;
}

}    // namespace lammps_adapter
}    // namespace adpack
