/* adpack LAMMPS adapter: parsing of the effect, rule and material keywords (see jkr_marshall_keywords.h). */
#include "jkr_marshall_keywords.h"

#include "error.h"
#include "lammps.h"
#include "utils.h"

#include <cmath>
#include <cstring>

namespace adpack {
namespace lammps_adapter {

using LAMMPS_NS::utils::numeric;

const char *const material_keyword_names[material_keyword_count] = {"E", "nu", "w", "e", "mu", "theta"};

namespace {

// The allowed range of each material keyword, for the error message (same order as the names).
const char *const material_keyword_ranges[material_keyword_count] = {
    "E > 0", "-1 < nu < 0.5", "w >= 0", "0 < e <= 1", "mu >= 0", "theta >= 0"};

bool read_on_off(LAMMPS_NS::LAMMPS *lmp, const std::string &command, const char *keyword, const char *value)
{
  if (strcmp(value, "on") == 0 || strcmp(value, "yes") == 0) return true;
  if (strcmp(value, "off") == 0 || strcmp(value, "no") == 0) return false;
  lmp->error->all(FLERR, "{}: keyword {} expects on or off, not '{}'", command, keyword, value);
  return false;
}

}  // namespace

int parse_model_keyword(LAMMPS_NS::LAMMPS *lmp, const std::string &command, int narg, char **arg,
                        int iarg, ModelSettings &settings)
{
  const char *keyword = arg[iarg];
  const bool known = strcmp(keyword, "adhesion") == 0 || strcmp(keyword, "damping") == 0 ||
      strcmp(keyword, "sliding") == 0 || strcmp(keyword, "rolling") == 0 ||
      strcmp(keyword, "twisting") == 0 || strcmp(keyword, "break") == 0 ||
      strcmp(keyword, "twist_limit") == 0 || strcmp(keyword, "stiffness_scale") == 0;
  if (!known) return 0;
  if (iarg + 1 >= narg) lmp->error->all(FLERR, "{}: keyword {} needs a value", command, keyword);
  const char *value = arg[iarg + 1];

  if (strcmp(keyword, "adhesion") == 0) {
    settings.effects.adhesion = read_on_off(lmp, command, keyword, value);
  } else if (strcmp(keyword, "damping") == 0) {
    if (strcmp(value, "marshall") == 0) {
      settings.effects.damping = true;
      settings.damping_rule = core::DampingRule::marshall;
    } else {
      settings.effects.damping = read_on_off(lmp, command, keyword, value);
      settings.damping_rule = core::DampingRule::exact;
    }
  } else if (strcmp(keyword, "sliding") == 0) {
    settings.effects.sliding = read_on_off(lmp, command, keyword, value);
  } else if (strcmp(keyword, "rolling") == 0) {
    settings.effects.rolling = read_on_off(lmp, command, keyword, value);
  } else if (strcmp(keyword, "twisting") == 0) {
    settings.effects.twisting = read_on_off(lmp, command, keyword, value);
  } else if (strcmp(keyword, "break") == 0) {
    if (strcmp(value, "neck") == 0)
      settings.rules.break_rule = core::BreakRule::neck;
    else if (strcmp(value, "pulloff") == 0)
      settings.rules.break_rule = core::BreakRule::pulloff;
    else
      lmp->error->all(FLERR, "{}: keyword break expects neck or pulloff, not '{}'", command, value);
  } else if (strcmp(keyword, "stiffness_scale") == 0) {
    const double lambda = numeric(FLERR, value, false, lmp);
    if (core::validate_stiffness_scale(lambda))
      lmp->error->all(FLERR, "{}: stiffness_scale = {} must be in (0, 1] (1 = the physical material)", command,
                      value);
    settings.stiffness_scale = lambda;
  } else {    // twist_limit
    const double c_t = numeric(FLERR, value, false, lmp);
    if (!(c_t >= 0.0) || !std::isfinite(c_t))
      lmp->error->all(FLERR, "{}: twist_limit = {} must be >= 0", command, value);
    settings.rules.twist_coeff = c_t;
  }
  return 2;
}

core::Material MaterialInput::material() const
{
  return core::Material{values[0], values[1], values[2], values[3], values[4], values[5]};
}

int parse_material_keyword(LAMMPS_NS::LAMMPS *lmp, const std::string &command, int narg, char **arg,
                           int iarg, MaterialInput &input)
{
  for (int k = 0; k < material_keyword_count; ++k) {
    if (strcmp(arg[iarg], material_keyword_names[k]) != 0) continue;
    if (iarg + 1 >= narg) lmp->error->all(FLERR, "{}: keyword {} needs a value", command, arg[iarg]);
    input.values[k] = numeric(FLERR, arg[iarg + 1], false, lmp);
    input.given[k] = true;
    input.text[k] = arg[iarg + 1];
    return 2;
  }
  return 0;
}

void require_valid_material(LAMMPS_NS::LAMMPS *lmp, const std::string &command, const MaterialInput &input)
{
  for (int k = 0; k < material_keyword_count; ++k)
    if (!input.given[k])
      lmp->error->all(FLERR, "{}: missing material keyword {} (needs E, nu, w, e, mu, theta)", command,
                      material_keyword_names[k]);
  const char *bad = core::validate(input.material());
  if (!bad) return;
  for (int k = 0; k < material_keyword_count; ++k)
    if (strcmp(bad, material_keyword_names[k]) == 0)
      lmp->error->all(FLERR, "{}: {} = {} is out of range (needs {})", command, bad, input.text[k],
                      material_keyword_ranges[k]);
  lmp->error->all(FLERR, "{}: invalid value of {}", command, bad);
}

}  // namespace lammps_adapter
}  // namespace adpack
