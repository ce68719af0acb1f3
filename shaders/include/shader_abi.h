// Structures shared by C++ and GLSL. Included by both, so the CPU and GPU
// layouts cannot drift apart; the C++ side static_asserts the sizes.
#ifndef FACESTYLER_SHADER_ABI_H
#define FACESTYLER_SHADER_ABI_H

#ifdef __cplusplus
#include <glm/glm.hpp>
namespace facestyler::shader_abi {
using mat4 = glm::mat4;
using vec4 = glm::vec4;
using vec2 = glm::vec2;
using ivec2 = glm::ivec2;
using uvec4 = glm::uvec4;
#endif

// Push constants of the textured, lit mesh pipeline (mesh.vert / mesh.frag).
// At most 128 bytes: the smallest maxPushConstantsSize (lavapipe's).
// Lighting happens in object space: the host turns the light direction into
// the object's frame, so no normal matrix is needed.
struct MeshPush {
  mat4 mvp;       // object -> clip
  vec4 lightDir;  // object-space direction towards the light, w = ambient
  vec4 tint;      // multiplied with the texture; a = texture weight (0 = untextured)
};

// Views blended in one bake pass (bake.vert, bake_*.frag); more views take more passes.
#define FS_BAKE_VIEWS_PER_PASS 8
// Confidence from which a texel of the face map counts as seen (alpha 255).
#define FS_BAKE_SEEN_CONFIDENCE 0.999
// Push-pull: each pyramid level is this many times smaller than the one above.
#define FS_PUSHPULL_FACTOR 4
// Push: a coarse texel is fully confident once this many of the 16 fine
// texels below it are (fewer: it fades towards the coarser levels).
#define FS_PUSHPULL_SATURATE 8.0
// Push constants of the pull (pushpull_up.comp).
struct PushPullPush {
  vec4 prior;  // linear colour; w = 1 on the step from the coarsest level when a prior is given
};
// Each view's light as the bake divides it out (bake_views.h): 9 RGB
// spherical-harmonic coefficients (sh_light.h), the albedo cap (rgb, linear)
// and the floor of the shading (w). A flat light (c0 = 1 / Y00, floor 0, cap
// above 1) leaves the photograph as it is.
struct BakeViewLight {
  vec4 sh[9];
  vec4 cap;
  vec4 flags;  // x = 1: the photograph's alpha is its person mask (0: the whole photograph counts)
};
struct BakeLights {
  BakeViewLight view[FS_BAKE_VIEWS_PER_PASS];
};
// Push constants of the bake's fragment shaders.
struct BakePush {
  float seenWeight;  // total raw view weight at which a texel is fully confident
  float invMapSize;  // 1 / width of the target being drawn
};

// The environment (env_fit.comp, blur.comp): fitted to the target once, blurred twice.
struct EnvFitPush {
  vec2 uvScale;  // target uv -> source uv: the source's part that covers the target
  vec2 uvOffset;
};
struct BlurPush {
  ivec2 direction;  // (1, 0) or (0, 1)
  float sigma;      // in working pixels
  int radius;       // taps either side
};

// The editor's user interface (ui.vert / ui.frag): Dear ImGui's draw lists.
struct UiPush {
  vec2 scale;      // pixels -> clip: 2 / display size
  vec2 translate;  // -1 - 2 * display origin / display size
  vec4 options;    // x = 1: the target is sRGB, so vertex colours (sRGB) are linearised first
};

// Animation (animated.vert). The 68 low-level FAPs (MPEG-4), four to a vec4.
#define FS_FAP_COUNT 68
#define FS_FAP_VEC4S 17
// AU, the angular FAP unit: radians per unit (animation/fapu.h: Fapu::AU).
#define FS_ANGLE_UNIT 1e-5
// One rule per FAP: how its value moves a vertex.
#define FS_RULE_OFF 0.0f
#define FS_RULE_TRANSLATE 1.0f
#define FS_RULE_ROTATE 2.0f
struct FapRule {
  vec4 direction;  // translate: unit direction; rotate: unit axis; w = FS_RULE_*
  vec4 pivot;      // rotate: pivot; w = model units (translate) or radians (rotate) per FAP unit
};
struct RigUniforms {
  FapRule rules[FS_FAP_COUNT];
  vec4 headPivot;  // 7.1, the top of the spine
  vec4 leftEye;    // eyeball centres; w = model units per ES (eye thrust)
  vec4 rightEye;
};
struct FrameUniforms {
  vec4 fap[FS_FAP_VEC4S];  // the 68 FAP values, FAP n at [(n-1)/4][(n-1)%4]
  vec4 light[9];           // the scene's light on the albedo: SH coefficients (sh_light.h), rgb, world space
};
struct VertexInfluences {
  uvec4 fap[2];  // up to 8 FAP numbers (0 = none)
  vec4 weight[2];
  vec4 extra;  // x = how much head rotation (48-50) moves the vertex
};
// Which mesh animated.vert is drawing.
#define FS_PART_SKIN 0u
#define FS_PART_LEFT_EYE 1u
#define FS_PART_RIGHT_EYE 2u
#define FS_PART_HAIR 3u
#define FS_PART_MOUTH 4u  // deformed like the skin, by the influences from part.y on
#define FS_PART_BUST 5u   // neck and shoulders: still (the head turns above the neck's ring)
struct AnimatedPush {
  mat4 viewProj;
  vec4 tint;   // a = texture weight
  uvec4 part;  // x = FS_PART_*, y = first influence of the mesh (skin 0, mouth after the skin)
};

// Push constants of the depth-only pipeline (depth.vert).
struct DepthPush {
  mat4 clipFromModel;
};

#ifdef __cplusplus
static_assert(sizeof(MeshPush) == 96, "MeshPush must match the GLSL std430 layout");
static_assert(sizeof(DepthPush) == 64, "DepthPush must match std430");
static_assert(sizeof(PushPullPush) == 16, "PushPullPush must match std430");
static_assert(sizeof(BakePush) == 8, "BakePush must match std430");
static_assert(sizeof(BakeViewLight) == 176 && sizeof(BakeLights) == 176 * FS_BAKE_VIEWS_PER_PASS,
              "BakeLights must match std140");
static_assert(sizeof(EnvFitPush) == 16 && sizeof(BlurPush) == 16, "environment push constants must match std430");
static_assert(FS_FAP_VEC4S * 4 == FS_FAP_COUNT, "four FAPs to a vec4");
static_assert(sizeof(FapRule) == 32 && sizeof(RigUniforms) == FS_FAP_COUNT * 32 + 48, "RigUniforms must match std140");
static_assert(sizeof(FrameUniforms) == 272 + 144, "FrameUniforms must match std140");
static_assert(sizeof(VertexInfluences) == 80, "VertexInfluences must match std430");
static_assert(sizeof(AnimatedPush) == 96, "AnimatedPush must fit 128 bytes");
}  // namespace facestyler::shader_abi
#endif
#endif
