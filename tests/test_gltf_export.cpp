// glTF export: the exported head, evaluated as a glTF reader does (morph
// targets, then skinning, at the animation's keyframes), lands where the
// engine's own deformation (deformSkin / deformMouth, the CPU twins of
// animated.vert) puts every vertex, for every frame of the xface FAP files;
// and a second reader (assimp) sees its meshes, targets and animation.
#include "animation/animation_rig.h"
#include "projection/cylinder.h"
#include "core/error.h"
#include "export/avatar_shapes.h"
#include "export/head_gltf.h"
#include "fap/fap_table.h"
#include "fap/high_level.h"
#include "hair/hair_mesh.h"
#include "head/bust.h"
#include "head/mouth.h"
#include "image/image_io.h"
#include "image/png_codec.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <map>

using namespace facestyler;
namespace fs = std::filesystem;

namespace {

const fs::path kXface = fs::path(FACESTYLER_SHARED_DIR) / "data" / "fap" / "xface";

struct Fixture {
  GenericHead head = loadMakeHumanHead();
  AnimationRig rig = buildAnimationRig(head);
  HeadAssets assets;
  Fixture() {
    const CylinderProjection cylinder = CylinderProjection::fit(head.skin);
    assets.skin = withCylinderUvs(head.skin, cylinder);
    assets.faceMap = Image8(64, 64, 200);
    const HairMesh hair = buildHairMesh(fitHairHemisphere(head));
    assets.hair = hairRenderMesh(hair, hairCylinder(hair, cylinder));
    assets.hairMap = Image8(32, 32, 90);
    assets.leftEye = head.leftEye;
    assets.rightEye = head.rightEye;
    assets.eyeTexture = head.eyeTexture;
    assets.mouth = buildMouthInterior(head).mesh;
    assets.mouthMap = mouthTexture(64);
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// An accessor's values as a reader sees them: zeros where it has no buffer
// view, then its sparse substitutions (glTF 2.0, 3.6.2.3).
template <typename T>
std::vector<T> readAccessor(const tinygltf::Model& m, int index) {
  const tinygltf::Accessor& a = m.accessors[size_t(index)];
  std::vector<T> out(a.count, T{});
  auto bytes = [&](int view, size_t offset) {
    const tinygltf::BufferView& v = m.bufferViews[size_t(view)];
    return m.buffers[size_t(v.buffer)].data.data() + v.byteOffset + offset;
  };
  if (a.bufferView >= 0) {
    const tinygltf::BufferView& v = m.bufferViews[size_t(a.bufferView)];
    const size_t stride = v.byteStride ? v.byteStride : sizeof(T);
    for (size_t i = 0; i < a.count; ++i)
      std::memcpy(&out[i], bytes(a.bufferView, a.byteOffset + i * stride), sizeof(T));
  }
  if (a.sparse.isSparse) {
    EXPECT_EQ(a.sparse.indices.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
    for (int i = 0; i < a.sparse.count; ++i) {
      uint32_t at = 0;
      std::memcpy(&at, bytes(a.sparse.indices.bufferView, size_t(a.sparse.indices.byteOffset) + size_t(i) * 4), 4);
      EXPECT_LT(at, a.count);
      if (at < a.count)
        std::memcpy(&out[at],
                    bytes(a.sparse.values.bufferView, size_t(a.sparse.values.byteOffset) + size_t(i) * sizeof(T)),
                    sizeof(T));
    }
  }
  return out;
}

// A reader's evaluation of one animation keyframe: node transforms from the
// channels, joint matrices, morphs then skinning.
struct Evaluator {
  const tinygltf::Model& m;
  size_t frame;
  std::map<int, glm::vec3> translation;
  std::map<int, glm::quat> rotation;
  std::map<int, std::vector<float>> weights;

  Evaluator(const tinygltf::Model& model, size_t f) : m(model), frame(f) {
    const tinygltf::Animation& anim = m.animations.at(0);
    for (const tinygltf::AnimationChannel& c : anim.channels) {
      const tinygltf::AnimationSampler& s = anim.samplers[size_t(c.sampler)];
      if (c.target_path == "translation") translation[c.target_node] = readAccessor<glm::vec3>(m, s.output).at(frame);
      if (c.target_path == "rotation") {
        const glm::vec4 q = readAccessor<glm::vec4>(m, s.output).at(frame);
        rotation[c.target_node] = glm::quat(q.w, q.x, q.y, q.z);
      }
      if (c.target_path == "weights") {
        const size_t n = m.meshes[size_t(m.nodes[size_t(c.target_node)].mesh)].primitives[0].targets.size();
        const std::vector<float> all = readAccessor<float>(m, s.output);
        weights[c.target_node].assign(all.begin() + long(frame * n), all.begin() + long((frame + 1) * n));
      }
    }
  }
  glm::mat4 local(int node) const {
    const tinygltf::Node& n = m.nodes[size_t(node)];
    glm::vec3 t =
        n.translation.empty() ? glm::vec3(0) : glm::vec3(n.translation[0], n.translation[1], n.translation[2]);
    glm::quat r = n.rotation.empty() ? glm::quat(1, 0, 0, 0)
                                     : glm::quat(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]),
                                                 float(n.rotation[2]));
    if (auto it = translation.find(node); it != translation.end()) t = it->second;
    if (auto it = rotation.find(node); it != rotation.end()) r = it->second;
    return glm::translate(glm::mat4(1.0f), t) * glm::mat4_cast(r);
  }
  glm::mat4 global(int node) const {
    for (size_t p = 0; p < m.nodes.size(); ++p)
      for (int c : m.nodes[p].children)
        if (c == node) return global(int(p)) * local(node);
    return local(node);
  }
  std::vector<glm::vec3> positions(int node) const {
    const tinygltf::Node& n = m.nodes[size_t(node)];
    const tinygltf::Primitive& p = m.meshes[size_t(n.mesh)].primitives[0];
    std::vector<glm::vec3> pos = readAccessor<glm::vec3>(m, p.attributes.at("POSITION"));
    if (auto it = weights.find(node); it != weights.end())
      for (size_t t = 0; t < p.targets.size(); ++t) {
        if (it->second[t] == 0.0f) continue;
        const std::vector<glm::vec3> d = readAccessor<glm::vec3>(m, p.targets[t].at("POSITION"));
        for (size_t v = 0; v < pos.size(); ++v) pos[v] += it->second[t] * d[v];
      }
    const tinygltf::Skin& skin = m.skins[size_t(n.skin)];
    const std::vector<glm::mat4> ibm = readAccessor<glm::mat4>(m, skin.inverseBindMatrices);
    std::vector<glm::mat4> joint;
    for (size_t j = 0; j < skin.joints.size(); ++j) joint.push_back(global(skin.joints[j]) * ibm[j]);
    const auto js = readAccessor<glm::u8vec4>(m, p.attributes.at("JOINTS_0"));
    const auto ws = readAccessor<glm::vec4>(m, p.attributes.at("WEIGHTS_0"));
    for (size_t v = 0; v < pos.size(); ++v) {
      glm::mat4 s(0.0f);
      for (int k = 0; k < 4; ++k) s += ws[v][k] * joint[js[v][k]];
      pos[v] = glm::vec3(s * glm::vec4(pos[v], 1.0f));
    }
    return pos;
  }
};

int nodeNamed(const tinygltf::Model& m, const std::string& name) {
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].name == name) return int(i);
  return -1;
}

tinygltf::Model load(const fs::path& file) {
  tinygltf::Model m;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader([](tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                           void*) { return true; },
                        nullptr);  // the maps' pixels are not what is checked here
  std::string err, warn;
  const bool ok = file.extension() == ".glb" ? loader.LoadBinaryFromFile(&m, &err, &warn, file.string())
                                             : loader.LoadASCIIFromFile(&m, &err, &warn, file.string());
  EXPECT_TRUE(ok) << err;
  return m;
}

// One keyframe of an exported animation as a reader shows it, against the
// engine's deformation of that frame's FAP values: the worst skin and mouth
// vertex, and the skin's largest motion.
struct FrameError {
  double skin = 0, mouth = 0, motion = 0;
};
FrameError frameError(const Fixture& f, const tinygltf::Model& m, size_t frame, const FapValues& values,
                      const std::vector<uint32_t>& source, const MouthInterior& mouth) {
  const Evaluator e(m, frame);
  FrameError d;
  const std::vector<glm::vec3> engine = deformSkin(f.head, f.rig, values);
  const std::vector<glm::vec3> gltf = e.positions(nodeNamed(m, "skin"));
  EXPECT_EQ(gltf.size(), source.size());
  for (size_t v = 0; v < gltf.size() && v < source.size(); ++v) {
    d.skin = std::max(d.skin, double(glm::length(gltf[v] - engine[source[v]])));
    d.motion = std::max(d.motion, double(glm::length(engine[source[v]] - f.head.skin.vertices[source[v]].position)));
  }
  const std::vector<glm::vec3> engineMouth = deformMouth(mouth, f.rig, values);
  const std::vector<glm::vec3> gltfMouth = e.positions(nodeNamed(m, "mouth"));
  for (size_t v = 0; v < gltfMouth.size(); ++v)
    d.mouth = std::max(d.mouth, double(glm::length(gltfMouth[v] - engineMouth[v])));
  return d;
}

// The head exported with `stream` as its animation and the `morphs` set,
// read back as a reader reads it.
tinygltf::Model exportedAnimation(const Fixture& f, const FapStream& stream, MorphSet morphs) {
  const fs::path out = fs::temp_directory_path() / ("facestyler_gltf_anim_" + std::to_string(::getpid()) + ".glb");
  GltfExportOptions options;
  options.morphs = morphs;
  options.animation = &stream;
  exportHeadGltf(f.head, f.assets, f.rig, options, out);
  tinygltf::Model m = load(out);
  fs::remove(out);
  return m;
}

}  // namespace

TEST(GltfExport, MatchesTheEnginesDeformationOnEveryXfaceFrameWithinHalfAMillimetre) {
  Fixture& f = fixture();
  const std::vector<uint32_t> source = rigVertexOf(f.assets.skin, f.rig);
  const MouthInterior mouth = buildMouthInterior(f.head);
  double worst = 0.0, worstMouth = 0.0, largestMotion = 0.0;
  size_t frames = 0;
  for (const auto& entry : fs::directory_iterator(kXface)) {
    if (entry.path().extension() != ".fap") continue;
    const FapStream stream = readFap(entry.path());
    const tinygltf::Model m = exportedAnimation(f, stream, MorphSet::All);
    ASSERT_GE(nodeNamed(m, "skin"), 0);
    ASSERT_GE(nodeNamed(m, "mouth"), 0);
    FapValues state{};
    for (size_t i = 0; i < stream.frames.size(); ++i) {
      const FapValues values = expandFrame(stream.frames[i], state);
      if (i % 3) continue;  // every third frame: the files' whole range, in a test's time
      const FrameError d = frameError(f, m, i, values, source, mouth);
      worst = std::max(worst, d.skin);
      worstMouth = std::max(worstMouth, d.mouth);
      largestMotion = std::max(largestMotion, d.motion);
      ++frames;
    }
  }
  std::printf("glTF vs engine over %zu xface frames: skin max %.4f mm, mouth max %.4f mm (largest motion %.1f mm)\n",
              frames, worst * 1000.0, worstMouth * 1000.0, largestMotion * 1000.0);
  EXPECT_GT(frames, 100u);
  EXPECT_GT(largestMotion, 0.005) << "the files should move the face by millimetres";
  EXPECT_LE(worst, 0.0005);
  EXPECT_LE(worstMouth, 0.0005);
}

TEST(GltfExport, AssimpReadsItsMeshesTargetsAndAnimation) {
  Fixture& f = fixture();
  const FapStream stream = readFap(kXface / "joy.fap");
  for (const char* ext : {".glb", ".gltf"}) {
    const fs::path out = fs::temp_directory_path() / ("facestyler_gltf_assimp_" + std::to_string(::getpid()) + ext);
    GltfExportOptions options;
    options.animation = &stream;
    const GltfExportReport r = exportHeadGltf(f.head, f.assets, f.rig, options, out);
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(out.string(), 0);
    ASSERT_NE(scene, nullptr) << ext << ": " << importer.GetErrorString();
    EXPECT_EQ(scene->mNumMeshes, 5u) << ext;  // skin, mouth, hair, two eyes
    size_t vertices = 0, targets = 0;
    for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
      vertices += scene->mMeshes[i]->mNumVertices;
      targets += scene->mMeshes[i]->mNumAnimMeshes;
      EXPECT_TRUE(scene->mMeshes[i]->HasNormals());
      EXPECT_TRUE(scene->mMeshes[i]->HasTextureCoords(0));
      EXPECT_GT(scene->mMeshes[i]->mNumBones, 0u) << "mesh " << scene->mMeshes[i]->mName.C_Str() << " is not skinned";
    }
    EXPECT_EQ(vertices, r.vertices) << ext;
    EXPECT_EQ(targets, r.skinTargets + r.mouthTargets + r.eyeTargets) << ext;
    EXPECT_GE(r.skinTargets, 14u + 6u + 1u + 30u + 72u) << "visemes, expressions, blink, the low-level FAPs, ARKit's";
    EXPECT_EQ(r.eyeTargets, 20u) << "the eyes' looks";
    ASSERT_EQ(scene->mNumAnimations, 1u) << ext;
    EXPECT_EQ(scene->mAnimations[0]->mNumChannels, unsigned(kHeadTurnSteps + 2)) << "head_1..8 and the eyes";
    EXPECT_EQ(scene->mAnimations[0]->mNumMorphMeshChannels, 2u) << "skin and mouth weights";
    EXPECT_EQ(scene->mNumMaterials, 5u);
    fs::remove(out);
    fs::remove(fs::path(out).replace_extension(".bin"));
  }
}

TEST(GltfExport, BadOutputsAreNamedAndLeaveNothing) {
  Fixture& f = fixture();
  const fs::path dir = fs::temp_directory_path() / ("facestyler_gltf_bad_" + std::to_string(::getpid()));
  fs::create_directories(dir / "taken.glb");
  EXPECT_THROW(exportHeadGltf(f.head, f.assets, f.rig, {}, dir / "head.obj"), Error);
  try {
    exportHeadGltf(f.head, f.assets, f.rig, {}, dir / "taken.glb");
    FAIL() << "wrote over a folder";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("taken.glb"), std::string::npos) << e.what();
  }
  try {
    exportHeadGltf(f.head, f.assets, f.rig, {}, dir / "missing" / "head.gltf");
    FAIL() << "wrote into a missing folder";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing/head"), std::string::npos) << e.what();
  }
  size_t left = 0;
  for (const auto& e : fs::directory_iterator(dir)) left += e.path().filename() != "taken.glb";
  EXPECT_EQ(left, 0u) << "temporaries left behind";
  fs::remove_all(dir);
}

// The baked PNG maps go in as they are when they go out as PNG at their own
// size (no second encode), and are encoded again when a smaller size is asked.
TEST(GltfExport, EmbedsTheBakedPngFilesAsTheyAreUnlessDownscaled) {
  Fixture& f = fixture();
  Image8 face(96, 64);
  for (size_t i = 0; i < face.pixels.size(); ++i) face.pixels[i] = std::uint8_t(i * 13 % 256);
  HeadAssets assets = f.assets;
  assets.faceMap = face;
  const std::vector<std::byte> facePng = encodePng(face, true, 1), hairPng = encodePng(assets.hairMap, true, 1);
  auto faceImageBytes = [&](const GltfExportOptions& options) {
    const fs::path out = fs::temp_directory_path() / ("facestyler_gltf_asis_" + std::to_string(::getpid()) + ".glb");
    exportHeadGltf(f.head, assets, f.rig, options, out);
    tinygltf::Model m;
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    loader.SetImageLoader([](tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*,
                             int, void*) { return true; },  // the bytes, not pixels
                          nullptr);
    EXPECT_TRUE(loader.LoadBinaryFromFile(&m, &err, &warn, out.string())) << err;
    fs::remove(out);
    std::map<std::string, std::vector<std::byte>> images;
    for (const tinygltf::Image& im : m.images) {
      const tinygltf::BufferView& v = m.bufferViews[size_t(im.bufferView)];
      const auto* p = reinterpret_cast<const std::byte*>(m.buffers[size_t(v.buffer)].data.data() + v.byteOffset);
      images[im.name].assign(p, p + v.byteLength);
    }
    return images;
  };
  GltfExportOptions options;
  options.faceMapPng = &facePng;
  options.hairMapPng = &hairPng;
  auto images = faceImageBytes(options);
  EXPECT_EQ(images["face"], facePng);
  EXPECT_EQ(images["hair"], hairPng);
  options.textureSize = 48;
  images = faceImageBytes(options);
  ASSERT_FALSE(images["face"].empty());
  EXPECT_NE(images["face"], facePng);
  const Image8 shrunk = decodeImage8(images["face"], "face");
  EXPECT_EQ(shrunk.width, 48);
  EXPECT_EQ(shrunk.height, 32);
}

namespace {

// The names avatar tools look for (Apple's 52, the 15 Oculus visemes, the
// extras): tests/data/avatar_names.json, the spec.
std::vector<std::string> avatarNames() {
  std::ifstream in(fs::path(FACESTYLER_TEST_DATA_DIR) / "avatar_names.json");
  return nlohmann::json::parse(in).at("shapes").get<std::vector<std::string>>();
}
const std::vector<std::string> kAvatarNames = avatarNames();

std::vector<std::string> targetNames(const tinygltf::Model& m, int node) {
  std::vector<std::string> names;
  const tinygltf::Value& v = m.meshes[size_t(m.nodes[size_t(node)].mesh)].extras.Get("targetNames");
  for (size_t i = 0; i < v.ArrayLen(); ++i) names.push_back(v.Get(int(i)).Get<std::string>());
  return names;
}

fs::path tempGlb(const std::string& stem) {
  return fs::temp_directory_path() / ("facestyler_" + stem + "_" + std::to_string(::getpid()) + ".glb");
}

}  // namespace

TEST(GltfExport, CarriesTheArkitAndOculusShapesUnderTheirNamesOnEveryHeadMesh) {
  Fixture& f = fixture();
  ASSERT_EQ(avatarShapes().size(), kAvatarNames.size());
  for (size_t i = 0; i < kAvatarNames.size(); ++i) EXPECT_EQ(avatarShapes()[i].name, kAvatarNames[i]) << i;
  for (const MorphSet set : {MorphSet::Arkit, MorphSet::All, MorphSet::Mpeg4}) {
    const fs::path out = tempGlb("gltf_sets");
    GltfExportOptions options;
    options.morphs = set;
    exportHeadGltf(f.head, f.assets, f.rig, options, out);
    const tinygltf::Model m = load(out);
    fs::remove(out);
    for (const char* mesh : {"skin", "mouth"}) {
      const std::vector<std::string> names = targetNames(m, nodeNamed(m, mesh));
      const size_t fapTargets = size_t(std::count_if(names.begin(), names.end(), [](const std::string& n) {
        return n.rfind("fap", 0) == 0 || n.rfind("expression_", 0) == 0;
      }));
      size_t avatar = 0;
      for (const std::string& want : kAvatarNames) avatar += std::count(names.begin(), names.end(), want);
      EXPECT_EQ(avatar, set == MorphSet::Mpeg4 ? 0u : kAvatarNames.size()) << mesh;
      EXPECT_EQ(fapTargets > 0, set != MorphSet::Arkit) << mesh;
      // The arcs' correctives: the jaw's and the four lids' power-series terms 2-5.
      std::vector<std::string> arcs;
      for (const char* fap : {"fap3_open_jaw", "fap19_close_t_l_eyelid", "fap20_close_t_r_eyelid",
                              "fap21_close_b_l_eyelid", "fap22_close_b_r_eyelid"})
        for (int n = 2; n <= 5; ++n) arcs.push_back("arkit_arc_" + std::string(fap) + "^" + std::to_string(n));
      size_t arc = 0;
      for (const std::string& want : arcs) arc += std::count(names.begin(), names.end(), want);
      EXPECT_EQ(arc, set == MorphSet::Mpeg4 ? 0u : arcs.size()) << mesh;
      if (set == MorphSet::Arkit)
        EXPECT_EQ(names.size(), kAvatarNames.size() + arcs.size()) << mesh << ": nothing but the avatar set";
    }
    const tinygltf::Mesh& eye = m.meshes[size_t(m.nodes[size_t(nodeNamed(m, "eye_left_ball"))].mesh)];
    EXPECT_EQ(eye.primitives[0].targets.size(), set == MorphSet::Mpeg4 ? 0u : 10u) << "the eyes' looks";
  }
  EXPECT_THROW(morphSetFromName("blender"), Error);
}

// The export guide's table of the avatar shapes (docs/guide/export.md, "Avatar
// shapes") is the code's: every shape made of FAP values has its row, with those values.
TEST(GltfExport, TheExportGuidesShapeTableIsTheCodes) {
  const fs::path guide = fs::path(FACESTYLER_TEST_DATA_DIR) / ".." / ".." / "docs" / "guide" / "export.md";
  std::ifstream in(guide);
  ASSERT_TRUE(in) << guide;
  std::map<std::string, std::string> rows;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("| `", 0) == 0) {
      const size_t end = line.find("` | ");
      if (end != std::string::npos) rows[line.substr(3, end - 3)] = line.substr(end + 4);
    }
  size_t checked = 0;
  for (const AvatarShape& s : avatarShapes()) {
    if (s.name.rfind("viseme_", 0) == 0 || s.turnsEyes()) continue;
    std::string want;
    for (int f = 1; f <= int(kFapCount); ++f) {
      const float v = s.faps[size_t(f - 1)];
      if (v == 0.0f) continue;
      char buf[96];
      std::snprintf(buf, sizeof buf, "%s%d %s %+d", want.empty() ? "" : ", ", f, std::string(fap(f).name).c_str(),
                    int(v));
      want += buf;
    }
    ASSERT_TRUE(rows.count(s.name)) << s.name << " has no row in " << guide;
    EXPECT_EQ(rows[s.name], want + " |") << s.name;
    ++checked;
  }
  EXPECT_GE(checked, 40u);
}

// Each avatar shape is the rig's own deformation of its FAP values: what a
// reader shows at weight 1 is where the engine puts every vertex.
TEST(GltfExport, EachArkitShapeIsTheEnginesDeformationOfItsFaps) {
  Fixture& f = fixture();
  const fs::path out = tempGlb("gltf_arkit_shapes");
  GltfExportOptions options;
  options.morphs = MorphSet::Arkit;
  exportHeadGltf(f.head, f.assets, f.rig, options, out);
  const tinygltf::Model m = load(out);
  fs::remove(out);
  const int skin = nodeNamed(m, "skin");
  const tinygltf::Primitive& p = m.meshes[size_t(m.nodes[size_t(skin)].mesh)].primitives[0];
  const std::vector<glm::vec3> rest = readAccessor<glm::vec3>(m, p.attributes.at("POSITION"));
  const std::vector<uint32_t> source = rigVertexOf(f.assets.skin, f.rig);
  ASSERT_EQ(p.targets.size(), avatarShapes().size() + 20) << "the shapes, then their arcs' correctives";
  double worst = 0;
  for (size_t t = 0; t < avatarShapes().size(); ++t) {
    const AvatarShape& s = avatarShapes()[t];
    const std::vector<glm::vec3> d = readAccessor<glm::vec3>(m, p.targets[t].at("POSITION"));
    const std::vector<glm::vec3> engine = deformSkin(f.head, f.rig, s.faps);
    double most = 0, sideways = 0, total = 0;  // the motion's largest, and its centre across the face
    double towards = 0;                        // the largest motion along x
    for (size_t v = 0; v < d.size(); ++v) {
      if (std::abs(d[v].x) > std::abs(towards)) towards = d[v].x;
      worst = std::max(worst, double(glm::length(rest[v] + d[v] - engine[source[v]])));
      most = std::max(most, double(glm::length(d[v])));
      sideways += double(glm::length(d[v]) * rest[v].x);
      total += double(glm::length(d[v]));
    }
    const bool moves = std::any_of(s.faps.begin(), s.faps.end(), [](float x) { return x != 0; });
    if (moves && s.name != "tongueOut") EXPECT_GT(most, 0.0005) << s.name << " moves the skin";
    if (!moves) EXPECT_EQ(most, 0.0) << s.name << " moves nothing";
    // A "Left" shape moves the person's left side (+x), or moves the face towards it.
    if (s.name.ends_with("Left") && moves)
      EXPECT_TRUE(sideways / total > 0.004 || towards > 0.0005) << s.name << ": the person's left (+x)";
    if (s.name.ends_with("Right") && moves)
      EXPECT_TRUE(sideways / total < -0.004 || towards < -0.0005) << s.name << ": the person's right (-x)";
  }
  EXPECT_LE(worst, 1e-5) << "a shape differs from the engine's deformation of its FAPs";
}

// A FAP animation exported with the ARKit shapes alone: each xface frame's
// fitted weights and their arcs' correctives, applied as a reader applies
// them, put the skin and the mouth where the engine's own FAP deformation
// puts them.
TEST(GltfExport, ArkitWeightsFollowTheEnginesDeformationOverTheXfaceFiles) {
  Fixture& f = fixture();
  const std::vector<uint32_t> source = rigVertexOf(f.assets.skin, f.rig);
  const MouthInterior mouth = buildMouthInterior(f.head);
  std::vector<double> errors;
  double largestMotion = 0;
  for (const auto& entry : fs::directory_iterator(kXface)) {
    if (entry.path().extension() != ".fap") continue;
    const FapStream stream = readFap(entry.path());
    const tinygltf::Model m = exportedAnimation(f, stream, MorphSet::Arkit);
    ASSERT_GE(nodeNamed(m, "skin"), 0);
    ASSERT_GE(nodeNamed(m, "mouth"), 0);
    FapValues state{};
    for (size_t i = 0; i < stream.frames.size(); ++i) {
      const FapValues values = expandFrame(stream.frames[i], state);
      const FrameError d = frameError(f, m, i, values, source, mouth);
      largestMotion = std::max(largestMotion, d.motion);
      errors.push_back(std::max(d.skin, d.mouth));
    }
  }
  ASSERT_GT(errors.size(), 100u);
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2], p95 = errors[errors.size() * 95 / 100], most = errors.back();
  std::printf(
      "ARKit weights vs engine over %zu xface frames: per-frame worst vertex median %.3f mm, p95 %.3f mm, max %.3f mm "
      "(largest motion %.1f mm)\n",
      errors.size(), median * 1000, p95 * 1000, most * 1000, largestMotion * 1000);
  EXPECT_GT(largestMotion, 0.005);
  // The figure, the FAP targets' check: every frame's worst vertex.
  EXPECT_LE(most, 0.0005);
  EXPECT_LE(p95, 0.0004);
}

// A reader that drives the 52 weights alone (a live face tracker's stream)
// blends the jaw and the lids along straight lines: the arcs' correctives are
// what bring the xface frames within 0.5 mm. Without them the chords show.
TEST(GltfExport, ArkitShapesWithoutTheirArcsAreChords) {
  Fixture& f = fixture();
  const ArkitFit fit(f.head, f.rig);
  std::vector<double> errors;
  for (const char* name : {"joy.fap", "fear.fap"}) {
    const FapStream stream = readFap(kXface / name);
    FapValues state{};
    for (size_t i = 0; i < stream.frames.size(); ++i) {
      const FapValues values = expandFrame(stream.frames[i], state);
      if (i % 4) continue;
      const std::vector<float> w = fit.weights(values);
      const std::vector<glm::vec3> engine = fit.engine(values), blended = fit.blend(w);
      double worst = 0;
      for (size_t v = 0; v < engine.size(); ++v) worst = std::max(worst, double(glm::length(engine[v] - blended[v])));
      errors.push_back(worst);
    }
  }
  std::sort(errors.begin(), errors.end());
  std::printf("the 52 ARKit shapes alone (no arcs) vs the engine: median %.3f mm, max %.3f mm over %zu frames\n",
              errors[errors.size() / 2] * 1000, errors.back() * 1000, errors.size());
  EXPECT_GT(errors.back(), 0.001) << "the jaw's chord at fear's open mouth";
  EXPECT_LE(errors.back(), 0.004);
}

namespace {

std::string joined(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (std::string_view p : parts) out += p;
  return out;
}

// Mixamo's (and Ready Player Me's) bones and their parents, as the spec.
std::vector<std::pair<std::string, std::string>> mixamoBones() {
  std::vector<std::pair<std::string, std::string>> b = {
      {"Hips", ""},     {"Spine", "Hips"},       {"Spine1", "Spine"}, {"Spine2", "Spine1"}, {"Neck", "Spine2"},
      {"Head", "Neck"}, {"HeadTop_End", "Head"}, {"LeftEye", "Head"}, {"RightEye", "Head"}};
  for (const std::string s : {"Left", "Right"}) {
    b.push_back({s + "Shoulder", "Spine2"});
    b.push_back({s + "Arm", s + "Shoulder"});
    b.push_back({s + "ForeArm", s + "Arm"});
    b.push_back({s + "Hand", s + "ForeArm"});
    for (const std::string f : {"Thumb", "Index", "Middle", "Ring", "Pinky"})
      for (int k = 1; k <= 4; ++k)
        b.push_back({joined({s, "Hand", f, std::to_string(k)}),
                     k == 1 ? s + "Hand" : joined({s, "Hand", f, std::to_string(k - 1)})});
    b.push_back({s + "UpLeg", "Hips"});
    b.push_back({s + "Leg", s + "UpLeg"});
    b.push_back({s + "Foot", s + "Leg"});
    b.push_back({s + "ToeBase", s + "Foot"});
    b.push_back({s + "Toe_End", s + "ToeBase"});
  }
  return b;
}

struct BodyFixture {
  GenericBody generic = loadMakeHumanBody();
  TriangleMesh bust;
  Image8 bustMap{16, 16, 0};
  AvatarBody body;
  BodyFixture() {
    Fixture& f = fixture();
    bust = joinBust(f.head.bust, f.head.skin);
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) {
        std::uint8_t* p = bustMap.at(x, y);
        p[0] = 40, p[1] = 60, p[2] = 160, p[3] = 255;  // a blue shirt
      }
    body = buildAvatarBody(generic, bust, bustMap, f.rig);
  }
};

BodyFixture& bodyFixture() {
  static BodyFixture b;
  return b;
}

}  // namespace

TEST(AvatarBody, HasMixamosSkeletonStandingInATPose) {
  const AvatarBody& b = bodyFixture().body;
  const auto bones = mixamoBones();
  ASSERT_EQ(b.joints.size(), bones.size());
  for (const auto& [name, parent] : bones) {
    const int j = b.joint(name);
    ASSERT_GE(j, 0) << name;
    EXPECT_EQ(parent.empty() ? -1 : b.joint(parent), b.joints[size_t(j)].parent) << name << "'s parent";
  }
  auto at = [&](const std::string& n) { return b.joints[size_t(b.joint(n))].position; };
  const AnimationRig& rig = fixture().rig;
  EXPECT_LT(glm::length(at("Head") - glm::vec3(rig.uniforms.headPivot)), 1e-5f);
  EXPECT_LT(glm::length(at("LeftEye") - glm::vec3(rig.uniforms.leftEye)), 1e-5f);
  for (const float side : {1.0f, -1.0f}) {
    const std::string s = side > 0 ? "Left" : "Right";
    // The arm straight out sideways, level with the shoulder.
    const glm::vec3 arm = at(s + "Arm"), fore = at(s + "ForeArm"), hand = at(s + "Hand");
    EXPECT_GT(side * (fore.x - arm.x), 0.2f) << s;
    EXPECT_GT(side * (hand.x - fore.x), 0.15f) << s;
    EXPECT_LT(std::abs(hand.y - arm.y), 0.01f) << s << ": the hand level with the shoulder";
    EXPECT_LT(std::abs(hand.z - arm.z), 0.01f) << s;
    // Five fingers apart, each running out from the hand.
    for (const std::string f : {"Thumb", "Index", "Middle", "Ring", "Pinky"}) {
      const std::string finger = joined({s, "Hand", f});
      EXPECT_GT(glm::length(at(finger + "4") - at(finger + "1")), 0.03f) << finger;
      for (const std::string g : {"Thumb", "Index", "Middle", "Ring", "Pinky"}) {
        const std::string other = joined({s, "Hand", g});
        if (f < g) EXPECT_GT(glm::length(at(finger + "4") - at(other + "4")), 0.01f) << finger << " " << other;
      }
    }
    // Legs down to the feet, toes forward.
    EXPECT_GT(at(s + "UpLeg").y, at(s + "Leg").y + 0.3f);
    EXPECT_GT(at(s + "Leg").y, at(s + "Foot").y + 0.3f);
    EXPECT_GT(at(s + "ToeBase").z, at(s + "Foot").z + 0.05f);
    EXPECT_GT(side * at(s + "UpLeg").x, 0.03f);
  }
  EXPECT_GT(at("Neck").y, at("Spine2").y);
  EXPECT_GT(at("Spine2").y, at("Spine1").y);
  EXPECT_GT(at("Spine1").y, at("Spine").y);
  EXPECT_GT(at("Spine").y, at("Hips").y);
}

TEST(AvatarBody, IsSkinnedWithoutCracksAndColouredFromThePhoto) {
  BodyFixture& f = bodyFixture();
  const AvatarBody& b = f.body;
  for (const SkinnedMesh* m : {&b.body, &b.bust}) {
    ASSERT_EQ(m->joints.size(), m->mesh.vertices.size());
    for (size_t v = 0; v < m->weights.size(); ++v) {
      const glm::vec4 w = m->weights[v];
      ASSERT_NEAR(w.x + w.y + w.z + w.w, 1.0f, 1e-4f) << v;
      for (int k = 0; k < 4; ++k) ASSERT_LT(m->joints[v][k], b.joints.size());
    }
  }
  // The T-pose moved the arms (the span), and the bust and the body still
  // meet: their vertices coincident at rest are coincident stood.
  float span = 0;
  for (const Vertex& v : b.body.mesh.vertices) span = std::max(span, std::abs(v.position.x));
  EXPECT_GT(span, 0.7f) << "the hands out at the sides";
  std::map<std::tuple<int, int, int>, size_t> rest;
  auto key = [](glm::vec3 p) {
    return std::tuple<int, int, int>(int(std::lround(p.x * 1e5)), int(std::lround(p.y * 1e5)),
                                     int(std::lround(p.z * 1e5)));
  };
  for (size_t v = 0; v < f.generic.body.vertices.size(); ++v) rest[key(f.generic.body.vertices[v].position)] = v;
  size_t shared = 0;
  double gap = 0;
  for (size_t v = 0; v < f.bust.vertices.size(); ++v)
    if (auto it = rest.find(key(f.bust.vertices[v].position)); it != rest.end()) {
      ++shared;
      gap = std::max(gap,
                     double(glm::length(b.bust.mesh.vertices[v].position - b.body.mesh.vertices[it->second].position)));
    }
  EXPECT_GT(shared, 50u) << "the bust and the body share their cut";
  EXPECT_LT(gap, 1e-5) << "a crack between the bust and the body";
  // The neck's end of the bust stays where the head's skin meets it.
  const float cut = f.generic.cutY;
  for (size_t v = 0; v < f.bust.vertices.size(); ++v)
    if (f.bust.vertices[v].position.y > cut - 0.01f)
      ASSERT_LT(glm::length(b.bust.mesh.vertices[v].position - f.bust.vertices[v].position), 1e-5f);
  // Clothes from the bust map (blue), hands the neck's skin (the same map here: blue too), shoes dark.
  ASSERT_EQ(b.body.colours.size(), b.body.mesh.vertices.size());
  size_t blue = 0, dark = 0;
  for (const glm::vec3& c : b.body.colours) {
    blue += c.b > 2.0f * c.r && c.b > 0.2f;
    dark += c.r < 0.03f && c.g < 0.03f && c.b < 0.03f;
  }
  EXPECT_GT(blue, b.body.colours.size() / 4) << "the shirt's colour on the arms and the body";
  EXPECT_GT(dark, 100u) << "shoes";
}

// The body's GLB: the head's meshes with it, one skin over Mixamo's joints,
// the head turned by its Head joint; at rest every head vertex is where the
// head-only export puts it.
TEST(AvatarBody, ExportsWithTheHeadOnItsJoints) {
  Fixture& f = fixture();
  BodyFixture& bf = bodyFixture();
  HeadAssets assets = f.assets;
  assets.bust = bf.bust;
  assets.bustMap = bf.bustMap;
  const FapStream stream = readFap(kXface / "joy.fap");
  const fs::path out = tempGlb("gltf_body");
  GltfExportOptions options;
  options.body = &bf.body;
  options.animation = &stream;
  const GltfExportReport r = exportHeadGltf(f.head, assets, f.rig, options, out);
  const tinygltf::Model m = load(out);
  fs::remove(out);
  EXPECT_EQ(r.joints, mixamoBones().size());
  ASSERT_EQ(m.skins.size(), 1u);
  EXPECT_EQ(m.nodes[size_t(m.skins[0].skeleton)].name, "Hips");
  for (const char* mesh : {"skin", "mouth", "hair", "bust", "body", "eye_left_ball", "eye_right_ball"})
    EXPECT_GE(nodeNamed(m, mesh), 0) << mesh;
  // Frame 0 of joy is all but neutral; the head's rotation channel is on Head.
  bool headTurns = false;
  for (const auto& c : m.animations.at(0).channels)
    headTurns = headTurns || (m.nodes[size_t(c.target_node)].name == "Head" && c.target_path == "rotation");
  EXPECT_TRUE(headTurns);
  // A frame the head turns in: vertices on the head's top turn as the engine turns them.
  FapValues state{};
  size_t turned = 0;
  for (size_t i = 0; i < stream.frames.size(); ++i) {
    const FapValues values = expandFrame(stream.frames[i], state);
    if (std::abs(values[48]) < 2000.0f) continue;  // head yaw, AU
    const Evaluator e(m, i);
    const std::vector<glm::vec3> engine = deformSkin(f.head, f.rig, values);
    const std::vector<glm::vec3> gltf = e.positions(nodeNamed(m, "skin"));
    const std::vector<uint32_t> source = rigVertexOf(f.assets.skin, f.rig);
    double worst = 0;
    for (size_t v = 0; v < gltf.size(); ++v)
      if (f.rig.influences[source[v]].extra.x >= 1.0f)
        worst = std::max(worst, double(glm::length(gltf[v] - engine[source[v]]))), ++turned;
    EXPECT_LT(worst, 0.0005) << "frame " << i;
    break;
  }
  EXPECT_GT(turned, 100u) << "no frame of joy turns the head";
}
