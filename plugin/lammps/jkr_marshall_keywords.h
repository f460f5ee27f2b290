/* adpack LAMMPS adapter: reading the keywords of pair_style jkr/marshall, pair_coeff and fix
   wall/jkr/marshall. The keywords, their values, ranges and messages are the core's
   (plugin/core/settings.hpp); this file only walks LAMMPS's argument list and turns the core's message
   into error->all, prefixed with the command. */
#pragma once

#include "core/settings.hpp"

#include <string>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace adpack {
namespace lammps_adapter {

// Stops with error->all("<command>: <message>") if the core rejected a keyword's value; returns the number
// of words the keyword used (0 if it was not the parser's keyword).
int accept(LAMMPS_NS::LAMMPS *lmp, const std::string &command, const core::KeywordResult &result);

// The word after arg[iarg], or nullptr at the end of the list.
inline const char *value_of(int narg, char **arg, int iarg)
{
  return iarg + 1 < narg ? arg[iarg + 1] : nullptr;
}

// Stops with error->all if a material keyword is missing or a value is out of range (core::check_material).
void require_valid_material(LAMMPS_NS::LAMMPS *lmp, const std::string &command, const core::MaterialInput &input);

[[noreturn]] void stop_unknown_keyword(LAMMPS_NS::LAMMPS *lmp, const std::string &command, const char *word);

// Offers arg[first], arg[first + 1], ... to parse(keyword, value), which returns a core::KeywordResult, and
// stops with error->all on a rejected value or on a word that parse does not take.
template <class Parse>
void read_keywords(LAMMPS_NS::LAMMPS *lmp, const std::string &command, int narg, char **arg, int first, Parse parse)
{
  for (int iarg = first; iarg < narg;) {
    const int used = accept(lmp, command, parse(arg[iarg], value_of(narg, arg, iarg)));
    if (!used) stop_unknown_keyword(lmp, command, arg[iarg]);
    iarg += used;
  }
}

}    // namespace lammps_adapter
}    // namespace adpack
