/* adpack: tangential jkr/marshall selects the sliding friction of the Marshall–Li law (Thornton sliding with
   the adhesion-raised limit, physics.md §5). The force itself is computed and added by normal model
   jkr/marshall in the same core::compute_contact call (plugin/liggghts/README.md); this model only declares
   the effect, and insists on that normal model (asked of the pair style or wall fix, contact_match). */
// Make.sh reads the registration line as it stands (no spaces in the name):
// clang-format off
#ifdef TANGENTIAL_MODEL
TANGENTIAL_MODEL(TANGENTIAL_JKR_MARSHALL,jkr/marshall,40)
#else
#ifndef TANGENTIAL_MODEL_JKR_MARSHALL_H_
// clang-format on
#define TANGENTIAL_MODEL_JKR_MARSHALL_H_
#include "contact_models.h"
#include "tangential_model_base.h"
#include "adpack_jkr_marshall.h"

namespace LIGGGHTS {
namespace ContactModels {

template <>
class TangentialModel<TANGENTIAL_JKR_MARSHALL> : public TangentialModelBase {
 public:
  TangentialModel(LAMMPS* lmp, IContactHistorySetup* hsetup, class ContactModelBase* c)
      : TangentialModelBase(lmp, hsetup, c) {}
  void registerSettings(Settings&) {}
  void postSettings(IContactHistorySetup* hsetup, ContactModelBase*) {
    adpack::liggghts_adapter::require_normal_model(lmp, hsetup, "tangential");
  }
  void connectToProperties(PropertyRegistry&) {}
  void surfacesIntersect(const SurfacesIntersectData&, ForceData&, ForceData&) {}
  void surfacesClose(SurfacesCloseData&, ForceData&, ForceData&) {}
  void beginPass(SurfacesIntersectData&, ForceData&, ForceData&) {}
  void endPass(SurfacesIntersectData&, ForceData&, ForceData&) {}
};

}  // namespace ContactModels
}  // namespace LIGGGHTS

#endif
#endif
