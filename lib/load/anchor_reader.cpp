// The anchoring keys of workflow files and world files (spec/anchor.md).
#include "anchor_reader.h"

#include <algorithm>
#include <map>

#include "tcc/load/document.h"
#include "tcc/load/world.h"
#include "tcc/support/strings.h"

#include "format_keys.h"
#include "readers.h"

namespace tcc::load {

using model::Location;
using model::Ontology;

namespace {

// Adds one node (and, recursively, its children); false when the name is unusable.
void AddOntologyNode(const Node& key, const Node* children, int parent, Ontology& ontology,
                     DiagnosticEngine& diags, int depth) {
  if (!CheckIdentifier(key, "part type", diags)) return;
  int existing = ontology.Find(key.scalar);
  if (existing >= 0) {
    Diagnostic& d = diags.Report(DiagCode::kDuplicateDefinition, key.loc,
                                 "part type " + Quote(key.scalar) + " is defined twice");
    d.notes.push_back({ontology.nodes[existing].loc, "first defined here"});
    return;
  }
  int index = static_cast<int>(ontology.nodes.size());
  ontology.nodes.push_back({key.scalar, key.loc, parent, {}});
  if (parent >= 0) ontology.nodes[parent].children.push_back(index);
  if (!children || children->is_null()) return;
  if (depth > 64) {
    diags.Report(DiagCode::kWrongType, children->loc, "the ontology is nested too deeply");
    return;
  }
  if (children->is_mapping()) {
    for (size_t i = 0; i < children->keys.size(); ++i)
      AddOntologyNode(children->keys[i], &children->items[i], index, ontology, diags, depth + 1);
  } else if (children->is_sequence()) {
    for (const Node& item : children->items) {
      if (!item.is_scalar()) {
        diags.Report(DiagCode::kWrongType, item.loc,
                     "a list in the ontology holds leaf type names, not a " + item.KindName());
        continue;
      }
      AddOntologyNode(item, nullptr, index, ontology, diags, depth + 1);
    }
  } else {
    diags.Report(DiagCode::kWrongType, children->loc,
                 "the subtypes of " + Quote(key.scalar) +
                     " must be a mapping, a list of names or empty, not a " + children->KindName());
  }
}

bool ReadRegion(const Node& node, Location::Kind kind, Location* out, DiagnosticEngine& diags) {
  bool area = kind == Location::Kind::kArea;
  std::string what = area ? "area" : "volume";
  MapReader map(node, what, kRegionKeys, diags);
  if (!map.ok()) return false;
  map.ReportUnknownKeys();
  const Node* center = map.Required("center");
  const Node* size = map.Required("size");
  if (!center || !size) return false;
  out->kind = kind;
  bool ok = ReadVec3(*center, "center of the " + what, model::dim::kLength, &out->center, diags);
  std::vector<double> s;
  if (ReadQuantityList(*size, "size of the " + what, model::dim::kLength, area ? 2 : 3, &s,
                       diags)) {
    out->size = model::Vec3(s[0], s[1], area ? 0.0 : s[2]);
    for (double v : s) {
      if (v <= 0) {
        diags.Report(DiagCode::kInvalidRegion, size->loc,
                     "the size of the " + what + " must be positive in every direction");
        ok = false;
        break;
      }
    }
  } else {
    ok = false;
  }
  if (const Node* c = map.Get("clearance")) {
    if (ReadQuantity(*c, "clearance", model::dim::kLength, &out->clearance, diags)) {
      if (out->clearance < 0) {
        diags.Report(DiagCode::kInvalidRegion, c->loc, "the clearance must not be negative");
        ok = false;
      }
    } else {
      ok = false;
    }
  }
  return ok;
}

// A location: a layout name, {area: ...}, {volume: ...} or a pose.
bool ReadLocation(const Node& node, const std::string& what, Location* out,
                  DiagnosticEngine& diags) {
  out->loc = node.loc;
  if (node.is_scalar()) {
    if (!ReadString(node, what, &out->layout_name, diags)) return false;
    return true;  // resolved by ResolveAnchoring
  }
  if (!node.is_mapping()) {
    diags.Report(DiagCode::kWrongType, node.loc,
                 what +
                     " must be a layout region name, {area: ...}, {volume: ...} or a pose, not a " +
                     node.KindName());
    return false;
  }
  const Node* area = node.Find("area");
  const Node* volume = node.Find("volume");
  if (area || volume) {
    MapReader map(node, what, kLocationKeys, diags);
    map.ReportUnknownKeys();
    if (area && volume) {
      diags.Report(DiagCode::kWrongType, volume->loc,
                   what + " is either an area or a volume, not both");
      return false;
    }
    return ReadRegion(area ? *area : *volume,
                      area ? Location::Kind::kArea : Location::Kind::kVolume, out, diags);
  }
  out->kind = Location::Kind::kPose;
  return ReadPose(node, what, &out->pose, diags);
}

void ReadTemplate(const Node& node, model::PartTemplate& t, DiagnosticEngine& diags) {
  std::string what = "template " + Quote(t.name);
  MapReader map(node, what, kTemplateKeys, diags);
  if (!map.ok()) return;
  map.ReportUnknownKeys();
  if (const Node* type = map.Required("type")) {
    if (ReadString(*type, "type of " + what, &t.type, diags)) t.type_loc = type->loc;
  }
  if (const Node* loc = map.Required("location"))
    ReadLocation(*loc, "location of " + what, &t.location, diags);
  t.part = t.name;
  t.part_loc = t.loc;
  if (const Node* p = map.Get("part")) {
    if (ReadString(*p, "part of " + what, &t.part, diags)) t.part_loc = p->loc;
  }
  if (const Node* g = map.Get("goal")) {
    Location goal;
    if (ReadLocation(*g, "goal of " + what, &goal, diags)) t.goal = goal;
  }
  if (const Node* f = map.Get("footprint")) {
    std::vector<double> v;
    if (ReadQuantityList(*f, "footprint of " + what, model::dim::kLength, 2, &v, diags)) {
      if (v[0] <= 0 || v[1] <= 0) {
        diags.Report(DiagCode::kInvalidRegion, f->loc, "a footprint must be positive");
      } else {
        t.footprint_x = v[0];
        t.footprint_y = v[1];
        t.footprint_loc = f->loc;
      }
    }
  }
}

// Replaces a layout name by the region it names.
void ResolveLocation(Location& loc, const std::vector<model::LayoutRegion>& layout,
                     DiagnosticEngine& diags) {
  if (loc.layout_name.empty() || loc.kind != Location::Kind::kNone) return;
  std::vector<std::string> names;
  for (const model::LayoutRegion& r : layout) {
    if (r.name == loc.layout_name) {
      SourceLoc where = loc.loc;
      loc = r.location;
      loc.layout_name = r.name;
      loc.loc = where;
      return;
    }
    names.push_back(r.name);
  }
  std::string guess = ClosestMatch(loc.layout_name, names);
  diags.Report(DiagCode::kUnknownLayoutRegion, loc.loc,
               "no layout region named " + Quote(loc.layout_name) +
                   (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
}

}  // namespace

void ReadOntology(const Node& node, Ontology& ontology, DiagnosticEngine& diags) {
  if (!node.is_mapping()) {
    diags.Report(
        DiagCode::kWrongType, node.loc,
        "ontology must be a mapping from part types to their subtypes, not a " + node.KindName());
    return;
  }
  for (size_t i = 0; i < node.keys.size(); ++i)
    AddOntologyNode(node.keys[i], &node.items[i], -1, ontology, diags, 0);
}

void ReadLayout(const Node& node, std::vector<model::LayoutRegion>& layout,
                DiagnosticEngine& diags) {
  if (!node.is_mapping()) {
    diags.Report(
        DiagCode::kWrongType, node.loc,
        "layout must be a mapping from region names to areas or volumes, not a " + node.KindName());
    return;
  }
  for (size_t i = 0; i < node.keys.size(); ++i) {
    const Node& key = node.keys[i];
    if (!CheckIdentifier(key, "layout region", diags)) continue;
    auto same = [&](const model::LayoutRegion& r) { return r.name == key.scalar; };
    auto it = std::find_if(layout.begin(), layout.end(), same);
    if (it != layout.end()) {
      Diagnostic& d = diags.Report(DiagCode::kDuplicateDefinition, key.loc,
                                   "layout region " + Quote(key.scalar) + " is defined twice");
      d.notes.push_back({it->loc, "first defined here"});
      continue;
    }
    model::LayoutRegion r{key.scalar, key.loc, {}};
    const Node& value = node.items[i];
    std::string what = "layout region " + Quote(key.scalar);
    if (!value.is_mapping() || !(value.Find("area") || value.Find("volume"))) {
      diags.Report(DiagCode::kWrongType, value.loc,
                   what + " must be {area: {center, size}} or {volume: {center, size}}");
      continue;
    }
    // Kept even when invalid, so that references to it do not cascade into unknown-region
    // errors; the file has an error already.
    ReadLocation(value, what, &r.location, diags);
    layout.push_back(std::move(r));
  }
}

void ReadTemplates(const Node& node, std::vector<model::PartTemplate>& templates,
                   DiagnosticEngine& diags) {
  if (!node.is_mapping()) {
    diags.Report(DiagCode::kWrongType, node.loc,
                 "templates must be a mapping from template names to part templates, not a " +
                     node.KindName());
    return;
  }
  for (size_t i = 0; i < node.keys.size(); ++i) {
    const Node& key = node.keys[i];
    if (!CheckIdentifier(key, "template", diags)) continue;
    auto same = [&](const model::PartTemplate& t) { return t.name == key.scalar; };
    auto it = std::find_if(templates.begin(), templates.end(), same);
    if (it != templates.end()) {
      Diagnostic& d = diags.Report(DiagCode::kDuplicateDefinition, key.loc,
                                   "template " + Quote(key.scalar) + " is defined twice");
      d.notes.push_back({it->loc, "first defined here"});
      continue;
    }
    model::PartTemplate t;
    t.name = key.scalar;
    t.loc = key.loc;
    ReadTemplate(node.items[i], t, diags);
    templates.push_back(std::move(t));
  }
}

void ResolveAnchoring(model::Project& project, DiagnosticEngine& diags) {
  std::vector<std::string> types;
  for (const model::OntologyNode& n : project.ontology.nodes) types.push_back(n.name);
  std::vector<std::string> parts;
  for (const model::Part& p : project.parts) parts.push_back(p.name);
  std::map<std::string, const model::PartTemplate*> part_of;
  for (model::PartTemplate& t : project.templates) {
    auto [it, fresh] = part_of.emplace(t.part, &t);
    if (!fresh) {
      Diagnostic& d = diags.Report(DiagCode::kDuplicateDefinition, t.part_loc,
                                   "templates " + Quote(it->second->name) + " and " +
                                       Quote(t.name) + " both stand for part " + Quote(t.part) +
                                       "; each part is anchored once");
      d.notes.push_back({it->second->part_loc, Quote(it->second->name) + " is defined here"});
    }
    ResolveLocation(t.location, project.layout, diags);
    if (t.goal) ResolveLocation(*t.goal, project.layout, diags);
    if (!t.type.empty() && project.ontology.Find(t.type) < 0) {
      std::string guess = ClosestMatch(t.type, types);
      diags.Report(DiagCode::kUnknownPartType, t.type_loc,
                   "template " + Quote(t.name) + " has type " + Quote(t.type) +
                       ", which is not in the ontology" +
                       (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
    }
    if (project.FindPart(t.part) < 0) {
      std::string guess = ClosestMatch(t.part, parts);
      diags.Report(DiagCode::kUnknownPart, t.part_loc,
                   "template " + Quote(t.name) + " stands for part " + Quote(t.part) +
                       ", which is not defined" +
                       (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?") +
                       " (give the part with 'part:')");
    }
  }
}

std::optional<model::WorldModel> ReadWorld(const Node& root, DiagnosticEngine& diags) {
  size_t errors = diags.error_count();
  model::WorldModel world;
  world.loc = root.loc;
  MapReader top(root, "the world file", kWorldKeys, diags);
  if (!top.ok()) return std::nullopt;
  top.ReportUnknownKeys();
  if (const Node* version = top.Required("tcc")) {
    double v;
    if (!model::ScalarToDouble(*version, &v) || v != 1) {
      diags.Report(
          DiagCode::kUnsupportedVersion, version->loc,
          "unsupported format version " + Quote(version->scalar) + "; this tcc reads 'tcc: 1'");
    }
  }
  const Node* perceived = top.Required("perceived");
  if (perceived && !perceived->is_null() && !perceived->is_mapping()) {
    diags.Report(DiagCode::kWrongType, perceived->loc,
                 "perceived must be a mapping from part names to {type, pose}, not a " +
                     perceived->KindName());
  } else if (perceived && perceived->is_mapping()) {
    std::map<std::string, SourceLoc> seen;
    for (size_t i = 0; i < perceived->keys.size(); ++i) {
      const Node& key = perceived->keys[i];
      if (!CheckIdentifier(key, "perceived part", diags)) continue;
      auto [it, fresh] = seen.emplace(key.scalar, key.loc);
      if (!fresh) {
        Diagnostic& d = diags.Report(DiagCode::kDuplicateDefinition, key.loc,
                                     "perceived part " + Quote(key.scalar) + " is listed twice");
        d.notes.push_back({it->second, "first listed here"});
        continue;
      }
      model::PerceivedPart p;
      p.name = key.scalar;
      p.loc = key.loc;
      std::string what = "perceived part " + Quote(p.name);
      MapReader map(perceived->items[i], what, kPerceivedKeys, diags);
      if (!map.ok()) continue;
      map.ReportUnknownKeys();
      if (const Node* type = map.Required("type")) {
        if (ReadString(*type, "type of " + what, &p.type, diags)) p.type_loc = type->loc;
      }
      if (const Node* pose = map.Required("pose")) {
        if (ReadPose(*pose, "pose of " + what, &p.pose, diags)) p.pose_loc = pose->loc;
      }
      world.parts.push_back(std::move(p));
    }
  }
  if (diags.error_count() > errors) return std::nullopt;
  return world;
}

std::optional<model::WorldModel> LoadWorldFile(const std::string& path, const SourceLoc& referrer,
                                               SourceManager& sources, DiagnosticEngine& diags,
                                               const FileSystem* fs) {
  RealFileSystem real;
  if (!fs) fs = &real;
  ReadResult r = fs->ReadFile(path);
  if (r.status != ReadResult::kOk) {
    if (referrer.valid()) {
      diags.Report(DiagCode::kFileNotFound, referrer,
                   "cannot read world file " + Quote(path) + ": " + r.error);
    } else {
      diags.Report(r.status == ReadResult::kIsDirectory ? DiagCode::kInputIsDirectory
                                                        : DiagCode::kInputUnreadable,
                   SourceLoc{}, "cannot read " + Quote(path) + ": " + r.error);
    }
    return std::nullopt;
  }
  FileId file = sources.AddBuffer(path, std::move(r.contents));
  std::optional<Node> root = ParseYaml(sources, file, diags);
  if (!root) return std::nullopt;
  if (root->is_null()) {
    diags.Report(DiagCode::kEmptyDocument, SourceLoc{file, 1, 1, 0, ""},
                 "the world file is empty; it starts with 'tcc: 1' and lists 'perceived:' parts");
    return std::nullopt;
  }
  std::optional<model::WorldModel> world = ReadWorld(*root, diags);
  if (world) world->path = path;
  return world;
}

}  // namespace tcc::load
