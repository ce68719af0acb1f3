#include "render/head_assets.h"

#include "head/bust.h"

#include "head/generic_head.h"
#include "head/mouth.h"
#include "projection/cylinder.h"

namespace facestyler {

HeadAssets headAssetsFor(const GenericHead& calibrated, const CylinderProjection& cylinder,
                         std::shared_ptr<const MouthInterior> mouth) {
  HeadAssets a;
  a.skin = withCylinderUvs(calibrated.skin, cylinder);
  a.leftEye = calibrated.leftEye;
  a.rightEye = calibrated.rightEye;
  a.eyeTexture = calibrated.eyeTexture;
  a.mouthInterior = mouth ? std::move(mouth) : std::make_shared<const MouthInterior>(buildMouthInterior(calibrated));
  a.mouth = a.mouthInterior->mesh;
  a.mouthMap = mouthTexture();
  TriangleMesh bust = joinBust(calibrated.bust, calibrated.skin);
  if (!bust.vertices.empty()) a.bust = withCylinderUvs(bust, bustCylinder(bust));
  return a;
}

CylinderProjection bustCylinder(const TriangleMesh& joinedBust) { return CylinderProjection::fit(joinedBust); }

}  // namespace facestyler
