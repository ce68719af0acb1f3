#include "track/internal/face_tracker.h"

#include "core/error.h"

#include <algorithm>
#include <cmath>

namespace facestyler {

namespace {

// The extent of the inner face (brows, eyes, nose, mouth: landmarks 17-67),
// steadier than the jaw's outline, which slides as the head turns.
glm::vec4 extentOf(const Landmarks68& points) {
  glm::vec2 lo = points[17], hi = points[17];
  for (size_t i = 17; i < points.size(); ++i) {
    lo = glm::min(lo, points[i]);
    hi = glm::max(hi, points[i]);
  }
  return {lo.x, lo.y, hi.x, hi.y};
}

float overlap(const glm::vec4& a, const glm::vec4& b) {
  const float w = std::max(0.0f, std::min(a.z, b.z) - std::max(a.x, b.x));
  const float h = std::max(0.0f, std::min(a.w, b.w) - std::max(a.y, b.y));
  const float inter = w * h;
  const float areaA = (a.z - a.x) * (a.w - a.y), areaB = (b.z - b.x) * (b.w - b.y);
  return inter / std::max(areaA + areaB - inter, 1e-6f);
}

glm::vec2 centreOf(const glm::vec4& b) { return {0.5f * (b.x + b.z), 0.5f * (b.y + b.w)}; }
float sizeOf(const glm::vec4& b) { return std::max(b.z - b.x, b.w - b.y); }

}  // namespace

FaceTracker::FaceTracker(LandmarkModel& model, const TrackerOptions& options) : model_(model), options_(options) {}

void FaceTracker::markLost() { tracking_ = false; }

glm::vec4 FaceTracker::boxOf(const Landmarks68& points) const {
  // The box the detector would draw round these landmarks (learnt on the
  // frames it ran on), so the predictor sees what it was trained on.
  const glm::vec4 e = extentOf(points);
  const float w = e.z - e.x, h = e.w - e.y;
  const glm::vec4& k = boxFromLandmarks_;
  const float x = e.x + k.x * w, y = e.y + k.y * h;
  return {x, y, x + k.z * w, y + k.w * h};
}

void FaceTracker::learnBox(const glm::vec4& box, const Landmarks68& points) {
  const glm::vec4 e = extentOf(points);
  const float w = std::max(e.z - e.x, 1.0f), h = std::max(e.w - e.y, 1.0f);
  boxFromLandmarks_ = {(box.x - e.x) / w, (box.y - e.y) / h, (box.z - box.x) / w, (box.w - box.y) / h};
}

std::optional<DetectedFace> FaceTracker::acquire(const GreyImage& frame, const std::string& source, int& faces) {
  ++detections_;
  std::vector<DetectedFace> found = model_.detect(frame);
  if (found.empty() && std::max(frame.width, frame.height) < 1000) found = model_.detect(frame, std::nullopt, true);
  faces = int(found.size());
  if (found.empty()) return std::nullopt;
  if (!everFound_) {
    firstFaces_ = int(found.size());
    size_t chosen = 0;
    if (options_.face) {
      if (*options_.face < 1 || size_t(*options_.face) > found.size())
        throwFileError(ErrorKind::InvalidInput, source,
                       "face " + std::to_string(*options_.face) + " asked for, but the first frame with faces holds " +
                           std::to_string(found.size()) + " (numbered left to right from 1)");
      chosen = size_t(*options_.face - 1);
    } else {
      double best = 0.0;
      for (const DetectedFace& f : found) best = std::max(best, f.confidence);
      float area = -1.0f;
      for (size_t i = 0; i < found.size(); ++i) {
        const float a = (found[i].box.z - found[i].box.x) * (found[i].box.w - found[i].box.y);
        if (found[i].confidence >= 0.5 * best && a > area) {
          area = a;
          chosen = i;
        }
      }
    }
    return found[chosen];
  }
  // Found again: the face nearest where the followed one was last seen, if
  // near enough to be it (within two of its sizes, and of a like size).
  const glm::vec2 c = centreOf(lastBox_);
  const float s = sizeOf(lastBox_);
  std::optional<DetectedFace> best;
  float bestDistance = 2.0f * s;
  for (const DetectedFace& f : found) {
    const float d = glm::length(centreOf(f.box) - c);
    const float ratio = sizeOf(f.box) / std::max(s, 1.0f);
    if (d < bestDistance && ratio > 0.5f && ratio < 2.0f) {
      bestDistance = d;
      best = f;
    }
  }
  // One face in view where one was at the start: the person moved (with others about, a lone
  // face far from where the followed one was may be another person's).
  if (!best && found.size() == 1 && firstFaces_ == 1) best = found.front();
  return best;
}

TrackedFace FaceTracker::next(const GreyImage& frame, const std::string& source) {
  TrackedFace out;
  if (tracking_) {
    glm::vec4 box = boxOf(last_);
    if (++sinceCheck_ >= options_.checkEvery) {
      sinceCheck_ = 0;
      // A look for the face near where it is, at little cost: where the
      // detector finds it, its box re-anchors the track (no drift); a turned
      // head it cannot find goes on from the landmarks.
      const glm::vec2 c = centreOf(box);
      const float r = 0.9f * sizeOf(box);
      const std::vector<DetectedFace> near = model_.detect(frame, glm::vec4(c.x - r, c.y - r, c.x + r, c.y + r));
      const DetectedFace* match = nullptr;
      for (const DetectedFace& f : near)
        if (overlap(f.box, box) > 0.3f) match = &f;
      if (match) {
        failedChecks_ = 0;
        box = match->box;
      } else {
        ++failedChecks_;
      }
    }
    // One pass: a second from the first pass's own box changes no figure of
    // the round trip (docs/guide/track.md).
    out.points = model_.landmarks(frame, box);
    out.box = boxOf(out.points);
    out.found = true;
  }
  if (!tracking_) {
    int faces = 0;
    const std::optional<DetectedFace> face = acquire(frame, source, faces);
    out.detected = true;
    out.faces = faces;
    if (!face) return out;
    out.points = model_.landmarks(frame, face->box);
    learnBox(face->box, out.points);
    out.box = face->box;
    out.found = true;
    out.foundAgain = everFound_;
    everFound_ = true;
    tracking_ = true;
    failedChecks_ = 0;
    sinceCheck_ = 0;
  }
  last_ = out.points;
  lastBox_ = out.box;
  return out;
}

}  // namespace facestyler
