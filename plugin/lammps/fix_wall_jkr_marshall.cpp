/* adpack LAMMPS adapter: fix wall/jkr/marshall (see fix_wall_jkr_marshall.h). No physics here: the force
   and torque of each wall contact come from core::compute_contact (physics.md §8). */
#include "fix_wall_jkr_marshall.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "update.h"

#include "core/contact_inputs.hpp"
#include "core/guards.hpp"
#include "core/units.hpp"
#include "jkr_marshall_keywords.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
namespace core = adpack::core;
namespace keywords = adpack::lammps_adapter;

/* ---------------------------------------------------------------------- */

FixWallJkrMarshall::FixWallJkrMarshall(LAMMPS *lmp, int narg, char **arg) :
    FixPerAtomRecord(lmp, narg, arg, "wall/jkr/marshall:history"), has_lo(false), has_hi(false), lo(0.0), hi(0.0)
{
  const std::string command = "fix wall/jkr/marshall";
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR,
               "{} requires atom_style sphere (per-atom radius, rmass, omega, torque); "
               "atom_style {} lacks them",
               command, atom->atom_style);
  if (narg < 6 || strcmp(arg[3], "zplane") != 0)
    error->all(FLERR, "{}: expected 'zplane <lo|NULL> <hi|NULL>' after the style, found '{}'", command,
               narg > 3 ? arg[3] : "");
  if (strcmp(arg[4], "NULL") != 0) has_lo = true, lo = utils::numeric(FLERR, arg[4], false, lmp);
  if (strcmp(arg[5], "NULL") != 0) has_hi = true, hi = utils::numeric(FLERR, arg[5], false, lmp);
  if (!has_lo && !has_hi) error->all(FLERR, "{}: zplane needs lo or hi (both are NULL)", command);
  if (has_lo && has_hi && !(lo < hi)) error->all(FLERR, "{}: zplane lo = {} must be below hi = {}", command, lo, hi);
  if (domain->zperiodic) error->all(FLERR, "{}: the box is periodic in z, a zplane wall needs z non-periodic", command);

  core::MaterialInput input;
  for (int iarg = 6; iarg < narg;) {
    const char *value = keywords::value_of(narg, arg, iarg);
    int used = keywords::accept(lmp, command, core::parse_model_keyword(arg[iarg], value, model));
    if (!used) used = keywords::accept(lmp, command, core::parse_material_keyword(arg[iarg], value, input));
    if (!used) keywords::stop_unknown_keyword(lmp, command, arg[iarg]);
    iarg += used;
  }
  keywords::require_valid_material(lmp, command, input);
  wall_parameters = core::same_material(model.model_material(input.material()), model.damping_rule);
  contact_rules = model.contact_rules();

  allocate_records(history_slot + core::history_size(model.effects));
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
    double *touch = &record[i][touch_slot];
    const bool was_touching = *touch != 0.0;

    const double overlap = radius[i] - (lower ? gap_lo : gap_hi);    // (1.2) with r_j = 0 at the wall plane
    if (!was_touching && overlap < 0.0) continue;                    // not touching (3.1): nothing to do
    // a branch that is never taken in a sound run (core/guards.hpp)
    if (core::wall_overlap_diverged(overlap, radius[i])) stop_beyond_wall(i, overlap, lower);

    const core::SphereState sphere{core::Vec3{x[i][0], x[i][1], x[i][2]}, core::Vec3{v[i][0], v[i][1], v[i][2]},
                                   core::Vec3{omega[i][0], omega[i][1], omega[i][2]}, radius[i], rmass[i]};
    const core::ContactInput in = core::wall_input(sphere, core::Vec3{0.0, 0.0, lower ? -1.0 : 1.0}, overlap,
                                                   core::Vec3{0.0, 0.0, 0.0}, was_touching, dt);
    const core::ContactOutput out =
        core::compute_contact<Fx>(in, wall_parameters, contact_rules, &record[i][history_slot], update_history);
    if (update_history) *touch = out.touching ? 1.0 : 0.0;
    if (!out.touching) continue;
    if (!core::finite(out.force_i) || !core::finite(out.torque_i)) stop_non_finite_result(i, lower);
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
  const core::Vec3 x{atom->x[i][0], atom->x[i][1], atom->x[i][2]};
  const core::Vec3 v{atom->v[i][0], atom->v[i][1], atom->v[i][2]};
  const char *style = "fix wall/jkr/marshall";
  const core::UnitNames units = core::unit_names(update->unit_style);
  if (!core::finite(x) || !core::finite(v))
    error->one(FLERR,
               core::wall_non_finite_state_message(style, atom->tag[i], x, v, update->ntimestep, update->dt, units));
  const std::string where = fmt::format("z = {:.6g} {}, v_z = {:.6g} {}", x.z, units.length, v.z, units.speed);
  error->one(FLERR, core::wall_overlap_message(style, atom->tag[i], lower ? "lower" : "upper", overlap, atom->radius[i],
                                               where.c_str(), update->ntimestep, update->dt, units));
}

void FixWallJkrMarshall::stop_non_finite_result(int i, bool lower) const
{
  const double overlap = atom->radius[i] - (lower ? atom->x[i][2] - lo : hi - atom->x[i][2]);
  error->one(FLERR, core::wall_non_finite_result_message(
                        "fix wall/jkr/marshall", atom->tag[i], lower ? "lower" : "upper", overlap, atom->radius[i],
                        update->ntimestep, update->dt, core::unit_names(update->unit_style)));
}
