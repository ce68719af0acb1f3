#include "export/head_gltf.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/version.h"
#include "export/internal/gltf_buffer.h"
#include "export/internal/head_morphs.h"
#include "fap/high_level.h"
#include "head/mouth.h"
#include "image/image_io.h"
#include "image/png_codec.h"
#include "image/resample.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <future>
#include <sstream>

namespace facestyler {
namespace {

using gltf::BufferBuilder;

void appendTargets(std::vector<MorphTarget>& to, std::vector<MorphTarget> more) {
  to.insert(to.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
}

// Rz(roll) Ry(yaw) Rx(pitch), as animated.vert composes them.
glm::quat euler(float pitch, float yaw, float roll) {
  return glm::angleAxis(roll, glm::vec3(0, 0, 1)) * glm::angleAxis(yaw, glm::vec3(0, 1, 0)) *
         glm::angleAxis(pitch, glm::vec3(1, 0, 0));
}

struct Skeleton {
  int neck = -1;          // the root node: "neck", or the body's "Hips"
  std::vector<int> head;  // head_0 ... head_N: node indices; the body's: its Head node alone
  int leftEye = -1, rightEye = -1;
  std::vector<int> joints;  // the skin's joint list (node indices); head_k is joint k
  int leftEyeJoint = 0, rightEyeJoint = 0;
  int neckJoint = -1, headJoint = -1;  // the body's (its head meshes blend the two)

  // Joints and weights of a vertex turning with the head by `w` (0..1).
  void turnWeights(float w, glm::u8vec4& j, glm::vec4& wt) const;
};

std::vector<double> d3(glm::vec3 v) { return {v.x, v.y, v.z}; }

int addNode(tinygltf::Model& m, const std::string& name) {
  tinygltf::Node n;
  n.name = name;
  m.nodes.push_back(n);
  return int(m.nodes.size() - 1);
}

// The model's one skin: the skeleton's joints, rooted at its first node.
void addSkin(tinygltf::Model& m, BufferBuilder& buf, const std::string& name, const Skeleton& s,
             const std::vector<glm::mat4>& inverseBind) {
  tinygltf::Skin skin;
  skin.name = name;
  skin.joints = s.joints;
  skin.skeleton = s.neck;
  skin.inverseBindMatrices = buf.mat4(inverseBind);
  m.skins.push_back(skin);
}

Skeleton buildSkeleton(tinygltf::Model& m, BufferBuilder& buf, const AnimationRig& rig) {
  Skeleton s;
  const glm::vec3 pivot(rig.uniforms.headPivot), le(rig.uniforms.leftEye), re(rig.uniforms.rightEye);
  s.neck = addNode(m, "neck");
  std::vector<glm::mat4> inverseBind;
  for (int k = 0; k <= kHeadTurnSteps; ++k) {
    const int n = addNode(m, "head_" + std::to_string(k));
    m.nodes[size_t(n)].translation = d3(pivot);
    m.nodes[size_t(s.neck)].children.push_back(n);
    s.head.push_back(n);
    s.joints.push_back(n);
    inverseBind.push_back(glm::translate(glm::mat4(1.0f), -pivot));
  }
  auto eye = [&](const std::string& name, glm::vec3 centre, int& node, int& joint) {
    node = addNode(m, name);
    m.nodes[size_t(node)].translation = d3(centre - pivot);
    m.nodes[size_t(s.head.back())].children.push_back(node);
    joint = int(s.joints.size());
    s.joints.push_back(node);
    inverseBind.push_back(glm::translate(glm::mat4(1.0f), -centre));
  };
  eye("eye_left", le, s.leftEye, s.leftEyeJoint);
  eye("eye_right", re, s.rightEye, s.rightEyeJoint);
  addSkin(m, buf, "head", s, inverseBind);
  return s;
}

// The body's skeleton (export/avatar_body.h): its joints as nodes under
// Mixamo's names, each a translation from its parent.
Skeleton buildBodySkeleton(tinygltf::Model& m, BufferBuilder& buf, const AvatarBody& body) {
  Skeleton s;
  std::vector<glm::mat4> inverseBind;
  for (size_t j = 0; j < body.joints.size(); ++j) {
    const BodyJoint& joint = body.joints[j];
    const int node = addNode(m, joint.name);
    const glm::vec3 from = joint.parent >= 0 ? body.joints[size_t(joint.parent)].position : glm::vec3(0.0f);
    m.nodes[size_t(node)].translation = d3(joint.position - from);
    if (joint.parent >= 0) m.nodes[size_t(s.joints[size_t(joint.parent)])].children.push_back(node);
    s.joints.push_back(node);
    inverseBind.push_back(glm::translate(glm::mat4(1.0f), -joint.position));
  }
  s.neck = s.joints[size_t(body.hips)];
  s.head = {s.joints[size_t(body.head)]};
  s.leftEye = s.joints[size_t(body.leftEye)], s.rightEye = s.joints[size_t(body.rightEye)];
  s.leftEyeJoint = body.leftEye, s.rightEyeJoint = body.rightEye;
  s.neckJoint = body.neck, s.headJoint = body.head;
  addSkin(m, buf, "body", s, inverseBind);
  return s;
}

void Skeleton::turnWeights(float w, glm::u8vec4& j, glm::vec4& wt) const {
  const float t = std::clamp(w, 0.0f, 1.0f);
  if (headJoint >= 0) {  // the body: Head and Neck blended (linear blend skinning)
    j = glm::u8vec4(uint8_t(headJoint), uint8_t(neckJoint), 0, 0);
    wt = glm::vec4(t, 1.0f - t, 0, 0);
    if (t <= 0.0f) j = glm::u8vec4(uint8_t(neckJoint), 0, 0, 0), wt = glm::vec4(1, 0, 0, 0);
    if (t >= 1.0f) j = glm::u8vec4(uint8_t(headJoint), 0, 0, 0), wt = glm::vec4(1, 0, 0, 0);
    return;
  }
  const float steps = t * float(kHeadTurnSteps);
  const int k0 = std::min(int(std::floor(steps)), kHeadTurnSteps - 1);
  const float f = steps - float(k0);
  j = glm::u8vec4(k0, k0 + 1, 0, 0);
  wt = glm::vec4(1.0f - f, f, 0, 0);
  if (f <= 0.0f) wt = glm::vec4(1, 0, 0, 0), j = glm::u8vec4(k0, 0, 0, 0);
  if (f >= 1.0f) wt = glm::vec4(1, 0, 0, 0), j = glm::u8vec4(k0 + 1, 0, 0, 0);
}

// A map encoded (downscaled first, if asked) on its own thread; or, when it
// goes out as PNG at its own size and its PNG file is at hand, that file.
std::shared_future<std::vector<std::byte>> encodeLater(const Image8& img, const std::string& format, uint32_t maxSide,
                                                       const std::vector<std::byte>* png = nullptr) {
  const bool shrink = maxSide && uint32_t(std::max(img.width, img.height)) > maxSide;
  if (format == "png" && !shrink && png && hasPngSignature(*png)) {
    std::promise<std::vector<std::byte>> asIs;
    asIs.set_value(*png);
    return asIs.get_future().share();
  }
  return std::async(std::launch::async,
                    [&img, format, maxSide, shrink] {
                      return encodeImage(shrink ? boxDownsample(img, int(maxSide)) : img, format);
                    })
      .share();
}

int addImage(tinygltf::Model& m, BufferBuilder& buf, const std::string& name,
             const std::shared_future<std::vector<std::byte>>& encoded, const std::string& format) {
  tinygltf::Image image;
  image.name = name;
  image.mimeType = format == "jpeg" ? "image/jpeg" : "image/png";
  image.bufferView = buf.view(encoded.get());
  m.images.push_back(image);
  tinygltf::Texture t;
  t.source = int(m.images.size() - 1);
  t.sampler = 0;
  m.textures.push_back(t);
  return int(m.textures.size() - 1);
}

int addMaterial(tinygltf::Model& m, const std::string& name, int texture, bool blend, bool doubleSided,
                double roughness) {
  tinygltf::Material mat;
  mat.name = name;
  mat.pbrMetallicRoughness.baseColorTexture.index = texture;  // -1: none (vertex colours)
  mat.pbrMetallicRoughness.metallicFactor = 0.0;
  mat.pbrMetallicRoughness.roughnessFactor = roughness;
  mat.alphaMode = blend ? "BLEND" : "OPAQUE";
  mat.doubleSided = doubleSided;
  m.materials.push_back(mat);
  return int(m.materials.size() - 1);
}

struct MeshPart {
  std::string name;
  const TriangleMesh* mesh = nullptr;
  int material = -1;
  std::vector<glm::u8vec4> joints;
  std::vector<glm::vec4> weights;
  const std::vector<MorphTarget>* targets = nullptr;
  const std::vector<glm::vec3>* colours = nullptr;  // COLOR_0, for a mesh without a map
};

int addMesh(tinygltf::Model& m, BufferBuilder& buf, const MeshPart& part, int skin) {
  const TriangleMesh& mesh = *part.mesh;
  std::vector<glm::vec3> pos, nrm;
  std::vector<glm::vec2> uv;
  for (const Vertex& v : mesh.vertices) {
    pos.push_back(v.position);
    const float len = glm::length(v.normal);
    nrm.push_back(len > 1e-6f ? v.normal / len : glm::vec3(0, 0, 1));
    uv.push_back(v.uv);
  }
  tinygltf::Primitive p;
  p.mode = TINYGLTF_MODE_TRIANGLES;
  p.attributes["POSITION"] = buf.vec3(pos, TINYGLTF_TARGET_ARRAY_BUFFER, true);
  p.attributes["NORMAL"] = buf.vec3(nrm);
  if (!part.colours) p.attributes["TEXCOORD_0"] = buf.vec2(uv);
  if (part.colours) p.attributes["COLOR_0"] = buf.vec3(*part.colours);
  p.attributes["JOINTS_0"] = buf.joints(part.joints);
  p.attributes["WEIGHTS_0"] = buf.vec4(part.weights);
  p.indices = buf.indices(mesh.indices);
  p.material = part.material;
  tinygltf::Mesh gm;
  gm.name = part.name;
  if (part.targets) {
    std::vector<tinygltf::Value> names;
    for (const MorphTarget& t : *part.targets) {
      p.targets.push_back({{"POSITION", buf.offsets(t.offsets)}});
      gm.weights.push_back(0.0);
      names.emplace_back(t.name);
    }
    tinygltf::Value::Object extras;
    extras["targetNames"] = tinygltf::Value(names);
    gm.extras = tinygltf::Value(extras);
  }
  gm.primitives.push_back(p);
  m.meshes.push_back(gm);
  const int node = addNode(m, part.name);
  m.nodes[size_t(node)].mesh = int(m.meshes.size() - 1);
  m.nodes[size_t(node)].skin = skin;
  return node;
}

// A frame's target weights: the FAP targets' from its values; the ARKit
// shapes' fitted, where the head has no FAP targets (the eyes' looks stay 0:
// the eye joints turn them).
std::vector<float> frameWeights(const std::vector<MorphTarget>& targets, const FapValues& values,
                                const std::vector<float>* arkit) {
  std::vector<float> w = morphWeights(targets, values);
  if (arkit)
    for (size_t i = 0; i < targets.size(); ++i) {
      const int a = targets[i].avatar;
      if (a >= 0 && size_t(a) < arkit->size() && !avatarShapes()[size_t(a)].turnsEyes()) w[i] = (*arkit)[size_t(a)];
      if (targets[i].arkitArc) w[i] = arkitArcWeight(*targets[i].drive, *arkit);
    }
  return w;
}

void addAnimation(tinygltf::Model& m, BufferBuilder& buf, const GltfExportOptions& o, const GenericHead& head,
                  const AnimationRig& rig, const Skeleton& s,
                  const std::vector<std::pair<int, const std::vector<MorphTarget>*>>& morphed) {
  const FapStream& stream = *o.animation;
  if (stream.frames.empty()) throw Error(ErrorKind::InvalidInput, "the FAP stream has no frames to export");
  const double fps = stream.fps > 0.0 ? stream.fps : 25.0;
  std::vector<FapValues> frames;
  FapValues state{};
  for (const FapFrame& f : stream.frames) frames.push_back(expandFrame(f, state));
  std::vector<float> times(frames.size());
  for (size_t i = 0; i < frames.size(); ++i) times[i] = float(double(i) / fps);
  tinygltf::Animation anim;
  anim.name = o.animationName;
  const int input = buf.scalars(times, true);
  auto channel = [&](int node, const std::string& path, int output) {
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.output = output;
    sampler.interpolation = "LINEAR";
    anim.samplers.push_back(sampler);
    tinygltf::AnimationChannel c;
    c.sampler = int(anim.samplers.size() - 1);
    c.target_node = node;
    c.target_path = path;
    anim.channels.push_back(c);
  };
  std::vector<std::vector<float>> arkit;
  if (o.morphs == MorphSet::Arkit) {
    const ArkitFit fit(head, rig);
    for (const FapValues& v : frames) arkit.push_back(fit.weights(v, arkit.empty() ? nullptr : &arkit.back()));
  }
  for (const auto& [node, targets] : morphed) {
    std::vector<float> weights;
    for (size_t f = 0; f < frames.size(); ++f) {
      const std::vector<float> w = frameWeights(*targets, frames[f], arkit.empty() ? nullptr : &arkit[f]);
      weights.insert(weights.end(), w.begin(), w.end());
    }
    channel(node, "weights", buf.scalars(weights));
  }
  const float au = Fapu::AU;
  const int turning = s.headJoint >= 0 ? 1 : kHeadTurnSteps;  // the body's Head turns whole
  for (int k = 1; k <= turning; ++k) {
    std::vector<glm::vec4> q;
    const float f = float(k) / float(turning);
    for (const FapValues& v : frames) {
      const glm::quat r = euler(v[47] * au * f, v[48] * au * f, v[49] * au * f);
      q.emplace_back(r.x, r.y, r.z, r.w);
    }
    channel(s.head[size_t(s.headJoint >= 0 ? 0 : k)], "rotation", buf.vec4(q, 0));
  }
  const glm::vec3 pivot(rig.uniforms.headPivot);
  auto eye = [&](int node, bool left) {
    const glm::vec4 e = left ? rig.uniforms.leftEye : rig.uniforms.rightEye;
    std::vector<glm::vec4> q;
    std::vector<glm::vec3> t;
    for (const FapValues& v : frames) {
      const glm::quat r = euler(v[left ? 24 : 25] * au, v[left ? 22 : 23] * au, 0.0f);
      q.emplace_back(r.x, r.y, r.z, r.w);
      t.push_back(glm::vec3(e) - pivot + glm::vec3(0, 0, v[left ? 26 : 27] * e.w));
    }
    channel(node, "rotation", buf.vec4(q, 0));
    channel(node, "translation", buf.vec3(t, 0));
  };
  eye(s.leftEye, true);
  eye(s.rightEye, false);
  m.animations.push_back(anim);
}

// The glTF being assembled: the model, its buffer, the skeleton, the scene's
// root nodes, the morphed meshes (for the animation) and the report.
struct Assembly {
  tinygltf::Model m;
  BufferBuilder buf{m};
  Skeleton s;
  std::vector<int> roots;
  std::vector<std::pair<int, const std::vector<MorphTarget>*>> morphed;
  GltfExportReport report;
  const std::string& format;
  uint32_t textureSize;
  // A mesh part added as one node under the scene.
  void add(const MeshPart& part) { roots.push_back(addMesh(m, buf, part, 0)); }
  // A mesh moved whole by one joint (its targets, if any).
  void rigid(const std::string& name, const TriangleMesh& mesh, int material, int joint,
             const std::vector<MorphTarget>* targets = nullptr) {
    MeshPart part{name, &mesh, material};
    part.targets = targets && !targets->empty() ? targets : nullptr;
    part.joints.assign(mesh.vertices.size(), glm::u8vec4(uint8_t(joint), 0, 0, 0));
    part.weights.assign(mesh.vertices.size(), glm::vec4(1, 0, 0, 0));
    add(part);
    report.vertices += mesh.vertices.size();
  }
  int textured(const std::string& name, const Image8& map, bool blend, bool doubleSided, double roughness) {
    return addMaterial(m, name, addImage(m, buf, name, encodeLater(map, format, textureSize), format), blend,
                       doubleSided, roughness);
  }
};

// The skin: its targets from the rig (seam duplicates move as the vertex they copy).
void addSkin(Assembly& a, const GenericHead& head, const HeadAssets& assets, const AnimationRig& rig,
             const GltfExportOptions& options, const std::shared_future<std::vector<std::byte>>& faceBytes,
             std::vector<MorphTarget>& skinTargets) {
  const std::vector<uint32_t> source = rigVertexOf(assets.skin, rig);
  std::vector<shader_abi::VertexInfluences> skinInfluences;
  std::vector<glm::vec3> skinRest;
  for (size_t v = 0; v < assets.skin.vertices.size(); ++v) {
    skinInfluences.push_back(rig.influences[source[v]]);
    skinRest.push_back(assets.skin.vertices[v].position);
  }
  const auto deformDisplayedSkin = [&](const FapValues& values) {
    const std::vector<glm::vec3> moved = deformSkin(head, rig, values);
    std::vector<glm::vec3> all(source.size());
    for (size_t v = 0; v < source.size(); ++v)
      all[v] = moved[source[v]] + (skinRest[v] - head.skin.vertices[source[v]].position);
    return all;
  };
  if (options.morphs != MorphSet::Arkit)
    skinTargets = buildMorphTargets(skinRest, skinInfluences, rig, deformDisplayedSkin);
  if (options.morphs != MorphSet::Mpeg4) {
    appendTargets(skinTargets, avatarTargets(skinRest, deformDisplayedSkin));
    appendTargets(skinTargets, arkitArcTargets(skinRest, skinInfluences, rig));
  }
  MeshPart skinPart{"skin", &assets.skin,
                    addMaterial(a.m, "skin", addImage(a.m, a.buf, "face", faceBytes, a.format), false, false, 0.6)};
  for (const auto& inf : skinInfluences) {
    skinPart.joints.emplace_back();
    skinPart.weights.emplace_back();
    a.s.turnWeights(inf.extra.x, skinPart.joints.back(), skinPart.weights.back());
  }
  skinPart.targets = &skinTargets;
  a.add(skinPart);
  a.morphed.push_back({a.roots.back(), &skinTargets});
  a.report.skinTargets = skinTargets.size();
  a.report.vertices += assets.skin.vertices.size();
}

// The mouth interior: teeth, cavity and tongue, with the rig's targets.
void addMouth(Assembly& a, const HeadAssets& assets, const AnimationRig& rig, const GltfExportOptions& options,
              const std::shared_future<std::vector<std::byte>>& mouthBytes, std::vector<MorphTarget>& mouthTargets) {
  if (!rig.mouth) throw Error(ErrorKind::InvalidInput, "the animation rig has no mouth interior");
  const MouthInterior& mouth = *rig.mouth;
  if (mouth.mesh.vertices.size() != assets.mouth->vertices.size() ||
      rig.mouthInfluences.size() != mouth.mesh.vertices.size())
    throw Error(ErrorKind::InvalidInput, "the mouth does not match the animation rig");
  std::vector<glm::vec3> rest;
  for (const Vertex& v : mouth.mesh.vertices) rest.push_back(v.position);
  const auto deform = [&](const FapValues& values) { return deformMouth(mouth, rig, values); };
  if (options.morphs != MorphSet::Arkit) mouthTargets = buildMorphTargets(rest, rig.mouthInfluences, rig, deform);
  if (options.morphs != MorphSet::Mpeg4) {
    appendTargets(mouthTargets, avatarTargets(rest, deform));
    appendTargets(mouthTargets, arkitArcTargets(rest, rig.mouthInfluences, rig));
  }
  MeshPart part{"mouth", &*assets.mouth,
                addMaterial(a.m, "mouth", addImage(a.m, a.buf, "mouth", mouthBytes, a.format), false, true, 0.4)};
  for (size_t v = 0; v < rest.size(); ++v) {
    part.joints.emplace_back();
    part.weights.emplace_back();
    a.s.turnWeights(rig.mouthInfluences[v].extra.x, part.joints.back(), part.weights.back());
  }
  part.targets = &mouthTargets;
  a.add(part);
  a.morphed.push_back({a.roots.back(), &mouthTargets});
  a.report.mouthTargets = mouthTargets.size();
  a.report.vertices += rest.size();
}

// The bust: with a body, skinned to the body's joints with the body stood in
// its T-pose; without, still on the first joint, which head rotation does not turn.
void addBust(Assembly& a, const HeadAssets& assets, const GltfExportOptions& options) {
  if (options.body) {
    const AvatarBody& body = *options.body;
    MeshPart bust{"bust", &body.bust.mesh, a.textured("bust", assets.bustMap, false, false, 0.8)};
    bust.joints = body.bust.joints, bust.weights = body.bust.weights;
    a.add(bust);
    MeshPart rest{"body", &body.body.mesh, addMaterial(a.m, "body", -1, false, false, 0.8)};
    rest.joints = body.body.joints, rest.weights = body.body.weights, rest.colours = &body.body.colours;
    a.add(rest);
    a.report.vertices += body.bust.mesh.vertices.size() + body.body.mesh.vertices.size();
  } else if (assets.bust && !assets.bustMap.empty()) {
    a.rigid("bust", *assets.bust, a.textured("bust", assets.bustMap, false, false, 0.8), 0);
  }
}

// GLB in one file; .gltf with its buffer in NAME.bin beside it. Returns the bytes written.
size_t serialise(tinygltf::Model& m, const std::filesystem::path& out) {
  const bool binary = out.extension() == ".glb";
  const std::filesystem::path bin = std::filesystem::path(out).replace_extension(".bin");
  std::vector<unsigned char> binData;
  if (!binary) binData = std::move(m.buffers[0].data), m.buffers[0].data.clear();
  tinygltf::TinyGLTF writer;
  std::ostringstream stream;
  if (!writer.WriteGltfSceneToStream(&m, stream, false, binary))
    throwFileError(ErrorKind::Io, out.string(), "the glTF writer failed");
  if (binary) {
    writeFileAtomically(out, stream.str());
    return stream.str().size();
  }
  nlohmann::json doc = nlohmann::json::parse(stream.str());
  doc["buffers"][0] = {{"byteLength", binData.size()}, {"uri", bin.filename().string()}};
  const std::string text = doc.dump(1);
  FileBatch batch;  // the .bin first, the .gltf that names it last
  batch.write(bin,
              [&](const std::filesystem::path& tmp) { writeBytesAtomically(tmp, std::as_bytes(std::span(binData))); });
  batch.write(out, [&](const std::filesystem::path& tmp) { writeFileAtomically(tmp, text); });
  batch.commit();
  return text.size() + binData.size();
}

}  // namespace

GltfExportReport exportHeadGltf(const GenericHead& head, const HeadAssets& assets, const AnimationRig& rig,
                                const GltfExportOptions& options, const std::filesystem::path& out) {
  const std::string ext = out.extension().string();
  if (ext != ".glb" && ext != ".gltf")
    throwFileError(ErrorKind::InvalidInput, out.string(), "the output must end in .glb or .gltf");
  if (options.textureFormat != "png" && options.textureFormat != "jpeg")
    throw Error(ErrorKind::InvalidInput, "the texture format must be png or jpeg, not " + options.textureFormat);
  if (assets.faceMap.empty()) throw Error(ErrorKind::InvalidInput, "the head has no face map to export");

  const std::string& format = options.textureFormat;
  const bool hasMouth = assets.mouth && !assets.mouthMap.empty(), hasHair = assets.hair && !assets.hairMap.empty();
  const auto faceBytes = encodeLater(assets.faceMap, format, options.textureSize, options.faceMapPng);
  const auto eyeBytes = encodeLater(assets.eyeTexture, format, options.textureSize);
  std::shared_future<std::vector<std::byte>> mouthBytes, hairBytes;
  if (hasMouth) mouthBytes = encodeLater(assets.mouthMap, format, options.textureSize);
  if (hasHair) hairBytes = encodeLater(assets.hairMap, "png", options.textureSize, options.hairMapPng);

  Assembly a{.format = format, .textureSize = options.textureSize};
  a.m.asset.version = "2.0";
  a.m.asset.generator = std::string(kProgramName) + " " + std::string(kVersion);
  tinygltf::Sampler sampler;
  sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
  sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
  sampler.wrapS = TINYGLTF_TEXTURE_WRAP_REPEAT;  // the skin's uvs pass 1 across the seam
  sampler.wrapT = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
  a.m.samplers.push_back(sampler);
  a.s = options.body ? buildBodySkeleton(a.m, a.buf, *options.body) : buildSkeleton(a.m, a.buf, rig);
  a.report.joints = a.s.joints.size();
  a.roots = {a.s.neck};

  std::vector<MorphTarget> skinTargets, mouthTargets, leftLooks, rightLooks;
  addSkin(a, head, assets, rig, options, faceBytes, skinTargets);
  if (hasMouth) addMouth(a, assets, rig, options, mouthBytes, mouthTargets);
  if (hasHair)
    a.rigid("hair", *assets.hair,
            addMaterial(a.m, "hair", addImage(a.m, a.buf, "hair", hairBytes, "png"), true, true, 0.8),
            a.s.headJoint >= 0 ? a.s.headJoint : kHeadTurnSteps);
  addBust(a, assets, options);
  const int eyeMaterial = addMaterial(a.m, "eye", addImage(a.m, a.buf, "eye", eyeBytes, format), false, false, 0.1);
  if (options.morphs != MorphSet::Mpeg4) {
    leftLooks = eyeLookTargets(assets.leftEye, glm::vec3(rig.uniforms.leftEye), true);
    rightLooks = eyeLookTargets(assets.rightEye, glm::vec3(rig.uniforms.rightEye), false);
  }
  a.rigid("eye_left_ball", assets.leftEye, eyeMaterial, a.s.leftEyeJoint, &leftLooks);
  a.rigid("eye_right_ball", assets.rightEye, eyeMaterial, a.s.rightEyeJoint, &rightLooks);
  a.report.eyeTargets = leftLooks.size() + rightLooks.size();
  a.report.meshes = a.m.meshes.size();

  if (options.animation) {
    addAnimation(a.m, a.buf, options, head, rig, a.s, a.morphed);
    a.report.frames = options.animation->frames.size();
  }
  tinygltf::Scene scene;
  scene.name = "Face Styler head";
  scene.nodes = a.roots;
  a.m.scenes.push_back(scene);
  a.m.defaultScene = 0;
  a.report.bytes = serialise(a.m, out);
  return a.report;
}

}  // namespace facestyler
