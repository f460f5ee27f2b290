/* adpack LIGGGHTS adapter: everything the three jkr/marshall sub-models share. The contact law itself is
   plugin/core (core::compute_contact, called once per contact by the normal model); this file only turns
   LIGGGHTS's data into core inputs and core outputs into LIGGGHTS's force data:

   - settings: the core's model keywords (damping on|off|marshall, break neck|pulloff, twisting on|off,
     adhesion, twist_limit, stiffness_scale, rolling_damping) are offered to core::parse_model_keyword through a LIGGGHTS
     Setting, so values and messages are the core's;
   - materials: youngsModulus, poissonsRatio (peratomtype), coefficientRestitution, coefficientFriction,
     workOfAdhesion, criticalRollingAngle (peratomtypepair) from fix property/global, mixed by D9;
   - history: the core's (the springs of the chosen effects and the JKR root, core layout) plus the touch flag, which LIGGGHTS does not
     keep for primitive walls (contact_flags is NULL there), so the adapter keeps it as one more history
     value; for sphere pairs the CONTACT_NORMAL_MODEL bit of contact_flags mirrors it so that LIGGGHTS
     keeps the history of a touching (also necked) pair across re-neighbouring;
   - necked contacts (overlap < 0) arrive in surfacesClose; the neighbour distance needed for them
     (core::max_separation) is registered as neighbor->contactDistanceFactor. */
#ifndef ADPACK_JKR_MARSHALL_LIGGGHTS_H
#define ADPACK_JKR_MARSHALL_LIGGGHTS_H

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "contact_interface.h"
#include "contact_model_base.h"
#include "contact_model_constants.h"
#include "error.h"
#include "fix.h"
#include "modify.h"
#include "global_properties.h"
#include "neighbor.h"
#include "property_registry.h"
#include "settings.h"
#include "update.h"

#include "core/contact_inputs.hpp"
#include "core/damping.hpp"
#include "core/guards.hpp"
#include "core/settings.hpp"
#include "core/sliding.hpp"
#include "core/type_pairs.hpp"
#include "core/units.hpp"

namespace adpack {
namespace liggghts_adapter {

// ---- settings ------------------------------------------------------------------------------------------

// LIGGGHTS's Settings offers on/off, yes/no and plain numbers only, through public calls; its map of
// settings is private. An explicit instantiation may name a private member ([temp.spec.general]), which is
// the one standard way to reach it without editing LIGGGHTS: it lets a keyword with the core's own values
// (damping marshall, break pulloff) take part in Settings::parseArguments like LIGGGHTS's own settings.
namespace detail {
using SettingMap = std::map<std::string, ::Setting*>;
using SettingsClass = ::Settings;
struct SettingMapMember {
  typedef SettingMap SettingsClass::*type;
  friend type setting_map(SettingMapMember);
};
template <class Tag, typename Tag::type Member>
struct ExposeMember {
  friend typename Tag::type setting_map(Tag) { return Member; }
};
template struct ExposeMember<SettingMapMember, &::Settings::settings>;
}  // namespace detail

// One core model keyword as a LIGGGHTS setting: the value goes to core::parse_model_keyword.
class CoreKeywordSetting : public ::Setting {
 public:
  CoreKeywordSetting(const std::string& keyword, core::ModelSettings* target)
      : ::Setting(keyword, 1), target_(target) {}
  int parseArguments(char** args) override {
    if (name != args[0]) return 0;
    const core::KeywordResult result = core::parse_model_keyword(args[0], args[1], *target_);
    if (!result.ok()) {
      error_message = "jkr/marshall: " + result.error;
      return -1;
    }
    typed_ = args[1];
    return result.used;
  }
  void print_value(FILE* out) override { fprintf(out, "%s", typed_.empty() ? "(default)" : typed_.c_str()); }

 private:
  core::ModelSettings* target_;
  std::string typed_;
};

inline void register_core_keyword(::Settings& settings, const char* keyword, core::ModelSettings* target) {
  detail::SettingMap& map = settings.*setting_map(detail::SettingMapMember());
  if (map.find(keyword) == map.end()) map[keyword] = new CoreKeywordSetting(keyword, target);
}

// The model keywords a jkr/marshall contact model takes after its model string. sliding and rolling are
// not among them: in LIGGGHTS they are the sub-models of the model string (tangential / rolling_friction
// jkr/marshall or off). Nor is events: this adapter runs the step integrator only (events exact needs the
// history slot of physics.md (4.5) named below and a broken contact's force applied, neither done here).
inline void register_model_keywords(::Settings& settings, core::ModelSettings* target) {
  for (const char* keyword : core::model_keywords)
    if (std::string(keyword) != "sliding" && std::string(keyword) != "rolling" && std::string(keyword) != "events")
      register_core_keyword(settings, keyword, target);
}

// Names the sub-models leave in the contact model's offset registry, so that each one can tell which of
// the others are jkr/marshall (the registry is the one thing the sub-models of a contact model share).
constexpr const char* normal_marker = "adpack_jkr_marshall_normal";
constexpr const char* tangential_marker = "adpack_jkr_marshall_tangential";
constexpr const char* rolling_marker = "adpack_jkr_marshall_rolling";

inline void mark(LIGGGHTS::ContactModels::ContactModelBase* cmb, const char* marker) {
  if (cmb) cmb->add_history_offset(marker, 0, true);
}
inline bool marked(LIGGGHTS::ContactModels::ContactModelBase* cmb, const char* marker) {
  return cmb && cmb->get_history_offset(marker) >= 0;
}

// ---- materials -----------------------------------------------------------------------------------------

// The per-type-pair properties of the names, read as LIGGGHTS reads its own.
inline ::MatrixProperty* create_work_of_adhesion(::PropertyRegistry& registry, const char* caller, bool) {
  return ::MODEL_PARAMS::createPerTypePairProperty(registry, "workOfAdhesion", caller);
}
inline ::MatrixProperty* create_critical_rolling_angle(::PropertyRegistry& registry, const char* caller, bool) {
  return ::MODEL_PARAMS::createPerTypePairProperty(registry, "criticalRollingAngle", caller);
}
inline ::MatrixProperty* create_restitution(::PropertyRegistry& registry, const char* caller, bool) {
  return ::MODEL_PARAMS::createPerTypePairProperty(registry, "coefficientRestitution", caller);
}
inline ::MatrixProperty* create_friction(::PropertyRegistry& registry, const char* caller, bool) {
  return ::MODEL_PARAMS::createPerTypePairProperty(registry, "coefficientFriction", caller);
}

// ---- the shared state of one contact model (pair style or wall) -----------------------------------------

class JkrMarshall {
 public:
  using ComputeFn = core::ContactOutput (*)(const core::ContactInput&, const core::PairParameters&,
                                            const core::ContactRules&, double*, bool);

  core::ModelSettings settings;  // effects.sliding / .rolling follow the model string (postSettings)

  // After the keywords: which effects the model string names, the history layout, the compiled contact.
  void post_settings(LAMMPS_NS::LAMMPS* lmp, LIGGGHTS::IContactHistorySetup* hsetup,
                     LIGGGHTS::ContactModels::ContactModelBase* cmb) {
    wall_ = cmb && cmb->is_wall();
    settings.effects.sliding = marked(cmb, tangential_marker);
    settings.effects.rolling = marked(cmb, rolling_marker);
    // twisting has no LIGGGHTS slot: it rides with rolling_friction jkr/marshall (physics.md §7)
    settings.effects.twisting = settings.effects.twisting && settings.effects.rolling;
    // the core's history in its order (springs, then the JKR root of (2.8)), then the touch flag; the
    // sliding spring flips sign for the partner (core::history_seen_from_partner), which is LIGGGHTS's
    // newton flag "1"
    std::vector<const char*> names;
    if (settings.effects.sliding) names.insert(names.end(), {"jkrm_slide_x", "jkrm_slide_y", "jkrm_slide_z"});
    if (settings.effects.rolling) names.insert(names.end(), {"jkrm_roll_x", "jkrm_roll_y", "jkrm_roll_z"});
    if (settings.effects.twisting) names.push_back("jkrm_twist");
    if (settings.effects.adhesion) names.push_back("jkrm_root");
    if (static_cast<int>(names.size()) != core::history_size(settings.effects))
      lmp->error->all(FLERR, "jkr/marshall: history names do not match the core's layout");
    const std::size_t sliding_end = settings.effects.sliding ? 3 : 0;
    spring_offset_ = -1;
    for (std::size_t k = 0; k < names.size(); ++k) {
      const int offset = hsetup->add_history_value(names[k], k < sliding_end ? "1" : "0");
      if (k == 0)
        spring_offset_ = offset;
      else if (offset != spring_offset_ + static_cast<int>(k))
        lmp->error->all(FLERR, "jkr/marshall: history values are not contiguous");
    }
    touch_offset_ = hsetup->add_history_value("jkrm_touching", "0");
    if (spring_offset_ < 0) spring_offset_ = touch_offset_;  // no springs: core reads nothing
    compute_ =
        core::dispatch_effects(settings, [](auto fx) -> ComputeFn { return &core::compute_contact<decltype(fx)>; });
    rules_ = settings.contact_rules();
  }

  // At every init: the material tables (D9) and the neighbour distance a necked contact needs.
  void connect(LAMMPS_NS::LAMMPS* lmp, ::PropertyRegistry& registry) {
    const char* caller = "model jkr/marshall";
    // Unit styles (core/units.hpp): LIGGGHTS's pair gran itself stops in metal and real, the styles whose
    // masses and moduli would need converting; the other consistent sets need nothing. electron is refused
    // here, as in LAMMPS.
    if (const char* why = core::unit_style_refusal(lmp->update->unit_style)) {
      const std::string message =
          std::string("jkr/marshall does not support units ") + lmp->update->unit_style + ": " + why;
      lmp->error->all(FLERR, message.c_str());
    }
    registry.registerProperty("youngsModulus", &::MODEL_PARAMS::createYoungsModulus);
    registry.registerProperty("poissonsRatio", &::MODEL_PARAMS::createPoissonsRatio);
    registry.connect("youngsModulus", youngs_, caller);
    registry.connect("poissonsRatio", poisson_, caller);
    // an effect that is off needs no property: the neutral value stands in (it never enters a force)
    double **w = nullptr, **e = nullptr, **mu = nullptr, **theta = nullptr;
    if (settings.effects.adhesion) {
      registry.registerProperty("workOfAdhesion", &create_work_of_adhesion);
      registry.connect("workOfAdhesion", w, caller);
    }
    if (settings.effects.damping) {
      registry.registerProperty("coefficientRestitution", &create_restitution);
      registry.connect("coefficientRestitution", e, caller);
    }
    if (settings.effects.sliding || settings.effects.twisting) {
      registry.registerProperty("coefficientFriction", &create_friction);
      registry.connect("coefficientFriction", mu, caller);
    }
    if (settings.effects.rolling) {
      registry.registerProperty("criticalRollingAngle", &create_critical_rolling_angle);
      registry.connect("criticalRollingAngle", theta, caller);
    }
    ntypes_ = registry.max_type();
    pairs_.assign((ntypes_ + 1) * (ntypes_ + 1), core::PairParameters{});
    for (int i = 1; i <= ntypes_; ++i)
      for (int j = 1; j <= ntypes_; ++j) {
        core::Material mi{youngs_[i],        poisson_[i],         w ? w[i][j] : 0.0,
                          e ? e[i][j] : 1.0, mu ? mu[i][j] : 0.0, theta ? theta[i][j] : 0.0};
        core::Material mj = mi;
        mj.E = youngs_[j];
        mj.nu = poisson_[j];
        for (const core::Material* m : {&mi, &mj})
          if (const char* bad = core::validate(*m)) {
            const std::string message = std::string("jkr/marshall: material value ") + property_name(bad) +
                                        " of types " + std::to_string(i) + " " + std::to_string(j) + " is out of range";
            lmp->error->all(FLERR, message.c_str());
          }
        // D9: E by (1.4), G by (1.5) from the two types; the pair values w, e, mu, theta are given per
        // pair (peratomtypepair), so their geometric mean is the value itself
        pairs_[index(i, j)] =
            core::mix(settings.model_material(mi), settings.model_material(mj), settings.damping_rule);
      }
    register_contact_distance(lmp);
  }

  const core::PairParameters& pair(int i, int j) const { return pairs_[index(i, j)]; }

  // Sphere i against sphere j (surfacesIntersect and surfacesClose of a pair style).
  void pair_contact(LAMMPS_NS::LAMMPS* lmp, LIGGGHTS::ContactModels::SurfacesCloseData& sd,
                    LIGGGHTS::ContactModels::ForceData& fi, LIGGGHTS::ContactModels::ForceData& fj) const {
    double* history = sd.contact_history;
    if (!history) return;
    const bool was_touching = history[touch_offset_] != 0.0;
    LAMMPS_NS::Atom* atom = lmp->atom;
    const int i = sd.i, j = sd.j;
    if (!was_touching && sd.rsq >= sd.radsum * sd.radsum) return;  // (3.1): no force before first touch
    const core::ContactInput in =
        core::sphere_pair_input(sphere(atom, i), sphere(atom, j), was_touching, lmp->update->dt);
    const bool update_history = sd.computeflag && sd.shearupdate;
    const core::ContactOutput out =
        compute_(in, pair(sd.itype, sd.jtype), rules_, history + spring_offset_, update_history);
    if (update_history) history[touch_offset_] = out.touching ? 1.0 : 0.0;
    if (sd.contact_flags) {
      if (history[touch_offset_] != 0.0)
        *sd.contact_flags |= LIGGGHTS::ContactModels::CONTACT_NORMAL_MODEL;
      else
        *sd.contact_flags &= ~LIGGGHTS::ContactModels::CONTACT_NORMAL_MODEL;
    }
    if (!out.touching) return;
    if (core::overlap_beyond_smaller_radius(out.overlap, sd.radi, sd.radj) > 0.0) {
      char message[256];
      snprintf(message, sizeof message,
               "jkr/marshall: atoms %d and %d overlap by %g, more than the smaller radius %g, at step " BIGINT_FORMAT
               ": the integration has diverged (reduce the timestep)",
               atom->tag[i], atom->tag[j], out.overlap, std::min(sd.radi, sd.radj), lmp->update->ntimestep);
      lmp->error->one(FLERR, message);
    }
    add(fi.delta_F, out.force_i, 1.0);
    add(fj.delta_F, out.force_i, -1.0);
    add(fi.delta_torque, out.torque_i, 1.0);
    add(fj.delta_torque, out.torque_j, 1.0);
    sd.has_force_update = true;
    publish(sd, out, in.effective_mass);
  }

  // Sphere i against a wall (fix wall/gran). LIGGGHTS gives en from the wall to the sphere, deltan = the
  // overlap (negative: the gap) and v_j = the wall's velocity; the wall's type is jtype.
  void wall_contact(LAMMPS_NS::LAMMPS* lmp, LIGGGHTS::ContactModels::SurfacesIntersectData& sd,
                    LIGGGHTS::ContactModels::ForceData& fi) const {
    double* history = sd.contact_history;
    if (!history) return;
    const bool was_touching = history[touch_offset_] != 0.0;
    if (!was_touching && sd.deltan <= 0.0) return;
    LAMMPS_NS::Atom* atom = lmp->atom;
    const int i = sd.i;
    const core::Vec3 normal{-sd.en[0], -sd.en[1], -sd.en[2]};  // core: from the sphere into the wall
    const core::Vec3 wall_velocity{sd.v_j[0], sd.v_j[1], sd.v_j[2]};
    core::SphereState s = sphere(atom, i);
    s.mass = sd.mi;  // LIGGGHTS's choice (rigid bodies: the body's mass)
    const core::ContactInput in = core::wall_input(s, normal, sd.deltan, wall_velocity, was_touching, lmp->update->dt);
    const bool update_history = sd.computeflag && sd.shearupdate;
    const core::ContactOutput out =
        compute_(in, pair(sd.itype, sd.jtype), rules_, history + spring_offset_, update_history);
    if (update_history) history[touch_offset_] = out.touching ? 1.0 : 0.0;
    if (!out.touching) return;
    if (core::wall_overlap_diverged(out.overlap, sd.radi)) {
      char message[256];
      snprintf(message, sizeof message,
               "jkr/marshall wall: atom %d overlaps the wall by %g, its radius is %g, at step " BIGINT_FORMAT
               ": the integration has diverged (reduce the timestep)",
               atom->tag[i], out.overlap, sd.radi, lmp->update->ntimestep);
      lmp->error->one(FLERR, message);
    }
    add(fi.delta_F, out.force_i, sd.area_ratio);
    add(fi.delta_torque, out.torque_i, sd.area_ratio);
    sd.has_force_update = true;
    publish(sd, out, in.effective_mass);
  }

 private:
  static core::SphereState sphere(LAMMPS_NS::Atom* atom, int i) {
    core::SphereState s;
    s.position = {atom->x[i][0], atom->x[i][1], atom->x[i][2]};
    s.velocity = {atom->v[i][0], atom->v[i][1], atom->v[i][2]};
    s.omega = {atom->omega[i][0], atom->omega[i][1], atom->omega[i][2]};
    s.radius = atom->radius[i];
    s.mass = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
    return s;
  }
  static void add(double* target, const core::Vec3& v, double factor) {
    target[0] += factor * v.x;
    target[1] += factor * v.y;
    target[2] += factor * v.z;
  }
  // What later stock sub-models (e.g. tangential history, cohesion) read from sidata; from the core's
  // stiffness and damping functions at this contact radius. LIGGGHTS's gamma = the core's eta.
  void publish(LIGGGHTS::ContactModels::SurfacesCloseData& scd, const core::ContactOutput& out, double mstar) const {
    auto& sd = static_cast<LIGGGHTS::ContactModels::SurfacesIntersectData&>(scd);
    const core::PairParameters& p = pair(sd.itype, sd.jtype);
    sd.Fn = out.normal_force;
    sd.kn = core::normal_stiffness(p.E_eff, out.contact_radius);
    sd.kt = core::tangential_stiffness(p.G_eff, out.contact_radius);
    sd.gamman = settings.effects.damping ? core::normal_damping_coefficient(p.alpha, mstar, sd.kn) : 0.0;
    sd.gammat = core::tangential_damping_coefficient(sd.gamman);
  }

  static const char* property_name(const char* core_keyword) {
    const std::string k = core_keyword;
    if (k == "E") return "youngsModulus";
    if (k == "nu") return "poissonsRatio";
    if (k == "w") return "workOfAdhesion";
    if (k == "e") return "coefficientRestitution";
    if (k == "mu") return "coefficientFriction";
    return "criticalRollingAngle";
  }

  // A necked contact lives up to max_separation beyond touching (§3, D1). LIGGGHTS calls surfacesClose for
  // pairs closer than contactDistanceFactor (r_i + r_j), and for walls closer than (factor - 1) r_i: the
  // factor is raised (never lowered, LIGGGHTS keeps the largest asked for) to cover the smallest sphere
  // LIGGGHTS knows of (atoms and insertion templates), with 10 % to spare.
  void register_contact_distance(LAMMPS_NS::LAMMPS* lmp) const {
    if (!settings.effects.adhesion) return;
    const double rmin = smallest_radius(lmp);
    if (!(rmin > 0.0) || !std::isfinite(rmin)) return;
    double factor = 1.0;
    for (int i = 1; i <= ntypes_; ++i)
      for (int j = 1; j <= ntypes_; ++j) {
        const core::PairParameters& p = pair(i, j);
        if (wall_)
          factor =
              std::max(factor, 1.0 + 1.1 * core::max_separation(p.E_eff, p.w, rmin, settings.rules.break_rule) / rmin);
        else
          factor = std::max(factor, 1.0 + 1.1 * core::break_distance(p, rmin, rmin, settings) / (2.0 * rmin));
      }
    lmp->neighbor->register_contact_dist_factor(factor);
  }

  // Properties::min_radius() without its floor: it stops for radii below 1e-6 (in any units), which are
  // the micrometre spheres of adhesive DEM in SI units. Atoms of all ranks and the radii insertion fixes
  // announce; HUGE_VAL if there is none yet.
  static double smallest_radius(LAMMPS_NS::LAMMPS* lmp) {
    double rmin = HUGE_VAL;
    for (int i = 0; i < lmp->atom->nlocal; ++i) rmin = std::min(rmin, lmp->atom->radius[i]);
    for (int k = 0; k < lmp->modify->nfix; ++k) {
      LAMMPS_NS::Fix* fix = lmp->modify->fix[k];
      if (!fix->use_rad_for_cut_neigh_and_ghost()) continue;
      for (int t = 1; t <= lmp->atom->ntypes; ++t) {
        const double r = fix->min_rad(t);
        if (r > 0.0) rmin = std::min(rmin, r);
      }
    }
    double all = rmin;
    MPI_Allreduce(&rmin, &all, 1, MPI_DOUBLE, MPI_MIN, lmp->world);
    return all;
  }

  int index(int i, int j) const { return i * (ntypes_ + 1) + j; }

  bool wall_ = false;
  int spring_offset_ = 0, touch_offset_ = 0;
  ComputeFn compute_ = nullptr;
  core::ContactRules rules_{};
  int ntypes_ = 0;
  std::vector<core::PairParameters> pairs_;
  double *youngs_ = nullptr, *poisson_ = nullptr;
};

}  // namespace liggghts_adapter
}  // namespace adpack

#endif
