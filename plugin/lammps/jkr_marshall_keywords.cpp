/* adpack LAMMPS adapter: keyword errors (see jkr_marshall_keywords.h). */
#include "jkr_marshall_keywords.h"

#include "error.h"
#include "lammps.h"

namespace adpack {
namespace lammps_adapter {

int accept(LAMMPS_NS::LAMMPS *lmp, const std::string &command, const core::KeywordResult &result)
{
  if (!result.ok()) lmp->error->all(FLERR, command + ": " + result.error);
  return result.used;
}

void require_valid_material(LAMMPS_NS::LAMMPS *lmp, const std::string &command, const core::MaterialInput &input)
{
  const std::string problem = core::check_material(input);
  if (!problem.empty()) lmp->error->all(FLERR, command + ": " + problem);
}

void stop_unknown_keyword(LAMMPS_NS::LAMMPS *lmp, const std::string &command, const char *word)
{
  lmp->error->all(FLERR, command + ": unknown keyword '" + std::string(word) + "'");
}

}    // namespace lammps_adapter
}    // namespace adpack
