// adpack core: a host's unit style — the words its messages print, and the two conversions a host whose units
// are not a consistent set applies where mass, force and time meet.
//
// The law is written for a consistent unit set (force = mass length / time^2, pressure = force / length^2,
// energy = force length): si, cgs, micro, nano and lj are such sets. LAMMPS's metal, real and electron are
// not: their mass unit (g/mol or amu) with their length and time units makes an energy unit other than the
// one forces are given in, and their pressure unit (bar, atm, Pa) is not energy per volume. LAMMPS bridges
// them with two factors (update.cpp): velocity = ftm2v force time / mass, and pressure = nktv2p energy /
// volume. So the law stays as it is if a host hands it
//   - every mass as mass / ftm2v (force time^2 / length), which is what m dv/dt = F means in those units, and
//   - every modulus (E, and G through E) as E / nktv2p (energy per volume = force per area), since pair_coeff
//     and the wall keywords take moduli in the style's pressure unit, as every LAMMPS granular style does.
// The work of adhesion is an energy per area (eV/Angstrom^2 in metal) and needs no factor; lengths, times,
// velocities, forces and torques are the host's own.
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
// (micro's force picogram micrometre / microsecond^2 is a nanonewton, nano's attogram nanometre /
// nanosecond^2 a piconewton: LAMMPS's units page names them by their base units.)
inline UnitNames unit_names(const char* style) {
  const auto is = [style](const char* name) { return style != nullptr && std::strcmp(style, name) == 0; };
  if (is("si")) return {"s", "m", "m/s", "N", "N m", "Pa"};
  if (is("cgs")) return {"s", "cm", "cm/s", "dyne", "dyne cm", "dyne/cm^2"};
  if (is("micro")) return {"us", "um", "um/us", "pg um/us^2", "pg um^2/us^2", "pg/(um us^2)"};
  if (is("nano")) return {"ns", "nm", "nm/ns", "ag nm/ns^2", "ag nm^2/ns^2", "ag/(nm ns^2)"};
  if (is("metal")) return {"ps", "Angstrom", "Angstrom/ps", "eV/Angstrom", "eV", "bar"};
  if (is("real")) return {"fs", "Angstrom", "Angstrom/fs", "kcal/mol-Angstrom", "kcal/mol", "atm"};
  if (is("electron")) return {"fs", "Bohr", "Bohr/atu", "Hartree/Bohr", "Hartree", "Pa"};
  return {"tau", "sigma", "sigma/tau", "epsilon/sigma", "epsilon", "epsilon/sigma^3"};  // lj (reduced units)
}

// nullptr if the law runs in this unit style, else the reason it does not (the host stops naming the style).
// electron: LAMMPS's units page gives its velocity in Bohr per atomic time unit (1.03275e-15 s) but its time
// in femtoseconds, so velocity times time step is not a length in its own units; the impact speed, the
// damping rate and the spring increments v dt would all be off by that ratio. Every other style is either a
// consistent set or made one by the two factors below.
inline const char* unit_style_refusal(const char* style) {
  if (style != nullptr && std::strcmp(style, "electron") == 0)
    return "its velocity unit (Bohr per atomic time unit, 1.03275e-15 s) is not its length unit per its time "
           "unit (Bohr per fs), so v dt is not a length; use units si, cgs, micro, nano, lj, metal or real";
  return nullptr;
}

// The two factors of a host's unit style (see the top). The defaults are a consistent unit set.
struct UnitConversion {
  double mass_factor = 1.0;     // 1 / ftm2v: a host mass times this is in force time^2 / length
  double modulus_factor = 1.0;  // 1 / nktv2p: a host pressure times this is in force / length^2

  double mass(double host_mass) const { return host_mass * mass_factor; }
  double modulus(double host_pressure) const { return host_pressure * modulus_factor; }
};

// From LAMMPS's (or LIGGGHTS's) force->ftm2v and force->nktv2p (both 1 in a consistent unit set).
inline UnitConversion unit_conversion(double ftm2v, double nktv2p) { return UnitConversion{1.0 / ftm2v, 1.0 / nktv2p}; }

}  // namespace core
}  // namespace adpack
