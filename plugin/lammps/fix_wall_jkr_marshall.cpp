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
#include "core/walls.hpp"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
namespace core = adpack::core;
namespace adapter = adpack::lammps_adapter;

/* ---------------------------------------------------------------------- */

FixWallJkrMarshall::FixWallJkrMarshall(LAMMPS *lmp, int narg, char **arg) :
    FixWallJkrMarshallBase(lmp, narg, arg, "wall/jkr/marshall:history", "fix wall/jkr/marshall"), shape(Shape::plane),
    axis(2), has_lo(false), has_hi(false), lo(0.0), hi(0.0), cylinder_radius(0.0), curvature_radius(0.0)
{
  const char *style = narg > 3 ? arg[3] : "";
  int first_keyword = 0;
  if (strcmp(style, "xplane") == 0 || strcmp(style, "yplane") == 0 || strcmp(style, "zplane") == 0) {
    axis = style[0] - 'x';
    if (narg < 6) error->all(FLERR, "{}: expected '{} <lo|NULL> <hi|NULL>' after the style", command, style);
    if (strcmp(arg[4], "NULL") != 0) has_lo = true, lo = utils::numeric(FLERR, arg[4], false, lmp);
    if (strcmp(arg[5], "NULL") != 0) has_hi = true, hi = utils::numeric(FLERR, arg[5], false, lmp);
    if (!has_lo && !has_hi) error->all(FLERR, "{}: {} needs lo or hi (both are NULL)", command, style);
    if (has_lo && has_hi && !(lo < hi))
      error->all(FLERR, "{}: {} lo = {} must be below hi = {}", command, style, lo, hi);
    if (domain->periodicity[axis])
      error->all(FLERR, "{}: the box is periodic in {}, a {} wall needs {} non-periodic", command, style[0], style,
                 style[0]);
    first_keyword = 6;
  } else if (strcmp(style, "zcylinder") == 0) {
    shape = Shape::zcylinder;
    if (narg < 5) error->all(FLERR, "{}: expected 'zcylinder <radius>' after the style", command);
    cylinder_radius = utils::numeric(FLERR, arg[4], false, lmp);
    if (!(cylinder_radius > 0.0) || !std::isfinite(cylinder_radius))
      error->all(FLERR, "{}: zcylinder radius = {} must be > 0", command, arg[4]);
    if (domain->xperiodic || domain->yperiodic)
      error->all(FLERR, "{}: the box is periodic in x or y, a zcylinder wall needs both non-periodic", command);
    first_keyword = 5;
  } else {
    error->all(FLERR,
               "{}: expected 'xplane|yplane|zplane <lo|NULL> <hi|NULL>' or 'zcylinder <radius>' after the style, "
               "found '{}'",
               command, style);
  }

  law = adapter::read_wall_law(lmp, command, narg, arg, first_keyword);
  // the inside of a cylinder: concave, the region convention (core/walls.hpp)
  if (shape == Shape::zcylinder && law.geometry.curvature) curvature_radius = -2.0 * cylinder_radius;

  allocate_records(history_slot + core::history_size(law.model));
}

FixWallJkrMarshall::~FixWallJkrMarshall() = default;

/* ---------------------------------------------------------------------- */

void FixWallJkrMarshall::post_force(int /*vflag*/)
{
  tally.clear();
  // one instantiation per effect combination, chosen once per force computation
  core::dispatch_effects(law.model, [this](auto effects) { this->apply_walls<decltype(effects)>(); });
}

template <class Fx> void FixWallJkrMarshall::apply_walls()
{
  const double *const *x = atom->x;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  // as in the pair style: setup does not advance the history (core::compute_contact then takes the
  // stored springs as they are), so that split and restarted runs follow one trajectory
  const bool update_history = update->setupflag == 0;
  const double dt = update->dt;
  const core::Vec3 zero{0.0, 0.0, 0.0};

  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double *touch = &record[i][touch_slot];
    const bool was_touching = *touch != 0.0;
    // the partner: the nearer plane, or the cylinder; the normal points from the sphere into the wall (1.1)
    bool lower = true;
    double overlap;
    core::Vec3 normal{0.0, 0.0, 0.0};
    if (shape == Shape::plane) {
      const double gap_lo = has_lo ? x[i][axis] - lo : HUGE_VAL;
      const double gap_hi = has_hi ? hi - x[i][axis] : HUGE_VAL;
      lower = gap_lo <= gap_hi;
      overlap = radius[i] - (lower ? gap_lo : gap_hi);    // (1.2) with r_j = 0 at the wall plane
      if (!was_touching && overlap < 0.0) continue;       // not touching (3.1): nothing to do
      (axis == 0 ? normal.x : axis == 1 ? normal.y : normal.z) = lower ? -1.0 : 1.0;
    } else {
      const double distance = std::sqrt(x[i][0] * x[i][0] + x[i][1] * x[i][1]);    // from the axis
      overlap = radius[i] - (cylinder_radius - distance);
      if (!was_touching && overlap < 0.0) continue;
      if (distance > 0.0)
        normal = core::Vec3{x[i][0] / distance, x[i][1] / distance, 0.0};
      else
        overlap = HUGE_VAL;    // on the axis and touching: only a sphere as wide as the cylinder
    }
    // a branch that is never taken in a sound run (core/guards.hpp)
    if (core::wall_overlap_diverged(overlap, radius[i])) stop_beyond_wall(i, overlap, lower);

    const core::SphereState sphere = sphere_state(i);
    core::ContactInput in;
    if (shape == Shape::plane) {
      in = core::wall_input(sphere, normal, overlap, zero, was_touching, dt);
    } else {
      const double R = core::curved_wall_radius(radius[i], curvature_radius);
      if (!core::wall_radius_supported(R, radius[i])) stop_bad_curvature(i);
      in = core::moving_wall_input(sphere, normal, overlap, zero, zero, R, was_touching, dt);
    }
    const core::ContactOutput out =
        core::compute_contact<Fx>(in, law.parameters, law.rules, &record[i][history_slot], update_history);
    if (update_history) *touch = out.touching ? 1.0 : 0.0;
    // a broken contact has no force, except its impulse up to the break under events exact (physics.md (3.5))
    if (!out.touching && !Fx::events) continue;
    if (!core::finite(out.force_i) || !core::finite(out.torque_i)) stop_non_finite_result(i, overlap, lower);
    add_contact(i, out);
  }
}

/* ----------------------------------------------------------------------
   Divergence guards (physics.md 12.5), as in the pair style: the sphere's centre beyond the wall
   (an overlap larger than its radius, or a non-finite position), or a contact that gives a non-finite
   force or torque, stops the run naming the atom, the quantity and the time step.
------------------------------------------------------------------------- */

const char *FixWallJkrMarshall::wall_name(bool lower) const
{
  if (shape == Shape::zcylinder) return "zcylinder";
  static const char *const names[3][2] = {{"lower x", "upper x"}, {"lower y", "upper y"}, {"lower", "upper"}};
  return names[axis][lower ? 0 : 1];
}

void FixWallJkrMarshall::stop_beyond_wall(int i, double overlap, bool lower) const
{
  stop_if_non_finite_state(i);
  const core::UnitNames units = core::unit_names(update->unit_style);
  std::string where;
  if (shape == Shape::plane) {
    const char name = static_cast<char>('x' + axis);
    where = fmt::format("{} = {:.6g} {}, v_{} = {:.6g} {}", name, atom->x[i][axis], units.length, name,
                        atom->v[i][axis], units.speed);
  } else {
    const double distance = std::sqrt(atom->x[i][0] * atom->x[i][0] + atom->x[i][1] * atom->x[i][1]);
    where = fmt::format("distance from the axis {:.6g} {}, cylinder radius {:.6g} {}", distance, units.length,
                        cylinder_radius, units.length);
  }
  if (overlap == HUGE_VAL) overlap = atom->radius[i];
  error->one(FLERR, core::wall_overlap_message(command, atom->tag[i], wall_name(lower), overlap, atom->radius[i],
                                               where.c_str(), update->ntimestep, update->dt, units));
}

void FixWallJkrMarshall::stop_non_finite_result(int i, double overlap, bool lower) const
{
  error->one(FLERR,
             core::wall_non_finite_result_message(command, atom->tag[i], wall_name(lower), overlap, atom->radius[i],
                                                  update->ntimestep, update->dt, core::unit_names(update->unit_style)));
}

void FixWallJkrMarshall::stop_bad_curvature(int i) const
{
  error->one(FLERR, core::wall_curvature_message(command, atom->tag[i], "the zcylinder wall", curvature_radius,
                                                 atom->radius[i], core::unit_names(update->unit_style)));
}
