/* adpack LAMMPS adapter: the command jkr/marshall/scales (see jkr_marshall_scales.h). */
#include "jkr_marshall_scales.h"

#include "comm.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "update.h"
#include "variable.h"

#include "core/scene_numerics.hpp"
#include "core/units.hpp"
#include "jkr_marshall_keywords.h"

#include <cmath>
#include <string>

using namespace LAMMPS_NS;
namespace core = adpack::core;
namespace keywords = adpack::lammps_adapter;

void JkrMarshallScales::command(int narg, char **arg)
{
  const std::string command = "jkr/marshall/scales";
  if (const char *why = core::unit_style_refusal(update->unit_style))
    error->all(FLERR, "{} does not support units {}: {}", command, update->unit_style, why);

  core::SceneInput scene;
  keywords::read_keywords(lmp, command, narg, arg, 0, [&](const char *keyword, const char *value) {
    return core::parse_scene_keyword(keyword, value, scene);
  });
  const std::string problem = core::check_scene(scene);
  if (!problem.empty()) error->all(FLERR, "{}: {}", command, problem);

  const core::SceneNumerics numbers = core::evaluate_scene(scene, core::unit_conversion(force->ftm2v, force->nktv2p));
  const std::string unusable = core::check_scene_numbers(numbers);
  if (!unusable.empty()) error->all(FLERR, "{}: {}", command, unusable);

  // an existing variable of a name the command owns (an index variable of the deck, e.g. stiffness_scale
  // -1) is replaced by the value
  for (const core::SceneVariable &v : core::scene_variables(numbers)) {
    input->variable->set(fmt::format("{} delete", v.name));
    input->variable->set(fmt::format("{} equal {:.17g}", v.name, v.value));
  }
  for (const core::SceneRule &r : core::scene_rules(numbers)) {
    input->variable->set(fmt::format("{} delete", r.name));
    input->variable->set(fmt::format("{} string {}", r.name, r.value));
  }
  if (comm->me == 0)
    utils::logmesg(lmp, core::describe(numbers, scene, command.c_str(), core::unit_names(update->unit_style)));
  // LAMMPS's own timestep command (it tells the fixes and outputs of a change between runs); last, because it
  // reuses the input buffers that arg points into
  input->one(fmt::format("timestep {:.17g}", numbers.dt));
}
