#include "tcc/emit/gltf_writer.h"

#include <algorithm>
#include <memory>
#include <utility>
#include <vector>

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

// The paths' two materials, unlit (KHR_materials_unlit) and apart from the parts' palette.
aiMaterial* PathMaterial(bool carrying) {
  aiMaterial* mat = new aiMaterial();
  aiString name(carrying ? "transfer carrying" : "transfer empty");
  mat->AddProperty(&name, AI_MATKEY_NAME);
  aiColor4D c =
      carrying ? aiColor4D(0.90f, 0.10f, 0.10f, 1.0f) : aiColor4D(0.10f, 0.25f, 0.95f, 1.0f);
  mat->AddProperty(&c, 1, AI_MATKEY_COLOR_DIFFUSE);
  mat->AddProperty(&c, 1, AI_MATKEY_BASE_COLOR);
  // As a buffer of the enum's type (not as an int): the exporter reads it as one.
  aiShadingMode unlit = aiShadingMode_Unlit;
  mat->AddProperty(&unlit, 1, AI_MATKEY_SHADING_MODEL);
  return mat;
}

// A path as line segments (glTF mode LINES, indexed): point i to point i + 1.
aiMesh* PathMesh(const std::string& name, const std::vector<model::Vec3>& points,
                 unsigned material) {
  aiMesh* m = new aiMesh();
  m->mName = aiString(name);
  m->mPrimitiveTypes = aiPrimitiveType_LINE;
  m->mMaterialIndex = material;
  m->mNumVertices = static_cast<unsigned>(points.size());
  m->mVertices = new aiVector3D[points.size()];
  for (size_t v = 0; v < points.size(); ++v) {
    m->mVertices[v] =
        aiVector3D(static_cast<ai_real>(points[v].x()), static_cast<ai_real>(points[v].y()),
                   static_cast<ai_real>(points[v].z()));
  }
  m->mNumFaces = static_cast<unsigned>(points.size() - 1);
  m->mFaces = new aiFace[points.size() - 1];
  for (unsigned f = 0; f + 1 < points.size(); ++f) {
    m->mFaces[f].mNumIndices = 2;
    m->mFaces[f].mIndices = new unsigned[2]{f, f + 1};
  }
  return m;
}

// The path without repeated points (a segment of length zero draws nothing).
std::vector<model::Vec3> Distinct(const std::vector<model::Vec3>& points) {
  std::vector<model::Vec3> out;
  for (const model::Vec3& p : points) {
    if (out.empty() || (p - out.back()).norm() > 1e-9) out.push_back(p);
  }
  return out;
}

}  // namespace

std::string WriteGlb(const model::Project& project, const std::vector<PathLine>& paths,
                     std::string* error) {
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
  std::vector<std::pair<const PathLine*, std::vector<model::Vec3>>> lines;
  bool used[2] = {false, false};  // the empty and the carrying material
  for (const PathLine& l : paths) {
    std::vector<model::Vec3> points = Distinct(l.points);
    if (points.size() < 2) continue;
    used[l.carrying] = true;
    lines.emplace_back(&l, std::move(points));
  }
  // Materials: the parts', then the paths' that are used (an unused one would be reported).
  unsigned path_material[2] = {0, 0};
  unsigned num_materials = static_cast<unsigned>(parts.size());
  for (int c = 0; c < 2; ++c) {
    if (used[c]) path_material[c] = num_materials++;
  }
  size_t num_meshes = parts.size() + lines.size();
  scene->mNumMeshes = static_cast<unsigned>(num_meshes);
  scene->mMeshes = new aiMesh*[num_meshes];
  scene->mNumMaterials = num_materials;
  scene->mMaterials = new aiMaterial*[num_materials];
  for (int c = 0; c < 2; ++c) {
    if (used[c]) scene->mMaterials[path_material[c]] = PathMaterial(c == 1);
  }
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
  unsigned num_children = lines.empty() ? 2 : 3;
  scene->mRootNode->mNumChildren = num_children;
  scene->mRootNode->mChildren = new aiNode*[num_children];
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
  // The paths, in the cell frame as the start layout is (one node and one mesh each).
  if (!lines.empty()) {
    aiNode* group = new aiNode("transfers");
    group->mParent = scene->mRootNode;
    group->mNumChildren = static_cast<unsigned>(lines.size());
    group->mChildren = new aiNode*[lines.size()];
    for (size_t k = 0; k < lines.size(); ++k) {
      const PathLine& l = *lines[k].first;
      unsigned mesh = static_cast<unsigned>(parts.size() + k);
      scene->mMeshes[mesh] = PathMesh(l.name, lines[k].second, path_material[l.carrying]);
      aiNode* n = new aiNode(l.name);
      n->mParent = group;
      n->mNumMeshes = 1;
      n->mMeshes = new unsigned[1]{mesh};
      group->mChildren[k] = n;
    }
    scene->mRootNode->mChildren[2] = group;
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
