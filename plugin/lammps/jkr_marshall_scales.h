/* adpack LAMMPS adapter: the command jkr/marshall/scales (docs/jkr_marshall_scales.md). It hands its
   keywords to the core (core/scene_numerics.hpp: the physical material, the model keywords, the scene's
   pairs, impact speed, dt_factor and stiffness_scale, each a number or auto), sets the timestep the core
   computes and exports the derived values (F_C, delta_C, v*, T0, t_c, T_R, dt, lambda and its rule, ...) as
   variables, so that a deck holds no formula of the law. LAMMPS glue only: arguments, errors, variables,
   the timestep command, the log.

   jkr/marshall/scales E <pressure> nu <-> w <energy/area> e <-> mu <-> theta <rad>
                       pair_radius <R> pair_mass <m*> [stick_radius <R> stick_mass <m*>]
                       smallest_radius <r> density <rho> impact_speed <V>
                       [dt_factor <f>|auto] [stiffness_scale <lambda>|auto] [pair style keywords ...] */
#pragma once

#include "command.h"

namespace LAMMPS_NS {

class JkrMarshallScales : public Command {
 public:
  JkrMarshallScales(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;
};

}    // namespace LAMMPS_NS
