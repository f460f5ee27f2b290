/* adpack LAMMPS adapter: pair_style jkr/marshall, the Marshall–Li adhesive contact law of plugin/core
   between finite-size spheres. Translates LAMMPS atoms and the per-contact history of fix NEIGH_HISTORY
   into core::ContactInput, calls core::compute_contact and accumulates forces and torques.

   pair_style jkr/marshall [adhesion on|off] [damping on|off|marshall] [sliding on|off] [rolling on|off]
                           [twisting on|off] [break neck|pulloff] [twist_limit c_t] [impact_speed V]
   pair_coeff I J E <Pa> nu <-> w <J/m^2> e <-> mu <-> theta <rad>

   single() feeds compute pair/local with p1 = signed normal force F_N (positive = repulsive,
   negative = attractive, physics.md D10), p2 = |F_S|, p3 = |M_R|, p4 = |M_t|, p5 = contact radius a,
   p6 = overlap delta (negative while necked), p7 = contact state (0 none, 1 compressed, 2 necked). */
#pragma once

#include "pair.h"

#include "core/contact.hpp"
#include "jkr_marshall_keywords.h"

#include <vector>

namespace LAMMPS_NS {

class PairJkrMarshall : public Pair {
 public:
  PairJkrMarshall(class LAMMPS *);
  ~PairJkrMarshall() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void transfer_history(double *, double *, int, int) override;
  double memory_usage() override;

 private:
  adpack::lammps_adapter::ModelSettings model;
  adpack::core::ContactRules contact_rules;    // the model's rules (model.contact_rules()), set at init
  double impact_speed;    // speed of the Hertz contact time in the timestep advice [m/s]
  double advised_timestep;    // min(t_c/50, T0/50, T_R/5), physics.md 12.5 (report_time_scales) [s]
  int type_stride;    // ntypes + 1, set by allocate()

  // per type pair (ntypes+1)^2, row-major: the material given by pair_coeff I J, and the constants used
  std::vector<adpack::core::Material> given_material;
  std::vector<adpack::core::PairParameters> pair_parameters;
  // per type: largest radius (present or announced by fix pour/deposit), smallest radius and mass present
  std::vector<double> max_radius, min_radius, min_mass;

  int size_history;
  class FixDummy *fix_dummy;
  class FixNeighHistory *fix_history;
  char *id_dummy, *id_history;
  int neighprev;    // search hint of single() in the neighbour list

  template <class Fx> void compute_contacts(int evflag_here);
  template <class Fx>
  adpack::core::ContactOutput contact_of(int i, int j, double *history, bool update_history) const;
  int index(int i, int j) const { return i * type_stride + j; }
  void allocate();
  void gather_particle_sizes();
  void report_time_scales();
  // divergence guards (physics.md 12.5): stop with the atoms and the quantity instead of writing NaN
  void require_finite_inputs() const;
  template <class Fx> void require_finite_results();
  [[noreturn]] void stop_diverged_overlap() const;
  double *find_history(int i, int j, bool &swapped);
};

}    // namespace LAMMPS_NS
