#include "live_bakes.h"

namespace facestyler::editor {

LiveBakes::LiveBakes(gpu::Instance& instance, const GenericHead& generic, const std::string& device,
                     LiveBakeSizes sizes)
    : sizes_(sizes), worker_(std::make_unique<BakeWorker>(instance, generic, device)) {}

LiveBakes::~LiveBakes() = default;

std::shared_ptr<const std::vector<BakePhoto>> LiveBakes::photos(const Document& doc, uint32_t maxSide) {
  // Decoded once per set of photographs and masks; the views (their alignment) are the document's now.
  std::string key;
  for (const View& v : doc.project().views) key += (v.image ? *v.image : "-") + "|" + (v.mask ? *v.mask : "-") + ";";
  if (key != photosKey_) {
    quickPhotos_.reset();
    fullPhotos_.reset();
    photosKey_ = key;
  }
  auto& cached = maxSide == sizes_.fullPhotoSize ? fullPhotos_ : quickPhotos_;
  if (!cached) cached = std::make_shared<std::vector<BakePhoto>>(loadBakePhotos(doc.project(), doc.path(), maxSide));
  bool same = true;
  size_t i = 0;
  for (const View& v : doc.project().views)
    if (v.image) same = same && i < cached->size() && (*cached)[i++].view == v;
  if (same) return cached;
  auto moved = std::make_shared<std::vector<BakePhoto>>(*cached);
  i = 0;
  for (const View& v : doc.project().views)
    if (v.image) (*moved)[i++].view = v;
  cached = moved;
  return cached;
}

// Every bake: the document's points and photos at `photoSize`, the maps at the
// sizes given; `out`: written as `facestyler bake` writes (the full bake).
uint64_t LiveBakes::submit(const Document& doc, uint32_t photoSize, uint32_t faceSize, uint32_t hairSize,
                           std::optional<std::filesystem::path> out) {
  BakeJob job;
  BakeRequest& r = job.request;
  r.placed = doc.fdp().points;
  r.placedFrom = PlacedFrom{doc.fdp(), doc.fdpPath().string()};
  r.photos = photos(doc, photoSize);
  r.options.faceMapSize = faceSize;
  r.options.hairMapSize = hairSize;
  r.options.previews = out.has_value();  // the previews are output files
  r.output = std::move(out);
  job.id = nextId_++;
  const uint64_t id = job.id;
  worker_->submit(std::move(job));
  return id;
}

void LiveBakes::quick(const Document& doc) {
  quickId_ = submit(doc, sizes_.quickPhotoSize, std::min(sizes_.quickFaceMapSize, sizes_.faceMapSize),
                    std::min(sizes_.quickHairMapSize, sizes_.hairMapSize), std::nullopt);
}

void LiveBakes::refine(const Document& doc) {
  refineId_ = submit(doc, sizes_.fullPhotoSize, sizes_.faceMapSize, sizes_.hairMapSize, std::nullopt);
}

void LiveBakes::full(const Document& doc, const std::filesystem::path& out) {
  fullId_ = submit(doc, sizes_.fullPhotoSize, sizes_.faceMapSize, sizes_.hairMapSize, out);
}

std::optional<TakenBake> LiveBakes::take(const Document& doc) {
  std::optional<BakeOutcome> done = worker_->take();
  if (!done) return std::nullopt;
  TakenBake t;
  const uint64_t id = done->id;
  settledId_ = std::max(settledId_, id);
  t.quick = id == quickId_;
  t.refine = id == refineId_;
  t.full = id == fullId_;
  if (t.full) fullId_ = 0;
  if (done->baked) {
    // A bake of points older than the document's is still the best map there is.
    t.newest = id >= shownId_;
    if (t.newest) shownId_ = id;
    // The quick maps of the newest points are up: refine them at full size (unless newer points wait).
    if (t.quick && !worker_->busy() && sizes_.faceMapSize > sizes_.quickFaceMapSize) refine(doc);
  }
  t.outcome = std::move(*done);
  return t;
}

}  // namespace facestyler::editor
