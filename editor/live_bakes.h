// The editor's bakes: after each edit a quick one (small maps from small
// photographs), then a full-size one that refines it, and "Bake" (written as
// `facestyler bake` writes); all on one worker thread and device (BakeWorker),
// numbered in the order asked, the newest the one shown. The photographs are
// decoded once per set of images and masks at each size.
#pragma once

#include "bake_worker.h"
#include "document.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>

namespace facestyler::editor {

struct LiveBakeSizes {
  uint32_t faceMapSize, hairMapSize;  // the full bake ("Bake", outputs) and the refining one
  uint32_t quickFaceMapSize, quickHairMapSize, quickPhotoSize;
  uint32_t fullPhotoSize;
};

// A finished bake and what it was for.
struct TakenBake {
  BakeOutcome outcome;
  bool quick = false, refine = false, full = false;
  bool newest = false;  // no later bake has been shown: its maps are the best there are
};

class LiveBakes {
public:
  LiveBakes(gpu::Instance& instance, const GenericHead& generic, const std::string& device, LiveBakeSizes sizes);
  ~LiveBakes();  // joins the worker
  LiveBakes(const LiveBakes&) = delete;
  LiveBakes& operator=(const LiveBakes&) = delete;

  // Each throws Error when the document's photographs cannot be read.
  void quick(const Document& doc);
  void refine(const Document& doc);
  void full(const Document& doc, const std::filesystem::path& out);

  // A finished bake, once; a quick one of the newest points is refined at full size (unless newer points wait).
  std::optional<TakenBake> take(const Document& doc);

  bool busy() const { return worker_->busy(); }
  bool fullRunning() const { return fullId_ != 0; }
  // A quick or refining bake not finished yet: new maps are on their way.
  bool mapsPending() const { return std::max(quickId_, refineId_) > settledId_; }
  std::pair<std::string, double> progress() const { return worker_->progress(); }
  uint64_t shownId() const { return shownId_; }  // the bake whose maps are shown (0: none yet)

private:
  uint64_t submit(const Document& doc, uint32_t photoSize, uint32_t faceSize, uint32_t hairSize,
                  std::optional<std::filesystem::path> out);
  std::shared_ptr<const std::vector<BakePhoto>> photos(const Document& doc, uint32_t maxSide);

  LiveBakeSizes sizes_;
  std::unique_ptr<BakeWorker> worker_;
  uint64_t nextId_ = 1, quickId_ = 0, refineId_ = 0, shownId_ = 0, fullId_ = 0;
  uint64_t settledId_ = 0;  // the newest bake finished, well or not
  std::shared_ptr<const std::vector<BakePhoto>> quickPhotos_, fullPhotos_;
  std::string photosKey_;
};

}  // namespace facestyler::editor
