#include "segment/body_mask.h"

#include "segment/internal/head_raster.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace facestyler {

using segment_detail::disc;

Image8 segmentBody(const Image8& photo, const TriangleMesh& bust, const ViewProjection& view) {
  if (photo.empty() || bust.vertices.empty()) return {};
  const glm::vec2 size(float(photo.width), float(photo.height));
  const cv::Mat full = segment_detail::rasterizeMesh(bust, view, size, cv::Size(photo.width, photo.height));
  cv::Mat head(photo.height, photo.width, CV_8U);
  for (int y = 0; y < photo.height; ++y)
    for (int x = 0; x < photo.width; ++x) head.at<uchar>(y, x) = photo.at(x, y)[3] >= 128 ? 255 : 0;
  if (cv::countNonZero(full) == 0 || cv::countNonZero(head) == 0) return {};
  const cv::Rect headBox = cv::boundingRect(head), bustBox = cv::boundingRect(full);
  // The region: the head and the bust, a head's width wider each side, down to the photograph's foot.
  const int wide = headBox.width;
  const int x0 = std::max(0, std::min(headBox.x, bustBox.x) - wide);
  const int x1 = std::min(photo.width, std::max(headBox.x + headBox.width, bustBox.x + bustBox.width) + wide);
  const int y0 = headBox.y, y1 = photo.height;
  const cv::Rect roi(x0, y0, std::max(1, x1 - x0), std::max(1, y1 - y0));
  const float scale = std::min(1.0f, 200.0f / float(std::max(roi.width, roi.height)));
  const int sw = std::max(8, int(std::lround(float(roi.width) * scale)));
  const int sh = std::max(8, int(std::lround(float(roi.height) * scale)));
  cv::Mat rgba(photo.height, photo.width, CV_8UC4, const_cast<uint8_t*>(photo.pixels.data()));
  cv::Mat small, bgr, headSmall, bustSmall;
  cv::resize(rgba(roi), small, cv::Size(sw, sh), 0, 0, cv::INTER_AREA);
  cv::cvtColor(small, bgr, cv::COLOR_RGBA2BGR);
  cv::resize(head(roi), headSmall, cv::Size(sw, sh), 0, 0, cv::INTER_NEAREST);
  cv::resize(full(roi), bustSmall, cv::Size(sw, sh), 0, 0, cv::INTER_NEAREST);
  cv::Mat mask(sh, sw, CV_8U, cv::Scalar(cv::GC_PR_BGD));
  cv::Mat probable;
  cv::dilate(bustSmall, probable, disc(std::max(1, sw / 30)));
  mask.setTo(cv::GC_PR_FGD, probable);
  // Surely the person: the head, and the bust's middle third under the chin.
  cv::Mat core;
  cv::erode(headSmall, core, disc(2));
  mask.setTo(cv::GC_FGD, core);
  const cv::Rect bs = cv::boundingRect(bustSmall);
  if (bs.width > 6 && bs.height > 6) {
    cv::Mat middle = cv::Mat::zeros(sh, sw, CV_8U);
    middle(cv::Rect(bs.x + bs.width / 3, bs.y, std::max(1, bs.width / 3), bs.height)).setTo(255);
    cv::Mat bustCore;
    cv::erode(bustSmall, bustCore, disc(3));
    mask.setTo(cv::GC_FGD, middle & bustCore);
  }
  // Surely background: the region's sides above the bust's top, unless the photograph ends there.
  const int shoulderLine = std::clamp(bs.y, 0, sh);
  const int border = std::max(1, sw / 40);
  if (roi.x > 0) mask(cv::Rect(0, 0, border, shoulderLine)).setTo(cv::GC_BGD);
  if (roi.x + roi.width < photo.width) mask(cv::Rect(sw - border, 0, border, shoulderLine)).setTo(cv::GC_BGD);
  cv::Mat bgModel, fgModel;
  cv::setRNGSeed(1);  // GrabCut's models start from k-means: the same mask for the same photograph, in any program
  try {
    cv::grabCut(bgr, mask, cv::Rect(), bgModel, fgModel, 3, cv::GC_INIT_WITH_MASK);
  } catch (const cv::Exception&) {
    return {};
  }
  cv::Mat person = (mask == cv::GC_FGD) | (mask == cv::GC_PR_FGD);
  cv::morphologyEx(person, person, cv::MORPH_CLOSE, disc(2));
  // The part connected to the head, holes filled.
  cv::Mat labels;
  const int n = cv::connectedComponents(person, labels, 8, CV_32S);
  if (n > 2) {
    std::vector<int> overlap(size_t(n), 0);
    for (int y = 0; y < sh; ++y)
      for (int x = 0; x < sw; ++x)
        if (core.at<uchar>(y, x)) ++overlap[size_t(labels.at<int>(y, x))];
    overlap[0] = -1;
    person = labels == int(std::max_element(overlap.begin(), overlap.end()) - overlap.begin());
  }
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(person.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  person.setTo(0);
  cv::drawContours(person, contours, -1, cv::Scalar(255), cv::FILLED);
  cv::Mat big;
  cv::resize(person, big, roi.size(), 0, 0, cv::INTER_LINEAR);
  Image8 out(photo.width, photo.height, 0);
  for (int y = 0; y < photo.height; ++y)
    for (int x = 0; x < photo.width; ++x) {
      const bool inRoi = roi.contains(cv::Point(x, y));
      const bool on = head.at<uchar>(y, x) || (inRoi && big.at<uchar>(y - roi.y, x - roi.x) >= 128);
      uint8_t* p = out.at(x, y);
      p[0] = p[1] = p[2] = on ? 255 : 0;
      p[3] = 255;
    }
  return out;
}

int personWidthAt(const Image8& mask, int x, int y) {
  if (y < 0 || y >= mask.height || x < 0 || x >= mask.width || mask.at(x, y)[0] < 128) return 0;
  int left = x, right = x;
  while (left > 0 && mask.at(left - 1, y)[0] >= 128) --left;
  while (right + 1 < mask.width && mask.at(right + 1, y)[0] >= 128) ++right;
  return right - left + 1;
}

}  // namespace facestyler

#include <opencv2/photo.hpp>

namespace facestyler {

Image8 removePerson(const Image8& photo, const Image8& mask, int maxSide) {
  if (photo.empty() || mask.width != photo.width || mask.height != photo.height) return {};
  const float scale = std::min(1.0f, float(maxSide) / float(std::max(photo.width, photo.height)));
  const int w = std::max(1, int(std::lround(float(photo.width) * scale)));
  const int h = std::max(1, int(std::lround(float(photo.height) * scale)));
  cv::Mat rgba(photo.height, photo.width, CV_8UC4, const_cast<uint8_t*>(photo.pixels.data()));
  cv::Mat m(mask.height, mask.width, CV_8UC4, const_cast<uint8_t*>(mask.pixels.data()));
  cv::Mat rgb, hole, out;
  cv::cvtColor(rgba, rgb, cv::COLOR_RGBA2RGB);
  std::vector<cv::Mat> channels;
  cv::split(m, channels);
  hole = channels[0] >= 128;
  // Inpainted at up to 400 pixels (it is blurred behind the head), then laid
  // under the photograph's own background at the output size.
  const float work = std::min(1.0f, 400.0f / float(std::max(photo.width, photo.height)));
  const cv::Size ws(std::max(1, int(float(photo.width) * work)), std::max(1, int(float(photo.height) * work)));
  cv::Mat smallRgb, smallHole, filled;
  cv::resize(rgb, smallRgb, ws, 0, 0, cv::INTER_AREA);
  cv::resize(hole, smallHole, ws, 0, 0, cv::INTER_NEAREST);
  const int grow = std::max(2, ws.width / 40);
  cv::dilate(smallHole, smallHole, disc(grow));
  cv::inpaint(smallRgb, smallHole, filled, 5.0, cv::INPAINT_TELEA);
  cv::Mat filledBig, holeBig, rgbOut;
  cv::resize(filled, filledBig, cv::Size(w, h), 0, 0, cv::INTER_LINEAR);
  cv::resize(smallHole, holeBig, cv::Size(w, h), 0, 0, cv::INTER_LINEAR);
  cv::resize(rgb, rgbOut, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  filledBig.copyTo(rgbOut, holeBig >= 128);
  Image8 result(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const cv::Vec3b c = rgbOut.at<cv::Vec3b>(y, x);
      uint8_t* p = result.at(x, y);
      p[0] = c[0];
      p[1] = c[1];
      p[2] = c[2];
      p[3] = 255;
    }
  return result;
}

}  // namespace facestyler
