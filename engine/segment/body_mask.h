// The person's body under the head: neck, clothes and shoulders, which the
// head's person mask leaves out. GrabCut again at a working size of about 200
// pixels over the region from the head down to the photograph's foot, seeded
// by the head's mask (surely the person), the projected bust (probably the
// person; its middle below the chin surely) and the region's sides above the
// shoulders (surely background). The result includes the head's mask.
#pragma once

#include "image/image.h"
#include "mesh/triangle_mesh.h"
#include "projection/view_projection.h"

namespace facestyler {

// `photo`: its alpha the head's person mask; `bust` the joined bust. An
// 8-bit mask of the photograph's size (255 = the person, in every channel);
// empty when the bust does not project into the photograph.
Image8 segmentBody(const Image8& photo, const TriangleMesh& bust, const ViewProjection& view);

// The person's width (pixels) on image row `y` of `mask` around column `x`:
// from the last person pixel left of it to the last right; 0 if `x` is not the person.
int personWidthAt(const Image8& mask, int x, int y);

}  // namespace facestyler

namespace facestyler {

// The photograph with the person taken out: `mask`'s person (dilated a
// little) inpainted from the background around it (OpenCV's Telea), at most
// `maxSide` pixels a side: an environment to show behind the head.
Image8 removePerson(const Image8& photo, const Image8& mask, int maxSide = 1024);

}  // namespace facestyler
