#include "pipeline/playable_head.h"

#include "animation/eyewear.h"
#include "core/error.h"
#include "core/output_set.h"
#include "head/head_cache.h"

namespace facestyler {

void requireBakedHead(const std::filesystem::path& headDir) {
  std::error_code ec;
  if (!std::filesystem::exists(headDir / "face.fdp", ec))
    throw Error(ErrorKind::Io, headDir.string() +
                                   ": no baked head here (face.fdp missing); make one with `facestyler demo` or "
                                   "`facestyler bake`");
}

PlayableHead loadPlayableHead(const GenericHead& generic, const std::filesystem::path& headDir) {
  LoadedHead loaded = loadHeadBuild(generic, headDir);
  PlayableHead p{std::move(loaded.build), {}, std::move(loaded.files)};
  p.rig = headRig(p.build);
  return p;
}

AnimationRig headRig(const HeadBuild& build) {
  AnimationRig rig = buildAnimationRig(build.shape.head, build.assets.mouthInterior);
  holdEyewearStill(rig, detectEyewear(build.assets.faceMap, build.assets.skin, build.shape.head), build.assets.skin);
  return rig;
}

std::future<PlayableHead> loadPlayableHeadAsync(std::filesystem::path headDir, CacheNote note) {
  return std::async(std::launch::async, [dir = std::move(headDir), note = std::move(note)] {
    return loadPlayableHead(loadMakeHumanHeadCached(kMakeHumanPath, note), dir);
  });
}

std::filesystem::path environmentFile(const std::string& spec, const std::filesystem::path& headDir) {
  if (spec != "photo") return spec;
  std::filesystem::path file = resolveOutputSet(headDir) / "background.png";
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throwFileError(ErrorKind::InvalidInput, headDir.string(),
                   "has no background.png for the photo environment (bake it again from a masked photograph)");
  return file;
}

}  // namespace facestyler
