#include "reenact_measure.h"

#include "core/error.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>

namespace facestyler::bench {

namespace {

cv::Mat matOf(const Image8& image) {
  return cv::Mat(image.height, image.width, CV_8UC4, const_cast<uint8_t*>(image.pixels.data()));
}

}  // namespace

std::vector<uint8_t> faceRegion(int width, int height, const Landmarks68& lm, const Image8* silhouette,
                                float dilation) {
  std::vector<cv::Point2f> points;
  for (const glm::vec2& p : lm) points.emplace_back(p.x, p.y);
  std::vector<cv::Point2f> hull;
  cv::convexHull(points, hull);
  std::vector<cv::Point> polygon;
  polygon.reserve(hull.size());
  for (const cv::Point2f& p : hull) polygon.emplace_back(int(std::lround(p.x)), int(std::lround(p.y)));
  cv::Mat mask = cv::Mat::zeros(height, width, CV_8U);
  cv::fillConvexPoly(mask, polygon, cv::Scalar(255));
  const float iod = glm::length(0.5f * (lm[42] + lm[45]) - 0.5f * (lm[36] + lm[39]));
  const int r = std::max(1, int(std::lround(dilation * iod)));
  cv::dilate(mask, mask, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));
  std::vector<uint8_t> out(size_t(width) * size_t(height));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      bool in = mask.at<uint8_t>(y, x) != 0;
      if (in && silhouette && silhouette->width == width && silhouette->height == height)
        in = silhouette->at(x, y)[3] > 127;
      out[size_t(y) * size_t(width) + size_t(x)] = in ? 1 : 0;
    }
  return out;
}

RegionFigures compareInRegion(const Image8& real, const Image8& ours, const std::vector<uint8_t>& region) {
  if (real.width != ours.width || real.height != ours.height ||
      region.size() != size_t(real.width) * size_t(real.height))
    throw Error(ErrorKind::InvalidInput, "reenactment figures: the images and the region differ in size");
  RegionFigures f;
  glm::ivec4 box(real.width, real.height, 0, 0);
  double se = 0.0;
  for (int y = 0; y < real.height; ++y)
    for (int x = 0; x < real.width; ++x) {
      if (!region[size_t(y) * size_t(real.width) + size_t(x)]) continue;
      ++f.pixels;
      box = glm::ivec4(std::min(box.x, x), std::min(box.y, y), std::max(box.z, x + 1), std::max(box.w, y + 1));
      for (int c = 0; c < 3; ++c) {
        const double d = double(real.at(x, y)[c]) - double(ours.at(x, y)[c]);
        se += d * d;
      }
    }
  if (!f.pixels) throw Error(ErrorKind::InvalidInput, "reenactment figures: the face region is empty");
  const double mse = se / (3.0 * double(f.pixels));
  f.psnr = mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : 99.0;
  f.box = box;
  // SSIM (Wang et al. 2004: 11x11 Gaussian windows, sigma 1.5) over the box,
  // the pixels outside the region taken from the real frame in both.
  const cv::Rect rect(box.x, box.y, box.z - box.x, box.w - box.y);
  cv::Mat a, b;
  cv::cvtColor(matOf(real)(rect), a, cv::COLOR_RGBA2RGB);
  cv::cvtColor(matOf(ours)(rect), b, cv::COLOR_RGBA2RGB);
  for (int y = 0; y < rect.height; ++y)
    for (int x = 0; x < rect.width; ++x)
      if (!region[size_t(y + rect.y) * size_t(real.width) + size_t(x + rect.x)])
        b.at<cv::Vec3b>(y, x) = a.at<cv::Vec3b>(y, x);
  a.convertTo(a, CV_64F);
  b.convertTo(b, CV_64F);
  const double c1 = std::pow(0.01 * 255, 2), c2 = std::pow(0.03 * 255, 2);
  auto blur = [](const cv::Mat& m) {
    cv::Mat out;
    cv::GaussianBlur(m, out, cv::Size(11, 11), 1.5);
    return out;
  };
  const cv::Mat mu1 = blur(a), mu2 = blur(b);
  const cv::Mat mu11 = mu1.mul(mu1), mu22 = mu2.mul(mu2), mu12 = mu1.mul(mu2);
  const cv::Mat s11 = blur(a.mul(a)) - mu11, s22 = blur(b.mul(b)) - mu22, s12 = blur(a.mul(b)) - mu12;
  const cv::Scalar k1 = cv::Scalar::all(c1), k2 = cv::Scalar::all(c2);
  cv::Mat num = (2 * mu12 + k1).mul(2 * s12 + k2), den = (mu11 + mu22 + k1).mul(s11 + s22 + k2);
  cv::Mat map;
  cv::divide(num, den, map);
  const cv::Scalar m = cv::mean(map);
  f.ssim = (m[0] + m[1] + m[2]) / 3.0;
  return f;
}

Image8 compositeOver(const Image8& render, const Image8& background) {
  Image8 out = background;
  for (size_t i = 0; i + 3 < out.pixels.size() && i + 3 < render.pixels.size(); i += 4) {
    const int a = render.pixels[i + 3];
    for (int c = 0; c < 3; ++c)
      out.pixels[i + size_t(c)] =
          uint8_t((render.pixels[i + size_t(c)] * a + background.pixels[i + size_t(c)] * (255 - a) + 127) / 255);
    out.pixels[i + 3] = 255;
  }
  return out;
}

Image8 similarityWarp(const Image8& image, const Landmarks68& from, const Landmarks68& to) {
  std::vector<cv::Point2f> a, b;
  for (size_t i = 0; i < from.size(); ++i) {
    a.emplace_back(from[i].x, from[i].y);
    b.emplace_back(to[i].x, to[i].y);
  }
  const cv::Mat m = cv::estimateAffinePartial2D(a, b, cv::noArray(), cv::LMEDS);
  Image8 out(image.width, image.height);
  if (m.empty()) return image;
  cv::Mat dst = matOf(out);
  cv::warpAffine(matOf(image), dst, m, dst.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

Image8 differenceImage(const Image8& a, const Image8& b) {
  Image8 out(a.width, a.height);
  for (size_t i = 0; i + 3 < out.pixels.size() && i < b.pixels.size(); i += 4) {
    for (int c = 0; c < 3; ++c)
      out.pixels[i + size_t(c)] =
          uint8_t(std::min(255, 4 * std::abs(int(a.pixels[i + size_t(c)]) - int(b.pixels[i + size_t(c)]))));
    out.pixels[i + 3] = 255;
  }
  return out;
}

}  // namespace facestyler::bench
