// adpack core: the names of a run's units, for messages. The law itself is unit-free (every formula is
// dimensionally consistent); only the words a host prints depend on the unit system it runs in.
#pragma once

#include <cstring>

namespace adpack {
namespace core {

struct UnitNames {
  const char* time;
  const char* length;
  const char* speed;
  const char* force;
  const char* torque;
  const char* pressure;
};

// The unit words of a LAMMPS/LIGGGHTS `units` style; an unknown style gets reduced-unit words.
inline UnitNames unit_names(const char* style) {
  const auto is = [style](const char* name) { return style != nullptr && std::strcmp(style, name) == 0; };
  if (is("si")) return {"s", "m", "m/s", "N", "N m", "Pa"};
  if (is("cgs")) return {"s", "cm", "cm/s", "dyne", "dyne cm", "dyne/cm^2"};
  if (is("micro")) return {"us", "um", "um/us", "pN", "pN um", "picogram/(um us^2)"};
  if (is("nano")) return {"ns", "nm", "nm/ns", "nN", "nN nm", "attogram/(nm ns^2)"};
  if (is("metal")) return {"ps", "Angstrom", "Angstrom/ps", "eV/Angstrom", "eV", "bar"};
  if (is("real")) return {"fs", "Angstrom", "Angstrom/fs", "kcal/mol-Angstrom", "kcal/mol", "atm"};
  return {"tau", "sigma", "sigma/tau", "epsilon/sigma", "epsilon", "epsilon/sigma^3"};  // lj (reduced units)
}

}  // namespace core
}  // namespace adpack
