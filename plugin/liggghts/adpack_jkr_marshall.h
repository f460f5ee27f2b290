/* adpack LIGGGHTS adapter: everything the three jkr/marshall sub-models share. The contact law and every rule
   around it are plugin/core's (core::compute_contact once per contact, called by the normal model); this file
   turns LIGGGHTS's data into core inputs and core outputs into LIGGGHTS's force data:

   - settings: the core's keywords (settings.hpp: the model keywords, impact_speed for pairs; walls.hpp:
     curvature for walls) offered to the core's parsers through a LIGGGHTS Setting, registered with the
     project's patch line Settings::registerCustomSetting (patches/adpack-access.patch);
   - sub-models: which ones the model string names, asked of the pair style or wall fix (contact_match);
   - materials: core::TypePairTable from youngsModulus, poissonsRatio (per type) and coefficientRestitution,
     coefficientFriction, workOfAdhesion, criticalRollingAngle (per type pair), checked and worded by the core;
   - history: core::history_layout, then the touch flag (LIGGGHTS keeps none for primitive walls), and for
     pairs the core's eight contact quantities (core::contact_quantities) for compute pair/gran/local;
   - walls: R by core::curved_wall_radius on cylinder primitives, the search distance core::wall_search_distance;
   - the timestep advice (core::advise_timestep) and the divergence guards (core/guards.hpp), as in LAMMPS.
   plugin/liggghts/README.md says where each LIGGGHTS hook is used. */
#ifndef ADPACK_JKR_MARSHALL_LIGGGHTS_H
#define ADPACK_JKR_MARSHALL_LIGGGHTS_H

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "contact_interface.h"
#include "contact_model_base.h"
#include "contact_model_constants.h"
#include "error.h"
#include "fix.h"
#include "fix_wall_gran.h"
#include "force.h"
#include "global_properties.h"
#include "modify.h"
#include "neighbor.h"
#include "pair_gran.h"
#include "primitive_wall.h"
#include "property_registry.h"
#include "settings.h"
#include "update.h"

#include "core/contact_inputs.hpp"
#include "core/guards.hpp"
#include "core/settings.hpp"
#include "core/timestep_advice.hpp"
#include "core/type_pairs.hpp"
#include "core/units.hpp"
#include "core/walls.hpp"

namespace adpack {
namespace liggghts_adapter {

constexpr const char* style_name = "jkr/marshall";

// ---- settings ------------------------------------------------------------------------------------------

// One core keyword as a LIGGGHTS setting: its value goes to a core parser, whose message is the error.
class CoreKeywordSetting : public ::Setting {
 public:
  using Parser = std::function<core::KeywordResult(const char*, const char*)>;
  CoreKeywordSetting(const std::string& keyword, Parser parse) : ::Setting(keyword, 1), parse_(std::move(parse)) {}
  int parseArguments(char** args) override {
    if (name != args[0]) return 0;
    const core::KeywordResult result = parse_(args[0], args[1]);
    if (!result.ok()) {
      error_message = std::string(style_name) + ": " + result.error;
      return -1;
    }
    typed_ = args[1];
    return result.used;
  }
  void print_value(FILE* out) override { fprintf(out, "%s", typed_.empty() ? "(default)" : typed_.c_str()); }

 private:
  Parser parse_;
  std::string typed_;
};

// The keywords a jkr/marshall contact model takes after its model string: the core's model keywords except
// sliding and rolling (in LIGGGHTS the sub-models tangential / rolling_friction jkr/marshall or off) and
// events (this adapter runs the step integrator only: events exact needs the history slot of physics.md
// (4.5) and a broken contact's force applied, neither done here), and impact_speed (the timestep advice)
// for the pair style or curvature for a wall.
inline void register_keywords(::Settings& settings, bool wall, core::PairStyleSettings* style,
                              core::WallSettings* geometry) {
  for (const char* keyword : core::model_keywords)
    if (std::string(keyword) != "sliding" && std::string(keyword) != "rolling" && std::string(keyword) != "events")
      settings.registerCustomSetting(new CoreKeywordSetting(
          keyword, [style](const char* k, const char* v) { return core::parse_model_keyword(k, v, style->model); }));
  if (wall)
    settings.registerCustomSetting(new CoreKeywordSetting(
        "curvature", [geometry](const char* k, const char* v) { return core::parse_wall_keyword(k, v, *geometry); }));
  else
    settings.registerCustomSetting(new CoreKeywordSetting("impact_speed", [style](const char* k, const char* v) {
      return core::parse_pair_style_keyword(k, v, *style);
    }));
}

// Whether the model string of the pair style or wall fix `host` names `model` for `slot` ("tangential",
// "rolling_friction", "cohesion", "surface", "normal"): the host's contact_match, the one thing that knows.
inline bool names(LIGGGHTS::IContactHistorySetup* host, const char* slot, const char* model) {
  if (auto* pair = dynamic_cast<LAMMPS_NS::PairGran*>(host)) return pair->contact_match(slot, model);
  if (auto* wall = dynamic_cast<LAMMPS_NS::FixWallGran*>(host)) return wall->contact_match(slot, model);
  return false;
}

// The tangential and rolling jkr/marshall models only select an effect: they need the normal model.
inline void require_normal_model(LAMMPS_NS::LAMMPS* lmp, LIGGGHTS::IContactHistorySetup* host, const char* slot) {
  if (!names(host, "normal", "jkr/marshall"))
    lmp->error->all(FLERR, (std::string(slot) + " jkr/marshall needs model jkr/marshall").c_str());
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

// LIGGGHTS's name of a core material value (the index of core::material_ranges).
inline const char* property_name(int material_index) {
  static const char* const names[core::material_keyword_count] = {"youngsModulus",       "poissonsRatio",
                                                                  "workOfAdhesion",      "coefficientRestitution",
                                                                  "coefficientFriction", "criticalRollingAngle"};
  return names[material_index];
}

// ---- the shared state of one contact model (pair style or wall) -----------------------------------------

class JkrMarshall {
 public:
  using ComputeFn = core::ContactOutput (*)(const core::ContactInput&, const core::PairParameters&,
                                            const core::ContactRules&, double*, bool);

  core::PairStyleSettings style;  // model.effects.sliding / .rolling follow the model string (post_settings)
  core::WallSettings geometry;    // walls: whether a cylinder's curvature enters R

  explicit JkrMarshall(bool wall) : wall_(wall) {}
  bool wall() const { return wall_; }

  // After the keywords: the sub-models the model string names, the history layout, the compiled contact.
  void post_settings(LAMMPS_NS::LAMMPS* lmp, LIGGGHTS::IContactHistorySetup* host) {
    require_own_sub_models(lmp, host);
    core::ModelSettings& settings = style.model;
    settings.effects.sliding = names(host, "tangential", "jkr/marshall");
    settings.effects.rolling = names(host, "rolling_friction", "jkr/marshall");
    // twisting has no LIGGGHTS slot: it rides with rolling_friction jkr/marshall (physics.md §7)
    settings.effects.twisting = settings.effects.twisting && settings.effects.rolling;
    wall_fix_ = dynamic_cast<LAMMPS_NS::FixWallGran*>(host);

    // pairs: the eight contact quantities first, so that they are compute pair/gran/local's history columns
    // 1-8 whatever the effects (the decks dump them); walls keep none
    if (!wall_) {
      for (int k = 0; k < core::contact_quantity_count; ++k) {
        const int offset = host->add_history_value(std::string("jkrm_") + core::contact_quantity_names[k], "0");
        if (offset != k) {
          const std::string message = std::string(style_name) +
                                      ": the contact quantities must be the first history values (compute "
                                      "pair/gran/local history columns 1-8), but another model registered some "
                                      "before them";
          lmp->error->all(FLERR, message.c_str());
        }
      }
    }
    // the core's history in its order; a value that flips for the partner is LIGGGHTS's newton flag "1"
    const core::HistoryLayout layout = core::history_layout(settings.effects);
    spring_offset_ = -1;
    for (int k = 0; k < layout.size; ++k) {
      const core::HistorySlot& slot = layout.slots[k];
      const int offset = host->add_history_value(std::string("jkrm_") + slot.name, slot.flips_for_partner ? "1" : "0");
      if (k == 0)
        spring_offset_ = offset;
      else if (offset != spring_offset_ + k)
        lmp->error->all(FLERR, "jkr/marshall: history values are not contiguous");
    }
    touch_offset_ = host->add_history_value("jkrm_touching", "0");
    // walls: the last step's contact normal, to see a centre that went through the wall (LIGGGHTS's primitive
    // walls are two-sided, so such a sphere meets the wall from the other side with an ordinary overlap)
    if (wall_) {
      normal_offset_ = host->add_history_value("jkrm_normal_x", "0");
      host->add_history_value("jkrm_normal_y", "0");
      host->add_history_value("jkrm_normal_z", "0");
    }
    if (spring_offset_ < 0) spring_offset_ = touch_offset_;  // no springs: core reads nothing
    compute_ =
        core::dispatch_effects(settings, [](auto fx) -> ComputeFn { return &core::compute_contact<decltype(fx)>; });
    rules_ = settings.contact_rules();
  }

  // At every init: the material table, the unit words, the wall's shape, the neighbour distance a necked
  // contact needs and (pairs) the timestep advice.
  void connect(LAMMPS_NS::LAMMPS* lmp, ::PropertyRegistry& registry) {
    const char* caller = "model jkr/marshall";
    // Unit styles (core/units.hpp): LIGGGHTS's pair gran itself stops in metal and real; the conversion is
    // applied all the same (its factors are 1 in every style LIGGGHTS runs); electron is refused as in LAMMPS.
    if (const char* why = core::unit_style_refusal(lmp->update->unit_style)) {
      const std::string message =
          std::string("jkr/marshall does not support units ") + lmp->update->unit_style + ": " + why;
      lmp->error->all(FLERR, message.c_str());
    }
    units_ = core::unit_names(lmp->update->unit_style);
    registry.registerProperty("youngsModulus", &::MODEL_PARAMS::createYoungsModulus);
    registry.registerProperty("poissonsRatio", &::MODEL_PARAMS::createPoissonsRatio);
    double *youngs = nullptr, *poisson = nullptr;
    registry.connect("youngsModulus", youngs, caller);
    registry.connect("poissonsRatio", poisson, caller);
    // an effect that is off needs no property: the neutral value stands in (it never enters a force)
    const core::EffectFlags& effects = style.model.effects;
    double **w = nullptr, **e = nullptr, **mu = nullptr, **theta = nullptr;
    if (effects.adhesion) {
      registry.registerProperty("workOfAdhesion", &create_work_of_adhesion);
      registry.connect("workOfAdhesion", w, caller);
    }
    if (effects.damping) {
      registry.registerProperty("coefficientRestitution", &create_restitution);
      registry.connect("coefficientRestitution", e, caller);
    }
    if (effects.sliding || effects.twisting) {
      registry.registerProperty("coefficientFriction", &create_friction);
      registry.connect("coefficientFriction", mu, caller);
    }
    if (effects.rolling) {
      registry.registerProperty("criticalRollingAngle", &create_critical_rolling_angle);
      registry.connect("criticalRollingAngle", theta, caller);
    }
    const int ntypes = registry.max_type();
    pairs_.resize(ntypes);
    pairs_.set_units(core::unit_conversion(lmp->force->ftm2v, lmp->force->nktv2p));
    for (int i = 1; i <= ntypes; ++i)
      for (int j = i; j <= ntypes; ++j) {
        // E and nu per type, the other four per pair (a pair of one type is that type's own material)
        const core::Material pair{
            0.0, 0.0, w ? w[i][j] : 0.0, e ? e[i][j] : 1.0, mu ? mu[i][j] : 0.0, theta ? theta[i][j] : 0.0};
        for (int t : {i, j}) {
          core::Material m = pair;
          m.E = youngs[t], m.nu = poisson[t];
          int bad = -1;
          const std::string problem = core::check_material_values(m, &bad);
          if (!problem.empty()) {
            const bool per_type = bad <= 1;  // E and nu are per type
            const std::string message = std::string(style_name) + ": " + property_name(bad) +
                                        (per_type ? " of type " + std::to_string(t)
                                                  : " of types " + std::to_string(i) + " " + std::to_string(j)) +
                                        ": " + problem;
            lmp->error->all(FLERR, message.c_str());
          }
        }
        if (i == j) {
          pairs_.set_explicit(i, i, core::Material{youngs[i], poisson[i], pair.w, pair.e, pair.mu, pair.theta});
        } else {
          pairs_.set_pair_constants(i, j, pair);
        }
      }
    pairs_.build(style.model);
    primitive_ = wall_fix_ ? wall_fix_->primitiveWall() : nullptr;
    register_contact_distance(lmp);
    if (!wall_) {
      sized_natoms_ = -1;
      follow_particles(lmp, false);
    }
  }

  const core::PairParameters& pair(int i, int j) const { return pairs_.parameters(i, j); }

  // Sphere i against sphere j (surfacesIntersect and surfacesClose of the pair style).
  void pair_contact(LAMMPS_NS::LAMMPS* lmp, LIGGGHTS::ContactModels::SurfacesCloseData& sd,
                    LIGGGHTS::ContactModels::ForceData& fi, LIGGGHTS::ContactModels::ForceData& fj) const {
    double* history = sd.contact_history;
    if (!history) return;
    const bool was_touching = history[touch_offset_] != 0.0;
    if (!was_touching && sd.rsq >= sd.radsum * sd.radsum) return;  // (3.1): no force before first touch
    LAMMPS_NS::Atom* atom = lmp->atom;
    const int i = sd.i, j = sd.j;
    const core::ContactInput in = core::sphere_pair_input(sphere(atom, i), sphere(atom, j), was_touching, dt(lmp));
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
    // compute pair/gran/local's pass (computeflag 0): the quantities of the force this contact gives now,
    // from the stored springs (as LAMMPS's single()), where the compute reads them
    if (!sd.computeflag) {
      const auto quantities = core::contact_quantities(out);
      std::copy(quantities.begin(), quantities.end(), history);
    }
    if (!out.touching) return;
    if (core::overlap_beyond_smaller_radius(out.overlap, sd.radi, sd.radj) > 0.0) stop_diverged_overlap(lmp, in, sd);
    add(fi.delta_F, out.force_i, 1.0);
    add(fj.delta_F, out.force_i, -1.0);
    add(fi.delta_torque, out.torque_i, 1.0);
    add(fj.delta_torque, out.torque_j, 1.0);
    sd.has_force_update = true;
  }

  // Sphere i against a wall (fix wall/gran). LIGGGHTS gives en from the wall to the sphere, deltan = the
  // overlap (negative: the gap) and v_j = the wall's velocity; the wall's type is jtype. A cylinder primitive
  // gives R by the curvature rule (core/walls.hpp), as LAMMPS's zcylinder wall; planes and mesh triangles are
  // flat (R = r_i).
  void wall_contact(LAMMPS_NS::LAMMPS* lmp, LIGGGHTS::ContactModels::SurfacesIntersectData& sd,
                    LIGGGHTS::ContactModels::ForceData& fi) const {
    double* history = sd.contact_history;
    if (!history) return;
    const bool was_touching = history[touch_offset_] != 0.0;
    if (!was_touching && sd.deltan <= 0.0) return;
    LAMMPS_NS::Atom* atom = lmp->atom;
    const int i = sd.i;
    if (core::wall_overlap_diverged(sd.deltan, sd.radi)) stop_beyond_wall(lmp, sd);
    const core::Vec3 normal{-sd.en[0], -sd.en[1], -sd.en[2]};  // core: from the sphere into the wall
    double* last_normal = history + normal_offset_;
    if (was_touching && normal.x * last_normal[0] + normal.y * last_normal[1] + normal.z * last_normal[2] < 0.0)
      stop_through_wall(lmp, sd);
    const core::Vec3 wall_velocity{sd.v_j[0], sd.v_j[1], sd.v_j[2]};
    const core::SphereState s = sphere(atom, i);
    core::ContactInput in;
    const double curvature_radius = wall_curvature_radius(atom->x[i], sd);
    if (curvature_radius == 0.0) {
      in = core::wall_input(s, normal, sd.deltan, wall_velocity, was_touching, dt(lmp));
    } else {
      const double R = core::curved_wall_radius(sd.radi, curvature_radius);
      if (!core::wall_radius_supported(R, sd.radi)) stop_bad_curvature(lmp, sd, curvature_radius);
      in = core::moving_wall_input(s, normal, sd.deltan, wall_velocity, core::Vec3{0.0, 0.0, 0.0}, R, was_touching,
                                   dt(lmp));
    }
    const bool update_history = sd.computeflag && sd.shearupdate;
    const core::ContactOutput out =
        compute_(in, pair(sd.itype, sd.jtype), rules_, history + spring_offset_, update_history);
    if (update_history) {
      history[touch_offset_] = out.touching ? 1.0 : 0.0;
      last_normal[0] = normal.x, last_normal[1] = normal.y, last_normal[2] = normal.z;
    }
    if (!out.touching) return;
    if (!core::finite(out.force_i) || !core::finite(out.torque_i))
      stop(lmp, core::wall_non_finite_result_message("jkr/marshall wall", atom->tag[i], wall_name(), out.overlap,
                                                     sd.radi, lmp->update->ntimestep, lmp->update->dt, units_));
    add(fi.delta_F, out.force_i, sd.area_ratio);
    add(fi.delta_torque, out.torque_i, sd.area_ratio);
    sd.has_force_update = true;
  }

  // The pair style's pass over its contacts begins: newly inserted particles (re-advise) and the finite-value
  // guard on the positions, velocities and spins of the local atoms (a diverged integration upstream).
  void begin_pass(LAMMPS_NS::LAMMPS* lmp) {
    if (lmp->atom->natoms != sized_natoms_) follow_particles(lmp, true);
    const int nlocal = lmp->atom->nlocal;
    if (nlocal == 0) return;
    const struct {
      double** values;
      const char* name;
    } inputs[3] = {{lmp->atom->x, "position"}, {lmp->atom->v, "velocity"}, {lmp->atom->omega, "angular velocity"}};
    for (const auto& input : inputs) {
      if (std::isfinite(core::checksum(input.values[0], 3 * nlocal))) continue;
      for (int i = 0; i < nlocal; i++)
        if (!core::finite(vec3(input.values[i])))
          stop(lmp, core::non_finite_atom_message(style_name, lmp->atom->tag[i], input.name, vec3(input.values[i]),
                                                  lmp->update->ntimestep, lmp->update->dt, advice_.advised, units_));
    }
  }

  // The pass ends: the forces and torques of the local atoms must be finite (one checksum; the search only
  // if it is not).
  void end_pass(LAMMPS_NS::LAMMPS* lmp, bool forces_added) const {
    const int nlocal = lmp->atom->nlocal;
    if (!forces_added || nlocal == 0) return;
    double** f = lmp->atom->f;
    double** torque = lmp->atom->torque;
    if (std::isfinite(core::checksum(f[0], 3 * nlocal) + core::checksum(torque[0], 3 * nlocal))) return;
    for (int i = 0; i < nlocal; i++)
      if (!core::finite(vec3(f[i])) || !core::finite(vec3(torque[i])))
        stop(lmp, core::non_finite_sum_message(style_name, lmp->atom->tag[i], vec3(f[i]), vec3(torque[i]),
                                               lmp->update->ntimestep, units_));
  }

 private:
  static core::Vec3 vec3(const double* v) { return core::Vec3{v[0], v[1], v[2]}; }
  static double dt(LAMMPS_NS::LAMMPS* lmp) { return lmp->update->dt; }
  // LIGGGHTS 3.8.0's error->one prints to the screen without flushing it, and not to the log, before it calls
  // MPI_Abort: a run whose output is piped (adpack run, the tests) would lose the message. The same words,
  // flushed to both, then the same abort.
  [[noreturn]] static void stop(LAMMPS_NS::LAMMPS* lmp, const std::string& message) {
    const std::string line = "ERROR on proc " + std::to_string(lmp->comm->me) + ": " + message + "\n";
    for (FILE* out : {lmp->screen, lmp->logfile})
      if (out) fputs(line.c_str(), out), fflush(out);
    MPI_Abort(lmp->world, 1);
    std::abort();  // not reached
  }

  // The one mass source, as in LAMMPS's adapters: the atom's rmass (per-type mass without it), for pairs and
  // walls alike (LIGGGHTS itself would give a wall the body mass of a fix rigid, which adpack does not use).
  core::SphereState sphere(LAMMPS_NS::Atom* atom, int i) const {
    core::SphereState s;
    s.position = vec3(atom->x[i]);
    s.velocity = vec3(atom->v[i]);
    s.omega = vec3(atom->omega[i]);
    s.radius = atom->radius[i];
    s.mass = pairs_.units().mass(atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]]);
    return s;
  }
  static void add(double* target, const core::Vec3& v, double factor) {
    target[0] += factor * v.x;
    target[1] += factor * v.y;
    target[2] += factor * v.z;
  }

  // The curvature radius r_c of the wall at the contact (core/walls.hpp convention: negative concave, 0 flat):
  // a cylinder primitive is -2 r_cyl from inside and +2 r_cyl from outside (the mean of its principal
  // curvatures, as LAMMPS's regions give it); curvature off, planes and mesh walls are flat.
  double wall_curvature_radius(const double* x, const LIGGGHTS::ContactModels::SurfacesIntersectData& sd) const {
    if (!geometry.curvature || !primitive_ || sd.mesh) return 0.0;
    const double cylinder = primitive_->cylinderRadius();
    if (!(cylinder > 0.0)) return 0.0;
    double offset[3];
    const double distance = primitive_->calcRadialDistance(const_cast<double*>(x), offset);
    return distance < cylinder ? -2.0 * cylinder : 2.0 * cylinder;
  }
  const char* wall_name() const {
    if (primitive_ && primitive_->cylinderRadius() > 0.0) return "cylinder";
    return primitive_ ? "primitive" : "mesh";
  }

  // Guards (core/guards.hpp, core/walls.hpp): the same rules and messages as LAMMPS's pair style and wall fixes.
  [[noreturn]] void stop_diverged_overlap(LAMMPS_NS::LAMMPS* lmp, const core::ContactInput& in,
                                          const LIGGGHTS::ContactModels::SurfacesCloseData& sd) const {
    LAMMPS_NS::Atom* atom = lmp->atom;
    const double smaller = std::min(sd.radi, sd.radj);
    const double speed = core::norm(in.relative_velocity);
    const double dt_now = lmp->update->dt;
    const std::string cause = core::deep_overlap_cause(pair(sd.itype, sd.jtype), in.effective_radius, in.effective_mass,
                                                       smaller, speed, dt_now, advice_.advised, units_);
    stop(lmp, core::diverged_overlap_message(style_name, atom->tag[sd.i], atom->tag[sd.j], in.overlap, smaller, speed,
                                             lmp->update->ntimestep, dt_now, advice_.advised, cause, units_));
  }
  [[noreturn]] void stop_beyond_wall(LAMMPS_NS::LAMMPS* lmp,
                                     const LIGGGHTS::ContactModels::SurfacesIntersectData& sd) const {
    LAMMPS_NS::Atom* atom = lmp->atom;
    const core::Vec3 x = vec3(atom->x[sd.i]), v = vec3(atom->v[sd.i]);
    if (!core::finite(x) || !core::finite(v))
      stop(lmp, core::wall_non_finite_state_message("jkr/marshall wall", atom->tag[sd.i], x, v, lmp->update->ntimestep,
                                                    lmp->update->dt, units_));
    const std::string where = core::detail::format("x = (%.6g, %.6g, %.6g) %s, v = (%.6g, %.6g, %.6g) %s", x.x, x.y,
                                                   x.z, units_.length, v.x, v.y, v.z, units_.speed);
    stop(lmp, core::wall_overlap_message("jkr/marshall wall", atom->tag[sd.i], wall_name(), sd.deltan, sd.radi,
                                         where.c_str(), lmp->update->ntimestep, lmp->update->dt, units_));
  }
  [[noreturn]] void stop_through_wall(LAMMPS_NS::LAMMPS* lmp,
                                      const LIGGGHTS::ContactModels::SurfacesIntersectData& sd) const {
    LAMMPS_NS::Atom* atom = lmp->atom;
    const std::string wall = std::string("the ") + wall_name() + " wall";
    stop(lmp, core::wall_centre_outside_message("jkr/marshall wall", atom->tag[sd.i], wall.c_str(), vec3(atom->x[sd.i]),
                                                vec3(atom->v[sd.i]), lmp->update->ntimestep, lmp->update->dt, units_));
  }
  [[noreturn]] void stop_bad_curvature(LAMMPS_NS::LAMMPS* lmp, const LIGGGHTS::ContactModels::SurfacesIntersectData& sd,
                                       double curvature_radius) const {
    stop(lmp, core::wall_curvature_message("jkr/marshall wall", lmp->atom->tag[sd.i], "the cylinder wall",
                                           curvature_radius, sd.radi, units_));
  }

  // The timestep advice (physics.md 12.5, core::advise_timestep) over the smallest particle of each type
  // present, reported by rank 0 with the core's words when it is new or stricter, and warned about when the
  // timestep exceeds it: at every init and when the number of particles changes (insertion).
  void follow_particles(LAMMPS_NS::LAMMPS* lmp, bool only_news) {
    const int n = pairs_.ntypes();
    std::vector<double> local_r(n + 1, HUGE_VAL), local_m(n + 1, HUGE_VAL);
    core::TypeSizes sizes{std::vector<double>(n + 1, HUGE_VAL), std::vector<double>(n + 1, HUGE_VAL)};
    LAMMPS_NS::Atom* atom = lmp->atom;
    for (int i = 0; i < atom->nlocal; ++i) {
      const int t = atom->type[i];
      local_r[t] = std::min(local_r[t], atom->radius[i]);
      local_m[t] = std::min(local_m[t], atom->rmass ? atom->rmass[i] : atom->mass[t]);
    }
    if (n > 0) {
      MPI_Allreduce(&local_r[1], &sizes.min_radius[1], n, MPI_DOUBLE, MPI_MIN, lmp->world);
      MPI_Allreduce(&local_m[1], &sizes.min_mass[1], n, MPI_DOUBLE, MPI_MIN, lmp->world);
    }
    sized_natoms_ = atom->natoms;
    const core::TimestepAdvice before = advice_;
    advice_ = core::advise_timestep(pairs_, style.model, style.impact_speed, sizes);
    const double dt_now = lmp->update->dt;
    const double advised = advice_.available ? advice_.advised : 0.0;
    if (only_news && !(advice_.available && (!before.available || advice_.advised < before.advised))) return;
    if (!only_news && advised == reported_advised_ && dt_now == reported_dt_) return;
    reported_advised_ = advised, reported_dt_ = dt_now;
    if (lmp->comm->me == 0) {
      std::string text = core::describe(advice_, style.impact_speed, dt_now, style_name, units_);
      if (only_news)
        text =
            core::detail::format("jkr/marshall: at step %lld, %lld particles:\n",
                                 static_cast<long long>(lmp->update->ntimestep), static_cast<long long>(atom->natoms)) +
            text;
      if (lmp->screen) fputs(text.c_str(), lmp->screen);
      if (lmp->logfile) fputs(text.c_str(), lmp->logfile);
    }
    const std::string warning = core::timestep_warning(advice_, dt_now, style_name, units_);
    if (!warning.empty() && lmp->comm->me == 0) lmp->error->warning(FLERR, warning.c_str());
  }

  // A necked contact lives up to the break distance beyond touching (§3, D1); a wall contact within
  // core::wall_search_distance of the surface. LIGGGHTS calls surfacesClose for pairs closer than
  // contactDistanceFactor (r_i + r_j), and for walls closer than (factor - 1) r_i: the factor is raised (never
  // lowered, LIGGGHTS keeps the largest asked for) to cover the smallest sphere LIGGGHTS knows of (atoms and
  // insertion templates), with 10 % to spare.
  void register_contact_distance(LAMMPS_NS::LAMMPS* lmp) const {
    if (!style.model.effects.adhesion) return;
    const double rmin = smallest_radius(lmp);
    if (!(rmin > 0.0) || !std::isfinite(rmin)) return;
    double factor = 1.0;
    for (int i = 1; i <= pairs_.ntypes(); ++i)
      for (int j = 1; j <= pairs_.ntypes(); ++j) {
        const core::PairParameters& p = pair(i, j);
        const double reach =
            wall_ ? (core::wall_search_distance(rmin, p, true, style.model.rules.break_rule) - rmin) / rmin
                  : core::break_distance(p, rmin, rmin, style.model) / (2.0 * rmin);
        factor = std::max(factor, 1.0 + 1.1 * reach);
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

  // Stock sub-models after model jkr/marshall would read sidata.Fn, kn, kt, gamman, gammat, which this normal
  // model does not set (its whole law is one core call): only jkr/marshall or off, no cohesion, the default
  // surface.
  static void require_own_sub_models(LAMMPS_NS::LAMMPS* lmp, LIGGGHTS::IContactHistorySetup* host) {
    const struct {
      const char* slot;
      const char* own;
    } slots[] = {{"tangential", "jkr/marshall"}, {"rolling_friction", "jkr/marshall"}, {"cohesion", nullptr}};
    for (const auto& s : slots)
      if (!names(host, s.slot, "off") && !(s.own && names(host, s.slot, s.own))) {
        const std::string message = std::string(
                                        "model jkr/marshall carries the whole law in one core call and sets "
                                        "none of the values a stock sub-model reads: use ") +
                                    s.slot + (s.own ? " jkr/marshall or off" : " off");
        lmp->error->all(FLERR, message.c_str());
      }
    if (!names(host, "surface", "default"))
      lmp->error->all(FLERR, "model jkr/marshall needs surface default (spheres)");
  }

  bool wall_ = false;
  LAMMPS_NS::FixWallGran* wall_fix_ = nullptr;
  LAMMPS_NS::PrimitiveWall* primitive_ = nullptr;
  int spring_offset_ = 0, touch_offset_ = 0, normal_offset_ = 0;
  ComputeFn compute_ = nullptr;
  core::ContactRules rules_{};
  core::TypePairTable pairs_;
  core::UnitNames units_ = core::unit_names("si");
  core::TimestepAdvice advice_{};
  LAMMPS_NS::bigint sized_natoms_ = -1;
  double reported_advised_ = -1.0, reported_dt_ = -1.0;
};

}  // namespace liggghts_adapter
}  // namespace adpack

#endif
