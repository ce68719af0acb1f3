// The C embedding API over the engine: one global session (as the thesis's
// layer had), every entry point catching everything so no exception crosses C.
#include "embed/fae_api.h"

#include "animation/animation_rig.h"
#include "projection/cylinder.h"
#include "calibration/calibrate.h"
#include "core/error.h"
#include "gpu/context.h"
#include "gpu/readback.h"
#include "lighting/sh.h"
#include "project/lighting_file.h"
#include "project/vrml.h"
#include "head/eye_texture.h"
#include "head/generic_head.h"
#include "head/head_cache.h"
#include "image/image_io.h"
#include "project/project.h"
#include "render/animated_head.h"
#include "render/environment.h"
#include "render/offscreen_target.h"
#include "render/talking_head.h"

#include <cstring>
#include <memory>
#include <optional>
#include <string>

namespace {

using namespace facestyler;

constexpr VkFormat kColor = VK_FORMAT_R8G8B8A8_SRGB;
constexpr VkFormat kDepth = VK_FORMAT_D32_SFLOAT;

struct Session {
  std::unique_ptr<gpu::Context> ctx;
  std::unique_ptr<OffscreenTarget> target;
  std::unique_ptr<Environment> environment;
  std::optional<GenericHead> generic;
  std::optional<CalibratedHead> calibrated;
  std::optional<AnimationRig> rig;
  std::optional<VrmlHair> hair;
  Image8 hairMap, faceMap, iris;
  ShLight photoLight = ShLight::flat();
  LightMode lightMode = LightMode::Photo;
  std::unique_ptr<AnimatedHead> head;  // rebuilt when face, FDP, iris or hair change
  bool headDirty = true;
  FapValues faps{};
  OrbitCamera camera;
  VkCommandBuffer frame = VK_NULL_HANDLE;
  bool inPass = false;
  bool backgroundCopied = false;
  std::string error;
};

std::unique_ptr<Session>& session() {
  static std::unique_ptr<Session> s;
  return s;
}

template <typename F>
int guarded(F&& f) {
  try {
    return f() ? 1 : 0;
  } catch (const std::exception& e) {
    if (session()) session()->error = e.what();
    return 0;
  }
}

bool fail(const std::string& why) {
  if (session()) session()->error = why;
  return false;
}

bool ready() { return session() && session()->ctx; }

void rebuildHead(Session& s) {
  if (!s.headDirty) return;
  s.headDirty = false;
  s.head.reset();
  if (!s.calibrated || !s.rig) return;
  HeadAssets assets = headAssetsFor(s.calibrated->head, CylinderProjection::fit(s.calibrated->head.skin), s.rig->mouth);
  assets.faceMap = s.faceMap;
  if (!s.iris.empty()) assets.eyeTexture = composeEye(assets.eyeTexture, s.iris);
  if (s.hair) {
    assets.hair = s.hair->mesh;
    assets.hairMap = s.hairMap;
  }
  s.ctx->device().waitIdle();  // the old head may be in the host's frames (the policy: gpu/device.h)
  assets.light = s.photoLight;
  s.head = std::make_unique<AnimatedHead>(*s.ctx, assets, *s.rig, kColor, kDepth, 1);
  s.head->setLightMode(s.lightMode);
}

// A new face map goes straight into the live head's GPU cache, or waits for its build.
void replaceFaceMap(Session& s, Image8 map) {
  s.faceMap = std::move(map);
  if (s.head) s.head->setFaceMap(s.faceMap);
  else
    s.headDirty = true;
}

void ensurePass(Session& s, VkCommandBuffer cmd) {
  if (s.inPass) return;
  if (s.backgroundCopied)
    gpu::beginPassLoad(cmd, s.target->extent(), s.target->colorAttachment(), s.target->depthAttachment());
  else
    gpu::beginPass(cmd, s.target->extent(), s.target->colorAttachment(), s.target->depthAttachment(),
                   glm::vec4(0.0f, 0.0f, 0.4f, 1.0f));  // the FAE's solid blue
  s.inPass = true;
}

}  // namespace

extern "C" {

int FS_FAE_Init(const FS_FAE_Config* config) {
  if (!session()) session() = std::make_unique<Session>();
  return guarded([&] {
    if (!config || config->width == 0 || config->height == 0)
      return fail("FS_FAE_Init: width and height must be positive");
    Session& s = *session();
    gpu::ContextOptions options;
    options.instance.validation = config->validation != 0;
    if (config->device) options.device = config->device;
    s.ctx = std::make_unique<gpu::Context>(options);
    s.target = std::make_unique<OffscreenTarget>(*s.ctx, config->width, config->height, kColor, kDepth);
    s.environment = std::make_unique<Environment>(*s.ctx, kColor, kDepth);
    s.generic = loadMakeHumanHeadCached();  // a cache that cannot be used is passed over silently
    return true;
  });
}

void FS_FAE_Shutdown(void) {
  if (session() && session()->ctx) session()->ctx->device().waitIdle();
  session().reset();
}

const char* FS_FAE_LastError(void) { return session() ? session()->error.c_str() : "FS_FAE_Init was not called"; }

int FS_FAE_GetVulkan(FS_FAE_Vulkan* out) {
  if (!ready() || !out) return 0;
  gpu::Context& c = *session()->ctx;
  out->instance = c.instance().get();
  out->physicalDevice = c.device().physical();
  out->device = c.vkDevice();
  out->queue = c.device().queue();
  out->queueFamily = c.device().queueFamily();
  return 1;
}

uint32_t FS_FAE_ValidationMessageCount(void) { return ready() ? uint32_t(session()->ctx->validationLog().count()) : 0; }

int FS_FAE_LoadEnvironment(const char* fileName) {
  if (!ready()) return 0;
  return guarded([&] {
    if (!fileName) return fail("FS_FAE_LoadEnvironment: no file name");
    session()->environment->load(fileName);
    return true;
  });
}

void FS_FAE_DisplayEnvironment(VkCommandBuffer cmd) {
  if (!ready() || !session()->frame || cmd != session()->frame || session()->inPass) return;  // must come first
  Session& s = *session();
  try {
    if (!s.environment->hasImage()) return;
    s.environment->prepare(cmd, s.target->extent());
    s.backgroundCopied = s.environment->copyTo(cmd, s.target->color().get(), *s.target->colorAttachment().state);
  } catch (const std::exception& e) {
    s.error = e.what();
  }
}

int FS_FAE_LoadHair(const char* fileName) {
  if (!ready()) return 0;
  return guarded([&] {
    if (!fileName) return fail("FS_FAE_LoadHair: no file name");
    Session& s = *session();
    VrmlHair hair = readHairVrml(fileName);
    Image8 map = loadImage8(resolveProjectPath(fileName, hair.textureUrl));
    s.hair = std::move(hair);
    s.hairMap = std::move(map);
    s.headDirty = true;
    return true;
  });
}

void FS_FAE_DisplayHair(VkCommandBuffer cmd) {
  if (!ready() || cmd != session()->frame || !session()->hair) return;
  Session& s = *session();
  try {
    rebuildHead(s);
    if (!s.head) return;
    ensurePass(s, cmd);
    const VkExtent2D e = s.target->extent();
    s.head->draw(cmd, 0, s.camera.viewProj(float(e.width) / float(e.height), s.head->center(), s.head->radius()), true,
                 AnimatedHead::Hair);
  } catch (const std::exception& ex) {
    s.error = ex.what();
  }
}

int FS_FAE_LoadFdp(const char* fileName) {
  if (!ready()) return 0;
  return guarded([&] {
    if (!fileName) return fail("FS_FAE_LoadFdp: no file name");
    Session& s = *session();
    const FdpFile fdp = readFdpFile(fileName);
    CalibratedHead calibrated = calibrate(*s.generic, fdp.points);
    AnimationRig rig = buildAnimationRig(calibrated.head);
    s.calibrated = std::move(calibrated);
    s.rig = std::move(rig);
    s.headDirty = true;
    return true;
  });
}

int FS_FAE_LoadFace(const char* fileName) {
  if (!ready()) return 0;
  return guarded([&] {
    if (!fileName) return fail("FS_FAE_LoadFace: no file name");
    Session& s = *session();
    replaceFaceMap(s, loadImage8(fileName));
    return true;
  });
}

int FS_FAE_LoadIris(const char* fileName) {
  if (!ready()) return 0;
  return guarded([&] {
    if (!fileName) return fail("FS_FAE_LoadIris: no file name");
    Session& s = *session();
    s.iris = loadImage8(fileName);
    s.headDirty = true;
    return true;
  });
}

int FS_FAE_LoadLighting(const char* fileName) {
  if (!ready()) return 0;
  return guarded([&] {
    if (!fileName) return fail("FS_FAE_LoadLighting: no file name");
    Session& s = *session();
    s.photoLight = readLighting(fileName).views.front().light;  // a bad file changes nothing
    s.headDirty = true;
    return true;
  });
}

int FS_FAE_SetLight(const char* name) {
  if (!ready()) return 0;
  return guarded([&] {
    if (!name) return fail("FS_FAE_SetLight: no light name");
    Session& s = *session();
    s.lightMode = lightModeFromName(name);
    if (s.head) s.head->setLightMode(s.lightMode);
    return true;
  });
}

void FS_FAE_DisplayFace(VkCommandBuffer cmd) {
  if (!ready() || cmd != session()->frame) return;
  Session& s = *session();
  try {
    rebuildHead(s);
    if (!s.head) return;  // no FDP loaded (or it failed): nothing to draw
    ensurePass(s, cmd);
    const VkExtent2D e = s.target->extent();
    s.head->draw(cmd, 0, s.camera.viewProj(float(e.width) / float(e.height), s.head->center(), s.head->radius()), true,
                 AnimatedHead::Skin | AnimatedHead::Eyes);
  } catch (const std::exception& ex) {
    s.error = ex.what();
  }
}

void FS_FAE_SetFaps(const float* values) {
  if (!ready() || !values) return;
  std::memcpy(session()->faps.data(), values, sizeof(float) * 68);
}

int FS_FAE_SetTextureImage(const uint8_t* rgba, uint32_t width, uint32_t height) {
  if (!ready()) return 0;
  return guarded([&] {
    if (!rgba || width == 0 || height == 0 || width > 16384 || height > 16384)
      return fail("FS_FAE_SetTextureImage: bad image");
    Session& s = *session();
    Image8 img{static_cast<int>(width), static_cast<int>(height)};
    std::memcpy(img.pixels.data(), rgba, img.byteSize());
    replaceFaceMap(s, std::move(img));
    return true;
  });
}

void FS_FAE_ResetTextures(void) {
  if (!ready()) return;
  session()->faceMap = {};
  session()->headDirty = true;  // the head's textures are dropped and rebuilt on the next display
}

int FS_FAE_BeginFrame(VkCommandBuffer cmd) {
  if (!ready() || cmd == VK_NULL_HANDLE) return 0;
  return guarded([&] {
    Session& s = *session();
    if (s.frame) return fail("FS_FAE_BeginFrame: the previous frame was not ended");
    rebuildHead(s);
    if (s.head) s.head->update(0, s.faps);
    s.frame = cmd;
    s.inPass = false;
    s.backgroundCopied = false;
    return true;
  });
}

void FS_FAE_EndFrame(VkCommandBuffer cmd) {
  if (!ready() || cmd != session()->frame) return;
  Session& s = *session();
  ensurePass(s, cmd);
  s.target->end(cmd);
  s.inPass = false;
  s.frame = VK_NULL_HANDLE;
}

int FS_FAE_ReadPixels(uint8_t* rgba) {
  if (!ready() || !rgba) return 0;
  return guarded([&] {
    Session& s = *session();
    if (s.frame) return fail("FS_FAE_ReadPixels: end the frame and wait for it first");
    const Image8 img = s.target->readColor(*s.ctx);
    std::memcpy(rgba, img.pixels.data(), img.byteSize());
    return true;
  });
}

}  // extern "C"
