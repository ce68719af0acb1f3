// The bust under the head: neck and shoulders from the generic body (the
// MakeHuman mesh the head is cut from), down to the upper chest, the arms cut
// at the shoulders; joined to the head's neck ring when the head is
// assembled, so the skin and the bust meet on the same positions and normals
// (the ring never moves: head rotation fades out down the neck).
#pragma once

#include "mesh/triangle_mesh.h"

namespace facestyler {

// The body's triangles below `cutY` (the head's cut) down to `depth` below
// it, within `halfWidth` of the midline; its largest piece.
TriangleMesh cutBust(const TriangleMesh& weldedBody, float cutY, float depth = 0.26f, float halfWidth = 0.19f);

// `bust` joined to the neck ring of `skin` (its lowest boundary loop) by a
// band, its other openings (the chest, the arms) capped, normals outward and
// the ring's the skin's. Empty when either is.
TriangleMesh joinBust(const TriangleMesh& bust, const TriangleMesh& skin);

}  // namespace facestyler
