// ARBench part JSON: every fact about the format is from reference/arbench.md.
#include "tcc/load/arbench.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "tcc/load/document.h"
#include "tcc/support/strings.h"

#include "format_keys.h"
#include "readers.h"

namespace tcc::load {

using model::Feature;
using model::Pose;
using model::PrimitiveKind;
using model::Vec3;

namespace {

bool ReadVector(const Node& n, std::string_view what, size_t count, std::vector<double>* out,
                DiagnosticEngine& diags) {
  if (!ReadNumberList(n, what, out, diags, kArbenchCodes)) return false;
  if (out->size() != count) {
    diags.Report(DiagCode::kArbenchWrongType, n.loc,
                 std::string(what) + " must have " + std::to_string(count) + " numbers, not " +
                     std::to_string(out->size()));
    return false;
  }
  for (double v : *out) {
    if (!std::isfinite(v)) {
      diags.Report(DiagCode::kNonFiniteValue, n.loc, std::string(what) + " must be finite");
      return false;
    }
  }
  return true;
}

bool ReadPoint(const Node& n, std::string_view what, Vec3* out, DiagnosticEngine& diags) {
  std::vector<double> v;
  if (!ReadVector(n, what, 3, &v, diags)) return false;
  *out = Vec3(v[0], v[1], v[2]);
  return true;
}

// ARBench pose: {"origin": [x, y, z] (m), "rotation": {"axis": [..], "angle": a (rad)}}.
bool ReadArbenchPose(const Node& n, std::string_view what, Pose* out, DiagnosticEngine& diags) {
  MapReader map(n, std::string(what), kArbenchPoseKeys, diags, kArbenchCodes);
  if (!map.ok()) return false;
  map.ReportUnknownKeys();
  const Node* origin = map.Required("origin");
  const Node* rotation = map.Required("rotation");
  if (!origin || !rotation) return false;
  Vec3 o;
  if (!ReadPoint(*origin, "origin of " + std::string(what), &o, diags)) return false;
  MapReader rot(*rotation, "rotation of " + std::string(what), kArbenchRotationKeys, diags,
                kArbenchCodes);
  if (!rot.ok()) return false;
  rot.ReportUnknownKeys();
  const Node* axis = rot.Required("axis");
  const Node* angle = rot.Required("angle");
  if (!axis || !angle) return false;
  double a;
  if (!ReadNumber(*angle, "rotation angle of " + std::string(what), &a, diags, kArbenchCodes)) {
    return false;
  }
  if (!std::isfinite(a)) {
    diags.Report(DiagCode::kNonFiniteValue, angle->loc, "rotation angle must be finite");
    return false;
  }
  Vec3 ax;
  // The identity comes out as axis [0,0,1], angle 0; a zero axis with angle 0 is harmless.
  std::vector<double> raw;
  if (!ReadVector(*axis, "rotation axis of " + std::string(what), 3, &raw, diags)) return false;
  Vec3 rv(raw[0], raw[1], raw[2]);
  if (rv.norm() < 1e-12) {
    if (a == 0) {
      *out = Pose{o, Eigen::Quaterniond::Identity()};
      return true;
    }
    diags.Report(DiagCode::kZeroAxis, axis->loc,
                 "rotation axis of " + std::string(what) + " is the zero vector");
    return false;
  }
  if (!ReadDirection(*axis, "rotation axis of " + std::string(what), &ax, diags, kArbenchCodes,
                     /*warn_non_unit=*/true)) {
    return false;
  }
  *out = Pose::FromAxisAngle(o, ax, a);
  return true;
}

struct PrimitiveKeyInfo {
  bool has_radius, has_center, has_axis, has_position, has_major, has_minor, has_semiangle,
      has_focal, has_anglexu, has_line;
  size_t range_size;
};

PrimitiveKeyInfo Keys(const Node& f) {
  PrimitiveKeyInfo k{};
  k.has_radius = f.Find("radius");
  k.has_center = f.Find("center");
  k.has_axis = f.Find("axis");
  k.has_position = f.Find("position");
  k.has_major = f.Find("majorradius");
  k.has_minor = f.Find("minorradius");
  k.has_semiangle = f.Find("semiangle");
  k.has_focal = f.Find("focal");
  k.has_anglexu = f.Find("anglexu");
  k.has_line = f.Find("startpoint") || f.Find("endpoint") || f.Find("infinite");
  const Node* range = f.Find("parameterrange");
  if (!range) range = f.Find("paramerrange");  // spelling before ARBench commit f6e7106
  k.range_size = range && range->is_sequence() ? range->size() : 0;
  return k;
}

bool IsEdge(const Node& f) {
  const Node* s = f.Find("shapetype");
  return s && s->is_scalar() && s->scalar == "Edge";
}

}  // namespace

PrimitiveKind InferPrimitiveKind(const Node& f) {
  if (!f.is_mapping()) return PrimitiveKind::kNone;
  PrimitiveKeyInfo k = Keys(f);
  if (k.has_semiangle) return PrimitiveKind::kCone;
  if (k.has_focal) return PrimitiveKind::kParabola;
  if (k.has_anglexu) return PrimitiveKind::kHyperbola;
  if (k.has_major && k.has_minor)
    return IsEdge(f) ? PrimitiveKind::kEllipse : PrimitiveKind::kToroid;
  if (k.has_position && k.has_axis) return PrimitiveKind::kPlane;
  if (k.has_line) return PrimitiveKind::kLine;
  if (k.has_radius && k.has_center && k.has_axis) {
    // Circles (edges) have a 2-value range [u0, u1]; cylinders and spheres are faces with
    // 4 values. A sphere's v range is an angle within [-pi/2, pi/2], and ARBench places its
    // frame with "Center"; a cylinder's v is a length and its frame is "PointOnCenterline".
    if (IsEdge(f) || k.range_size == 2) return PrimitiveKind::kCircle;
    const Node* pos = f.Find("positioning");
    if (pos && pos->is_scalar() && pos->scalar == "Center" && k.range_size == 4) {
      const Node* range = f.Find("parameterrange");
      if (!range) range = f.Find("paramerrange");
      double v0, v1;
      if (model::ScalarToDouble(range->items[2], &v0) &&
          model::ScalarToDouble(range->items[3], &v1) && v0 >= -std::numbers::pi / 2 - 1e-9 &&
          v1 <= std::numbers::pi / 2 + 1e-9 && v0 < 0 && v1 > 0) {
        return PrimitiveKind::kSphere;
      }
    }
    return PrimitiveKind::kCylinder;
  }
  return PrimitiveKind::kNone;
}

std::optional<Feature> ReadFeature(const Node& node, const std::string& name, const Pose& to_local,
                                   bool yaml_units, DiagnosticEngine& diags) {
  const ReadCodes& codes = yaml_units ? kYamlCodes : kArbenchCodes;
  MapReader map(node, "feature " + Quote(name), kFeatureKeys, diags, codes);
  if (!map.ok()) return std::nullopt;
  map.ReportUnknownKeys();
  Feature f;
  f.name = name;
  f.loc = node.loc;
  bool ok = true;

  if (const Node* label = map.Get("label")) {
    std::string s;
    if (ReadString(*label, "feature label", &s, diags, codes) && s != name) {
      diags.Report(DiagCode::kArbenchLabelMismatch, label->loc,
                   "feature label " + Quote(s) + " differs from its key " + Quote(name) +
                       "; tcc uses the key");
    }
  }
  if (const Node* s = map.Get("shapetype"))
    ok &= ReadString(*s, "shapetype", &f.shape_type, diags, codes);
  if (const Node* s = map.Get("positioning"))
    ok &= ReadString(*s, "positioning", &f.positioning, diags, codes);

  // Frame: ARBench's full frame pose in the part is featureplacement * placement. Inline YAML
  // features may give `frame:` (a tcc pose) instead.
  Pose feature_placement, placement;
  if (yaml_units) {
    // Inline features take tcc poses, or ARBench's {origin, rotation: {axis, angle}} form.
    auto read_any = [&](const Node& n, const std::string& what, Pose* out) {
      return n.Find("origin") ? ReadArbenchPose(n, what, out, diags)
                              : ReadPose(n, what, out, diags);
    };
    if (const Node* fr = map.Get("frame"))
      ok &= read_any(*fr, "frame of feature " + Quote(name), &feature_placement);
    if (const Node* fp = map.Get("featureplacement"))
      ok &= read_any(*fp, "featureplacement of " + Quote(name), &feature_placement);
    if (const Node* p = map.Get("placement"))
      ok &= read_any(*p, "placement of " + Quote(name), &placement);
  } else {
    const Node* fp = map.Required("featureplacement");
    if (fp)
      ok &= ReadArbenchPose(*fp, "featureplacement of " + Quote(name), &feature_placement, diags);
    else
      ok = false;
    if (const Node* p = map.Get("placement")) {
      ok &= ReadArbenchPose(*p, "placement of " + Quote(name), &placement, diags);
    }
  }
  f.frame = feature_placement * placement;

  // Primitive.
  model::Primitive& prim = f.primitive;
  if (const Node* type = map.Get("type")) {
    std::string t;
    static const std::vector<std::string> kKinds = {"none",   "cylinder",  "plane",   "circle",
                                                    "sphere", "cone",      "toroid",  "ellipse",
                                                    "line",   "hyperbola", "parabola"};
    if (ReadString(*type, "feature type", &t, diags, codes)) {
      auto it = std::find(kKinds.begin(), kKinds.end(), t);
      if (it == kKinds.end()) {
        std::string guess = ClosestMatch(t, kKinds);
        Diagnostic& d =
            diags.Report(DiagCode::kInvalidValue, type->loc,
                         "unknown primitive type " + Quote(t) +
                             (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
        if (!guess.empty()) d.fix = FixHint{type->loc, guess};
        ok = false;
      } else {
        prim.kind = static_cast<PrimitiveKind>(it - kKinds.begin());
      }
    } else {
      ok = false;
    }
  } else {
    prim.kind = InferPrimitiveKind(node);
  }

  auto read_length = [&](const char* key, double* out) {
    const Node* n = map.Get(key);
    if (!n) return true;
    bool r = yaml_units ? ReadQuantity(*n, std::string(key) + " of feature " + Quote(name),
                                       model::dim::kLength, out, diags)
                        : ReadNumber(*n, std::string(key) + " of feature " + Quote(name), out,
                                     diags, codes);
    if (r && !std::isfinite(*out)) {
      diags.Report(DiagCode::kNonFiniteValue, n->loc, std::string(key) + " must be finite");
      return false;
    }
    if (r && *out < 0) {
      diags.Report(DiagCode::kValueOutOfRange, n->loc,
                   std::string(key) + " of feature " + Quote(name) + " is negative");
      return false;
    }
    return r;
  };
  auto read_point = [&](const char* key, Vec3* out) {
    const Node* n = map.Get(key);
    if (!n) return true;
    Vec3 p;
    bool r = yaml_units ? ReadVec3(*n, std::string(key) + " of feature " + Quote(name),
                                   model::dim::kLength, &p, diags)
                        : ReadPoint(*n, std::string(key) + " of feature " + Quote(name), &p, diags);
    if (r) *out = to_local.Apply(p);
    return r;
  };
  if (const Node* axis = map.Get("axis")) {
    Vec3 a;
    if (ReadDirection(*axis, "axis of feature " + Quote(name), &a, diags, codes)) {
      prim.axis = to_local.ApplyDirection(a);
    } else {
      ok = false;
    }
  }
  ok &= read_length("radius", &prim.radius);
  ok &= read_length("majorradius", &prim.major_radius);
  ok &= read_length("minorradius", &prim.minor_radius);
  ok &= read_length("focal", &prim.focal);
  if (const Node* s = map.Get("semiangle")) {
    ok &= yaml_units ? ReadQuantity(*s, "semiangle", model::dim::kAngle, &prim.semi_angle, diags)
                     : ReadNumber(*s, "semiangle", &prim.semi_angle, diags, codes);
  }
  ok &= read_point("center", &prim.center);
  ok &= read_point("position", &prim.position);
  ok &= read_point("startpoint", &prim.start_point);
  ok &= read_point("endpoint", &prim.end_point);
  const Node* range = map.Get("parameterrange");
  if (!range) range = map.Get("paramerrange");
  if (range) {
    if (yaml_units && range->is_sequence()) {
      // Inline features may write lengths with units ([0, 6.283, 0 mm, 192 mm]).
      prim.parameter_range.clear();
      for (const Node& item : range->items) {
        double v = 0;
        model::QuantityParse q = model::ParseQuantity(item.scalar);
        if (!item.is_scalar() || !q.ok) {
          diags.Report(DiagCode::kMalformedQuantity, item.loc,
                       "parameterrange entries must be numbers");
          ok = false;
          break;
        }
        v = q.quantity.value;
        prim.parameter_range.push_back(v);
      }
    } else {
      ok &= ReadNumberList(*range, "parameterrange of feature " + Quote(name),
                           &prim.parameter_range, diags, codes);
    }
  }
  if (prim.kind == PrimitiveKind::kNone && !map.Get("type") &&
      (map.Get("axis") || map.Get("radius"))) {
    diags.Report(DiagCode::kArbenchUnknownPrimitive, node.loc,
                 "the attributes of feature " + Quote(name) +
                     " match no primitive type; it is read as a plain frame");
  }
  if ((prim.kind == PrimitiveKind::kCylinder || prim.kind == PrimitiveKind::kCircle) &&
      !map.Get("radius")) {
    diags.Report(codes.missing, node.loc,
                 "feature " + Quote(name) + " is a " +
                     std::string(model::PrimitiveKindName(prim.kind)) + " without a radius");
    ok = false;
  }
  if (!ok) return std::nullopt;
  return f;
}

std::optional<ArbenchPart> ReadArbenchPart(const Node& root, DiagnosticEngine& diags) {
  MapReader map(root, "ARBench part file",
                {"label", "placement", "boundingbox", "volume", "centerofmass",
                 "principalproperties", "features"},
                diags, kArbenchCodes);
  if (!map.ok()) return std::nullopt;
  map.ReportUnknownKeys();
  ArbenchPart part;
  part.info.present = true;
  if (const Node* label = map.Required("label")) {
    ReadString(*label, "label", &part.info.label, diags, kArbenchCodes);
  }
  if (const Node* p = map.Required("placement")) {
    ReadArbenchPose(*p, "part placement", &part.placement, diags);
  }
  if (const Node* bb = map.Get("boundingbox")) {
    std::vector<double> v;
    if (ReadVector(*bb, "boundingbox", 6, &v, diags)) {
      std::copy(v.begin(), v.end(), part.info.bounding_box.begin());
      if (v[0] > v[1] || v[2] > v[3] || v[4] > v[5]) {
        diags.Report(DiagCode::kArbenchWrongType, bb->loc,
                     "boundingbox must be [xmin, xmax, ymin, ymax, zmin, zmax] with min <= max");
      }
    }
  }
  if (const Node* v = map.Get("volume"))
    ReadNumber(*v, "volume", &part.info.volume, diags, kArbenchCodes);
  if (const Node* c = map.Get("centerofmass"))
    ReadPoint(*c, "centerofmass", &part.info.center_of_mass, diags);
  if (const Node* pp = map.Get("principalproperties")) {
    MapReader props(*pp, "principalproperties",
                    {"symmetryaxis", "symmetrypoint", "moments", "firstaxisofinertia",
                     "secondaxisofinertia", "thirdaxisofinertia", "radiusofgyration"},
                    diags, kArbenchCodes);
    if (props.ok()) {
      props.ReportUnknownKeys();
      if (const Node* s = props.Get("symmetryaxis"))
        ReadBool(*s, "symmetryaxis", &part.info.symmetry_axis, diags, kArbenchCodes);
      if (const Node* s = props.Get("symmetrypoint"))
        ReadBool(*s, "symmetrypoint", &part.info.symmetry_point, diags, kArbenchCodes);
      if (const Node* m = props.Get("moments")) ReadPoint(*m, "moments", &part.info.moments, diags);
      const char* axes[] = {"firstaxisofinertia", "secondaxisofinertia", "thirdaxisofinertia"};
      for (int i = 0; i < 3; ++i) {
        // ARBench scales these unit vectors by 1e-3 (a bug): normalise them back.
        if (const Node* a = props.Get(axes[i])) {
          Vec3 v;
          if (ReadPoint(*a, axes[i], &v, diags) && v.norm() > 0)
            part.info.principal_axes[i] = v.normalized();
        }
      }
    }
  }
  const Node* features = map.Required("features");
  if (features && !features->is_mapping()) {
    diags.Report(
        DiagCode::kArbenchWrongType, features->loc,
        "features must be an object mapping frame labels to frames, not a " + features->KindName());
  } else if (features) {
    // Primitive attributes include the part's placement (arbench.md section 4): undo it.
    Pose to_local = part.placement.Inverse();
    for (size_t i = 0; i < features->keys.size(); ++i) {
      const std::string& name = features->keys[i].scalar;
      std::optional<Feature> f = ReadFeature(features->items[i], name, to_local, false, diags);
      if (!f) {  // keep the name so that references do not cascade; the error is reported
        f = Feature{};
        f->name = name;
        f->loc = features->keys[i].loc;
      }
      if (const Node* p = features->items[i].Find("part")) {
        if (p->is_scalar() && !part.info.label.empty() && p->scalar != part.info.label) {
          diags.Report(DiagCode::kArbenchLabelMismatch, p->loc,
                       "feature " + Quote(name) + " says it belongs to part " + Quote(p->scalar) +
                           ", but the file is part " + Quote(part.info.label));
        }
      }
      part.features.push_back(std::move(*f));
    }
    std::sort(part.features.begin(), part.features.end(),
              [](const Feature& a, const Feature& b) { return a.name < b.name; });
  }
  return part;
}

std::optional<ArbenchPart> LoadArbenchPart(const SourceManager& sources, FileId file,
                                           DiagnosticEngine& diags) {
  std::optional<Node> root = ParseJson(sources, file, diags);
  if (!root) return std::nullopt;
  if (root->is_null()) {
    diags.Report(DiagCode::kEmptyDocument, root->loc, "ARBench part file is empty");
    return std::nullopt;
  }
  return ReadArbenchPart(*root, diags);
}

std::optional<std::map<std::string, Pose>> LoadPlacementsCsv(const SourceManager& sources,
                                                             FileId file, DiagnosticEngine& diags) {
  const std::string& text = sources.contents(file);
  std::map<std::string, Pose> out;
  std::istringstream in(text);
  std::string line;
  uint32_t line_no = 0;
  bool ok = true;
  auto loc_at = [&](uint32_t l) {
    SourceLoc loc;
    loc.file = file;
    loc.line = l;
    loc.column = 1;
    loc.length = static_cast<uint32_t>(sources.LineText(file, l).size());
    return loc;
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_no == 1) {
      if (line != "Label,x [m],y [m],z [m],axis_x,axis_y,axis_z,angle") {
        diags.Report(DiagCode::kPlacementsCsv, loc_at(1),
                     "placements.csv must start with the header 'Label,x [m],y [m],z "
                     "[m],axis_x,axis_y,axis_z,angle'");
        return std::nullopt;
      }
      continue;
    }
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream row(line);
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    if (cells.size() != 8) {
      diags.Report(DiagCode::kPlacementsCsv, loc_at(line_no),
                   "row has " + std::to_string(cells.size()) + " columns, not 8");
      ok = false;
      continue;
    }
    double v[7];
    bool row_ok = true;
    for (int i = 0; i < 7; ++i) {
      Node n;
      n.kind = Node::Kind::kScalar;
      n.scalar = cells[i + 1];
      if (!model::ScalarToDouble(n, &v[i]) || !std::isfinite(v[i])) {
        diags.Report(
            DiagCode::kPlacementsCsv, loc_at(line_no),
            "column " + std::to_string(i + 2) + " is not a finite number: " + Quote(cells[i + 1]));
        row_ok = false;
        break;
      }
    }
    if (!row_ok) {
      ok = false;
      continue;
    }
    Vec3 axis(v[3], v[4], v[5]);
    if (axis.norm() < 1e-12 && v[6] != 0) {
      diags.Report(DiagCode::kZeroAxis, loc_at(line_no), "rotation axis is the zero vector");
      ok = false;
      continue;
    }
    Pose p = axis.norm() < 1e-12
                 ? Pose{Vec3(v[0], v[1], v[2]), Eigen::Quaterniond::Identity()}
                 : Pose::FromAxisAngle(Vec3(v[0], v[1], v[2]), axis.normalized(), v[6]);
    out[cells[0]] = p;
  }
  if (line_no == 0) {
    diags.Report(DiagCode::kPlacementsCsv, loc_at(1), "placements.csv is empty");
    return std::nullopt;
  }
  if (!ok) return std::nullopt;
  return out;
}

}  // namespace tcc::load
