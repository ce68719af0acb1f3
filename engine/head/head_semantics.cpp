// Generic heads other than MakeHuman: any mesh assimp reads, plus a semantic
// JSON file saying where each FDP lies (and, optionally, the regions).
//
// The file's format: project/semantics_file.h.
// Regions are derived from the FDPs (head_regions.cpp), as for MakeHuman.
// The skin is the largest mesh whose name does not contain "eye"; eyes are
// meshes named *eye*, split into the person's left (+x) and right.
#include "core/atomic_file.h"
#include "core/error.h"
#include "head/eye_texture.h"
#include "head/generic_head.h"
#include "head/internal/head_regions.h"
#include "mesh/mesh_import.h"
#include "mesh/mesh_ops.h"
#include "project/semantics_file.h"

#include <algorithm>
#include <cmath>

namespace facestyler {

void writeSemantics(const std::filesystem::path& path, const GenericHead& head) {
  HeadSemantics s;
  s.fdp = head.fdp;
  s.eyeCenters = HeadSemantics::EyeCenters{head.leftEyeCenter, head.rightEyeCenter};
  writeFileAtomically(path, formatSemantics(s));
}

GenericHead loadGenericHead(const std::filesystem::path& meshPath, const std::filesystem::path& semanticsPath) {
  const HeadSemantics semantics = readSemantics(semanticsPath);
  std::vector<ImportedMesh> meshes = importMeshes(meshPath);
  GenericHead head;
  TriangleMesh eyes;
  const ImportedMesh* skin = nullptr;
  for (const ImportedMesh& m : meshes) {
    std::string lower = m.name;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (lower.find("eye") != std::string::npos) {
      appendMesh(eyes, m.mesh);
      if (m.diffuseTexture && head.eyeTexture.empty()) head.eyeTexture = *m.diffuseTexture;
    } else if (!skin || m.mesh.vertices.size() > skin->mesh.vertices.size()) {
      skin = &m;
    }
  }
  if (!skin) throwFileError(ErrorKind::Format, meshPath.string(), "no skin mesh (a mesh not named *eye*)");
  head.fdp = semantics.fdp;
  // Keep the lip line's two sides apart (an open mouth whose lips touch at rest).
  std::vector<glm::vec3> lipLine;
  {
    const glm::vec3 l = head.point({8, 3}), r = head.point({8, 4});
    const float cx = 0.5f * (l.x + r.x), mouthY = 0.5f * (head.point({2, 2}).y + head.point({2, 3}).y);
    float thinnest = 1e30f;
    for (const auto& loop : boundaryLoops(skin->mesh)) {
      Bounds b;
      for (uint32_t v : loop) b.add(skin->mesh.vertices[v].position);
      if (std::abs(b.center().x - cx) < 0.005f && std::abs(b.center().y - mouthY) < 0.006f &&
          b.size().x > 0.5f * std::abs(l.x - r.x) && b.size().y < thinnest) {
        thinnest = b.size().y;
        lipLine.clear();
        for (uint32_t v : loop) lipLine.push_back(skin->mesh.vertices[v].position);
      }
    }
  }
  head.skin = weldVertices(skin->mesh, 1e-6f, nullptr, lipLine);
  computeNormals(head.skin);
  head.leftEye = extractTriangles(eyes, [](const Vertex& v) { return v.position.x > 0.0f; });
  head.rightEye = extractTriangles(eyes, [](const Vertex& v) { return v.position.x < 0.0f; });
  if (head.leftEye.vertices.empty() || head.rightEye.vertices.empty())
    throwFileError(ErrorKind::Format, meshPath.string(), "needs eye meshes (named *eye*) on both sides");
  head.leftEyeCenter = boundsOf(head.leftEye).center();
  head.rightEyeCenter = boundsOf(head.rightEye).center();
  if (semantics.eyeCenters) {
    head.leftEyeCenter = semantics.eyeCenters->left;
    head.rightEyeCenter = semantics.eyeCenters->right;
  }
  mapEyeball(head.leftEye, head.leftEyeCenter);
  mapEyeball(head.rightEye, head.rightEyeCenter);
  if (head.eyeTexture.empty()) head.eyeTexture = Image8(64, 64, 235);

  // FDPs: each sits on the skin vertex at its position (or is off the surface: pupils, teeth, 7.1...).
  const float size = glm::length(boundsOf(head.skin).size());
  for (size_t i = 0; i < kFaceFdpCount; ++i) {
    int32_t nearest = kOffSurface;
    float best = 1e-4f * size;
    for (size_t v = 0; v < head.skin.vertices.size(); ++v) {
      const float d = glm::length(head.skin.vertices[v].position - head.fdp[i]);
      if (d <= best) {
        best = d;
        nearest = int32_t(v);
      }
    }
    head.fdpVertex[i] = nearest;
  }
  head.region = labelRegions(head);
  if (head.skin.triangleCount() > 10000)
    throwFileError(ErrorKind::Limit, meshPath.string(), "head has more than 10,000 triangles");
  return head;
}

}  // namespace facestyler
