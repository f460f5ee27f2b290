/* adpack LAMMPS adapter: pair_style jkr/marshall, the Marshall–Li adhesive contact law of plugin/core
   between finite-size spheres. Translates LAMMPS atoms and the per-contact history of fix NEIGH_HISTORY
   into core::ContactInput, calls core::compute_contact and accumulates forces and torques. Settings,
   per-type-pair constants, the timestep advice, the cutoff and the divergence rules are the core's; this
   class holds the LAMMPS glue: arguments and errors, MPI reductions, neighbour lists, restart I/O, printing.

   pair_style jkr/marshall [adhesion on|off] [damping on|off|marshall] [sliding on|off] [rolling on|off]
                           [twisting on|off] [break neck|pulloff] [twist_limit c_t] [stiffness_scale lambda]
                           [rolling_damping zeta_R] [events step|exact]
                           [impact_speed V]
   pair_coeff I J E <Pa> nu <-> w <J/m^2> e <-> mu <-> theta <rad>

   single() feeds compute pair/local with p1 = signed normal force F_N (positive = repulsive,
   negative = attractive, physics.md D10), p2 = |F_S|, p3 = |M_R|, p4 = |M_t|, p5 = contact radius a,
   p6 = overlap delta (negative while necked), p7 = contact state (0 none, 1 compressed, 2 necked),
   p8 = mobilisation (physics.md (8.1); 1 = a spring at its limit). */
#pragma once

#include "pair.h"

#include "core/contact.hpp"
#include "core/settings.hpp"
#include "core/timestep_advice.hpp"
#include "core/type_pairs.hpp"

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
  adpack::core::PairStyleSettings style;       // keywords of pair_style (physical values)
  adpack::core::ContactRules contact_rules;    // the model's rules (style.model.contact_rules()), set at init
  adpack::core::TypePairTable pairs;           // pair_coeff materials and the constants of every type pair
  adpack::core::TimestepAdvice advice;         // physics.md 12.5, from the particles present
  bigint sized_natoms;                         // atom count when the sizes were last gathered
  // what the last report said: a deck of many `run` commands re-inits the style at each, and the report
  // and its warning are repeated only when the advice or the timestep changed
  double reported_advised = -1.0, reported_dt = -1.0;
  // per type: largest radius (present or announced by fix pour/deposit), smallest radius and mass present
  std::vector<double> max_radius;
  adpack::core::TypeSizes sizes;

  int size_history;    // doubles per contact in fix NEIGH_HISTORY (the core's history_size, at least 1)
  class FixDummy *fix_dummy;
  class FixNeighHistory *fix_history;
  char *id_dummy, *id_history;
  int neighprev;    // search hint of single() in the neighbour list

  // Stops naming the unit style if the law cannot run in it (core::unit_style_refusal).
  void require_supported_units() const;

  // The contact loop, with everything it calls inlined into it (the law of plugin/core is header-only and
  // otherwise partly left as calls: measured in bench/); the cold paths below are kept out of it.
  template <class Fx> [[gnu::flatten]] void compute_contacts(int evflag_here);
  template <class Fx>
  adpack::core::ContactOutput contact_of(int i, int j, double *history, bool was_touching, bool update_history) const;
  void allocate();
  void gather_particle_sizes();
  void report_time_scales();
  [[gnu::noinline]] void follow_insertions();
  // divergence guards (core/guards.hpp): stop with the atoms and the quantity instead of writing NaN
  [[gnu::noinline]] void require_finite_inputs() const;
  template <class Fx> [[gnu::noinline]] void require_finite_results();
  [[noreturn, gnu::noinline, gnu::cold]] void stop_diverged_overlap() const;
  // the neighbour-list slot of pair i-j: the owner atom and the index in its list (owner < 0: not found)
  struct ListSlot {
    int owner, index;
    bool swapped;    // stored as j-i
  };
  ListSlot find_pair(int i, int j);
};

}    // namespace LAMMPS_NS
