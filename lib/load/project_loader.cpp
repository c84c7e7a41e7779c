// The tcc YAML format v1 (spec/format.md): workflow files, imports, parts, tasks, cell.
#include "tcc/load/project_loader.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "tcc/load/arbench.h"
#include "tcc/load/document.h"
#include "tcc/load/mesh.h"
#include "tcc/model/expr_lang.h"
#include "tcc/support/embedded_file.h"
#include "tcc/support/strings.h"

#include "anchor_reader.h"
#include "readers.h"
#include "schedule_reader.h"
#include "skill_reader.h"

namespace tcc::load {

namespace fs = std::filesystem;
using model::Part;
using model::Pose;
using model::Project;
using model::Task;
using model::TaskType;

namespace {

constexpr std::string_view kStdPrefix = "std:";

// The top-level keys of format v1. Later format additions are optional keys, so files
// written today stay valid.
const std::initializer_list<const char*> kTopLevelKeys = {
    "tcc",    "name",          "description", "import", "parts",         "tasks",    "cell",
    "skills", "atomic_skills", "profiles",    "tables", "model_masters", "workflow", "workflows",
    "selection", "ontology", "layout", "templates", "world", "schedule"};

struct FileRef {
  std::string display;  // display path, also the path handed to the file system
  bool embedded = false;
};

class ProjectLoader {
 public:
  ProjectLoader(const LoadOptions& options, SourceManager& sources, DiagnosticEngine& diags)
      : options_(options), sources_(sources), diags_(diags) {
    fs_ = options.file_system ? options.file_system : &real_fs_;
  }

  std::optional<Project> Load(const std::string& entry_path) {
    std::string entry = fs::path(entry_path).lexically_normal().generic_string();
    root_ = options_.project_root.empty()
                ? fs::path(entry).parent_path().generic_string()
                : fs::path(options_.project_root).lexically_normal().generic_string();
    if (root_.empty()) root_ = ".";
    root_canonical_ = fs_->Canonical(root_);

    ReadResult r = fs_->ReadFile(entry);
    if (r.status != ReadResult::kOk) {
      SourceLoc none;
      diags_.Report(r.status == ReadResult::kIsDirectory ? DiagCode::kInputIsDirectory
                                                         : DiagCode::kInputUnreadable,
                    none, "cannot read " + Quote(entry_path) + ": " + r.error);
      return std::nullopt;
    }
    FileId id = sources_.AddBuffer(entry, std::move(r.contents));
    project_.entry_file = id;
    project_.entry_path = entry;
    project_.files.push_back(entry);
    loaded_[entry] = id;
    if (!ReadWorkflowFile(id, /*is_entry=*/true)) return std::nullopt;
    if (options_.load_prelude) LoadPrelude();
    ResolveReferences();
    ResolveAnchoring(project_, diags_);
    return std::move(project_);
  }

 private:
  // ---- files -------------------------------------------------------------------------------

  std::string DirOf(FileId file) const {
    std::string p = fs::path(sources_.path(file)).parent_path().generic_string();
    return p.empty() ? "." : p;
  }

  // Resolves a reference written in \p referrer. Reports (and returns nullopt) when it escapes
  // the project folder.
  std::optional<FileRef> ResolvePath(const std::string& ref, FileId referrer,
                                     const SourceLoc& loc) {
    if (ref.rfind(kStdPrefix, 0) == 0) {
      std::string rest = ref.substr(kStdPrefix.size());
      std::string key = "std/" + fs::path(rest).lexically_normal().generic_string();
      if (!FindSpecFile(key)) {
        diags_.Report(DiagCode::kFileNotFound, loc, "the standard library has no " + Quote(rest));
        return std::nullopt;
      }
      return FileRef{ref, true};
    }
    if (ref.empty()) {
      diags_.Report(DiagCode::kFileNotFound, loc, "empty file reference");
      return std::nullopt;
    }
    fs::path p(ref);
    fs::path full = p.is_absolute() ? p : fs::path(DirOf(referrer)) / p;
    std::string display = full.lexically_normal().generic_string();
    if (!WithinRoot(display)) {
      diags_.Report(DiagCode::kPathEscapesProject, loc,
                    Quote(ref) + " lies outside the project folder " + Quote(root_) +
                        "; tcc does not read it");
      return std::nullopt;
    }
    return FileRef{display, false};
  }

  bool WithinRoot(const std::string& path) const {
    fs::path rel = fs::path(path).lexically_relative(root_);
    if (rel.empty() || rel.is_absolute()) return path == root_;
    auto first = *rel.begin();
    if (first == "..") return false;
    // Symbolic links may point elsewhere: compare the resolved paths too.
    if (!root_canonical_.empty()) {
      std::string canon = fs_->Canonical(path);
      if (!canon.empty()) {
        fs::path crel = fs::path(canon).lexically_relative(root_canonical_);
        if (crel.empty() || *crel.begin() == "..") return false;
      }
    }
    return true;
  }

  // Reads a referenced text file into the source manager (once per path).
  FileId ReadReferenced(const FileRef& ref, const SourceLoc& loc, std::string_view what) {
    auto it = loaded_.find(ref.display);
    if (it != loaded_.end()) return it->second;
    std::string contents;
    if (ref.embedded) {
      std::string key =
          "std/" +
          fs::path(ref.display.substr(kStdPrefix.size())).lexically_normal().generic_string();
      contents = std::string(FindSpecFile(key)->data);
    } else {
      ReadResult r = fs_->ReadFile(ref.display);
      if (r.status != ReadResult::kOk) {
        diags_.Report(
            DiagCode::kFileNotFound, loc,
            "cannot read " + std::string(what) + " " + Quote(ref.display) + ": " + r.error);
        loaded_[ref.display] = kNoFile;
        return kNoFile;
      }
      contents = std::move(r.contents);
    }
    FileId id = sources_.AddBuffer(ref.display, std::move(contents));
    loaded_[ref.display] = id;
    project_.files.push_back(ref.display);
    return id;
  }

  // The standard library is read after the project, so that the project's own definitions
  // of the same names take precedence (see LibraryContext).
  void LoadPrelude() {
    FileRef ref{std::string(kStdPrefix) + "prelude.yaml", true};
    if (loaded_.count(ref.display)) return;
    FileId id = ReadReferenced(ref, SourceLoc{}, "standard library");
    if (id == kNoFile) return;
    prelude_ = true;
    ReadWorkflowFile(id, /*is_entry=*/false);
    prelude_ = false;
  }

  // ---- workflow files ------------------------------------------------------------------------

  bool ReadWorkflowFile(FileId file, bool is_entry) {
    std::optional<Node> root = ParseYaml(sources_, file, diags_);
    if (!root) return false;
    if (root->is_null()) {
      SourceLoc loc;
      loc.file = file;
      loc.line = 1;
      loc.column = 1;
      diags_.Report(DiagCode::kEmptyDocument, loc,
                    "the file is empty; a tcc file starts with 'tcc: 1'");
      return false;
    }
    std::string what =
        is_entry ? "the workflow file" : "imported file " + Quote(sources_.path(file));
    MapReader top(*root, what, kTopLevelKeys, diags_);
    if (!top.ok()) return false;
    top.ReportUnknownKeys();
    files_seen_.push_back(file);

    SourceLoc start_loc = root->loc;
    start_loc.line = start_loc.line ? start_loc.line : 1;
    if (const Node* version = top.Required("tcc", &start_loc)) {
      double v;
      if (!model::ScalarToDouble(*version, &v) || v != kFormatVersion) {
        diags_.Report(
            DiagCode::kUnsupportedVersion, version->loc,
            "unsupported format version " + Quote(version->scalar) + "; this tcc reads 'tcc: 1'");
      }
    }
    if (is_entry) {
      if (const Node* name = top.Required("name", &start_loc)) {
        if (ReadString(*name, "name", &project_.name, diags_)) project_.name_loc = name->loc;
      }
      if (const Node* d = top.Get("description"))
        ReadString(*d, "description", &project_.description, diags_);
    } else if (const Node* name = top.Get("name")) {
      std::string ignored;
      ReadString(*name, "name", &ignored, diags_);
    }

    if (const Node* imports = top.Get("import")) ReadImports(*imports, file);
    if (const Node* parts = top.Get("parts")) ReadParts(*parts);
    if (const Node* tasks = top.Get("tasks")) ReadTasks(*tasks);
    if (const Node* cell = top.Get("cell")) ReadCell(*cell);
    LibraryContext ctx{prelude_};
    if (const Node* n = top.Get("atomic_skills")) ReadAtomicSkills(*n, project_, ctx, diags_);
    if (const Node* n = top.Get("profiles")) ReadProfiles(*n, project_, ctx, diags_);
    if (const Node* n = top.Get("skills")) ReadSkills(*n, project_, ctx, diags_);
    if (const Node* n = top.Get("model_masters")) ReadMasters(*n, project_, ctx, diags_);
    if (const Node* n = top.Get("tables")) ReadTables(*n, project_, ctx, diags_);
    if (const Node* n = top.Get("selection")) ReadSelection(*n, project_, ctx, diags_);
    if (const Node* n = top.Get("workflow")) ReadMainWorkflow(*n, project_, diags_);
    if (const Node* n = top.Get("workflows")) ReadWorkflows(*n, project_, diags_);
    if (const Node* n = top.Get("ontology")) ReadOntology(*n, project_.ontology, diags_);
    if (const Node* n = top.Get("layout")) ReadLayout(*n, project_.layout, diags_);
    if (const Node* n = top.Get("templates")) ReadTemplates(*n, project_.templates, diags_);
    if (const Node* n = top.Get("world")) ReadWorldRef(*n, file);
    if (const Node* n = top.Get("schedule")) ReadScheduleSection(*n, project_, diags_);
    return true;
  }

  // `world:` the default world file (read by `tcc anchor`, not here).
  void ReadWorldRef(const Node& node, FileId file) {
    std::string ref;
    if (!ReadString(node, "world", &ref, diags_)) return;
    if (!project_.world.empty()) {
      Diagnostic& d = diags_.Report(DiagCode::kDuplicateDefinition, node.loc,
                                    "the default world file is given twice");
      d.notes.push_back({project_.world_loc, "first given here"});
      return;
    }
    std::optional<FileRef> path = ResolvePath(ref, file, node.loc);
    if (!path || path->embedded) return;
    project_.world = path->display;
    project_.world_loc = node.loc;
  }

  void ReadImports(const Node& node, FileId file) {
    std::vector<const Node*> items;
    if (node.is_scalar()) {
      items.push_back(&node);
    } else if (node.is_sequence()) {
      for (const Node& item : node.items) items.push_back(&item);
    } else {
      diags_.Report(DiagCode::kWrongType, node.loc,
                    "import must be a file name or a list of file names, not a " + node.KindName());
      return;
    }
    for (const Node* item : items) {
      std::string ref;
      if (!ReadString(*item, "import", &ref, diags_)) continue;
      std::optional<FileRef> path = ResolvePath(ref, file, item->loc);
      if (!path) continue;
      auto on_stack = std::find_if(import_stack_.begin(), import_stack_.end(),
                                   [&](const ImportFrame& f) { return f.path == path->display; });
      if (on_stack != import_stack_.end() || path->display == project_.entry_path) {
        Diagnostic& d = diags_.Report(DiagCode::kImportCycle, item->loc,
                                      "import cycle: " + Quote(sources_.path(file)) + " imports " +
                                          Quote(path->display) + ", which imports it back");
        for (auto it = on_stack; it != import_stack_.end(); ++it) {
          d.notes.push_back({it->loc, Quote(it->path) + " is imported here"});
        }
        continue;
      }
      if (loaded_.count(path->display)) continue;  // diamond imports are read once
      FileId id = ReadReferenced(*path, item->loc, "imported file");
      if (id == kNoFile) continue;
      import_stack_.push_back({path->display, item->loc});
      ReadWorkflowFile(id, /*is_entry=*/false);
      import_stack_.pop_back();
    }
  }

  bool CheckName(const Node& key, std::string_view what) {
    if (!IsIdentifier(key.scalar)) {
      diags_.Report(
          DiagCode::kInvalidName, key.loc,
          std::string(what) + " name " + Quote(key.scalar) +
              " is not an identifier (letters, digits, '_' and '-', not starting with a digit)");
      return false;
    }
    return true;
  }

  // ---- parts ---------------------------------------------------------------------------------

  void ReadParts(const Node& node) {
    if (!node.is_mapping()) {
      diags_.Report(DiagCode::kWrongType, node.loc,
                    "parts must be a mapping from part names to parts, not a " + node.KindName());
      return;
    }
    for (size_t i = 0; i < node.keys.size(); ++i) {
      const Node& key = node.keys[i];
      if (!CheckName(key, "part")) continue;
      int existing = PartIndex(key.scalar);
      if (existing >= 0) {
        Diagnostic& d = diags_.Report(DiagCode::kDuplicateDefinition, key.loc,
                                      "part " + Quote(key.scalar) + " is defined twice");
        d.notes.push_back({project_.parts[existing].loc, "first defined here"});
        continue;
      }
      Part part;
      part.name = key.scalar;
      part.loc = key.loc;
      ReadPart(node.items[i], part);
      part_index_[part.name] = static_cast<int>(project_.parts.size());
      project_.parts.push_back(std::move(part));
    }
  }

  void ReadPart(const Node& node, Part& part) {
    std::string what = "part " + Quote(part.name);
    MapReader map(node, what,
                  {"cad", "mesh", "fixed", "pose", "start", "material", "features", "placements", "master"},
                  diags_);
    if (!map.ok()) return;
    map.ReportUnknownKeys();
    FileId file = node.loc.file;

    std::optional<ArbenchPart> cad;
    if (const Node* c = map.Get("cad")) {
      std::string ref;
      if (ReadString(*c, "cad", &ref, diags_)) {
        part.cad_loc = c->loc;
        if (std::optional<FileRef> path = ResolvePath(ref, file, c->loc)) {
          part.cad_path = path->display;
          FileId id = ReadReferenced(*path, c->loc, "CAD export");
          if (id != kNoFile) cad = LoadArbenchPart(sources_, id, diags_);
          if (cad) {
            part.cad = cad->info;
            part.pose = cad->placement;
            part.features = cad->features;
          } else {
            parts_without_cad_.insert(part.name);
          }
        }
      }
    }
    if (const Node* p = map.Get("placements")) ReadPlacements(*p, part, file);
    if (const Node* f = map.Get("fixed")) ReadBool(*f, "fixed", &part.fixed, diags_);
    if (const Node* p = map.Get("pose")) {
      Pose pose;
      if (ReadPose(*p, "pose of " + what, &pose, diags_)) {
        part.pose = pose;
        part.pose_loc = p->loc;
      }
    }
    if (part.pose_loc.file == kNoFile)
      part.pose_loc = part.cad_loc.valid() ? part.cad_loc : part.loc;
    if (const Node* s = map.Get("start")) {
      Pose pose;
      if (ReadPose(*s, "start pose of " + what, &pose, diags_)) {
        part.start = pose;
        part.start_loc = s->loc;
      }
    }
    if (const Node* m = map.Get("material")) ReadString(*m, "material", &part.material, diags_);
    if (const Node* m = map.Get("master")) {
      if (ReadString(*m, "master", &part.master, diags_)) part.master_loc = m->loc;
    }
    if (const Node* f = map.Get("features")) ReadInlineFeatures(*f, part);
    if (const Node* m = map.Get("mesh")) ReadMeshRef(*m, part, file);
  }

  void ReadPlacements(const Node& node, Part& part, FileId file) {
    std::string ref;
    if (!ReadString(node, "placements", &ref, diags_)) return;
    std::optional<FileRef> path = ResolvePath(ref, file, node.loc);
    if (!path) return;
    FileId id = ReadReferenced(*path, node.loc, "placements file");
    if (id == kNoFile) return;
    auto rows = LoadPlacementsCsv(sources_, id, diags_);
    if (!rows) return;
    std::string label = part.cad.label.empty() ? part.name : part.cad.label;
    auto it = rows->find(label);
    if (it == rows->end()) {
      diags_.Report(DiagCode::kUnknownPart, node.loc,
                    Quote(path->display) + " has no row for " + Quote(label));
      return;
    }
    part.pose = it->second;
    part.pose_loc = node.loc;
  }

  void ReadInlineFeatures(const Node& node, Part& part) {
    if (!node.is_mapping()) {
      diags_.Report(
          DiagCode::kWrongType, node.loc,
          "features must be a mapping from feature names to features, not a " + node.KindName());
      return;
    }
    for (size_t i = 0; i < node.keys.size(); ++i) {
      const Node& key = node.keys[i];
      if (!CheckName(key, "feature")) continue;
      if (const model::Feature* existing = part.FindFeature(key.scalar)) {
        Diagnostic& d = diags_.Report(
            DiagCode::kDuplicateDefinition, key.loc,
            "feature " + Quote(key.scalar) + " of part " + Quote(part.name) + " is defined twice");
        d.notes.push_back({existing->loc, "first defined here"});
        continue;
      }
      std::optional<model::Feature> f =
          ReadFeature(node.items[i], key.scalar, Pose{}, /*yaml_units=*/true, diags_);
      if (!f) {
        // Keep the name (as a plain frame) so that references to it do not cascade into
        // "no feature" errors; the file has an error already.
        f = model::Feature{};
        f->name = key.scalar;
      }
      f->loc = key.loc;
      part.features.push_back(std::move(*f));
    }
    std::sort(part.features.begin(), part.features.end(),
              [](const model::Feature& a, const model::Feature& b) { return a.name < b.name; });
  }

  void ReadMeshRef(const Node& node, Part& part, FileId file) {
    model::MeshRef ref;
    ref.loc = node.loc;
    std::string path_text;
    bool unit_given = false;
    const Node* path_node = &node;
    if (node.is_mapping()) {
      MapReader map(node, "mesh of part " + Quote(part.name), {"file", "unit"}, diags_);
      map.ReportUnknownKeys();
      const Node* f = map.Required("file");
      if (!f) return;
      path_node = f;
      if (const Node* u = map.Get("unit")) {
        std::string unit;
        if (!ReadString(*u, "mesh unit", &unit, diags_)) return;
        double scale;
        model::Dimension d;
        size_t off, len;
        if (!model::ParseUnit(unit, &scale, &d, &off, &len)) {
          diags_.Report(DiagCode::kUnknownUnit, u->loc,
                        "unknown mesh unit " + Quote(unit) + "; use m, mm, cm or in");
          return;
        }
        if (!(d == model::dim::kLength)) {
          diags_.Report(DiagCode::kUnitMismatch, u->loc,
                        "mesh unit must be a length, but " + Quote(unit) + " is " +
                            WithArticle(model::DimensionName(d)));
          return;
        }
        ref.unit = unit;
        ref.scale = scale;
        unit_given = true;
      }
    }
    if (!ReadString(*path_node, "mesh", &path_text, diags_)) return;
    std::optional<FileRef> path = ResolvePath(path_text, file, path_node->loc);
    if (!path) return;
    ref.path = path->display;
    ref.loc = path_node->loc;
    std::string ext = fs::path(ref.path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (!unit_given && (ext == ".gltf" || ext == ".glb")) {
      ref.unit = "m";  // glTF is metres by definition
      ref.scale = 1;
    }
    if (options_.load_meshes) {
      if (!fs_->Exists(ref.path) && !path->embedded) {
        diags_.Report(DiagCode::kFileNotFound, ref.loc,
                      "cannot read mesh " + Quote(ref.path) + ": no such file or directory");
      } else if (std::optional<model::Mesh> mesh =
                     LoadMesh(*fs_, ref.path, ref.scale, ref.loc, diags_)) {
        CheckMeshUnit(*mesh, ref, part, unit_given);
        ref.mesh_index = static_cast<int>(project_.meshes.size());
        project_.meshes.push_back(std::move(*mesh));
      }
    }
    part.mesh = ref;
  }

  // A mesh in the wrong unit is off by a factor of 1000 (mm vs m) or 25.4 (in vs mm): compare
  // with the CAD bounding box when there is one, else with the size of things robots assemble.
  void CheckMeshUnit(const model::Mesh& mesh, const model::MeshRef& ref, const Part& part,
                     bool unit_given) {
    double extent = (mesh.max - mesh.min).maxCoeff();
    std::string hint = unit_given ? ""
                                  : " (no unit was given, so tcc assumed " + ref.unit +
                                        "; write 'mesh: {file: ..., unit: ...}')";
    if (part.cad.present) {
      const auto& bb = part.cad.bounding_box;
      double cad_extent = std::max({bb[1] - bb[0], bb[3] - bb[2], bb[5] - bb[4]});
      if (cad_extent > 0 && extent > 0) {
        double ratio = extent / cad_extent;
        if (ratio > 2 || ratio < 0.5) {
          diags_.Report(DiagCode::kMeshUnitSuspicious, ref.loc,
                        "mesh " + Quote(ref.path) + " is " + FormatSignificant(ratio, 3) +
                            " times the size of the CAD bounding box in unit " + Quote(ref.unit) +
                            hint);
        }
      }
      return;
    }
    if (extent > 20 || extent < 5e-4) {
      diags_.Report(DiagCode::kMeshUnitSuspicious, ref.loc,
                    "mesh " + Quote(ref.path) + " is " + FormatSignificant(extent, 3) +
                        " m across in unit " + Quote(ref.unit) +
                        ", which is implausible for an assembly part" + hint);
    }
  }

  // ---- tasks ---------------------------------------------------------------------------------

  void ReadTasks(const Node& node) {
    if (!node.is_mapping()) {
      diags_.Report(DiagCode::kWrongType, node.loc,
                    "tasks must be a mapping from task names to tasks, not a " + node.KindName());
      return;
    }
    for (size_t i = 0; i < node.keys.size(); ++i) {
      const Node& key = node.keys[i];
      if (!CheckName(key, "task")) continue;
      int existing = TaskIndex(key.scalar);
      if (existing >= 0) {
        Diagnostic& d = diags_.Report(DiagCode::kDuplicateDefinition, key.loc,
                                      "task " + Quote(key.scalar) + " is defined twice");
        d.notes.push_back({project_.tasks[existing].loc, "first defined here"});
        continue;
      }
      Task task;
      task.name = key.scalar;
      task.loc = key.loc;
      if (ReadTask(node.items[i], task)) {
        task_index_[task.name] = static_cast<int>(project_.tasks.size());
        project_.tasks.push_back(std::move(task));
      }
    }
  }

  struct Roles {
    const char* moving;
    const char* target;  // nullptr: none
    bool target_required;
    bool moving_needs_feature;
  };

  static Roles RolesOf(TaskType t) {
    switch (t) {
      case TaskType::kInsert:
        return {"peg", "hole", true, true};
      case TaskType::kPlace:
        return {"part", "onto", true, true};
      case TaskType::kScrew:
        return {"screw", "hole", true, true};
      case TaskType::kPress:
        return {"part", "onto", true, false};
      case TaskType::kPickAndPlace:
        return {"part", "onto", false, false};
      case TaskType::kHold:
        return {"part", nullptr, false, false};
      case TaskType::kRecognize:
        return {"part", nullptr, false, false};
      case TaskType::kToolChange:
        return {nullptr, nullptr, false, false};
    }
    return {"part", nullptr, false, false};
  }

  bool ReadTask(const Node& node, Task& task) {
    std::string what = "task " + Quote(task.name);
    MapReader map(node, what,
                  {"type", "peg", "hole", "part", "onto", "screw", "tool", "after", "direction",
                   "directions", "agent", "skill", "params", "description"},
                  diags_);
    if (!map.ok()) return false;
    const Node* type = map.Required("type", &task.loc);
    if (!type) return false;
    std::string type_name;
    if (!ReadString(*type, "task type", &type_name, diags_)) return false;
    if (!model::ParseTaskType(type_name, &task.type)) {
      std::string guess = ClosestMatch(type_name, model::TaskTypeNames());
      Diagnostic& d =
          diags_.Report(DiagCode::kInvalidValue, type->loc,
                        "unknown task type " + Quote(type_name) + "; expected one of " +
                            Join(model::TaskTypeNames(), ", ") +
                            (guess.empty() ? "" : " (did you mean " + Quote(guess) + "?)"));
      if (!guess.empty()) d.fix = FixHint{type->loc, guess};
      return false;
    }
    task.type_loc = type->loc;

    // Keys that belong to other task types are unknown here.
    Roles roles = RolesOf(task.type);
    std::set<std::string> allowed = {"type",  "after", "direction", "directions",
                                     "agent", "skill", "params",    "description"};
    if (roles.moving) allowed.insert(roles.moving);
    if (roles.target) allowed.insert(roles.target);
    if (task.type == TaskType::kToolChange) allowed.insert("tool");
    for (const Node& key : node.keys) {
      if (allowed.count(key.scalar)) continue;
      std::vector<std::string> cands(allowed.begin(), allowed.end());
      std::string guess = ClosestMatch(key.scalar, cands);
      Diagnostic& d =
          diags_.Report(DiagCode::kUnknownKey, key.loc,
                        "unknown key " + Quote(key.scalar) + " in " + type_name + " " + what +
                            (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
      if (!guess.empty()) d.fix = FixHint{key.loc, guess};
    }

    bool ok = true;
    if (roles.moving) {
      task.moving_role = roles.moving;
      if (const Node* m = map.Required(roles.moving, &task.loc)) {
        ok &= ReadFeatureRef(*m, std::string(roles.moving) + " of " + what, &task.moving);
      } else {
        ok = false;
      }
    }
    if (roles.target) {
      task.target_role = roles.target;
      const Node* t =
          roles.target_required ? map.Required(roles.target, &task.loc) : map.Get(roles.target);
      if (t) {
        model::FeatureRef ref;
        if (ReadFeatureRef(*t, std::string(roles.target) + " of " + what, &ref))
          task.target = ref;
        else
          ok = false;
      } else if (roles.target_required) {
        ok = false;
      }
    }
    if (task.type == TaskType::kToolChange) {
      if (const Node* t = map.Required("tool", &task.loc)) {
        ok &= ReadString(*t, "tool", &task.tool, diags_);
        task.tool_loc = t->loc;
      } else {
        ok = false;
      }
    }
    if (const Node* a = map.Get("after")) ReadAfter(*a, task);
    if (const Node* d = map.Get("direction")) {
      model::Direction dir;
      dir.loc = d->loc;
      if (ReadDirection(*d, "direction of " + what, &dir.vector, diags_))
        task.directions.push_back(dir);
    }
    if (const Node* ds = map.Get("directions")) {
      if (map.Get("direction")) {
        diags_.Report(DiagCode::kDuplicateDefinition, ds->loc,
                      what + " gives both 'direction' and 'directions'");
      } else if (!ds->is_sequence() || ds->items.empty()) {
        diags_.Report(DiagCode::kWrongType, ds->loc,
                      "directions must be a non-empty list of vectors");
      } else {
        for (const Node& item : ds->items) {
          model::Direction dir;
          dir.loc = item.loc;
          if (ReadDirection(item, "direction of " + what, &dir.vector, diags_))
            task.directions.push_back(dir);
        }
      }
    }
    if (const Node* a = map.Get("agent")) {
      ReadString(*a, "agent", &task.agent, diags_);
      task.agent_loc = a->loc;
    }
    if (const Node* s = map.Get("skill")) {
      ReadString(*s, "skill", &task.skill, diags_);
      task.skill_loc = s->loc;
    }
    if (const Node* p = map.Get("params")) ReadArguments(*p, "params of " + what, &task.params, diags_);
    return ok;
  }

  bool ReadFeatureRef(const Node& node, const std::string& what, model::FeatureRef* ref) {
    std::string text;
    if (!ReadString(node, what, &text, diags_)) return false;
    ref->loc = node.loc;
    size_t dot = text.find('.');
    ref->part = text.substr(0, dot);
    ref->feature = dot == std::string::npos ? "" : text.substr(dot + 1);
    if (ref->part.empty() || (dot != std::string::npos && ref->feature.empty())) {
      diags_.Report(DiagCode::kMalformedReference, node.loc,
                    what + " must be 'part.feature' or 'part', not " + Quote(text));
      return false;
    }
    return true;
  }

  void ReadAfter(const Node& node, Task& task) {
    std::vector<const Node*> items;
    if (node.is_scalar())
      items.push_back(&node);
    else if (node.is_sequence())
      for (const Node& n : node.items) items.push_back(&n);
    else {
      diags_.Report(DiagCode::kWrongType, node.loc,
                    "after must be a task name or a list of task names");
      return;
    }
    for (const Node* n : items) {
      model::TaskDependency dep;
      if (!ReadString(*n, "after", &dep.task, diags_)) continue;
      dep.loc = n->loc;
      task.after.push_back(dep);
    }
  }

  // ---- cell ----------------------------------------------------------------------------------

  void ReadCell(const Node& node) {
    MapReader map(node, "cell", {"controller", "tools", "agents"}, diags_);
    if (!map.ok()) return;
    map.ReportUnknownKeys();
    model::Cell& cell = project_.cell;
    if (!cell.loc.valid()) cell.loc = node.loc;
    if (const Node* c = map.Get("controller")) {
      if (!cell.controller.empty()) {
        Diagnostic& d = diags_.Report(DiagCode::kDuplicateDefinition, c->loc,
                                      "the cell's controller is given twice");
        d.notes.push_back({cell.controller_loc, "first given here"});
      } else if (ReadString(*c, "controller", &cell.controller, diags_)) {
        cell.controller_loc = c->loc;
      }
    }
    if (const Node* tools = map.Get("tools")) ReadTools(*tools);
    if (const Node* agents = map.Get("agents")) ReadAgents(*agents);
  }

  void ReadTools(const Node& node) {
    if (!node.is_mapping()) {
      diags_.Report(DiagCode::kWrongType, node.loc,
                    "tools must be a mapping from tool names to tools");
      return;
    }
    for (size_t i = 0; i < node.keys.size(); ++i) {
      const Node& key = node.keys[i];
      if (!CheckName(key, "tool")) continue;
      model::Tool tool;
      tool.name = key.scalar;
      tool.loc = key.loc;
      MapReader map(node.items[i], "tool " + Quote(tool.name), {"kind", "station", "settings"},
                    diags_);
      if (!map.ok()) continue;
      map.ReportUnknownKeys();
      if (const Node* k = map.Required("kind", &key.loc))
        ReadString(*k, "tool kind", &tool.kind, diags_);
      if (const Node* s = map.Get("station")) {
        Pose p;
        if (ReadPose(*s, "station of tool " + Quote(tool.name), &p, diags_)) tool.station = p;
      }
      if (const Node* s = map.Get("settings")) tool.settings = *s;
      for (const model::Tool& t : project_.cell.tools) {
        if (t.name == tool.name) {
          Diagnostic& d = diags_.Report(DiagCode::kDuplicateDefinition, key.loc,
                                        "tool " + Quote(tool.name) + " is defined twice");
          d.notes.push_back({t.loc, "first defined here"});
        }
      }
      project_.cell.tools.push_back(std::move(tool));
    }
  }

  void ReadAgents(const Node& node) {
    if (!node.is_mapping()) {
      diags_.Report(DiagCode::kWrongType, node.loc,
                    "agents must be a mapping from agent names to agents");
      return;
    }
    for (size_t i = 0; i < node.keys.size(); ++i) {
      const Node& key = node.keys[i];
      if (!CheckName(key, "agent")) continue;
      model::Agent agent;
      agent.name = key.scalar;
      agent.loc = key.loc;
      MapReader map(node.items[i], "agent " + Quote(agent.name), {"kind", "can", "durations"},
                    diags_);
      if (!map.ok()) continue;
      map.ReportUnknownKeys();
      if (const Node* k = map.Get("kind")) {
        std::string kind;
        if (ReadString(*k, "agent kind", &kind, diags_)) {
          if (kind == "robot")
            agent.kind = model::Agent::Kind::kRobot;
          else if (kind == "human")
            agent.kind = model::Agent::Kind::kHuman;
          else
            diags_.Report(DiagCode::kInvalidValue, k->loc,
                          "agent kind must be 'robot' or 'human', not " + Quote(kind));
        }
      } else {
        // Seed 003's convention: an agent called "human" is a human, anything else a robot.
        agent.kind =
            agent.name == "human" ? model::Agent::Kind::kHuman : model::Agent::Kind::kRobot;
      }
      if (const Node* can = map.Get("can")) {
        agent.can_loc = can->loc;
        if (!can->is_sequence()) {
          diags_.Report(DiagCode::kWrongType, can->loc, "can must be a list of task types");
        } else {
          for (const Node& item : can->items) {
            std::string t;
            if (!ReadString(item, "task type", &t, diags_)) continue;
            TaskType tt;
            if (!model::ParseTaskType(t, &tt)) {
              std::string guess = ClosestMatch(t, model::TaskTypeNames());
              diags_.Report(DiagCode::kInvalidValue, item.loc,
                            "unknown task type " + Quote(t) +
                                (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
              continue;
            }
            agent.can.push_back(t);
          }
        }
      }
      if (const Node* d = map.Get("durations")) {
        if (!d->is_mapping()) {
          diags_.Report(DiagCode::kWrongType, d->loc,
                        "durations must map task types to [min, max] intervals");
        } else {
          for (size_t j = 0; j < d->keys.size(); ++j) {
            const std::string& t = d->keys[j].scalar;
            TaskType tt;
            if (t != "default" && !model::ParseTaskType(t, &tt)) {
              std::string guess = ClosestMatch(t, model::TaskTypeNames());
              diags_.Report(DiagCode::kInvalidValue, d->keys[j].loc,
                            "unknown task type " + Quote(t) +
                                (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
              continue;
            }
            std::vector<double> v;
            if (!ReadQuantityList(d->items[j], "duration of " + t, model::dim::kTime, 2, &v,
                                  diags_))
              continue;
            if (v[0] < 0 || v[1] < v[0]) {
              diags_.Report(DiagCode::kValueOutOfRange, d->items[j].loc,
                            "duration bounds must satisfy 0 <= min <= max");
              continue;
            }
            agent.durations[t] = model::Interval{v[0], v[1], d->items[j].loc};
          }
        }
      }
      for (const model::Agent& a : project_.cell.agents) {
        if (a.name == agent.name) {
          Diagnostic& dd = diags_.Report(DiagCode::kDuplicateDefinition, key.loc,
                                         "agent " + Quote(agent.name) + " is defined twice");
          dd.notes.push_back({a.loc, "first defined here"});
        }
      }
      project_.cell.agents.push_back(std::move(agent));
    }
  }

  // ---- references ----------------------------------------------------------------------------

  // A part that instantiates a model master takes the master's mesh and frames (as
  // features) unless it gives its own.
  void ApplyMasters() {
    for (Part& part : project_.parts) {
      if (part.master.empty()) continue;
      const model::ModelMaster* master = project_.FindMaster(part.master);
      if (!master) {
        std::vector<std::string> names;
        for (const auto& m : project_.masters) names.push_back(m.name);
        std::string guess = ClosestMatch(part.master, names);
        diags_.Report(DiagCode::kUnknownBinding, part.master_loc,
                      "part " + Quote(part.name) + " instantiates unknown model master " + Quote(part.master) +
                          (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
        continue;
      }
      if (part.features.empty()) {
        for (const model::MasterFrame& f : master->frames) {
          model::Feature feat;
          feat.name = f.name;
          feat.loc = f.loc;
          if (f.value.literal && f.value.literal->type.kind == model::ValueKind::kPose) {
            feat.frame = f.value.literal->pose;
          } else if (!EvalMasterFrame(f, &feat.frame)) {
            continue;
          }
          part.features.push_back(std::move(feat));
        }
        std::sort(part.features.begin(), part.features.end(),
                  [](const model::Feature& a, const model::Feature& b) { return a.name < b.name; });
      }
      if (!part.mesh && !master->file.empty()) {
        Node ref;
        ref.kind = Node::Kind::kScalar;
        ref.scalar = master->file;
        ref.loc = master->loc;
        ReadMeshRef(ref, part, master->loc.file);
      }
    }
  }

  // teachingPlugin frames: "origin + [x, y, z, R, P, Y]" (metres, degrees).
  bool EvalMasterFrame(const model::MasterFrame& f, model::Pose* out) {
    auto e = model::ParseExpr(f.value, diags_);
    if (!e) return false;
    model::Symbol origin{model::Type{model::ValueKind::kPose, {}, false}, model::Value::MakePose(model::Pose{}), false, "origin"};
    model::SymbolLookup lookup = [&](std::string_view n) -> const model::Symbol* { return n == "origin" ? &origin : nullptr; };
    model::CheckOptions o;
    o.dialect = model::Dialect::kTeaching;
    o.known_names = {"origin"};
    if (!model::CheckExpr(*e, f.value, lookup, o, diags_)) return false;
    std::optional<model::Value> v = model::EvalExpr(*e, lookup, model::Dialect::kTeaching);
    if (!v || v->type.kind != model::ValueKind::kPose) {
      diags_.Report(DiagCode::kExprTypeMismatch, f.value.loc, "frame " + Quote(f.name) + " must be a pose");
      return false;
    }
    *out = v->pose;
    return true;
  }

  void ResolveReferences() {
    ApplyMasters();
    std::vector<std::string> part_names, task_names;
    for (const Part& p : project_.parts) part_names.push_back(p.name);
    for (const Task& t : project_.tasks) task_names.push_back(t.name);
    for (Task& task : project_.tasks) {
      std::string what = "task " + Quote(task.name);
      bool needs_feature = RolesOf(task.type).moving_needs_feature;
      if (task.type != TaskType::kToolChange)
        ResolveFeatureRef(task.moving, needs_feature, part_names, what);
      if (task.target)
        ResolveFeatureRef(*task.target,
                          task.type != TaskType::kPickAndPlace || !task.target->feature.empty(),
                          part_names, what);
      if (task.target && task.moving.valid() && task.target->valid() &&
          task.moving.part_index == task.target->part_index) {
        diags_.Report(DiagCode::kSelfReference, task.target->loc,
                      what + " relates part " + Quote(task.moving.part) + " to itself");
      }
      if (task.type == TaskType::kToolChange && !task.tool.empty()) {
        std::vector<std::string> tool_names;
        bool found = false;
        for (const model::Tool& t : project_.cell.tools) {
          tool_names.push_back(t.name);
          found |= t.name == task.tool;
        }
        if (!found)
          ReportUnknown(DiagCode::kUnknownTool, task.tool_loc, "tool", task.tool, tool_names);
      }
      for (model::TaskDependency& dep : task.after) {
        dep.task_index = TaskIndex(dep.task);
        if (dep.task_index < 0) {
          ReportUnknown(DiagCode::kUnknownTask, dep.loc, "task", dep.task, task_names);
        } else if (dep.task == task.name) {
          diags_.Report(DiagCode::kSelfReference, dep.loc, what + " cannot come after itself");
          dep.task_index = -1;
        }
      }
      if (!task.agent.empty()) {
        std::vector<std::string> agent_names;
        bool found = false;
        for (const model::Agent& a : project_.cell.agents) {
          agent_names.push_back(a.name);
          found |= a.name == task.agent;
        }
        if (!found) {
          std::string guess = ClosestMatch(task.agent, agent_names);
          diags_.Report(
              DiagCode::kUnknownAgent, task.agent_loc,
              "unknown agent " + Quote(task.agent) + " (the cell defines " +
                  (agent_names.empty() ? std::string("no agents") : Join(agent_names, ", ")) + ")" +
                  (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
        }
      }
    }
  }

  void ReportUnknown(DiagCode code, const SourceLoc& loc, const std::string& kind,
                     const std::string& name, const std::vector<std::string>& candidates) {
    std::string guess = ClosestMatch(name, candidates);
    SourceLoc at = loc;
    Diagnostic& d =
        diags_.Report(code, at,
                      "unknown " + kind + " " + Quote(name) +
                          (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
    if (!guess.empty()) {
      SourceLoc fix_loc = at;
      fix_loc.length = static_cast<uint32_t>(name.size());
      d.fix = FixHint{fix_loc, guess};
    }
  }

  void ResolveFeatureRef(model::FeatureRef& ref, bool needs_feature,
                         const std::vector<std::string>& part_names, const std::string& what) {
    int index = PartIndex(ref.part);
    if (index < 0) {
      SourceLoc at = ref.loc;
      if (at.line) at.length = static_cast<uint32_t>(ref.part.size());
      ReportUnknown(DiagCode::kUnknownPart, at, "part", ref.part, part_names);
      return;
    }
    const Part& part = project_.parts[index];
    if (ref.feature.empty()) {
      if (needs_feature) {
        diags_.Report(DiagCode::kMalformedReference, ref.loc,
                      what + " needs a feature: write '" + ref.part + ".<feature>'");
        return;
      }
      ref.part_index = index;
      return;
    }
    if (!part.FindFeature(ref.feature) && !parts_without_cad_.count(part.name)) {
      std::vector<std::string> names;
      for (const model::Feature& f : part.features) names.push_back(f.name);
      std::string guess = ClosestMatch(ref.feature, names);
      SourceLoc at = ref.loc;
      // Point at the feature half of 'part.feature' when the reference is on one line.
      if (at.line && !at.path.empty()) {
        at.column += static_cast<uint32_t>(ref.part.size() + 1);
        at.length = static_cast<uint32_t>(ref.feature.size());
      }
      Diagnostic& d =
          diags_.Report(DiagCode::kUnknownFeature, at,
                        "part " + Quote(ref.part) + " has no feature " + Quote(ref.feature) +
                            (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
      if (!guess.empty()) d.fix = FixHint{at, guess};
      if (names.empty())
        d.notes.push_back({part.loc, "part " + Quote(ref.part) + " has no features"});
      else
        d.notes.push_back(
            {part.loc, "part " + Quote(ref.part) + " has features " + Join(names, ", ")});
      return;
    }
    ref.part_index = index;
  }

  // Name lookups stay O(log n): a project with 100,000 parts must not take minutes.
  int PartIndex(const std::string& name) const {
    auto it = part_index_.find(name);
    return it == part_index_.end() ? -1 : it->second;
  }
  int TaskIndex(const std::string& name) const {
    auto it = task_index_.find(name);
    return it == task_index_.end() ? -1 : it->second;
  }

  const LoadOptions& options_;
  SourceManager& sources_;
  std::map<std::string, int> part_index_, task_index_;
  DiagnosticEngine& diags_;
  RealFileSystem real_fs_;
  const FileSystem* fs_;
  std::string root_, root_canonical_;
  Project project_;
  std::map<std::string, FileId> loaded_;
  struct ImportFrame {
    std::string path;
    SourceLoc loc;  // where it is imported
  };
  std::vector<ImportFrame> import_stack_;
  std::set<std::string> parts_without_cad_;  // CAD export unreadable: features unknown
  bool prelude_ = false;
  std::vector<FileId> files_seen_;
};

}  // namespace

std::optional<Project> LoadProject(const std::string& entry_path, const LoadOptions& options,
                                   SourceManager& sources, DiagnosticEngine& diags) {
  ProjectLoader loader(options, sources, diags);
  return loader.Load(entry_path);
}

}  // namespace tcc::load
