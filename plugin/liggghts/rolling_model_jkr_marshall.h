/* adpack: rolling_friction jkr/marshall selects the rolling resistance (Dominik–Tielens, physics.md §6) and,
   with the setting twisting on (default), the twisting resistance (§7), which has no slot of its own in
   LIGGGHTS. The torques are computed and added by normal model jkr/marshall in the same
   core::compute_contact call (plugin/liggghts/README.md); this model only declares the effects. */
// Make.sh reads the registration line as it stands (no spaces in the name):
// clang-format off
#ifdef ROLLING_MODEL
ROLLING_MODEL(ROLLING_JKR_MARSHALL,jkr/marshall,40)
#else
#ifndef ROLLING_MODEL_JKR_MARSHALL_H_
// clang-format on
#define ROLLING_MODEL_JKR_MARSHALL_H_
#include "contact_models.h"
#include "rolling_model_base.h"
#include "adpack_jkr_marshall.h"

namespace LIGGGHTS {
namespace ContactModels {

template <>
class RollingModel<ROLLING_JKR_MARSHALL> : public RollingModelBase {
 public:
  RollingModel(LAMMPS* lmp, IContactHistorySetup* hsetup, class ContactModelBase* c)
      : RollingModelBase(lmp, hsetup, c) {}
  void registerSettings(Settings&) {}
  void postSettings(IContactHistorySetup* hsetup, ContactModelBase*) {
    adpack::liggghts_adapter::require_normal_model(lmp, hsetup, "rolling_friction");
  }
  void connectToProperties(PropertyRegistry&) {}
  void surfacesIntersect(SurfacesIntersectData&, ForceData&, ForceData&) {}
  void surfacesClose(SurfacesCloseData&, ForceData&, ForceData&) {}
  void beginPass(SurfacesIntersectData&, ForceData&, ForceData&) {}
  void endPass(SurfacesIntersectData&, ForceData&, ForceData&) {}
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif
#endif
