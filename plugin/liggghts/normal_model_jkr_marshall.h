/* adpack: the Marshall–Li contact law as LIGGGHTS's normal model jkr/marshall (plugin/liggghts/README.md).
   The normal model carries the whole law: it calls core::compute_contact once per contact, with the effects
   the model string names (tangential / rolling_friction jkr/marshall), and adds the total force and the
   torques; the tangential and rolling jkr/marshall models select those effects. The pair style's passes
   over its contacts carry the timestep advice and the finite-value guards. */
// Make.sh reads the registration line as it stands (no spaces in the name):
// clang-format off
#ifdef NORMAL_MODEL
NORMAL_MODEL(JKR_MARSHALL,jkr/marshall,40)
#else
#ifndef NORMAL_MODEL_JKR_MARSHALL_H_
// clang-format on
#define NORMAL_MODEL_JKR_MARSHALL_H_
#include "contact_models.h"
#include "normal_model_base.h"
#include "adpack_jkr_marshall.h"

namespace LIGGGHTS {
namespace ContactModels {

template <>
class NormalModel<JKR_MARSHALL> : public NormalModelBase {
 public:
  NormalModel(LAMMPS* lmp, IContactHistorySetup* hsetup, class ContactModelBase* c)
      : NormalModelBase(lmp, hsetup, c), law_(c && c->is_wall()) {}

  void registerSettings(Settings& settings) {
    adpack::liggghts_adapter::register_keywords(settings, law_.wall(), &law_.style, &law_.geometry);
  }

  void postSettings(IContactHistorySetup* hsetup, ContactModelBase*) { law_.post_settings(lmp, hsetup); }

  void connectToProperties(PropertyRegistry& registry) { law_.connect(lmp, registry); }

  // JKR contacts are Hertzian at large overlap (2.1): F ~ delta^(3/2)
  double stressStrainExponent() { return 1.5; }

  void surfacesIntersect(SurfacesIntersectData& sidata, ForceData& i_forces, ForceData& j_forces) {
    if (sidata.is_wall)
      law_.wall_contact(lmp, sidata, i_forces);
    else
      law_.pair_contact(lmp, sidata, i_forces, j_forces);
  }

  // Not overlapping: a necked contact (delta < 0) acts until it breaks (§3).
  void surfacesClose(SurfacesCloseData& scdata, ForceData& i_forces, ForceData& j_forces) {
    if (scdata.is_wall)
      law_.wall_contact(lmp, static_cast<SurfacesIntersectData&>(scdata), i_forces);
    else
      law_.pair_contact(lmp, scdata, i_forces, j_forces);
  }

  // Only the pair style calls these (around its loop over the neighbour pairs), walls do not.
  void beginPass(SurfacesIntersectData&, ForceData&, ForceData&) { law_.begin_pass(lmp); }
  void endPass(SurfacesIntersectData& sidata, ForceData&, ForceData&) { law_.end_pass(lmp, sidata.computeflag); }

 private:
  adpack::liggghts_adapter::JkrMarshall law_;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif
#endif
