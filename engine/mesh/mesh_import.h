// Mesh files through assimp (OBJ, glTF, Collada/ZAE, PLY, FBX, ...).
#pragma once

#include "image/image.h"
#include "mesh/triangle_mesh.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace facestyler {

struct ImportedMesh {
  std::string name;
  std::string material;
  TriangleMesh mesh;  // node transforms applied; identical vertices joined
  std::optional<Image8> diffuseTexture;  // embedded or next to the file, if any
};

// Every mesh in the file. Throws Error(Io/Format) naming the file.
std::vector<ImportedMesh> importMeshes(const std::filesystem::path& path);

// Writes a mesh as Wavefront OBJ (v, vt, vn, f), atomically.
void writeObj(const std::filesystem::path& path, const TriangleMesh& mesh, const std::string& comment = {});
// Several named meshes as OBJ objects ("o name") in one file.
void writeObj(const std::filesystem::path& path, const std::vector<std::pair<std::string, const TriangleMesh*>>& meshes,
              const std::string& comment = {});

}  // namespace facestyler
