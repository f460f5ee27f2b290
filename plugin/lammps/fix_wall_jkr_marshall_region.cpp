/* adpack LAMMPS adapter: fix wall/jkr/marshall/region (see fix_wall_jkr_marshall_region.h). No physics
   here: the geometry comes from LAMMPS's Region (surface, velocity_contact), the force and torque of each
   contact from core::compute_contact (physics.md §8) with core::moving_wall_input (core/walls.hpp). */
#include "fix_wall_jkr_marshall_region.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "region.h"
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

FixWallJkrMarshallRegion::FixWallJkrMarshallRegion(LAMMPS *lmp, int narg, char **arg) :
    FixWallJkrMarshallBase(lmp, narg, arg, "wall/jkr/marshall/region:history", "fix wall/jkr/marshall/region"),
    region(nullptr), motion_reset(false), slots(0), slot_width(0), slot_of_contact(nullptr), contact_capacity(0),
    fresh_history(nullptr)
{
  if (narg < 4) error->all(FLERR, "{}: expected a region ID after the style", command);
  region_id = arg[3];
  region = domain->get_region_by_id(region_id);
  if (!region) error->all(FLERR, "{}: region {} does not exist", command, region_id);
  law = adapter::read_wall_law(lmp, command, narg, arg, 4);

  restart_global = 1;

  slots = region->tmax > 0 ? region->tmax : 1;
  contact_capacity = region->cmax;
  slot_of_contact = new int[contact_capacity > 0 ? contact_capacity : 1];
  const int history = core::history_size(law.model);
  fresh_history = new double[history];
  slot_width = history_offset + history;
  allocate_records(slots * slot_width);
}

FixWallJkrMarshallRegion::~FixWallJkrMarshallRegion()
{
  delete[] slot_of_contact;
  delete[] fresh_history;
}

void FixWallJkrMarshallRegion::init()
{
  FixWallJkrMarshallBase::init();
  // the region may have been deleted and defined again between runs (as LAMMPS's funnel example does)
  Region *current = domain->get_region_by_id(region_id);
  if (!current) error->all(FLERR, "{}: region {} does not exist", command, region_id);
  if (current != region) {
    if ((current->tmax > 0 ? current->tmax : 1) != slots)
      error->all(FLERR,
                 "{}: region {} was defined again with a different number of touching faces ({} instead of {}): "
                 "define the fix again too",
                 command, region_id, current->tmax, slots);
    region = current;
    if (comm->me == 0)
      error->warning(FLERR, "{}: region {} changed between runs, its motion is reset", command, region_id);
    region->reset_vel();
  }
  // the contact list's size, also for a region defined again at the address of the deleted one
  if (region->cmax != contact_capacity) {
    delete[] slot_of_contact;
    contact_capacity = region->cmax;
    slot_of_contact = new int[contact_capacity > 0 ? contact_capacity : 1];
  }
  if (motion_reset) {
    if (comm->me == 0)
      error->warning(FLERR, "{}: region {} does not match the one in the restart file, its motion is reset", command,
                     region_id);
    region->reset_vel();
    motion_reset = false;
  }
}

/* ---------------------------------------------------------------------- */

void FixWallJkrMarshallRegion::post_force(int /*vflag*/)
{
  tally.clear();
  // the region's position, angle and (by differences from the last step) velocity at this step, on every
  // rank (variables of a moving region may need all ranks)
  if (region->dynamic_check()) {
    region->prematch();
    region->set_velocity();
  }
  core::dispatch_effects(law.model, [this](auto effects) { this->apply_wall<decltype(effects)>(); });
}

template <class Fx> void FixWallJkrMarshallRegion::apply_wall()
{
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  // as in the pair style: setup does not advance the history, so that split and restarted runs follow one
  // trajectory; a contact that is new at setup is evaluated from a zero history and claims no slot
  const bool update_history = update->setupflag == 0;
  const double dt = update->dt;
  const bool moving = region->dynamic_check() != 0;
  const bool rotating = region->rotateflag != 0;
  const core::Vec3 zero{0.0, 0.0, 0.0};

  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double *slot_data = record[i];
    if (!region->match(x[i][0], x[i][1], x[i][2])) {
      // not in the region: no contact, unless the atom was touching a face, then it went through it
      for (int s = 0; s < slots; s++)
        if (slot_data[s * slot_width + touch_offset] != 0.0) stop_outside(i);
      continue;
    }
    // every face within reach of a live contact, necked ones included (core/walls.hpp)
    const double reach =
        core::wall_search_distance(radius[i], law.parameters, law.model.effects.adhesion, law.rules.break_rule);
    const int contacts = region->surface(x[i][0], x[i][1], x[i][2], reach);

    // the atom's slot of each reported face (-1: no live contact with it yet)
    for (int c = 0; c < contacts; c++) {
      slot_of_contact[c] = -1;
      const double face = region->contact[c].iwall;
      for (int s = 0; s < slots; s++) {
        const double *slot = slot_data + s * slot_width;
        if (slot[touch_offset] != 0.0 && slot[face_offset] == face) slot_of_contact[c] = s;
      }
    }
    // a live contact whose face is no longer reported is beyond any break distance: broken (3.2)
    if (update_history)
      for (int s = 0; s < slots; s++) {
        double *slot = slot_data + s * slot_width;
        if (slot[touch_offset] == 0.0) continue;
        bool reported = false;
        for (int c = 0; c < contacts; c++) reported = reported || slot_of_contact[c] == s;
        if (!reported)
          for (int k = 0; k < slot_width; k++) slot[k] = 0.0;
      }

    const core::SphereState sphere = sphere_state(i);
    for (int c = 0; c < contacts; c++) {
      const Region::Contact &contact = region->contact[c];
      const int s = slot_of_contact[c];
      const bool was_touching = s >= 0;
      const double overlap = radius[i] - contact.r;    // (1.2): r = the centre's distance to the surface
      if (!was_touching && overlap < 0.0) continue;    // not touching (3.1)
      if (core::wall_overlap_diverged(overlap, radius[i])) stop_beyond_wall(i, overlap, contact.iwall);
      const double R = law.geometry.curvature ? core::curved_wall_radius(radius[i], contact.radius) : radius[i];
      if (!core::wall_radius_supported(R, radius[i])) stop_bad_curvature(i, contact.radius, contact.iwall);
      // from the centre to the surface point, into the wall (1.1)
      const core::Vec3 normal = core::Vec3{-contact.delx, -contact.dely, -contact.delz} / contact.r;
      core::Vec3 surface_velocity = zero, wall_omega = zero;
      if (moving) {
        double xi[3] = {x[i][0], x[i][1], x[i][2]}, vw[3];
        region->velocity_contact(vw, xi, c);
        surface_velocity = core::Vec3{vw[0], vw[1], vw[2]};
        if (rotating) {
          // the face's angular velocity, from its velocity at two shifted points (Region keeps it per
          // sub-region, out of reach for a union)
          const double h = radius[i];
          double vx[3], vy[3];
          xi[0] += h;
          region->velocity_contact(vx, xi, c);
          xi[0] -= h;
          xi[1] += h;
          region->velocity_contact(vy, xi, c);
          wall_omega = core::angular_velocity_from_samples(surface_velocity, core::Vec3{vx[0], vx[1], vx[2]},
                                                           core::Vec3{vy[0], vy[1], vy[2]}, h);
        }
      }
      const core::ContactInput in =
          core::moving_wall_input(sphere, normal, overlap, surface_velocity, wall_omega, R, was_touching, dt);
      double *history;
      if (was_touching) {
        history = slot_data + s * slot_width + history_offset;
      } else {
        for (int k = 0; k < slot_width - history_offset; k++) fresh_history[k] = 0.0;
        history = fresh_history;
      }
      const core::ContactOutput out = core::compute_contact<Fx>(in, law.parameters, law.rules, history, update_history);
      if (update_history) {
        if (was_touching && !out.touching) {    // broken: the core zeroed the history
          slot_data[s * slot_width + touch_offset] = 0.0;
          slot_data[s * slot_width + face_offset] = 0.0;
        } else if (!was_touching && out.touching) {    // new: claim a free slot
          int free_slot = -1;
          for (int k = 0; k < slots && free_slot < 0; k++)
            if (slot_data[k * slot_width + touch_offset] == 0.0) free_slot = k;
          if (free_slot < 0)
            error->one(FLERR, core::wall_slots_message(command, atom->tag[i], wall_name(contact.iwall).c_str(), slots));
          double *slot = slot_data + free_slot * slot_width;
          slot[touch_offset] = 1.0;
          slot[face_offset] = contact.iwall;
          for (int k = history_offset; k < slot_width; k++) slot[k] = fresh_history[k - history_offset];
        }
      }
      // a broken contact has no force, except its impulse up to the break under events exact (physics.md (3.5))
      if (!out.touching && !Fx::events) continue;
      if (!core::finite(out.force_i) || !core::finite(out.torque_i)) stop_non_finite_result(i, overlap, contact.iwall);
      add_contact(i, out);
    }
  }
}

/* ----------------------------------------------------------------------
   Restarts: the per-atom record through FixPerAtomRecord (checked for its width, which depends on the
   region's faces and the effects), the region's motion state as fix wall/gran/region writes it.
------------------------------------------------------------------------- */

void FixWallJkrMarshallRegion::write_restart(FILE *fp)
{
  if (comm->me) return;
  int size = 0;
  region->length_restart_string(size);
  fwrite(&size, sizeof(int), 1, fp);
  region->write_restart(fp);
}

void FixWallJkrMarshallRegion::restart(char *buf)
{
  int n = 0;
  if (!region->restart(buf, n)) motion_reset = true;
}

std::string FixWallJkrMarshallRegion::restart_width_causes() const
{
  return fmt::format("region {} or the effect keywords differ from the run that wrote it", region_id);
}

/* ----------------------------------------------------------------------
   Guards (physics.md 12.5) and other stops, cold paths naming the atom.
------------------------------------------------------------------------- */

std::string FixWallJkrMarshallRegion::wall_name(int face) const
{
  return fmt::format("face {} of region {}", face, region_id);
}

void FixWallJkrMarshallRegion::stop_outside(int i) const
{
  stop_if_non_finite_state(i);
  const core::Vec3 x{atom->x[i][0], atom->x[i][1], atom->x[i][2]};
  const core::Vec3 v{atom->v[i][0], atom->v[i][1], atom->v[i][2]};
  const core::UnitNames units = core::unit_names(update->unit_style);
  const std::string wall = "region " + region_id;
  error->one(FLERR, core::wall_centre_outside_message(command, atom->tag[i], wall.c_str(), x, v, update->ntimestep,
                                                      update->dt, units));
}

void FixWallJkrMarshallRegion::stop_beyond_wall(int i, double overlap, int face) const
{
  const core::UnitNames units = core::unit_names(update->unit_style);
  const std::string where =
      fmt::format("x = ({:.6g}, {:.6g}, {:.6g}) {}", atom->x[i][0], atom->x[i][1], atom->x[i][2], units.length);
  error->one(FLERR, core::wall_overlap_message(command, atom->tag[i], wall_name(face).c_str(), overlap, atom->radius[i],
                                               where.c_str(), update->ntimestep, update->dt, units));
}

void FixWallJkrMarshallRegion::stop_non_finite_result(int i, double overlap, int face) const
{
  error->one(FLERR, core::wall_non_finite_result_message(command, atom->tag[i], wall_name(face).c_str(), overlap,
                                                         atom->radius[i], update->ntimestep, update->dt,
                                                         core::unit_names(update->unit_style)));
}

void FixWallJkrMarshallRegion::stop_bad_curvature(int i, double curvature_radius, int face) const
{
  error->one(FLERR, core::wall_curvature_message(command, atom->tag[i], wall_name(face).c_str(), curvature_radius,
                                                 atom->radius[i], core::unit_names(update->unit_style)));
}
