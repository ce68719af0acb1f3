#include "mesh/mesh_import.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/input_file.h"
#include "image/image_io.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <functional>
#include <sstream>

namespace facestyler {
namespace {


std::optional<Image8> decodeEmbedded(const aiTexture* tex, const std::string& source) {
  if (!tex) return std::nullopt;
  if (tex->mHeight != 0) {  // raw ARGB8888 texels
    Image8 img(int(tex->mWidth), int(tex->mHeight));
    for (size_t i = 0; i < size_t(tex->mWidth) * tex->mHeight; ++i) {
      const aiTexel& t = tex->pcData[i];
      img.pixels[i * 4 + 0] = t.r;
      img.pixels[i * 4 + 1] = t.g;
      img.pixels[i * 4 + 2] = t.b;
      img.pixels[i * 4 + 3] = t.a;
    }
    return img;
  }
  // Compressed (PNG/JPEG) bytes: decoded from memory; the name gives the format by its extension.
  const std::string name = source + " (embedded texture)." + (tex->achFormatHint[0] ? tex->achFormatHint : "png");
  return decodeImage8(std::as_bytes(std::span(reinterpret_cast<const unsigned char*>(tex->pcData), tex->mWidth)), name);
}

}  // namespace

std::vector<ImportedMesh> importMeshes(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  checkInputFile(path);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      name, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals |
                aiProcess_SortByPType | aiProcess_FindDegenerates | aiProcess_ValidateDataStructure);
  if (!scene || !scene->mRootNode)
    throwFileError(ErrorKind::Format, name, std::string("cannot import mesh: ") + importer.GetErrorString());

  std::vector<ImportedMesh> out;
  std::function<void(const aiNode*, const aiMatrix4x4&)> walk = [&](const aiNode* node, const aiMatrix4x4& parent) {
    const aiMatrix4x4 transform = parent * node->mTransformation;
    aiMatrix3x3 normalMatrix(transform);
    normalMatrix.Inverse().Transpose();
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      const aiMesh* m = scene->mMeshes[node->mMeshes[i]];
      if (!(m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
      ImportedMesh im;
      im.name = m->mName.C_Str();
      const aiMaterial* material = scene->mMaterials[m->mMaterialIndex];
      aiString matName;
      material->Get(AI_MATKEY_NAME, matName);
      im.material = matName.C_Str();
      aiString texPath;
      if (material->GetTexture(aiTextureType_DIFFUSE, 0, &texPath) == AI_SUCCESS) {
        if (const aiTexture* embedded = scene->GetEmbeddedTexture(texPath.C_Str()))
          im.diffuseTexture = decodeEmbedded(embedded, name);
        else if (std::filesystem::exists(path.parent_path() / texPath.C_Str()))
          im.diffuseTexture = loadImage8(path.parent_path() / texPath.C_Str());
      }
      im.mesh.vertices.resize(m->mNumVertices);
      for (unsigned v = 0; v < m->mNumVertices; ++v) {
        const aiVector3D p = transform * m->mVertices[v];
        Vertex& dst = im.mesh.vertices[v];
        dst.position = {p.x, p.y, p.z};
        if (m->HasNormals()) {
          aiVector3D n = normalMatrix * m->mNormals[v];
          n.Normalize();
          dst.normal = {n.x, n.y, n.z};
        }
        if (m->HasTextureCoords(0)) dst.uv = {m->mTextureCoords[0][v].x, 1.0f - m->mTextureCoords[0][v].y};
      }
      for (unsigned f = 0; f < m->mNumFaces; ++f) {
        if (m->mFaces[f].mNumIndices != 3) continue;
        for (unsigned k = 0; k < 3; ++k) im.mesh.indices.push_back(m->mFaces[f].mIndices[k]);
      }
      out.push_back(std::move(im));
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) walk(node->mChildren[c], transform);
  };
  walk(scene->mRootNode, aiMatrix4x4());
  if (out.empty()) throwFileError(ErrorKind::Format, name, "contains no triangle mesh");
  return out;
}

void writeObj(const std::filesystem::path& path, const std::vector<std::pair<std::string, const TriangleMesh*>>& meshes,
              const std::string& comment) {
  std::ostringstream os;
  os.precision(7);
  if (!comment.empty()) os << "# " << comment << "\n";
  size_t base = 1;
  for (const auto& [name, mesh] : meshes) {
    if (!name.empty()) os << "o " << name << "\n";
    for (const Vertex& v : mesh->vertices) os << "v " << v.position.x << ' ' << v.position.y << ' ' << v.position.z << '\n';
    for (const Vertex& v : mesh->vertices) os << "vt " << v.uv.x << ' ' << 1.0f - v.uv.y << '\n';
    for (const Vertex& v : mesh->vertices) os << "vn " << v.normal.x << ' ' << v.normal.y << ' ' << v.normal.z << '\n';
    for (size_t t = 0; t + 2 < mesh->indices.size(); t += 3) {
      os << 'f';
      for (int k = 0; k < 3; ++k) {
        const size_t i = mesh->indices[t + size_t(k)] + base;
        os << ' ' << i << '/' << i << '/' << i;
      }
      os << '\n';
    }
    base += mesh->vertices.size();
  }
  writeFileAtomically(path, os.str());
}

void writeObj(const std::filesystem::path& path, const TriangleMesh& mesh, const std::string& comment) {
  writeObj(path, {{"", &mesh}}, comment);
}

}  // namespace facestyler
