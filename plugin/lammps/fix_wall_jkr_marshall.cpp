/* adpack LAMMPS adapter: fix wall/jkr/marshall (see fix_wall_jkr_marshall.h). No physics here: the force
   and torque of each wall contact come from core::compute_contact (physics.md §8). */
#include "fix_wall_jkr_marshall.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
namespace core = adpack::core;
namespace keywords = adpack::lammps_adapter;

/* ---------------------------------------------------------------------- */

FixWallJkrMarshall::FixWallJkrMarshall(LAMMPS *lmp, int narg, char **arg) :
    FixPerAtomRecord(lmp, narg, arg, "wall/jkr/marshall:history"), has_lo(false), has_hi(false), lo(0.0), hi(0.0),
    size_history(0)
{
  const std::string command = "fix wall/jkr/marshall";
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "{} requires atom_style sphere (per-atom radius, rmass, omega, torque); "
               "atom_style {} lacks them", command, atom->atom_style);
  if (narg < 6 || strcmp(arg[3], "zplane") != 0)
    error->all(FLERR, "{}: expected 'zplane <lo|NULL> <hi|NULL>' after the style, found '{}'", command,
               narg > 3 ? arg[3] : "");
  if (strcmp(arg[4], "NULL") != 0) has_lo = true, lo = utils::numeric(FLERR, arg[4], false, lmp);
  if (strcmp(arg[5], "NULL") != 0) has_hi = true, hi = utils::numeric(FLERR, arg[5], false, lmp);
  if (!has_lo && !has_hi) error->all(FLERR, "{}: zplane needs lo or hi (both are NULL)", command);
  if (has_lo && has_hi && !(lo < hi)) error->all(FLERR, "{}: zplane lo = {} must be below hi = {}", command, lo, hi);
  if (domain->zperiodic) error->all(FLERR, "{}: the box is periodic in z, a zplane wall needs z non-periodic", command);

  keywords::MaterialInput input;
  int iarg = 6;
  while (iarg < narg) {
    int used = keywords::parse_model_keyword(lmp, command, narg, arg, iarg, model);
    if (!used) used = keywords::parse_material_keyword(lmp, command, narg, arg, iarg, input);
    if (!used) error->all(FLERR, "{}: unknown keyword '{}'", command, arg[iarg]);
    iarg += used;
  }
  keywords::require_valid_material(lmp, command, input);
  wall_parameters = core::same_material(model.model_material(input.material()), model.damping_rule);
  contact_rules = model.contact_rules();
  size_history = core::history_size(model.effects);

  allocate_records(size_history);
}

FixWallJkrMarshall::~FixWallJkrMarshall() = default;

int FixWallJkrMarshall::setmask()
{
  return POST_FORCE;
}

void FixWallJkrMarshall::init()
{
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "fix wall/jkr/marshall does not support run_style respa");
}

void FixWallJkrMarshall::setup(int vflag)
{
  post_force(vflag);
}

/* ---------------------------------------------------------------------- */

void FixWallJkrMarshall::post_force(int /*vflag*/)
{
  // one instantiation per effect combination, chosen once per force computation
  core::dispatch_effects(model.effects, [this](auto effects) { this->apply_walls<decltype(effects)>(); });
}

template <class Fx> void FixWallJkrMarshall::apply_walls()
{
  const double *const *x = atom->x;
  const double *const *v = atom->v;
  const double *const *omega = atom->omega;
  double **f = atom->f;
  double **torque = atom->torque;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  // as in the pair style: setup does not advance the history (core::compute_contact then takes the
  // stored springs as they are), so that split and restarted runs follow one trajectory
  const bool update_history = update->setupflag == 0;
  const double dt = update->dt;

  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    // the nearer wall is the partner; the normal points from the sphere into the wall (1.1)
    const double gap_lo = has_lo ? x[i][2] - lo : HUGE_VAL;
    const double gap_hi = has_hi ? hi - x[i][2] : HUGE_VAL;
    const bool lower = gap_lo <= gap_hi;
    double *h = record[i];

    core::ContactInput in;
    in.normal = core::Vec3{0.0, 0.0, lower ? -1.0 : 1.0};
    in.overlap = radius[i] - (lower ? gap_lo : gap_hi);    // (1.2) with r_j = 0 at the wall plane
    if (h[0] == 0.0 && in.overlap < 0.0) continue;    // not touching (3.1): nothing to do
    // the centre is past the wall plane, or the position is not finite (NaN fails the comparison): the
    // integration has diverged (physics.md 12.5); a branch that is never taken in a sound run
    if (!(in.overlap < radius[i])) stop_beyond_wall(i, in.overlap, lower);
    in.radius_i = radius[i];
    in.radius_j = radius[i];    // unused: the wall does not rotate (Ω_j = 0)
    in.effective_radius = radius[i];
    in.effective_mass = rmass[i];
    in.relative_velocity = core::Vec3{v[i][0], v[i][1], v[i][2]};
    in.omega_i = core::Vec3{omega[i][0], omega[i][1], omega[i][2]};
    in.omega_j = core::Vec3{0.0, 0.0, 0.0};
    in.dt = dt;

    const core::ContactOutput out = core::compute_contact<Fx>(in, wall_parameters, contact_rules, h, update_history);
    if (!out.touching) {
      for (int k = 0; k < size_history; k++) h[k] = 0.0;
      continue;
    }
    if (!std::isfinite(out.force_i.x + out.force_i.y + out.force_i.z + out.torque_i.x + out.torque_i.y +
                       out.torque_i.z))
      stop_non_finite_result(i, lower);
    f[i][0] += out.force_i.x;
    f[i][1] += out.force_i.y;
    f[i][2] += out.force_i.z;
    torque[i][0] += out.torque_i.x;
    torque[i][1] += out.torque_i.y;
    torque[i][2] += out.torque_i.z;
  }
}

/* ----------------------------------------------------------------------
   Divergence guards (physics.md 12.5), as in the pair style: the sphere's centre beyond the wall plane
   (an overlap larger than its radius, or a non-finite position), or a contact that gives a non-finite
   force or torque, stops the run naming the atom, the quantity and the time step.
------------------------------------------------------------------------- */

void FixWallJkrMarshall::stop_beyond_wall(int i, double overlap, bool lower) const
{
  const double *x = atom->x[i];
  const double *v = atom->v[i];
  const char *wall = lower ? "lower" : "upper";
  if (!std::isfinite(x[0] + x[1] + x[2]) || !std::isfinite(v[0] + v[1] + v[2]))
    error->one(FLERR, "fix wall/jkr/marshall: atom {} has a non-finite position or velocity (x = ({}, {}, {}), "
               "v = ({}, {}, {})) at step {}: the integration diverged before this step (timestep {:.6g} s)",
               atom->tag[i], x[0], x[1], x[2], v[0], v[1], v[2], update->ntimestep, update->dt);
  error->one(FLERR, "fix wall/jkr/marshall: atom {} overlaps the {} wall by {:.6g} m, more than its radius "
             "{:.6g} m (z = {:.6g} m, v_z = {:.6g} m/s), at step {}: the integration has diverged, or the atom "
             "was placed beyond the wall (timestep {:.6g} s)", atom->tag[i], wall, overlap, atom->radius[i], x[2],
             v[2], update->ntimestep, update->dt);
}

void FixWallJkrMarshall::stop_non_finite_result(int i, bool lower) const
{
  error->one(FLERR, "fix wall/jkr/marshall: the contact of atom {} with the {} wall gives a non-finite force or "
             "torque at step {} (overlap {:.6g} m, radius {:.6g} m; timestep {:.6g} s)", atom->tag[i],
             lower ? "lower" : "upper", update->ntimestep, atom->radius[i] - (lower ? atom->x[i][2] - lo : hi - atom->x[i][2]),
             atom->radius[i], update->dt);
}
