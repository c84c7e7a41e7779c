#include "tcc/emit/gltf_writer.h"

#include <algorithm>
#include <memory>

#include <assimp/Exporter.hpp>
#include <assimp/scene.h>

namespace tcc::emit {

namespace {

aiMatrix4x4 ToAi(const model::Pose& p) {
  Eigen::Matrix3d r = p.rotation.toRotationMatrix();
  aiMatrix4x4 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i][j] = static_cast<ai_real>(r(i, j));
    m[i][3] = static_cast<ai_real>(p.position[i]);
  }
  m[3][0] = m[3][1] = m[3][2] = 0;
  m[3][3] = 1;
  return m;
}

// A fixed palette so that the colours are the same on every run.
aiColor4D Colour(size_t i) {
  static const float kPalette[][3] = {
      {0.60f, 0.62f, 0.66f}, {0.85f, 0.45f, 0.20f}, {0.20f, 0.50f, 0.80f}, {0.30f, 0.70f, 0.35f},
      {0.80f, 0.75f, 0.25f}, {0.55f, 0.35f, 0.70f}, {0.20f, 0.70f, 0.70f}, {0.80f, 0.30f, 0.45f}};
  const float* c = kPalette[i % 8];
  return aiColor4D(c[0], c[1], c[2], 1.0f);
}

}  // namespace

std::string WriteGlb(const model::Project& project, std::string* error) {
  auto scene = std::make_unique<aiScene>();
  std::vector<const model::Part*> parts;
  for (const auto& p : project.parts) {
    if (p.mesh && p.mesh->mesh_index >= 0) parts.push_back(&p);
  }
  std::sort(parts.begin(), parts.end(),
            [](const model::Part* a, const model::Part* b) { return a->name < b->name; });
  if (parts.empty()) {
    *error = "no part has a mesh";
    return "";
  }
  scene->mNumMeshes = static_cast<unsigned>(parts.size());
  scene->mMeshes = new aiMesh*[parts.size()];
  scene->mNumMaterials = static_cast<unsigned>(parts.size());
  scene->mMaterials = new aiMaterial*[parts.size()];
  // The assembled layout is shifted along x beside the start layout, by the extent of both.
  double min_x = 1e300, max_x = -1e300;
  for (size_t i = 0; i < parts.size(); ++i) {
    const model::Mesh& src = project.meshes[parts[i]->mesh->mesh_index];
    aiMesh* m = new aiMesh();
    m->mName = aiString(parts[i]->name);
    m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    m->mMaterialIndex = static_cast<unsigned>(i);
    m->mNumVertices = static_cast<unsigned>(src.vertices.size());
    m->mVertices = new aiVector3D[src.vertices.size()];
    for (size_t v = 0; v < src.vertices.size(); ++v) {
      m->mVertices[v] = aiVector3D(static_cast<ai_real>(src.vertices[v].x()),
                                   static_cast<ai_real>(src.vertices[v].y()),
                                   static_cast<ai_real>(src.vertices[v].z()));
    }
    m->mNumFaces = static_cast<unsigned>(src.triangles.size());
    m->mFaces = new aiFace[src.triangles.size()];
    for (size_t f = 0; f < src.triangles.size(); ++f) {
      m->mFaces[f].mNumIndices = 3;
      m->mFaces[f].mIndices =
          new unsigned[3]{src.triangles[f][0], src.triangles[f][1], src.triangles[f][2]};
    }
    scene->mMeshes[i] = m;
    aiMaterial* mat = new aiMaterial();
    aiString name(parts[i]->name);
    mat->AddProperty(&name, AI_MATKEY_NAME);
    aiColor4D c = Colour(i);
    mat->AddProperty(&c, 1, AI_MATKEY_COLOR_DIFFUSE);
    mat->AddProperty(&c, 1, AI_MATKEY_BASE_COLOR);
    scene->mMaterials[i] = mat;
    for (const model::Pose* p :
         {parts[i]->start ? &*parts[i]->start : &parts[i]->pose, &parts[i]->pose}) {
      for (const model::Vec3& v : {src.min, src.max}) {
        double x = p->Apply(v).x();
        min_x = std::min(min_x, x);
        max_x = std::max(max_x, x);
      }
    }
  }
  double shift = (max_x - min_x) + 0.2;
  // Root: CAD z-up to glTF y-up (a -90 degree turn about x), then the two layouts.
  scene->mRootNode = new aiNode("cell");
  model::Pose yup =
      model::Pose::FromAxisAngle(model::Vec3::Zero(), model::Vec3::UnitX(), -M_PI / 2);
  scene->mRootNode->mTransformation = ToAi(yup);
  const char* layout_names[] = {"start_layout", "assembled"};
  scene->mRootNode->mNumChildren = 2;
  scene->mRootNode->mChildren = new aiNode*[2];
  for (int l = 0; l < 2; ++l) {
    aiNode* layout = new aiNode(layout_names[l]);
    layout->mParent = scene->mRootNode;
    if (l == 1)
      layout->mTransformation =
          ToAi(model::Pose{model::Vec3(shift, 0, 0), Eigen::Quaterniond::Identity()});
    layout->mNumChildren = static_cast<unsigned>(parts.size());
    layout->mChildren = new aiNode*[parts.size()];
    for (size_t i = 0; i < parts.size(); ++i) {
      aiNode* n = new aiNode(std::string(layout_names[l]) + "/" + parts[i]->name);
      n->mParent = layout;
      const model::Pose& pose =
          l == 0 ? (parts[i]->start ? *parts[i]->start : parts[i]->pose) : parts[i]->pose;
      n->mTransformation = ToAi(pose);
      n->mNumMeshes = 1;
      n->mMeshes = new unsigned[1]{static_cast<unsigned>(i)};
      layout->mChildren[i] = n;
    }
    scene->mRootNode->mChildren[l] = layout;
  }
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(scene.get(), "glb2");
  if (!blob) {
    *error = exporter.GetErrorString();
    return "";
  }
  return std::string(static_cast<const char*>(blob->data), blob->size);
}

}  // namespace tcc::emit
