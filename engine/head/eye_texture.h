// Eyeball texturing. Each eyeball is mapped by orthographic projection along
// its gaze (+z at rest): uv = 0.5 + 0.5 (x, -y) / radius on the front half, the
// rim beyond. The eyeball texture is therefore a front view of an eye, and the
// iris sits in a centred disc of radius kIrisRadius (in uv), where
// composeEye() puts the iris cut from the photograph.
#pragma once

#include "image/image.h"
#include "mesh/triangle_mesh.h"

namespace facestyler {

inline constexpr float kIrisRadius = 0.23f;  // iris radius in eyeball uv (MakeHuman's proportions)

// Gives `eye` the projection above about `center`.
void mapEyeball(TriangleMesh& eye, const glm::vec3& center);

// The front view of one eyeball cut from the MakeHuman eye texture (found by
// its pupil), as a square eyeball texture of `size`.
Image8 eyeballFromMakeHuman(const Image8& texture, int size = 512);

// The eyeball texture with `iris` (a square iris image) blended into its iris disc.
Image8 composeEye(const Image8& eyeball, const Image8& iris);

}  // namespace facestyler
