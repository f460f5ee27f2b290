/* adpack LIGGGHTS adapter: the command jkr/marshall/scales, the twin of the LAMMPS plugin's
   (plugin/lammps/jkr_marshall_scales.cpp; docs/jkr_marshall_scales.md). It hands its keywords to the core
   (core/scene_numerics.hpp), sets the timestep the core computes and exports the derived values as variables,
   so that a deck holds no formula of the law. LIGGGHTS glue only: arguments, errors, variables, the timestep
   command, the log. Make.sh lists it in style_command.h (COMMAND_CLASS); input.cpp compiles it. */
// clang-format off
#ifdef COMMAND_CLASS
CommandStyle(jkr/marshall/scales,JkrMarshallScales)
#else
// clang-format on
#ifndef ADPACK_JKR_MARSHALL_SCALES_LIGGGHTS_H
#define ADPACK_JKR_MARSHALL_SCALES_LIGGGHTS_H

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "comm.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "pointers.h"
#include "update.h"
#include "variable.h"

#include "core/scene_numerics.hpp"
#include "core/units.hpp"

namespace LAMMPS_NS {

class JkrMarshallScales : protected Pointers {
 public:
  explicit JkrMarshallScales(LAMMPS* lmp) : Pointers(lmp) {}

  void command(int narg, char** arg) {
    namespace core = adpack::core;
    const std::string name = "jkr/marshall/scales";
    if (const char* why = core::unit_style_refusal(update->unit_style))
      stop(name + " does not support units " + update->unit_style + ": " + why);

    core::SceneInput scene;
    for (int iarg = 0; iarg < narg;) {
      const core::KeywordResult result =
          core::parse_scene_keyword(arg[iarg], iarg + 1 < narg ? arg[iarg + 1] : nullptr, scene);
      if (!result.ok()) stop(name + ": " + result.error);
      if (!result.used) stop(name + ": unknown keyword '" + arg[iarg] + "'");
      iarg += result.used;
    }
    const std::string problem = core::check_scene(scene);
    if (!problem.empty()) stop(name + ": " + problem);
    const core::SceneNumerics numbers = core::evaluate_scene(scene, core::unit_conversion(force->ftm2v, force->nktv2p));
    const std::string unusable = core::check_scene_numbers(numbers);
    if (!unusable.empty()) stop(name + ": " + unusable);

    // an existing variable of a name the command owns (an index variable of the deck) is replaced
    for (const core::SceneVariable& v : core::scene_variables(numbers)) {
      char value[40];
      std::snprintf(value, sizeof value, "%.17g", v.value);
      define(v.name, "equal", value);
    }
    for (const core::SceneRule& r : core::scene_rules(numbers)) define(r.name, "string", r.value);
    if (comm->me == 0) {
      const std::string report = core::describe(numbers, scene, name.c_str(), core::unit_names(update->unit_style));
      if (screen) fputs(report.c_str(), screen);
      if (logfile) fputs(report.c_str(), logfile);
    }
    // LIGGGHTS's own timestep command; last, because it reuses the input buffers that arg points into
    char timestep[64];
    std::snprintf(timestep, sizeof timestep, "timestep %.17g", numbers.dt);
    input->one(timestep);
  }

 private:
  void stop(const std::string& message) { error->all(FLERR, message.c_str()); }

  // `variable <name> delete`, then `variable <name> <style> <value>`
  void define(const char* name, const char* style, const char* value) {
    std::vector<std::string> words = {name, "delete"};
    set(words);
    words = {name, style, value};
    set(words);
  }
  void set(std::vector<std::string>& words) {
    std::vector<char*> args;
    for (std::string& w : words) args.push_back(&w[0]);
    input->variable->set(static_cast<int>(args.size()), args.data());
  }
};

}  // namespace LAMMPS_NS

#endif
#endif
