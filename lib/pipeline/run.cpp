// `tcc-run`'s inputs: the bundle JSON and its meshes, the answers and world YAML files.
#include "tcc/pipeline/run.h"

#include <filesystem>

#include "tcc/load/input_file.h"
#include "tcc/runtime/bundle_reader.h"
#include "tcc/support/file_system.h"

namespace tcc::pipeline {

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
  for (const runtime::Part& p : out.bundle.parts) {
    if (p.mesh.empty()) continue;
    std::optional<model::Mesh> mesh =
        load::LoadBundleMesh(out.folder, p.mesh, p.mesh_loc, options.load_meshes, diags);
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
