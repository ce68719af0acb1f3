// The hair as VRML97 in exactly the thesis's structure (Appendix D): one Shape
// with Appearance/Material/ImageTexture, and an IndexedFaceSet with ccw FALSE,
// Coordinate, normalPerVertex TRUE + Normal, TextureCoordinate and coordIndex
// triples ending in -1. The reader accepts that structure and nothing else,
// naming the line of anything unexpected.
#pragma once

#include "mesh/triangle_mesh.h"

#include <filesystem>
#include <string>

namespace facestyler {

struct VrmlHair {
  TriangleMesh mesh;       // counter-clockwise from outside; uv with v down (as every map here)
  std::string textureUrl;  // as written in the file (relative to it)
};

std::string formatHairVrml(const VrmlHair& hair);
void writeHairVrml(const std::filesystem::path& path, const VrmlHair& hair);

VrmlHair parseHairVrml(std::string_view text, const std::string& fileName);
VrmlHair readHairVrml(const std::filesystem::path& path);

}  // namespace facestyler
