#include "segment/person_mask.h"

#include "core/error.h"
#include "image/image_io.h"
#include "segment/internal/head_raster.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace facestyler {
namespace {

using segment_detail::disc;
using segment_detail::rasterizeMesh;

cv::Mat wrap(const Image8& img) {
  return cv::Mat(img.height, img.width, CV_8UC4, const_cast<std::uint8_t*>(img.pixels.data()));
}

// Where GrabCut looks: the head's outline at full size tells where, and the
// region around it is worked on at a size of about 300 pixels a side (its
// colour models need no more; a megapixel photograph takes a fraction of a
// second).
struct WorkRegion {
  cv::Rect roi;         // in the photograph
  float margin = 0.0f;  // the hair margin, pixels of the photograph
  float scale = 1.0f;   // working size / the region's
  int sw = 0, sh = 0;   // the working size
};

WorkRegion workRegion(const Image8& photo, const SegmentationSeeds& seeds, const std::string& photoName) {
  const float coarse = std::min(1.0f, 1024.0f / float(std::max(photo.width, photo.height)));
  const glm::vec2 photoSize(float(photo.width), float(photo.height));
  const cv::Mat outline =
      rasterizeMesh(*seeds.head, seeds.view, photoSize,
                    cv::Size(std::max(1, int(photoSize.x * coarse)), std::max(1, int(photoSize.y * coarse))),
                    glm::vec2(0.0f), glm::vec2(coarse));
  if (cv::countNonZero(outline) == 0)
    throwFileError(ErrorKind::InvalidInput, photoName, "the head does not project into the photograph");
  const cv::Rect headBox = cv::boundingRect(outline);
  const float headHeight = float(headBox.height) / coarse;  // pixels of the photograph
  WorkRegion w;
  w.margin = seeds.hairMargin * headHeight;
  // Region of interest: the head and its hair margin, twice over, clipped to the photograph.
  const int x0 = std::max(0, int(float(headBox.x) / coarse - 2.0f * w.margin));
  const int y0 = std::max(0, int(float(headBox.y) / coarse - 2.0f * w.margin));
  const int x1 = std::min(photo.width, int(float(headBox.x + headBox.width) / coarse + 2.0f * w.margin));
  const int y1 = std::min(photo.height, int(float(headBox.y + headBox.height) / coarse + 0.5f * w.margin));
  w.roi = cv::Rect(x0, y0, std::max(1, x1 - x0), std::max(1, y1 - y0));
  w.scale = std::min(1.0f, (seeds.quick ? 200.0f : 300.0f) / float(std::max(w.roi.width, w.roi.height)));
  w.sw = std::max(8, int(std::lround(float(w.roi.width) * w.scale)));
  w.sh = std::max(8, int(std::lround(float(w.roi.height) * w.scale)));
  return w;
}

// GrabCut's seeds at the working size, from the projected head: `core`
// receives what is surely the person.
cv::Mat seedMask(const Image8& photo, const SegmentationSeeds& seeds, const WorkRegion& w, cv::Mat& core) {
  const int sw = w.sw, sh = w.sh;
  const cv::Rect& roi = w.roi;
  const glm::vec2 photoSize(float(photo.width), float(photo.height));
  const cv::Mat head =
      rasterizeMesh(*seeds.head, seeds.view, photoSize, cv::Size(sw, sh), glm::vec2(float(roi.x), float(roi.y)),
                    glm::vec2(float(sw) / float(roi.width), float(sh) / float(roi.height)));
  const cv::Rect box = cv::boundingRect(head);
  const int m = std::max(2, int(std::lround(w.margin * w.scale)));
  cv::Mat mask(sh, sw, CV_8U, cv::Scalar(cv::GC_BGD));
  // Probably the person: the head and, above the ears' bottom, a hair margin
  // around it; below, a narrow margin (neck, collar).
  cv::Mat around, near;
  cv::dilate(head, around, disc(m));
  cv::dilate(head, near, disc(std::max(1, m / 6)));
  const int earLine = std::clamp(box.y + int(0.62f * float(box.height)), 0, sh);
  near(cv::Rect(0, 0, sw, earLine)).setTo(0);
  around(cv::Rect(0, earLine, sw, sh - earLine)).setTo(0);
  cv::Mat probable = around | near;
  // Probably background: a band beyond that; surely background further out.
  cv::Mat band;
  cv::dilate(probable, band, disc(2 * m));
  mask.setTo(cv::GC_PR_BGD, band);
  mask.setTo(cv::GC_PR_FGD, probable);
  // Surely the person: the head well inside its outline, and the inner face.
  cv::erode(head, core, disc(std::max(1, m / 3)));
  mask.setTo(cv::GC_FGD, core);
  if (seeds.face.size() >= 3) {
    std::vector<cv::Point> poly;
    for (const glm::vec2& p : seeds.face)
      poly.emplace_back(int(std::lround((p.x - float(roi.x)) * w.scale)),
                        int(std::lround((p.y - float(roi.y)) * w.scale)));
    std::vector<cv::Point> hull;
    cv::convexHull(poly, hull);
    cv::fillConvexPoly(mask, hull, cv::Scalar(cv::GC_FGD));
    cv::fillConvexPoly(core, hull, cv::Scalar(255));
  }
  // The region's top and side borders are background unless the photograph ends there.
  const int border = std::max(1, sw / 100);
  cv::Mat edge = cv::Mat::zeros(sh, sw, CV_8U);
  if (roi.y > 0) edge(cv::Rect(0, 0, sw, border)).setTo(255);
  if (roi.x > 0) edge(cv::Rect(0, 0, border, sh)).setTo(255);
  if (roi.x + roi.width < photo.width) edge(cv::Rect(sw - border, 0, border, sh)).setTo(255);
  mask.setTo(cv::GC_BGD, edge & (core == 0));
  return mask;
}

// GrabCut's person: the part connected to the head, small gaps and holes closed.
cv::Mat keepPerson(const cv::Mat& mask, const cv::Mat& core) {
  cv::Mat person = (mask == cv::GC_FGD) | (mask == cv::GC_PR_FGD);
  cv::morphologyEx(person, person, cv::MORPH_CLOSE, disc(2));
  cv::Mat labels;
  const int n = cv::connectedComponents(person, labels, 8, CV_32S);
  if (n > 2) {
    std::vector<int> overlap(size_t(n), 0);
    for (int y = 0; y < person.rows; ++y)
      for (int x = 0; x < person.cols; ++x)
        if (core.at<uchar>(y, x)) ++overlap[size_t(labels.at<int>(y, x))];
    overlap[0] = -1;
    const int keep = int(std::max_element(overlap.begin(), overlap.end()) - overlap.begin());
    person = labels == keep;
  }
  // Holes inside the person (a highlight read as background) are the person.
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(person.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  person.setTo(0);
  cv::drawContours(person, contours, -1, cv::Scalar(255), cv::FILLED);
  return person;
}

}  // namespace

Image8 segmentPerson(const Image8& photo, const SegmentationSeeds& seeds, const std::string& photoName) {
  if (photo.empty() || !seeds.head) throw Error(ErrorKind::InvalidInput, "segmentation: no photograph or head");
  const WorkRegion w = workRegion(photo, seeds, photoName);
  const cv::Rect& roi = w.roi;
  cv::Mat small, bgr;
  cv::resize(wrap(photo)(roi), small, cv::Size(w.sw, w.sh), 0, 0, cv::INTER_AREA);
  cv::cvtColor(small, bgr, cv::COLOR_RGBA2BGR);
  cv::Mat core;
  cv::Mat mask = seedMask(photo, seeds, w, core);
  cv::Mat bgModel, fgModel;
  try {
    cv::grabCut(bgr, mask, cv::Rect(), bgModel, fgModel, seeds.quick ? 1 : 3, cv::GC_INIT_WITH_MASK);
  } catch (const cv::Exception& e) {
    throwFileError(ErrorKind::InvalidInput, photoName, std::string("segmentation failed: ") + e.what());
  }
  const cv::Mat person = keepPerson(mask, core);
  // The silhouette scaled back up.
  cv::Mat full;
  cv::resize(person, full, roi.size(), 0, 0, cv::INTER_LINEAR);
  Image8 out(photo.width, photo.height, 0);
  for (size_t i = 3; i < out.pixels.size(); i += 4) out.pixels[i] = 255;
  size_t on = 0;
  for (int y = 0; y < roi.height; ++y) {
    const uchar* row = full.ptr<uchar>(y);
    for (int x = 0; x < roi.width; ++x) {
      if (row[x] < 128) continue;
      ++on;
      uint8_t* p = out.at(roi.x + x, roi.y + y);
      p[0] = p[1] = p[2] = 255;
    }
  }
  if (on == 0) throwFileError(ErrorKind::InvalidInput, photoName, "segmentation found no person");
  if (on == size_t(photo.width) * size_t(photo.height))
    throwFileError(ErrorKind::InvalidInput, photoName, "segmentation found no background");
  return out;
}

Image8 loadPersonMask(const std::filesystem::path& path, int photoWidth, int photoHeight) {
  Image8 m = loadImage8(path);
  // The photograph's size, or its shape at another size (to a pixel of the
  // mask's): init writes the mask of a huge photograph at the size it read.
  const double widthForShape = double(photoWidth) * double(m.height) / double(photoHeight);
  if ((m.width != photoWidth || m.height != photoHeight) && std::abs(double(m.width) - widthForShape) > 1.0)
    throwFileError(ErrorKind::InvalidInput, path.string(),
                   "mask is " + std::to_string(m.width) + "x" + std::to_string(m.height) + ", its photograph " +
                       std::to_string(photoWidth) + "x" + std::to_string(photoHeight) + " (another shape)");
  size_t on = 0;
  for (size_t i = 0; i < m.pixels.size(); i += 4) on += isPerson(&m.pixels[i]);
  if (on == 0) throwFileError(ErrorKind::InvalidInput, path.string(), "mask is empty (no pixel is the person)");
  if (on == m.pixels.size() / 4)
    throwFileError(ErrorKind::InvalidInput, path.string(), "mask is all foreground (no pixel is background)");
  return m;
}

void savePersonMask(const std::filesystem::path& path, const Image8& mask) { saveImage(path, mask); }

void applyPersonMask(Image8& photo, const Image8& mask, float bandFraction) {
  if (mask.width != photo.width || mask.height != photo.height)
    throw Error(ErrorKind::InvalidInput, "mask and photograph differ in size");
  cv::Mat binary(photo.height, photo.width, CV_8U);
  for (int y = 0; y < photo.height; ++y)
    for (int x = 0; x < photo.width; ++x) binary.at<uchar>(y, x) = isPerson(mask.at(x, y)) ? 255 : 0;
  cv::Mat dist;
  cv::distanceTransform(binary, dist, cv::DIST_L2, 3);
  const float band = std::max(1.0f, bandFraction * float(photo.height));
  for (int y = 0; y < photo.height; ++y) {
    const float* row = dist.ptr<float>(y);
    for (int x = 0; x < photo.width; ++x)
      photo.at(x, y)[3] = uint8_t(std::lround(255.0f * std::clamp(row[x] / band, 0.0f, 1.0f)));
  }
}

bool hasTransparency(const Image8& photo) {
  for (size_t i = 3; i < photo.pixels.size(); i += 4)
    if (photo.pixels[i] != 255) return true;
  return false;
}

std::optional<glm::vec3> medianOf(std::vector<glm::u8vec3>& pixels, size_t minPixels) {
  if (pixels.size() < std::max<size_t>(minPixels, 1)) return std::nullopt;
  glm::vec3 out;
  for (int c = 0; c < 3; ++c) {
    auto mid = pixels.begin() + std::ptrdiff_t(pixels.size() / 2);
    std::nth_element(pixels.begin(), mid, pixels.end(), [c](auto& a, auto& b) { return a[c] < b[c]; });
    out[c] = float((*mid)[c]) / 255.0f;
  }
  return out;
}

}  // namespace facestyler
