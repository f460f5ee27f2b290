/* adpack LAMMPS adapter: registration of the plugin's styles with `plugin load adpackplugin.so`. */
#include "lammpsplugin.h"

#include "version.h"

#include "fix_restart_forces.h"
#include "fix_wall_jkr_marshall.h"
#include "fix_wall_jkr_marshall_region.h"
#include "jkr_marshall_scales.h"
#include "pair_jkr_marshall.h"

using namespace LAMMPS_NS;

static Pair *create_pair_jkr_marshall(LAMMPS *lmp)
{
  return new PairJkrMarshall(lmp);
}

static Fix *create_fix_wall_jkr_marshall(LAMMPS *lmp, int argc, char **argv)
{
  return new FixWallJkrMarshall(lmp, argc, argv);
}

static Fix *create_fix_wall_jkr_marshall_region(LAMMPS *lmp, int argc, char **argv)
{
  return new FixWallJkrMarshallRegion(lmp, argc, argv);
}

static Fix *create_fix_restart_forces(LAMMPS *lmp, int argc, char **argv)
{
  return new FixRestartForces(lmp, argc, argv);
}

static Command *create_jkr_marshall_scales(LAMMPS *lmp)
{
  return new JkrMarshallScales(lmp);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto register_plugin = (lammpsplugin_regfunc)regfunc;
  lammpsplugin_t plugin;

  plugin.version = LAMMPS_VERSION;
  plugin.style = "pair";
  plugin.name = "jkr/marshall";
  plugin.info = "adpack Marshall-Li adhesive DEM contact (JKR with necking, sliding, rolling, twisting)";
  plugin.author = "adpack";
  plugin.creator.v1 = (lammpsplugin_factory1 *)&create_pair_jkr_marshall;
  plugin.handle = handle;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "wall/jkr/marshall";
  plugin.info = "adpack flat x/y/z walls and z cylinders with the Marshall-Li adhesive DEM contact";
  plugin.creator.v2 = (lammpsplugin_factory2 *)&create_fix_wall_jkr_marshall;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "wall/jkr/marshall/region";
  plugin.info = "adpack region walls (any LAMMPS region, moving or rotating) with the Marshall-Li contact";
  plugin.creator.v2 = (lammpsplugin_factory2 *)&create_fix_wall_jkr_marshall_region;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = FixRestartForces::style_name;
  plugin.info = "adpack internal: last-step forces in restart files, for restart-exact damped runs";
  plugin.creator.v2 = (lammpsplugin_factory2 *)&create_fix_restart_forces;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "command";
  plugin.name = "jkr/marshall/scales";
  plugin.info = "adpack: the time step and the law's scales of a scene, set and exported as variables";
  plugin.creator.v1 = (lammpsplugin_factory1 *)&create_jkr_marshall_scales;
  (*register_plugin)(&plugin, lmp);
}
