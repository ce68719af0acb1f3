#include "app.h"

#include "point_groups.h"

#include "core/error.h"
#include "gpu/context.h"
#include "gpu/upload.h"
#include "image/image_io.h"
#include "image/resample.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace facestyler::editor {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

constexpr int kPhotoTextureSide = 2048;  // photographs are shown at most this large

}  // namespace

EditorApp::EditorApp(gpu::Context& ctx, gpu::Instance& instance, UiRenderer& ui, const GenericHead& generic,
                     Document doc, AppOptions options)
    : ctx_(ctx),
      ui_(ui),
      generic_(generic),
      doc_(std::move(doc)),
      options_(std::move(options)),
      bakes_(instance, generic, options_.device,
             {options_.faceMapSize, options_.hairMapSize, options_.quickFaceMapSize, options_.quickHairMapSize,
              options_.quickPhotoSize, options_.fullPhotoSize}),
      head_(ctx) {
  if (options_.bakeOutput.empty())
    options_.bakeOutput = doc_.path().parent_path() / (doc_.path().stem().string() + "_head");
  syncPhotos();
  recalibrate();
  requestQuickBake();
}

EditorApp::~EditorApp() {
  ctx_.device().waitIdle();
  player_.reset();
}

size_t EditorApp::viewIndex(const std::string& name) const {
  const auto& views = doc_.project().views;
  for (size_t i = 0; i < views.size(); ++i)
    if (views[i].name == name) return i;
  throw Error(ErrorKind::InvalidInput, doc_.path().string() + ": no view named \"" + name + "\"");
}

// Photographs as textures, one per view; loaded again when a view's image changes.
void EditorApp::syncPhotos() {
  const auto& views = doc_.project().views;
  if (photos_.size() != views.size()) {
    ctx_.device().waitIdle();
    photos_.resize(views.size());
    canvases_.resize(views.size());
  }
  for (size_t i = 0; i < views.size(); ++i) {
    const std::string source = views[i].image ? doc_.resolve(*views[i].image).string() : std::string();
    Photo& p = photos_[i];
    if (p.source == source && (p.texture || source.empty())) continue;
    ctx_.device().waitIdle();
    p = Photo{};
    p.source = source;
    if (source.empty()) continue;
    try {
      ImageLimits enough;
      enough.enoughSide = kPhotoTextureSide;
      Image8 img = loadImage8(source, enough);
      const ImageInfo stored = probeImage(source);
      p.size = glm::vec2(float(stored.width), float(stored.height));  // the project's pixels
      img = boxDownsample(img, kPhotoTextureSide);
      for (size_t k = 3; k < img.pixels.size(); k += 4) img.pixels[k] = 255;
      p.image = gpu::uploadTexture(ctx_, img);
      p.texture = ui_.addTexture(p.image.view());
    } catch (const Error& e) {
      report(e.what());
    }
  }
  if (activeView_ >= views.size()) activeView_ = views.empty() ? 0 : views.size() - 1;
}

ViewCamera EditorApp::cameraOf(size_t view) const {
  const glm::vec2 size = photos_.at(view).size;
  return makeViewCamera(doc_.project().views.at(view), int(size.x), int(size.y));
}

bool EditorApp::visible(FdpId id) const {
  const bool hair = isHairPoint(id);
  if (hair ? !showHair_ : !showFace_) return false;
  if (groupFilter_ >= 0 && hideOthers_) {
    const auto& pts = pointGroups()[size_t(groupFilter_)].points;
    return std::find(pts.begin(), pts.end(), id) != pts.end();
  }
  return true;
}

// The calibrated mesh follows the points (the maps follow through their texture coordinates).
void EditorApp::recalibrate() {
  const auto t = Clock::now();
  try {
    const HeadBuild calibrated = [&] {
      try {
        return calibrateHead(generic_, doc_.fdp().points);
      } catch (const FeaturePointError& e) {  // the document's FDP file and the point's line
        throw featurePointErrorIn(e, doc_.fdp(), doc_.fdpPath().string());
      }
    }();
    timings_.calibrateMs.push_back(msSince(t));
    head_.setGeometry(calibrated.assets);
    if (!lastBuild_ && !genericEyes_) {  // the generic eye texture until a bake brings the iris
      head_.setMaps(calibrated.assets);
      genericEyes_ = true;
    }
    if (status_.starts_with("calibration: ")) status_.clear();
  } catch (const Error& e) {
    const std::string message = std::string("calibration: ") + e.what();
    if (message != status_) report(message);
  }
}

// The quick bake after each edit; its failure (an unreadable photograph) is in the status bar.
void EditorApp::requestQuickBake() {
  try {
    bakes_.quick(doc_);
  } catch (const Error& e) {
    report(e.what());
  }
}

void EditorApp::startFullBake() {
  try {
    bakes_.full(doc_, options_.bakeOutput);
    status_ = "baking into " + options_.bakeOutput.string();
  } catch (const Error& e) {
    report(e.what());
  }
}

void EditorApp::takeBakes() {
  std::optional<TakenBake> taken;
  try {
    taken = bakes_.take(doc_);
  } catch (const Error& e) {  // the refining bake could not start
    report(e.what());
    return;
  }
  if (!taken) return;
  BakeOutcome& done = taken->outcome;
  if (!done.baked) {
    lastBakeError_ = "bake: " + done.error;
    report(lastBakeError_);
    return;
  }
  lastBakeError_.clear();
  if (taken->quick) timings_.quickBakeMs.push_back(done.seconds * 1000.0);
  if (taken->refine) timings_.refineBakeMs.push_back(done.seconds * 1000.0);
  // The newest bake's maps are shown; the geometry stays the live one.
  if (taken->newest) {
    head_.setMaps(done.baked->build.assets);
    if (dragEndedAt_ != Clock::time_point{}) {
      if (taken->quick) timings_.dragEndToMapsMs.push_back(msSince(dragEndedAt_));
      if (taken->refine) {
        timings_.dragEndToFullMapsMs.push_back(msSince(dragEndedAt_));
        dragEndedAt_ = {};
      }
    }
    lastBuild_ = std::move(done.baked);
    mapDirty_ = true;
    playerStale_ = true;  // a playing head speaks with the new maps from the next frame
  }
  if (taken->full) {
    ++fullBakesDone_;
    char text[160];
    std::snprintf(text, sizeof text, "baked %zu files into %s in %.1f s", done.baked->written.size(),
                  options_.bakeOutput.string().c_str(), done.seconds);
    status_ = text;
  }
}

const char* toolName(Tool t) {
  static constexpr const char* kNames[] = {"move", "scale", "rotate"};  // in Tool's order
  return kNames[static_cast<size_t>(t)];
}

void EditorApp::beginDrag(size_t view) {
  dragView_ = view;
  const auto centre = selectionCentre(doc_.fdp().points, selection_, cameraOf(view));
  dragPivot_ = centre.value_or(glm::vec2(0.0f));
  doc_.beginGesture(std::string(toolName(tool_)) + " " + std::to_string(selection_.size()) + " point(s) in " +
                    doc_.project().views[view].name);
}

void EditorApp::dragTo(glm::vec2 totalPixels) {
  if (!dragView_) return;
  const auto t = Clock::now();
  const ViewCamera cam = cameraOf(*dragView_);
  ImageTransform transform;
  transform.pivot = dragPivot_;
  switch (tool_) {
    case Tool::Move: transform.translate = totalPixels; break;
    case Tool::Scale: transform.scale = std::exp(totalPixels.x / 200.0f); break;
    case Tool::Rotate: transform.rotate = -totalPixels.x / 200.0f; break;
  }
  const std::vector<FdpId> ids = selection_;
  const bool mirror = mirror_;
  doc_.updateGesture([&](DocumentState& s) { transformPoints(s.fdp.points, ids, cam, transform, mirror); });
  recalibrate();
  timings_.dragEventMs.push_back(msSince(t));
}

void EditorApp::endDrag() {
  if (!dragView_) return;
  dragView_.reset();
  const uint64_t before = doc_.history().pushes();
  doc_.endGesture();
  if (doc_.history().pushes() != before) {
    dragEndedAt_ = Clock::now();
    requestQuickBake();
  }
}

void EditorApp::undo() {
  if (!doc_.undo()) return;
  syncPhotos();
  recalibrate();
  requestQuickBake();
}

void EditorApp::redo() {
  if (!doc_.redo()) return;
  syncPhotos();
  recalibrate();
  requestQuickBake();
}

void EditorApp::report(const std::string& error) {
  status_ = error;
  std::fprintf(stderr, "facestyler-editor: %s\n", error.c_str());
}

void EditorApp::saveAs(const std::filesystem::path& path) {
  try {
    doc_.saveAs(path);
    status_ = "saved " + doc_.path().string();
  } catch (const Error& e) {
    report(e.what());
  }
}

void EditorApp::save() {
  try {
    doc_.save();
    status_ = "saved " + doc_.path().string();
  } catch (const Error& e) {
    report(e.what());
  }
}

void EditorApp::frame() {
  takeBakes();
  shortcuts();
  menuBar();
  pointsPanel();
  viewsPanel();
  headPanel();
  statusBar();
  helpWindow();
  popups();
}

}  // namespace facestyler::editor
