// facestyler demo: the embedded default, end to end with no manual step:
// the Grace Hopper portrait (Debian's python-matplotlib-data) -> project -> baked head.
#include "commands.h"
#include "core/output_set.h"
#include "landmarks/face_landmarks.h"
#include "core/error.h"
#include "gpu/context.h"
#include "animation/animation_rig.h"
#include "fap/synthetic_stream.h"
#include "image/image_io.h"
#include "pipeline/head_builder.h"
#include "pipeline/playable_head.h"
#include "pipeline/headless_player.h"
#include "reconstruct.h"

#include <cstdio>
#include <memory>

namespace facestyler::cli {

struct DemoArgs {
  std::string dir = "facestyler-demo";
  std::string photo = kDemoPhoto;
};

Command addDemoCommand(CLI::App& app, const GlobalOptions& global) {
  auto a = std::make_shared<DemoArgs>();
  CLI::App* sub = app.add_subcommand("demo", "Build the demo head from the Grace Hopper portrait");
  sub->add_option("-o,--output", a->dir, "Directory for the demo project and head")->capture_default_str();
  sub->add_option("--photo", a->photo, "Front photograph to use instead")->capture_default_str();
  sub->footer("Examples:\n  facestyler demo\n  facestyler demo -o my-demo --photo me.jpg");
  return {
      sub, [&global, a] {
        const std::filesystem::path root(a->dir);
        preloadLandmarkModel();                       // while the generic head loads
        const GenericHead generic = makeHumanHead();  // once, for every stage
        gpu::Context ctx(contextOptions(global));
        const auto summary = buildDemoHead(ctx, generic, root, a->photo, true);
        const std::filesystem::path headDir = root / "head";
        std::printf("demo head: %s (face map, hair, iris, eyeball, previews) in %.0f ms on %s\n",
                    headDir.string().c_str(), summary["timings_ms"]["total"].get<double>(),
                    ctx.device().info().properties.deviceName);
        // A few stills of it talking (the built-in stream: visemes, expressions, blinks).
        const PlayableHead head = loadPlayableHead(generic, headDir);
        TalkingHead scene(ctx, head.build.assets, head.rig, VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_D32_SFLOAT, 2);
        // Behind it, its own photograph with the person taken out (or the photograph, unmasked).
        const std::filesystem::path background = resolveOutputSet(headDir) / "background.png";
        scene.environment().load(std::filesystem::exists(background) ? background : std::filesystem::path(a->photo));
        scene.environment().setBlurRadius(12.0f);
        const FapStream talk = syntheticTalkStream(120);
        PlayOptions play;
        play.width = 640;
        play.height = 480;
        play.readBack = true;
        const std::filesystem::path stills = root / "animation";
        std::filesystem::create_directories(stills);
        play.onFrame = [&](size_t f, const Image8& image) {
          if (f % 40 == 0) saveImage(stills / ("talking_" + std::to_string(f) + ".png"), image);
        };
        playHeadless(ctx, scene, talk, play);
        std::printf("look at %s/preview_front.png, preview_three_quarter.png and %s/talking_*.png\n",
                    headDir.string().c_str(), stills.string().c_str());
        std::printf("watch it: %s --head %s --environment photo\n", viewerCommand().c_str(), headDir.string().c_str());
        return validationExit(ctx);
      }};
}

}  // namespace facestyler::cli
