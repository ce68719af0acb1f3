#include "pipeline/playable_head.h"

#include "head/head_cache.h"

namespace facestyler {

PlayableHead loadPlayableHead(const GenericHead& generic, const std::filesystem::path& headDir) {
  PlayableHead p{loadHeadBuild(generic, headDir), {}};
  p.rig = buildAnimationRig(p.build.head);
  return p;
}

std::future<PlayableHead> loadPlayableHeadAsync(std::filesystem::path headDir, CacheNote note) {
  return std::async(std::launch::async, [dir = std::move(headDir), note = std::move(note)] {
    return loadPlayableHead(loadMakeHumanHeadCached(kMakeHumanPath, note), dir);
  });
}

}  // namespace facestyler
