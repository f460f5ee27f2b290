/* adpack: the Marshall–Li contact law as LIGGGHTS's normal model jkr/marshall (plugin/liggghts/README.md).
   The normal model carries the whole law: it calls core::compute_contact once per contact, with the effects
   the model string names (tangential / rolling_friction jkr/marshall), and adds the total force and the
   torques; the tangential and rolling jkr/marshall models select those effects. */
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
  NormalModel(LAMMPS* lmp, IContactHistorySetup* hsetup, class ContactModelBase* c) : NormalModelBase(lmp, hsetup, c) {
    adpack::liggghts_adapter::mark(c, adpack::liggghts_adapter::normal_marker);
  }

  void registerSettings(Settings& settings) {
    adpack::liggghts_adapter::register_model_keywords(settings, &law_.settings);
  }

  void postSettings(IContactHistorySetup* hsetup, ContactModelBase* cmb) { law_.post_settings(lmp, hsetup, cmb); }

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

  void beginPass(SurfacesIntersectData&, ForceData&, ForceData&) {}
  void endPass(SurfacesIntersectData&, ForceData&, ForceData&) {}

 private:
  adpack::liggghts_adapter::JkrMarshall law_;
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif
#endif
