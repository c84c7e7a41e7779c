// `tcc-run`'s inputs: the bundle JSON and its meshes, the answers and world YAML files.
#include "tcc/pipeline/run.h"

#include <filesystem>

#include "tcc/load/input_file.h"
#include "tcc/load/mesh.h"
#include "tcc/runtime/bundle_reader.h"
#include "tcc/support/file_system.h"
#include "tcc/support/strings.h"

namespace tcc::pipeline {

namespace {

// Mesh references are relative and stay inside the bundle's folder (no absolute paths, no ..).
bool MeshPathOk(const std::string& mesh, const SourceLoc& loc, DiagnosticEngine& diags) {
  std::filesystem::path p(mesh);
  bool escapes = p.is_absolute();
  int depth = 0;
  for (const auto& part : p.lexically_normal()) {
    if (part == "..")
      --depth;
    else if (part != ".")
      ++depth;
    if (depth < 0) escapes = true;
  }
  if (escapes) {
    diags.Report(DiagCode::kPathEscapesProject, loc,
                 loc.path + ": mesh " + Quote(mesh) +
                     " lies outside the bundle's folder; bundles are self-contained");
    return false;
  }
  return true;
}

}  // namespace

std::optional<LoadedBundle> LoadBundle(const std::string& path, const LoadBundleOptions& options,
                                       SourceManager& sources, DiagnosticEngine& diags) {
  std::optional<model::Node> root = load::LoadDocumentFile(path, true, sources, diags);
  if (!root) return std::nullopt;
  runtime::BundleReadOptions ro;
  ro.teach = options.teach;
  std::optional<runtime::Bundle> bundle = runtime::ReadBundle(*root, ro, diags);
  if (!bundle) return std::nullopt;
  LoadedBundle out;
  out.bundle = std::move(*bundle);
  out.folder = std::filesystem::path(path).parent_path().string();
  size_t errors = diags.error_count();
  RealFileSystem fs;
  for (const runtime::Part& p : out.bundle.parts) {
    if (p.mesh.empty() || !MeshPathOk(p.mesh, p.mesh_loc, diags)) continue;
    std::string file = (std::filesystem::path(out.folder) / p.mesh).string();
    if (!fs.Exists(file)) {
      diags.Report(DiagCode::kFileNotFound, p.mesh_loc,
                   p.mesh_loc.path + ": mesh " + Quote(p.mesh) + " is not in the bundle's folder");
      continue;
    }
    if (!options.load_meshes) continue;
    std::optional<model::Mesh> mesh = load::LoadMesh(fs, file, 1.0, p.mesh_loc, diags);
    if (mesh) out.meshes[p.name] = std::move(*mesh);
  }
  if (diags.error_count() != errors) return std::nullopt;
  return out;
}

std::optional<runtime::AnswersFile> LoadAnswers(const std::string& path, SourceManager& sources,
                                                DiagnosticEngine& diags) {
  std::optional<model::Node> root = load::LoadDocumentFile(path, false, sources, diags);
  if (!root) return std::nullopt;
  if (root->is_null()) return runtime::AnswersFile{};
  return runtime::ReadAnswers(*root, diags);
}

std::optional<runtime::WorldFile> LoadWorld(const std::string& path, const runtime::Bundle& bundle,
                                            SourceManager& sources, DiagnosticEngine& diags) {
  std::optional<model::Node> root = load::LoadDocumentFile(path, false, sources, diags);
  if (!root) return std::nullopt;
  return runtime::ReadWorld(*root, bundle, diags);
}

std::optional<std::string> ReadBundleFile(const LoadedBundle& bundle, const std::string& name) {
  RealFileSystem fs;
  ReadResult r = fs.ReadFile((std::filesystem::path(bundle.folder) / name).string());
  if (r.status != ReadResult::kOk) return std::nullopt;
  return r.contents;
}

}  // namespace tcc::pipeline
