// A baked head, ready to play: what the viewer, play, export, bench and demo
// all need from a head directory (the calibrated head, its assets with the
// iris in the eyes, and the animation rig), loaded one way.
#pragma once

#include "animation/animation_rig.h"
#include "core/cache_dir.h"
#include "head/generic_head.h"
#include "pipeline/head_builder.h"

#include <filesystem>
#include <future>

namespace facestyler {

struct PlayableHead {
  HeadBuild build;
  AnimationRig rig;
  LoadedFiles files;  // the maps' files as read (exports embed them as they are)
};

PlayableHead loadPlayableHead(const GenericHead& generic, const std::filesystem::path& headDir);

// The one check every program makes before minutes of work on a head folder:
// Error(Io) "<dir>: no baked head here (face.fdp missing); ..." unless it holds one.
void requireBakedHead(const std::filesystem::path& headDir);

// The animation rig of a built or loaded head: the calibrated head's, with the
// eyelids confined inside the rims of glasses its face map shows (animation/eyewear.h).
AnimationRig headRig(const HeadBuild& build);

// The MakeHuman head through its cache (notes to `note`), then the baked head,
// on a thread of its own: a program starts Vulkan meanwhile and waits on the
// future when it needs the head (errors come out of get()).
std::future<PlayableHead> loadPlayableHeadAsync(std::filesystem::path headDir, CacheNote note = {});

// An environment given by name: "photo" is the head's own photograph with the
// person taken out (background.png, written by the bake); anything else is a
// file. Error(InvalidInput) naming the head when it has no background.png.
std::filesystem::path environmentFile(const std::string& spec, const std::filesystem::path& headDir);

}  // namespace facestyler
