// The hair drawn and exported: a shell over the scalp, finer than the
// thesis's 101-point mesh (which hair.wrl keeps) and reaching where the
// person's hair does. Built on a grid around the hair's centre: columns of
// longitude, rows from the hairline (the forehead's 11.x border in front,
// over or behind the ears, the nape or lower at the back as the style says)
// up to the crown. Along each direction the shell lies on the thesis mesh
// where that covers it (its outline is the person's), else a few millimetres
// off the skin (thicker for longer hair), smoothed, never inside the skin.
#pragma once

#include "hair/hair_mesh.h"
#include "hair/hair_style.h"

#include <vector>

namespace facestyler {

struct HairShell {
  TriangleMesh mesh;        // counter-clockwise from outside; uv unset (the caller's cylinder)
  std::vector<float> edge;  // per vertex: 0 on the hairline, 1 from a band inside it (soft edges)
};

HairShell buildHairShell(const GenericHead& calibrated, const HairMesh& thesisHair, const HairStyle& style);

// The cylinder of the hair map for the shell: the head's axis, spanning the shell.
CylinderProjection shellCylinder(const HairShell& shell, const CylinderProjection& headCylinder);

// The shell's uv from `cylinder`; vertices of triangles across the map's seam
// (at the back) and the crown's are duplicated so no triangle's texture wraps.
void mapHairShell(HairShell& shell, const CylinderProjection& cylinder);

}  // namespace facestyler
