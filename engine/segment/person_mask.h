// Which pixels of a photograph are the person (skin, hair, neck) and which are
// background. A mask is an image of the photograph's size: white = person,
// black = background (grey values in between are thresholded at 128;
// transparent pixels count as background), so any paint program can edit it.
//
// `segmentPerson` makes one automatically with OpenCV's GrabCut, seeded by the
// projected head (probably the person), a margin around it for the hair
// (probably the person), the inner face (surely the person) and the image's
// top and side borders (surely background). `applyPersonMask` puts a mask into
// a photograph's alpha for the bake: 0 over the background, rising to 1 over a
// band inside the silhouette, so background colour never reaches a map.
#pragma once

#include "projection/view_projection.h"
#include "image/image.h"
#include "mesh/triangle_mesh.h"

#include <glm/glm.hpp>

#include <filesystem>
#include <optional>
#include <span>
#include <string>

namespace facestyler {

struct SegmentationSeeds {
  ViewProjection view;                 // how the head lies over the photograph
  const TriangleMesh* head = nullptr;  // calibrated skin (head and neck)
  // The inner face in this photograph (pixels), e.g. the landmarks' outline; empty: none.
  std::span<const glm::vec2> face;
  bool quick = false;        // a rough mask (one iteration at 200 pixels), e.g. to align a view before the real one
  float hairMargin = 0.12f;  // hair may reach this fraction of the head's image height (with the neck) beyond it
};

// Throws Error(InvalidInput) naming `photoName` if the result is empty or the whole image.
Image8 segmentPerson(const Image8& photo, const SegmentationSeeds& seeds, const std::string& photoName);

// Reads a mask and checks it against its photograph: its size, or its shape at
// another size (scale it to the photograph's), some person and some
// background. Throws Error naming the mask file.
Image8 loadPersonMask(const std::filesystem::path& path, int photoWidth, int photoHeight);

// Writes 0/255 grey (RGB, opaque) so it can be edited by hand.
void savePersonMask(const std::filesystem::path& path, const Image8& mask);

// Person value of a mask pixel, 0-1.
inline bool isPerson(const std::uint8_t* maskPixel) { return maskPixel[0] >= 128 && maskPixel[3] >= 128; }

// photo.alpha = clamp(distance inside the silhouette / band, 0, 1);
// `bandFraction` of the image height.
void applyPersonMask(Image8& photo, const Image8& mask, float bandFraction = 0.012f);

// True if some pixel is not opaque (the photograph carries a mask).
bool hasTransparency(const Image8& photo);

// Median sRGB colour (0-1) of the pixels `select` accepts that are fully the
// person (alpha 255); none if fewer than `minPixels`.
template <typename Select>
std::optional<glm::vec3> medianColour(const Image8& photo, Select select, size_t minPixels = 64);
std::optional<glm::vec3> medianOf(std::vector<glm::u8vec3>& pixels, size_t minPixels);

template <typename Select>
std::optional<glm::vec3> medianColour(const Image8& photo, Select select, size_t minPixels) {
  std::vector<glm::u8vec3> picked;
  for (int y = 0; y < photo.height; ++y)
    for (int x = 0; x < photo.width; ++x) {
      const std::uint8_t* p = photo.at(x, y);
      if (p[3] == 255 && select(x, y)) picked.push_back({p[0], p[1], p[2]});
    }
  return medianOf(picked, minPixels);
}

}  // namespace facestyler
