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

#include "core/timescales.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
namespace core = adpack::core;
namespace keywords = adpack::lammps_adapter;

namespace {

constexpr int single_quantity_count = 7;    // p1..p7 of compute pair/local, see the header
// one restart-forces fix serves every instance of the pair style
constexpr const char *restart_forces_id = "ADPACK_RESTART_FORCES";
// Advised timestep, physics.md 12.5: dt <= min(t_c/50, T0/50, T_R/5) — the rule the decks apply with
// dt_factor = 0.02 (inputs/model.lmp). The warning allows 0.1 % for rounding of the decks' own arithmetic.
constexpr double contact_time_fraction = 1.0 / 50.0;    // of the Hertz contact time and the JKR period
constexpr double rayleigh_time_fraction = 1.0 / 5.0;
constexpr double advice_rounding_allowance = 1e-3;

core::Vec3 vec3(const double *v) { return core::Vec3{v[0], v[1], v[2]}; }

void add_to(double *target, const core::Vec3 &v)
{
  target[0] += v.x;
  target[1] += v.y;
  target[2] += v.z;
}

// Largest distance beyond r_i + r_j at which a contact of this pair can still be alive (§3, D1).
double break_distance(const core::PairParameters &p, double radius_i, double radius_j,
                      const keywords::ModelSettings &model)
{
  if (!model.effects.adhesion || radius_i <= 0.0 || radius_j <= 0.0) return 0.0;
  const double R = radius_i * radius_j / (radius_i + radius_j);
  return core::max_separation(p.E_eff, p.w, R, model.rules.break_rule);
}

}    // namespace

/* ---------------------------------------------------------------------- */

PairJkrMarshall::PairJkrMarshall(LAMMPS *lmp) :
    Pair(lmp), impact_speed(1.0), advised_timestep(0.0), type_stride(0), size_history(0), fix_dummy(nullptr), fix_history(nullptr),
    neighprev(0)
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
  type_stride = n + 1;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  given_material.assign((n + 1) * (n + 1), core::Material{0, 0, 0, 0, 0, 0});
  pair_parameters.assign((n + 1) * (n + 1), core::PairParameters{0, 0, 0, 0, 0, 0, 0});
  max_radius.assign(n + 1, 0.0);
  min_radius.assign(n + 1, 0.0);
  min_mass.assign(n + 1, 0.0);
}

/* ---------------------------------------------------------------------- */

void PairJkrMarshall::settings(int narg, char **arg)
{
  const std::string command = "pair_style jkr/marshall";
  keywords::ModelSettings parsed;
  double speed = 1.0;
  int iarg = 0;
  while (iarg < narg) {
    const int used = keywords::parse_model_keyword(lmp, command, narg, arg, iarg, parsed);
    if (used) {
      iarg += used;
    } else if (strcmp(arg[iarg], "impact_speed") == 0) {
      if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword impact_speed needs a value", command);
      speed = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(speed > 0.0) || !std::isfinite(speed))
        error->all(FLERR, "{}: impact_speed = {} must be > 0", command, arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "{}: unknown keyword '{}'", command, arg[iarg]);
    }
  }
  if (fix_history && core::history_size(parsed.effects) != size_history)
    error->all(FLERR, "{}: the effects cannot change once contacts have history; "
               "use a new pair_style command after clear", command);
  model = parsed;
  impact_speed = speed;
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

  keywords::MaterialInput input;
  int iarg = 2;
  while (iarg < narg) {
    const int used = keywords::parse_material_keyword(lmp, command, narg, arg, iarg, input);
    if (!used) error->all(FLERR, "{}: unknown keyword '{}'", command, arg[iarg]);
    iarg += used;
  }
  keywords::require_valid_material(lmp, command, input);

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = std::max(jlo, i); j <= jhi; j++) {
      given_material[index(i, j)] = given_material[index(j, i)] = input.material();
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "{}: no type pair selected", command);
}

/* ---------------------------------------------------------------------- */

void PairJkrMarshall::init_style()
{
  std::string missing;
  if (!atom->radius_flag) missing += " radius";
  if (!atom->rmass_flag) missing += " rmass";
  if (!atom->omega_flag) missing += " omega";
  if (!atom->torque_flag) missing += " torque";
  if (!missing.empty())
    error->all(FLERR, "Pair style jkr/marshall requires atom_style sphere (per-atom radius, rmass, "
               "omega, torque); atom_style {} lacks{}", atom->atom_style, missing);
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Pair style jkr/marshall requires comm_modify vel yes "
               "(ghost atoms must carry velocities); found comm_modify vel no");

  // The constants of every type pair: explicit pair_coeff I J uses its own material; I != J
  // without pair_coeff mixes the two types' materials (D9); both of the model material when
  // stiffness_scale < 1 (the reduction commutes with D9's mixing).
  contact_rules = model.contact_rules();
  const int n = atom->ntypes;
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      core::PairParameters p;
      if (setflag[i][j])
        p = core::same_material(model.model_material(given_material[index(i, j)]), model.damping_rule);
      else
        p = core::mix(model.model_material(given_material[index(i, i)]),
                      model.model_material(given_material[index(j, j)]), model.damping_rule);
      pair_parameters[index(i, j)] = pair_parameters[index(j, i)] = p;
    }

  size_history = core::history_size(model.effects);
  // a plain (not size-based) list: the cutoff of init_one already covers the necking range
  neighbor->add_request(this, NeighConst::REQ_HISTORY);

  if (fix_history == nullptr) {
    fix_history = dynamic_cast<FixNeighHistory *>(modify->replace_fix(
        id_dummy, fmt::format("{} all NEIGH_HISTORY {}", id_history, size_history), 1));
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

/* ---------------------------------------------------------------------- */

void PairJkrMarshall::gather_particle_sizes()
{
  const int n = atom->ntypes;
  std::vector<double> local_max(n + 1, 0.0), local_min_r(n + 1, HUGE_VAL), local_min_m(n + 1, HUGE_VAL);

  // particles that fix pour / fix deposit will insert later count as present
  for (const char *style : {"^pour", "^deposit"})
    for (auto *inserter : modify->get_fix_by_style(style))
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
  MPI_Allreduce(&local_min_r[1], &min_radius[1], n, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(&local_min_m[1], &min_mass[1], n, MPI_DOUBLE, MPI_MIN, world);
}

/* ----------------------------------------------------------------------
   Timestep advice (physics.md 12.5): characteristic times of the smallest particles present.
------------------------------------------------------------------------- */

void PairJkrMarshall::report_time_scales()
{
  const int n = atom->ntypes;
  double hertz = HUGE_VAL, oscillation = HUGE_VAL, rayleigh = HUGE_VAL;
  int hertz_i = 0, hertz_j = 0, osc_i = 0, osc_j = 0, rayleigh_type = 0;
  for (int i = 1; i <= n; i++) {
    if (!std::isfinite(min_radius[i])) continue;    // no atom of type i
    const core::Material m = model.model_material(given_material[index(i, i)]);
    const double density = min_mass[i] / (4.0 / 3.0 * core::pi * std::pow(min_radius[i], 3));
    const double t_r = core::rayleigh_time(min_radius[i], density, core::shear_modulus(m.E, m.nu), m.nu);
    if (t_r < rayleigh) rayleigh = t_r, rayleigh_type = i;
    for (int j = i; j <= n; j++) {
      if (!std::isfinite(min_radius[j])) continue;
      const core::PairParameters &p = pair_parameters[index(i, j)];
      const double R = min_radius[i] * min_radius[j] / (min_radius[i] + min_radius[j]);
      const double m_eff = min_mass[i] * min_mass[j] / (min_mass[i] + min_mass[j]);
      const double t_c = core::hertz_contact_time(p.E_eff, R, m_eff, impact_speed);
      if (t_c < hertz) hertz = t_c, hertz_i = i, hertz_j = j;
      if (model.effects.adhesion && p.w > 0.0) {
        const double t0 = core::jkr_oscillation_period(p.E_eff, p.w, R, m_eff);
        if (t0 < oscillation) oscillation = t0, osc_i = i, osc_j = j;
      }
    }
  }
  advised_timestep = 0.0;
  if (!std::isfinite(hertz)) {
    if (comm->me == 0) utils::logmesg(lmp, "jkr/marshall: no particles yet, characteristic times not reported\n");
    return;
  }
  std::string text = "jkr/marshall: characteristic times of the smallest particles present:\n";
  text += fmt::format("  Hertz contact time at impact speed {} m/s (types {} {}): {:.6g} s\n", impact_speed,
                      hertz_i, hertz_j, hertz);
  if (std::isfinite(oscillation))
    text += fmt::format("  JKR oscillation period 6.313 t* (types {} {}):        {:.6g} s\n", osc_i, osc_j,
                        oscillation);
  text += fmt::format("  Rayleigh time (type {}):                             {:.6g} s\n", rayleigh_type,
                      rayleigh);
  advised_timestep = std::min({contact_time_fraction * hertz, contact_time_fraction * oscillation,
                               rayleigh_time_fraction * rayleigh});
  if (comm->me != 0) return;
  const double dt = update->dt;
  text += fmt::format("  advised timestep min(t_c/50, T0/50, T_R/5) (physics.md 12.5): {:.6g} s\n", advised_timestep);
  text += fmt::format("  timestep {:.6g} s = {:.4g} of the advised\n", dt, dt / advised_timestep);
  utils::logmesg(lmp, text);
  if (dt > advised_timestep * (1.0 + advice_rounding_allowance))
    error->warning(FLERR, "jkr/marshall: timestep {:.6g} s exceeds the advised min(t_c/50, T0/50, T_R/5) "
                   "(physics.md 12.5); use timestep <= {:.6g}", dt, advised_timestep);
}

/* ---------------------------------------------------------------------- */

double PairJkrMarshall::init_one(int i, int j)
{
  const core::PairParameters &p = pair_parameters[index(i, j)];
  double cut = 0.0;
  if (max_radius[i] > 0.0 && max_radius[j] > 0.0) {
    cut = max_radius[i] + max_radius[j] + break_distance(p, max_radius[i], max_radius[j], model);
  } else {
    // no particle of type i or j known yet: take the widest pair so the binning stays sensible
    for (int k = 1; k <= atom->ntypes; k++)
      cut = std::max(cut, 2.0 * max_radius[k] +
                         break_distance(pair_parameters[index(k, k)], max_radius[k], max_radius[k], model));
  }

  // a sphere must not reach its own periodic image (no self contact through the boundary)
  const int periodic[3] = {domain->xperiodic, domain->yperiodic, domain->zperiodic};
  const char *axis[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; d++)
    if (periodic[d] && domain->prd[d] < cut)
      error->all(FLERR, "Pair style jkr/marshall: periodic box length in {} = {} is shorter than the pair "
                 "cutoff {} of types {} {} (r_i + r_j + break distance)", axis[d], domain->prd[d], cut, i, j);
  return cut;
}

/* ---------------------------------------------------------------------- */

template <class Fx>
core::ContactOutput PairJkrMarshall::contact_of(int i, int j, double *history, bool update_history) const
{
  const double *const *x = atom->x;
  const double *const *v = atom->v;
  const double *const *omega = atom->omega;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;

  core::ContactInput in;
  const core::Vec3 centre_line = vec3(x[j]) - vec3(x[i]);
  const double distance = core::norm(centre_line);
  in.normal = centre_line / distance;    // (1.1)
  in.overlap = radius[i] + radius[j] - distance;    // (1.2)
  in.radius_i = radius[i];
  in.radius_j = radius[j];
  in.effective_radius = radius[i] * radius[j] / (radius[i] + radius[j]);    // (1.3)
  in.effective_mass = rmass[i] * rmass[j] / (rmass[i] + rmass[j]);    // (1.6)
  in.relative_velocity = vec3(v[i]) - vec3(v[j]);
  in.omega_i = vec3(omega[i]);
  in.omega_j = vec3(omega[j]);
  // without a history update core::compute_contact takes the stored springs as they are (no v dt)
  in.dt = update->dt;
  return core::compute_contact<Fx>(in, pair_parameters[index(atom->type[i], atom->type[j])], contact_rules,
                                   history, update_history);
}

/* ---------------------------------------------------------------------- */

void PairJkrMarshall::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  // one instantiation per effect combination, chosen once per force computation
  core::dispatch_effects(model.effects, [this](auto effects) {
    this->compute_contacts<decltype(effects)>(evflag);
  });
}

template <class Fx> void PairJkrMarshall::compute_contacts(int evflag_here)
{
  require_finite_inputs();
  double deepest = -HUGE_VAL;    // largest overlap minus the smaller radius of the pair
  double **x = atom->x;
  double **f = atom->f;
  double **torque = atom->torque;
  const double *radius = atom->radius;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double *special_lj = force->special_lj;
  // setup (start of a run) evaluates forces without advancing the history, so that a run split in
  // two or continued from a restart follows the same trajectory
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
    int *touch = firsttouch[i];
    double *allhistory = firsthistory[i];

    for (int jj = 0; jj < jnum; jj++) {
      int j = jlist[jj];
      if (special_lj[sbmask(j)] == 0.0) continue;
      j &= NEIGHMASK;

      const double delx = x[i][0] - x[j][0];
      const double dely = x[i][1] - x[j][1];
      const double delz = x[i][2] - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const double radsum = radius[i] + radius[j];
      // a pair that is not in contact can only start one at delta >= 0 (3.1)
      if (!touch[jj] && rsq >= radsum * radsum) continue;

      double *history = &allhistory[size_history * jj];
      const core::ContactOutput out = contact_of<Fx>(i, j, history, update_history);
      if (!out.touching) {
        touch[jj] = 0;
        for (int k = 0; k < size_history; k++) history[k] = 0.0;
        continue;
      }
      touch[jj] = 1;
      // an overlap beyond the smaller radius puts a centre inside the other sphere: no contact law holds
      // there, the integration has diverged (physics.md 12.5). Tracked without a branch, checked below.
      deepest = std::max(deepest, out.overlap - std::min(radius[i], radius[j]));

      add_to(f[i], out.force_i);
      add_to(torque[i], out.torque_i);
      if (newton_pair || j < nlocal) {
        add_to(f[j], -out.force_i);
        add_to(torque[j], out.torque_j);
      }
      if (evflag_here)
        ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, out.force_i.x, out.force_i.y, out.force_i.z,
                     delx, dely, delz);
    }
  }
  if (deepest > 0.0) stop_diverged_overlap();
  require_finite_results<Fx>();
}

/* ----------------------------------------------------------------------
   Divergence guards (physics.md 12.5). Once per compute(): positions, velocities and spins of the local
   atoms before the contacts (a diverged integration upstream), forces and torques after them (a contact
   that produced a non-finite value; only then the contacts are searched, so the check costs O(nlocal)).
   Each stops with error->one naming the atoms, the quantity and the advised time step.
------------------------------------------------------------------------- */

namespace {
bool finite3(const double *v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }
bool finite3(const core::Vec3 &v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}    // namespace

namespace {
// Sum of n contiguous doubles (a LAMMPS per-atom array): non-finite if any value is (inf and NaN propagate);
// four partial sums keep the adds independent. Finite values large enough to overflow the sum (> 1e300)
// are flagged too, and then the exact per-atom search below finds nothing and the run goes on.
double checksum(const double *values, int n)
{
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int k = 0;
  for (; k + 4 <= n; k += 4) s0 += values[k], s1 += values[k + 1], s2 += values[k + 2], s3 += values[k + 3];
  for (; k < n; k++) s0 += values[k];
  return (s0 + s1) + (s2 + s3);
}
}    // namespace

void PairJkrMarshall::require_finite_inputs() const
{
  const int nlocal = atom->nlocal;
  if (nlocal == 0) return;
  const struct {
    double **values;
    const char *name;
  } inputs[3] = {{atom->x, "position"}, {atom->v, "velocity"}, {atom->omega, "angular velocity"}};
  for (const auto &input : inputs) {
    if (std::isfinite(checksum(input.values[0], 3 * nlocal))) continue;
    for (int i = 0; i < nlocal; i++)
      if (!finite3(input.values[i]))
        error->one(FLERR, "jkr/marshall: atom {} has a non-finite {} ({}, {}, {}) at step {}: the integration "
                   "diverged before this step (timestep {:.6g} s; advised timestep <= {:.6g} s)",
                   atom->tag[i], input.name, input.values[i][0], input.values[i][1], input.values[i][2],
                   update->ntimestep, update->dt, advised_timestep);
  }
}

template <class Fx> void PairJkrMarshall::require_finite_results()
{
  const int nlocal = atom->nlocal;
  if (nlocal == 0) return;
  if (std::isfinite(checksum(atom->f[0], 3 * nlocal) + checksum(atom->torque[0], 3 * nlocal))) return;
  int bad = -1;
  for (int i = 0; i < nlocal && bad < 0; i++)
    if (!finite3(atom->f[i]) || !finite3(atom->torque[i])) bad = i;
  if (bad < 0) return;    // a finite sum that overflowed: nothing is wrong

  // cold path: find the contact of atom `bad` whose output is not finite (history untouched)
  const tagint *tag = atom->tag;
  const int *ilist = list->ilist;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      if (i != bad && j != bad) continue;
      if (!fix_history->firstflag[i][jj]) continue;
      double history[core::Effects<true, true, true, true, true>::history_size] = {0};
      const double *stored = &fix_history->firstvalue[i][size_history * jj];
      for (int k = 0; k < size_history; k++) history[k] = stored[k];
      const core::ContactOutput out = contact_of<Fx>(i, j, history, false);
      const char *quantity = !finite3(out.force_i) ? "force" : !finite3(out.torque_i) ? "torque on the first atom"
          : !finite3(out.torque_j) ? "torque on the second atom" : nullptr;
      if (!quantity) continue;
      const core::Vec3 d = vec3(atom->x[j]) - vec3(atom->x[i]);
      error->one(FLERR, "jkr/marshall: the contact of atoms {} and {} gives a non-finite {} at step {} "
                 "(force ({}, {}, {}) N, overlap {} m, centre distance {} m, radii {} {} m, relative speed {} m/s; "
                 "timestep {:.6g} s, advised timestep <= {:.6g} s)", tag[i], tag[j], quantity, update->ntimestep,
                 out.force_i.x, out.force_i.y, out.force_i.z, out.overlap, core::norm(d), atom->radius[i],
                 atom->radius[j], core::norm(vec3(atom->v[i]) - vec3(atom->v[j])), update->dt, advised_timestep);
    }
  }
  error->one(FLERR, "jkr/marshall: atom {} has a non-finite force or torque after the contact forces at step {} "
             "(force ({}, {}, {}) N, torque ({}, {}, {}) N m)", tag[bad], update->ntimestep, atom->f[bad][0],
             atom->f[bad][1], atom->f[bad][2], atom->torque[bad][0], atom->torque[bad][1], atom->torque[bad][2]);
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
      const double distance = core::norm(vec3(x[j]) - vec3(x[i]));
      const double beyond = radius[i] + radius[j] - distance - std::min(radius[i], radius[j]);
      if (fix_history->firstflag[i][jj] && beyond > worst) worst = beyond, worst_i = i, worst_j = j;
    }
  }
  if (worst_i < 0) error->one(FLERR, "jkr/marshall: an overlap beyond the smaller radius was seen but not found again");
  const double smaller = std::min(radius[worst_i], radius[worst_j]);
  error->one(FLERR, "jkr/marshall: atoms {} and {} overlap by {:.6g} m, more than the smaller radius {:.6g} m, at "
             "step {}: the integration has diverged, or the spheres were placed that way (relative speed {:.6g} m/s; "
             "timestep {:.6g} s, advised timestep <= {:.6g} s)", atom->tag[worst_i], atom->tag[worst_j],
             worst + smaller, smaller, update->ntimestep,
             core::norm(vec3(atom->v[worst_i]) - vec3(atom->v[worst_j])), update->dt, advised_timestep);
}

/* ----------------------------------------------------------------------
   The history of pair i-j in this style's neighbour list; swapped = true if it is stored as j-i.
   nullptr if the pair is not in the list (then it has no contact history).
------------------------------------------------------------------------- */

double *PairJkrMarshall::find_history(int i, int j, bool &swapped)
{
  if (!fix_history || !fix_history->firstvalue || !list) return nullptr;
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
      if ((jlist[neighprev] & NEIGHMASK) == partner) {
        swapped = pass == 1;
        return &fix_history->firstvalue[owner][size_history * neighprev];
      }
    }
  }
  return nullptr;
}

double PairJkrMarshall::single(int i, int j, int /*itype*/, int /*jtype*/, double rsq,
                               double /*factor_coul*/, double factor_lj, double &fforce)
{
  fforce = 0.0;
  for (int m = 0; m < single_extra; m++) svector[m] = 0.0;
  if (factor_lj == 0.0) return 0.0;

  // work on a copy: single() must never change the contact's history
  double history[core::Effects<true, true, true, true, true>::history_size] = {0};
  bool swapped = false;
  const double *stored = find_history(i, j, swapped);
  if (stored)
    for (int k = 0; k < size_history; k++) history[k] = stored[k];

  const core::ContactOutput out = core::dispatch_effects(model.effects, [&](auto effects) {
    using Fx = decltype(effects);
    return swapped ? contact_of<Fx>(j, i, history, false) : contact_of<Fx>(i, j, history, false);
  });
  if (!out.touching) return 0.0;

  fforce = out.normal_force / sqrt(rsq);    // force on i along x_i - x_j, per unit distance
  svector[0] = out.normal_force;    // positive = repulsive, negative = attractive (D10)
  svector[1] = out.tangential_force;
  svector[2] = out.rolling_torque;
  svector[3] = out.twisting_torque;
  svector[4] = out.contact_radius;
  svector[5] = out.overlap;
  svector[6] = out.state;
  return 0.0;
}

/* ----------------------------------------------------------------------
   History as seen from the partner (fix NEIGH_HISTORY, when i and j swap roles): the sliding spring
   integrates v_S, which changes sign under i <-> j (5.1); the rolling (6.1) and twisting (7.1)
   springs and the touch flag do not.
------------------------------------------------------------------------- */

void PairJkrMarshall::transfer_history(double *source, double *target, int, int)
{
  core::dispatch_effects(model.effects, [&](auto effects) {
    using Fx = decltype(effects);
    for (int k = 0; k < Fx::history_size; k++) target[k] = source[k];
    if constexpr (Fx::sliding)
      for (int k = Fx::sliding_slot; k < Fx::sliding_slot + 3; k++) target[k] = -source[k];
  });
}

/* ---------------------------------------------------------------------- */

void PairJkrMarshall::write_restart_settings(FILE *fp)
{
  const int flags[7] = {model.effects.adhesion, model.effects.damping, model.effects.sliding,
                        model.effects.rolling, model.effects.twisting,
                        model.damping_rule == core::DampingRule::marshall,
                        model.rules.break_rule == core::BreakRule::pulloff};
  const double values[3] = {model.rules.twist_coeff, impact_speed, model.stiffness_scale};
  fwrite(flags, sizeof(int), 7, fp);
  fwrite(values, sizeof(double), 3, fp);
}

void PairJkrMarshall::read_restart_settings(FILE *fp)
{
  int flags[7];
  double values[3];
  if (comm->me == 0) {
    utils::sfread(FLERR, flags, sizeof(int), 7, fp, nullptr, error);
    utils::sfread(FLERR, values, sizeof(double), 3, fp, nullptr, error);
  }
  MPI_Bcast(flags, 7, MPI_INT, 0, world);
  MPI_Bcast(values, 3, MPI_DOUBLE, 0, world);
  model.effects = core::EffectFlags{flags[0] != 0, flags[1] != 0, flags[2] != 0, flags[3] != 0, flags[4] != 0};
  model.damping_rule = flags[5] ? core::DampingRule::marshall : core::DampingRule::exact;
  model.rules.break_rule = flags[6] ? core::BreakRule::pulloff : core::BreakRule::neck;
  model.rules.twist_coeff = values[0];
  impact_speed = values[1];
  model.stiffness_scale = values[2];
}

void PairJkrMarshall::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        const core::Material &m = given_material[index(i, j)];
        const double values[6] = {m.E, m.nu, m.w, m.e, m.mu, m.theta};
        fwrite(values, sizeof(double), 6, fp);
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
      double values[6];
      if (comm->me == 0) utils::sfread(FLERR, values, sizeof(double), 6, fp, nullptr, error);
      MPI_Bcast(values, 6, MPI_DOUBLE, 0, world);
      given_material[index(i, j)] = given_material[index(j, i)] =
          core::Material{values[0], values[1], values[2], values[3], values[4], values[5]};
    }
}

/* ---------------------------------------------------------------------- */

double PairJkrMarshall::memory_usage()
{
  return static_cast<double>(given_material.size() * sizeof(core::Material) +
                             pair_parameters.size() * sizeof(core::PairParameters));
}
