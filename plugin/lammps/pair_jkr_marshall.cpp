/* adpack LAMMPS adapter: pair_style jkr/marshall (see pair_jkr_marshall.h). No physics here: every force,
   torque and history update comes from core::compute_contact (physics.md §8). */
#include "pair_jkr_marshall.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_dummy.h"
#include "fix_neigh_history.h"
#include "fix_restart_forces.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include "core/contact_inputs.hpp"
#include "core/guards.hpp"
#include "core/units.hpp"
#include "jkr_marshall_keywords.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
namespace core = adpack::core;
namespace keywords = adpack::lammps_adapter;

namespace {

constexpr int single_quantity_count = core::contact_quantity_count;    // p1..p8 of compute pair/local
// one restart-forces fix serves every instance of the pair style
constexpr const char *restart_forces_id = "ADPACK_RESTART_FORCES";
constexpr const char *style_name = "jkr/marshall";

core::Vec3 vec3(const double *v)
{
  return core::Vec3{v[0], v[1], v[2]};
}

void add_to(double *target, const core::Vec3 &v)
{
  target[0] += v.x;
  target[1] += v.y;
  target[2] += v.z;
}

}    // namespace

/* ---------------------------------------------------------------------- */

PairJkrMarshall::PairJkrMarshall(LAMMPS *lmp) :
    Pair(lmp), sized_natoms(-1), size_history(0), fix_dummy(nullptr), fix_history(nullptr), neighprev(0)
{
  single_enable = 1;
  no_virial_fdotr_compute = 1;    // torques make f.r incomplete; the virial is tallied per pair
  centroidstressflag = CENTROID_NOTAVAIL;
  finitecutflag = 1;
  single_extra = single_quantity_count;
  svector = new double[single_extra];
  // necked contacts live beyond r_i + r_j: keep their history across rebuilds (§3, 12.9)
  beyond_contact = 1;
  // the sliding spring changes sign when i and j swap, the other slots do not (transfer_history)
  nondefault_history_transfer = 1;

  // a placeholder keeps the history fix at this position in the fix list (as pair granular does)
  id_dummy = utils::strdup("NEIGH_HISTORY_JKR_MARSHALL_DUMMY" + std::to_string(instance_me));
  id_history = utils::strdup("NEIGH_HISTORY_JKR_MARSHALL" + std::to_string(instance_me));
  fix_dummy = dynamic_cast<FixDummy *>(modify->add_fix(std::string(id_dummy) + " all DUMMY"));
}

PairJkrMarshall::~PairJkrMarshall()
{
  delete[] svector;
  if (!fix_history)
    modify->delete_fix(id_dummy);
  else
    modify->delete_fix(id_history);
  delete[] id_dummy;
  delete[] id_history;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

/* ---------------------------------------------------------------------- */

void PairJkrMarshall::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  pairs.resize(n);
  max_radius.assign(n + 1, 0.0);
  sizes.min_radius.assign(n + 1, HUGE_VAL);
  sizes.min_mass.assign(n + 1, HUGE_VAL);
}

/* ---------------------------------------------------------------------- */

void PairJkrMarshall::settings(int narg, char **arg)
{
  const std::string command = "pair_style jkr/marshall";
  core::PairStyleSettings parsed;
  keywords::read_keywords(lmp, command, narg, arg, 0, [&](const char *keyword, const char *value) {
    return core::parse_pair_style_keyword(keyword, value, parsed);
  });
  require_supported_units();
  if (fix_history && std::max(1, core::history_size(parsed.model)) != size_history)
    error->all(FLERR,
               "{}: the effects and the events rule cannot change once contacts have history; "
               "use a new pair_style command after clear",
               command);
  style = parsed;
}

/* ---------------------------------------------------------------------- */

void PairJkrMarshall::coeff(int narg, char **arg)
{
  if (narg < 2) error->all(FLERR, "pair_coeff for jkr/marshall needs two atom types and E nu w e mu theta");
  if (!allocated) allocate();
  const std::string command = fmt::format("pair_coeff {} {}", arg[0], arg[1]);

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  if (ilo > jhi) std::swap(ilo, jlo), std::swap(ihi, jhi);    // pair_coeff 2 1 means the pair 1 2

  core::MaterialInput input;
  keywords::read_keywords(lmp, command, narg, arg, 2, [&](const char *keyword, const char *value) {
    return core::parse_material_keyword(keyword, value, input);
  });
  keywords::require_valid_material(lmp, command, input);

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = std::max(jlo, i); j <= jhi; j++) {
      pairs.set_explicit(i, j, input.material());
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "{}: no type pair selected", command);
}

/* ---------------------------------------------------------------------- */

void PairJkrMarshall::require_supported_units() const
{
  if (const char *why = core::unit_style_refusal(update->unit_style))
    error->all(FLERR, "Pair style jkr/marshall does not support units {}: {}", update->unit_style, why);
}

/* ---------------------------------------------------------------------- */

void PairJkrMarshall::init_style()
{
  require_supported_units();    // again: `units` may change after pair_style, until the box exists
  std::string missing;
  if (!atom->radius_flag) missing += " radius";
  if (!atom->rmass_flag) missing += " rmass";
  if (!atom->omega_flag) missing += " omega";
  if (!atom->torque_flag) missing += " torque";
  if (!missing.empty())
    error->all(FLERR,
               "Pair style jkr/marshall requires atom_style sphere (per-atom radius, rmass, "
               "omega, torque); atom_style {} lacks{}",
               atom->atom_style, missing);
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Pair style jkr/marshall requires comm_modify vel yes "
                      "(ghost atoms must carry velocities); found comm_modify vel no");

  contact_rules = style.model.contact_rules();
  // moduli in the style's pressure unit and masses as LAMMPS integrates them (core/units.hpp): the law
  // needs both in force units in metal, real and electron; every other style has factors of 1
  pairs.set_units(core::unit_conversion(force->ftm2v, force->nktv2p));
  pairs.build(style.model);

  // fix NEIGH_HISTORY needs at least one value per pair (a Hertz-only law has no springs)
  size_history = std::max(1, core::history_size(style.model));
  // a plain (not size-based) list: the cutoff of init_one already covers the necking range
  neighbor->add_request(this, NeighConst::REQ_HISTORY);

  if (fix_history == nullptr) {
    fix_history = dynamic_cast<FixNeighHistory *>(
        modify->replace_fix(id_dummy, fmt::format("{} all NEIGH_HISTORY {}", id_history, size_history), 1));
    fix_history->pair = this;
    fix_dummy = nullptr;
  } else {
    fix_history = dynamic_cast<FixNeighHistory *>(modify->get_fix_by_id(id_history));
    if (!fix_history) error->all(FLERR, "Pair style jkr/marshall lost its fix NEIGH_HISTORY {}", id_history);
  }
  // restart-exact continuation of damped runs (fix_restart_forces.h); appended, so it is the last fix
  if (!modify->get_fix_by_id(restart_forces_id))
    modify->add_fix(fmt::format("{} all {}", restart_forces_id, FixRestartForces::style_name), 1);

  gather_particle_sizes();
  report_time_scales();
}

/* ----------------------------------------------------------------------
   Particles that arrive after init (fix pour, fix deposit, create_atoms between runs are seen at init):
   when the atom count changes, the sizes are gathered again (a collective call, as every rank computes
   forces at the same step) and the advice is reported again if it became available or stricter.
------------------------------------------------------------------------- */

void PairJkrMarshall::follow_insertions()
{
  if (atom->natoms == sized_natoms) return;
  const core::TimestepAdvice before = advice;
  gather_particle_sizes();
  advice = core::advise_timestep(pairs, style.model, style.impact_speed, sizes);
  const bool news = advice.available && (!before.available || advice.advised < before.advised);
  if (!news) return;
  reported_advised = advice.advised, reported_dt = update->dt;
  if (comm->me != 0) return;
  const core::UnitNames units = core::unit_names(update->unit_style);
  utils::logmesg(lmp, fmt::format("jkr/marshall: at step {}, {} particles:\n", update->ntimestep, atom->natoms) +
                          core::describe(advice, style.impact_speed, update->dt, style_name, units));
  const std::string warning = core::timestep_warning(advice, update->dt, style_name, units);
  if (!warning.empty()) error->warning(FLERR, warning);
}

/* ---------------------------------------------------------------------- */

void PairJkrMarshall::gather_particle_sizes()
{
  const int n = atom->ntypes;
  std::vector<double> local_max(n + 1, 0.0), local_min_r(n + 1, HUGE_VAL), local_min_m(n + 1, HUGE_VAL);

  // particles that fix pour / fix deposit will insert later count as present
  for (const char *inserter_style : {"^pour", "^deposit"})
    for (auto *inserter : modify->get_fix_by_style(inserter_style))
      for (int itype = 1; itype <= n; itype++) {
        int type_arg = itype;
        auto *r = static_cast<double *>(inserter->extract("radius", type_arg));
        if (r && *r > 0.0) local_max[itype] = std::max(local_max[itype], *r);
      }

  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    local_max[type[i]] = std::max(local_max[type[i]], radius[i]);
    local_min_r[type[i]] = std::min(local_min_r[type[i]], radius[i]);
    local_min_m[type[i]] = std::min(local_min_m[type[i]], rmass[i]);
  }
  MPI_Allreduce(&local_max[1], &max_radius[1], n, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&local_min_r[1], &sizes.min_radius[1], n, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(&local_min_m[1], &sizes.min_mass[1], n, MPI_DOUBLE, MPI_MIN, world);
  sized_natoms = atom->natoms;
}

/* ----------------------------------------------------------------------
   Timestep advice (physics.md 12.5, core/timestep_advice.hpp): printed by rank 0, warned about if exceeded.
------------------------------------------------------------------------- */

void PairJkrMarshall::report_time_scales()
{
  advice = core::advise_timestep(pairs, style.model, style.impact_speed, sizes);
  const double advised = advice.available ? advice.advised : 0.0;
  if (advised == reported_advised && update->dt == reported_dt) return;
  reported_advised = advised, reported_dt = update->dt;
  if (comm->me != 0) return;
  const core::UnitNames units = core::unit_names(update->unit_style);
  utils::logmesg(lmp, core::describe(advice, style.impact_speed, update->dt, style_name, units));
  const std::string warning = core::timestep_warning(advice, update->dt, style_name, units);
  if (!warning.empty()) error->warning(FLERR, warning);
}

/* ---------------------------------------------------------------------- */

double PairJkrMarshall::init_one(int i, int j)
{
  const double cut = pairs.cutoff(i, j, max_radius, style.model);
  // a sphere must not reach its own periodic image (no self contact through the boundary)
  const int periodic[3] = {domain->xperiodic, domain->yperiodic, domain->zperiodic};
  const char *axis[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; d++)
    if (periodic[d] && domain->prd[d] < cut)
      error->all(FLERR,
                 "Pair style jkr/marshall: periodic box length in {} = {} is shorter than the pair "
                 "cutoff {} of types {} {} (r_i + r_j + break distance)",
                 axis[d], domain->prd[d], cut, i, j);
  return cut;
}

/* ---------------------------------------------------------------------- */

template <class Fx>
core::ContactOutput PairJkrMarshall::contact_of(int i, int j, double *history, bool was_touching,
                                                bool update_history) const
{
  const double *const *x = atom->x;
  const double *const *v = atom->v;
  const double *const *omega = atom->omega;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const core::UnitConversion &units = pairs.units();
  const core::SphereState si{vec3(x[i]), vec3(v[i]), vec3(omega[i]), radius[i], units.mass(rmass[i])};
  const core::SphereState sj{vec3(x[j]), vec3(v[j]), vec3(omega[j]), radius[j], units.mass(rmass[j])};
  // without a history update core::compute_contact takes the stored springs as they are (no v dt)
  return core::compute_contact<Fx>(core::sphere_pair_input(si, sj, was_touching, update->dt),
                                   pairs.parameters(atom->type[i], atom->type[j]), contact_rules, history,
                                   update_history);
}

/* ---------------------------------------------------------------------- */

void PairJkrMarshall::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  // one instantiation per effect combination, chosen once per force computation
  core::dispatch_effects(style.model, [this](auto effects) { this->compute_contacts<decltype(effects)>(evflag); });
}

template <class Fx> void PairJkrMarshall::compute_contacts(int evflag_here)
{
  follow_insertions();
  require_finite_inputs();
  double deepest = -HUGE_VAL;    // largest overlap minus the smaller radius of the pair
  double **x = atom->x;
  double **f = atom->f;
  double **torque = atom->torque;
  const double *radius = atom->radius;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double *special_lj = force->special_lj;
  // setup (start of a run) evaluates forces without advancing the history or the touch flags, so that a
  // run split in two or continued from a restart follows the same trajectory
  const bool update_history = update->setupflag == 0;

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firsthistory = fix_history->firstvalue;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    int *touch = firsttouch[i];    // the one touch flag of each pair (core::ContactInput::was_touching)
    double *allhistory = firsthistory[i];
    // held in registers for the walk over i's neighbours: the force stores below could alias x and radius
    // for all the compiler knows, so it would reload them for every neighbour, touching or not
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2], radi = radius[i];

    for (int jj = 0; jj < jnum; jj++) {
      int j = jlist[jj];
      if (special_lj[sbmask(j)] == 0.0) continue;
      j &= NEIGHMASK;

      const double delx = xi - x[j][0];
      const double dely = yi - x[j][1];
      const double delz = zi - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const double radsum = radi + radius[j];
      // a pair that is not in contact can only start one at delta >= 0 (3.1)
      const bool was_touching = touch[jj] != 0;
      if (!was_touching && rsq >= radsum * radsum) continue;

      const core::ContactOutput out =
          contact_of<Fx>(i, j, &allhistory[size_history * jj], was_touching, update_history);
      if (update_history) touch[jj] = out.touching;
      // a broken contact has no force, except the step's share of its impulse up to the break (events
      // exact, physics.md (3.5)); breaks are rare, so its force is added as any other
      if (!out.touching && !Fx::events) continue;
      // tracked without a branch, checked below (core/guards.hpp)
      deepest = std::max(deepest, core::overlap_beyond_smaller_radius(out.overlap, radi, radius[j]));

      // a law without sliding, rolling and twisting has no torque: its loop does not touch the torques
      constexpr bool has_torque = Fx::sliding || Fx::rolling || Fx::twisting;
      add_to(f[i], out.force_i);
      if constexpr (has_torque) add_to(torque[i], out.torque_i);
      if (newton_pair || j < nlocal) {
        add_to(f[j], -out.force_i);
        if constexpr (has_torque) add_to(torque[j], out.torque_j);
      }
      if (evflag_here)
        ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, out.force_i.x, out.force_i.y, out.force_i.z, delx, dely,
                     delz);
    }
  }
  if (deepest > 0.0) stop_diverged_overlap();
  require_finite_results<Fx>();
}

/* ----------------------------------------------------------------------
   Divergence guards (physics.md 12.5, core/guards.hpp). Once per compute(): positions, velocities and spins
   of the local atoms before the contacts (a diverged integration upstream), forces and torques after them
   (a contact that produced a non-finite value; only then the contacts are searched, so the check costs
   O(nlocal)). Each stops with error->one and the core's message naming the atoms and the quantity.
------------------------------------------------------------------------- */

void PairJkrMarshall::require_finite_inputs() const
{
  const int nlocal = atom->nlocal;
  if (nlocal == 0) return;
  const struct {
    double **values;
    const char *name;
  } inputs[3] = {{atom->x, "position"}, {atom->v, "velocity"}, {atom->omega, "angular velocity"}};
  for (const auto &input : inputs) {
    if (std::isfinite(core::checksum(input.values[0], 3 * nlocal))) continue;
    for (int i = 0; i < nlocal; i++)
      if (!core::finite(vec3(input.values[i])))
        error->one(FLERR, core::non_finite_atom_message(style_name, atom->tag[i], input.name, vec3(input.values[i]),
                                                        update->ntimestep, update->dt, advice.advised,
                                                        core::unit_names(update->unit_style)));
  }
}

template <class Fx> void PairJkrMarshall::require_finite_results()
{
  const int nlocal = atom->nlocal;
  if (nlocal == 0) return;
  if (std::isfinite(core::checksum(atom->f[0], 3 * nlocal) + core::checksum(atom->torque[0], 3 * nlocal))) return;
  int bad = -1;
  for (int i = 0; i < nlocal && bad < 0; i++)
    if (!core::finite(vec3(atom->f[i])) || !core::finite(vec3(atom->torque[i]))) bad = i;
  if (bad < 0) return;    // a finite sum that overflowed: nothing is wrong

  // cold path: find the contact of atom `bad` whose output is not finite (history untouched)
  const core::UnitNames units = core::unit_names(update->unit_style);
  const tagint *tag = atom->tag;
  const int *ilist = list->ilist;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      if (i != bad && j != bad) continue;
      const bool was_touching = fix_history->firstflag[i][jj] != 0;
      const double radsum = atom->radius[i] + atom->radius[j];
      if (!was_touching && core::norm2(vec3(atom->x[j]) - vec3(atom->x[i])) >= radsum * radsum) continue;
      double history[core::max_history_size] = {0};
      const double *stored = &fix_history->firstvalue[i][size_history * jj];
      for (int k = 0; k < Fx::history_size; k++) history[k] = stored[k];
      const core::ContactOutput out = contact_of<Fx>(i, j, history, was_touching, false);
      const char *quantity = !core::finite(out.force_i)    ? "force"
                             : !core::finite(out.torque_i) ? "torque on the first atom"
                             : !core::finite(out.torque_j) ? "torque on the second atom"
                                                           : nullptr;
      if (!quantity) continue;
      const double distance = core::norm(vec3(atom->x[j]) - vec3(atom->x[i]));
      const double speed = core::norm(vec3(atom->v[i]) - vec3(atom->v[j]));
      error->one(FLERR, core::non_finite_contact_message(style_name, tag[i], tag[j], quantity, out.force_i, out.overlap,
                                                         distance, atom->radius[i], atom->radius[j], speed,
                                                         update->ntimestep, update->dt, advice.advised, units));
    }
  }
  error->one(FLERR, core::non_finite_sum_message(style_name, tag[bad], vec3(atom->f[bad]), vec3(atom->torque[bad]),
                                                 update->ntimestep, units));
}

void PairJkrMarshall::stop_diverged_overlap() const
{
  // cold path: find the pair of this rank's list with the deepest overlap beyond the smaller radius
  const double *const *x = atom->x;
  const double *radius = atom->radius;
  int worst_i = -1, worst_j = -1;
  double worst = 0.0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      const double overlap = radius[i] + radius[j] - core::norm(vec3(x[j]) - vec3(x[i]));
      const double beyond = core::overlap_beyond_smaller_radius(overlap, radius[i], radius[j]);
      // an overlap this deep is a contact whatever the touch flag says (at setup the flags are not advanced)
      if (beyond > worst) worst = beyond, worst_i = i, worst_j = j;
    }
  }
  if (worst_i < 0) error->one(FLERR, "jkr/marshall: an overlap beyond the smaller radius was seen but not found again");
  const double smaller = std::min(radius[worst_i], radius[worst_j]);
  const double speed = core::norm(vec3(atom->v[worst_i]) - vec3(atom->v[worst_j]));
  const double R = radius[worst_i] * radius[worst_j] / (radius[worst_i] + radius[worst_j]);    // (1.3)
  const double mass_i = pairs.units().mass(atom->rmass[worst_i]), mass_j = pairs.units().mass(atom->rmass[worst_j]);
  const double m_eff = mass_i * mass_j / (mass_i + mass_j);    // (1.6)
  const core::UnitNames units = core::unit_names(update->unit_style);
  const std::string cause = core::deep_overlap_cause(pairs.parameters(atom->type[worst_i], atom->type[worst_j]), R,
                                                     m_eff, smaller, speed, update->dt, advice.advised, units);
  error->one(FLERR, core::diverged_overlap_message(style_name, atom->tag[worst_i], atom->tag[worst_j], worst + smaller,
                                                   smaller, speed, update->ntimestep, update->dt, advice.advised, cause,
                                                   units));
}

/* ----------------------------------------------------------------------
   Where pair i-j sits in this style's neighbour list (swapped = stored as j-i); owner < 0 if it is not in
   the list (then it has no contact history).
------------------------------------------------------------------------- */

PairJkrMarshall::ListSlot PairJkrMarshall::find_pair(int i, int j)
{
  if (!fix_history || !fix_history->firstvalue || !list) return {-1, -1, false};
  const int nlocal = atom->nlocal;
  for (int pass = 0; pass < 2; pass++) {
    const int owner = pass == 0 ? i : j;
    const int partner = pass == 0 ? j : i;
    if (owner >= nlocal) continue;
    const int jnum = list->numneigh[owner];
    const int *jlist = list->firstneigh[owner];
    for (int k = 0; k < jnum; k++) {
      neighprev++;
      if (neighprev >= jnum) neighprev = 0;
      if ((jlist[neighprev] & NEIGHMASK) == partner) return {owner, neighprev, pass == 1};
    }
  }
  return {-1, -1, false};
}

double PairJkrMarshall::single(int i, int j, int /*itype*/, int /*jtype*/, double rsq, double /*factor_coul*/,
                               double factor_lj, double &fforce)
{
  fforce = 0.0;
  for (int m = 0; m < single_extra; m++) svector[m] = 0.0;
  if (factor_lj == 0.0) return 0.0;

  // work on a copy: single() must never change the contact's history
  double history[core::max_history_size] = {0};
  const ListSlot slot = find_pair(i, j);
  bool was_touching = false;
  if (slot.owner >= 0) {
    was_touching = fix_history->firstflag[slot.owner][slot.index] != 0;
    const double *stored = &fix_history->firstvalue[slot.owner][size_history * slot.index];
    for (int k = 0; k < core::history_size(style.model); k++) history[k] = stored[k];
  }

  const core::ContactOutput out = core::dispatch_effects(style.model, [&](auto effects) {
    using Fx = decltype(effects);
    return slot.swapped ? contact_of<Fx>(j, i, history, was_touching, false)
                        : contact_of<Fx>(i, j, history, was_touching, false);
  });
  if (!out.touching) return 0.0;

  fforce = out.normal_force / sqrt(rsq);    // force on i along x_i - x_j, per unit distance
  // p1..p8: the core's contact quantities (fn, ft, m_roll, m_twist, a, delta, state, mobilisation)
  const auto quantities = core::contact_quantities(out);
  for (int m = 0; m < single_extra; m++) svector[m] = quantities[m];
  return 0.0;
}

/* ----------------------------------------------------------------------
   History as seen from the partner (fix NEIGH_HISTORY, when i and j swap roles): the core's rule.
------------------------------------------------------------------------- */

void PairJkrMarshall::transfer_history(double *source, double *target, int, int)
{
  core::dispatch_effects(style.model,
                         [&](auto effects) { core::history_seen_from_partner<decltype(effects)>(source, target); });
}

/* ----------------------------------------------------------------------
   Restart files: the core's settings record (core::encode / decode), then the materials of explicit pairs.
------------------------------------------------------------------------- */

void PairJkrMarshall::write_restart_settings(FILE *fp)
{
  const auto record = core::encode(style);
  fwrite(record.data(), sizeof(double), record.size(), fp);
}

// The record's length follows from its version (core::settings_record_size): the version first, then the rest.
void PairJkrMarshall::read_restart_settings(FILE *fp)
{
  std::array<double, core::settings_record_max_size> record{};
  if (comm->me == 0) utils::sfread(FLERR, record.data(), sizeof(double), 1, fp, nullptr, error);
  MPI_Bcast(record.data(), 1, MPI_DOUBLE, 0, world);
  const int size = core::settings_record_size(record[0]);
  if (size == 0)
    error->all(FLERR,
               "pair_style jkr/marshall: the restart file holds settings of another layout (version {}); "
               "it was written by another adpack version",
               record[0]);
  if (comm->me == 0) utils::sfread(FLERR, record.data() + 1, sizeof(double), size - 1, fp, nullptr, error);
  MPI_Bcast(record.data() + 1, size - 1, MPI_DOUBLE, 0, world);
  core::decode(record, style);
}

void PairJkrMarshall::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        const auto values = core::encode(pairs.given(i, j));
        fwrite(values.data(), sizeof(double), values.size(), fp);
      }
    }
}

void PairJkrMarshall::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (comm->me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (!setflag[i][j]) continue;
      std::array<double, core::material_keyword_count> values{};
      if (comm->me == 0) utils::sfread(FLERR, values.data(), sizeof(double), values.size(), fp, nullptr, error);
      MPI_Bcast(values.data(), values.size(), MPI_DOUBLE, 0, world);
      pairs.set_explicit(i, j, core::decode_material(values));
    }
}

/* ---------------------------------------------------------------------- */

double PairJkrMarshall::memory_usage()
{
  return static_cast<double>(pairs.memory_bytes());
}
