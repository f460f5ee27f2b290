/* adpack LAMMPS adapter: the keywords shared by pair_style jkr/marshall and fix wall/jkr/marshall.
   Effects and rules (design.md, "LAMMPS interface"):
     adhesion on|off  damping on|off|marshall  sliding on|off  rolling on|off  twisting on|off
     break neck|pulloff  twist_limit <c_t>  stiffness_scale <lambda> (reduced-stiffness model, 0 < lambda <= 1)
   Material (pair_coeff / wall): E <Pa> nu <-> w <J/m^2> e <-> mu <-> theta <rad>, any order, all six required.
   Parsing only: the physics behind each value lives in plugin/core. */
#pragma once

#include "core/contact.hpp"
#include "core/reduced_stiffness.hpp"

#include <string>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace adpack {
namespace lammps_adapter {

// Which effects are compiled into the contact loop, and the rules they follow.
// `rules` and the materials are the user's (physical) values; with stiffness_scale < 1 the contact law
// runs the reduced model of core/reduced_stiffness.hpp, built by contact_rules() and model_material().
struct ModelSettings {
  core::EffectFlags effects{true, true, true, true, true};
  core::DampingRule damping_rule = core::DampingRule::exact;
  core::ContactRules rules{};
  double stiffness_scale = 1.0;
  core::ContactRules contact_rules() const { return core::reduced_stiffness_rules(rules, stiffness_scale); }
  core::Material model_material(const core::Material &physical) const
  {
    return core::reduced_stiffness_material(physical, stiffness_scale);
  }
};

// If arg[iarg] is an effect or rule keyword, reads it (and its value) into `settings` and returns the
// number of words used; returns 0 if arg[iarg] is not such a keyword. `command` names the command in
// error messages (e.g. "pair_style jkr/marshall").
int parse_model_keyword(LAMMPS_NS::LAMMPS *lmp, const std::string &command, int narg, char **arg,
                        int iarg, ModelSettings &settings);

// Number of material keywords and their names, in the order of core::Material's members.
constexpr int material_keyword_count = 6;
extern const char *const material_keyword_names[material_keyword_count];

// Material keywords as read from the input; `given[k]` tells whether keyword k appeared.
struct MaterialInput {
  double values[material_keyword_count] = {0, 0, 0, 0, 0, 0};
  bool given[material_keyword_count] = {false, false, false, false, false, false};
  std::string text[material_keyword_count];    // the words as typed, for error messages
  core::Material material() const;
};

// If arg[iarg] is a material keyword, reads its value and returns 2; returns 0 otherwise.
int parse_material_keyword(LAMMPS_NS::LAMMPS *lmp, const std::string &command, int narg, char **arg,
                           int iarg, MaterialInput &input);

// Stops with error->all if a material keyword is missing or a value lies outside its range
// (core::validate); the message names the keyword, the value and the allowed range.
void require_valid_material(LAMMPS_NS::LAMMPS *lmp, const std::string &command, const MaterialInput &input);

}  // namespace lammps_adapter
}  // namespace adpack
