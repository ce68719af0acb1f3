// Self-reenactment measured the way the field measures head avatars (the
// tracking issue): a render of the head at a tracked frame's pose against the
// real frame, inside the face region only — PSNR, and SSIM over the region's
// box with the pixels outside the region the same in both — and the 2-D
// baseline a flat method gets for free (the reference frame as it is, or
// warped by the similarity that best maps its landmarks onto the frame's).
#pragma once

#include "image/image.h"
#include "track/fap_fit.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace facestyler::bench {

// The face region, one byte a pixel (non-zero inside): the 68 landmarks'
// convex hull, dilated by `dilation` inter-ocular distances, and where
// `silhouette` is given, only where its alpha is over half.
std::vector<uint8_t> faceRegion(int width, int height, const Landmarks68& landmarks, const Image8* silhouette,
                                float dilation = 0.2f);

struct RegionFigures {
  double psnr = 0.0, ssim = 0.0;
  size_t pixels = 0;
  glm::ivec4 box{0};  // x0, y0, x1, y1 (exclusive)
};
// Throws Error(InvalidInput) for images of different sizes or an empty region.
RegionFigures compareInRegion(const Image8& real, const Image8& ours, const std::vector<uint8_t>& region);

// `render` (alpha = its coverage) over `background`, opaque.
Image8 compositeOver(const Image8& render, const Image8& background);

// `image` warped by the 2-D similarity (rotation, uniform scale, shift) that
// best maps `from` onto `to` (least squares over the 68 landmarks).
Image8 similarityWarp(const Image8& image, const Landmarks68& from, const Landmarks68& to);

// |a - b| x4, opaque (contact sheets).
Image8 differenceImage(const Image8& a, const Image8& b);

}  // namespace facestyler::bench
