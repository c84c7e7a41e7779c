#include "node_read.h"

#include <cmath>

#include "tcc/support/strings.h"

namespace tcc::runtime {

const ReadStyle kBundleStyle{DiagCode::kBundleMissingField,
                             DiagCode::kBundleWrongType,
                             DiagCode::kBundleInvalidValue,
                             DiagCode::kBundleUnknownKey,
                             true,
                             false};
const ReadStyle kInputStyle{DiagCode::kRunnerInputInvalid,
                            DiagCode::kRunnerInputInvalid,
                            DiagCode::kRunnerInputInvalid,
                            DiagCode::kRunnerInputInvalid,
                            false,
                            true};

std::string PointerOf(const Node& n) { return n.loc.path; }

Diagnostic& Reader::Report(DiagCode code, const SourceLoc& at, const std::string& message) const {
  std::string text = message;
  if (style_.pointer_prefix && !at.path.empty() && at.path != "/") text = at.path + ": " + message;
  return diags_.Report(code, at, text);
}

Diagnostic& Reader::Report(DiagCode code, const Node& at, const std::string& message) const {
  return Report(code, at.loc, message);
}

namespace {

std::string Shown(const Node& n) { return WithArticle(n.KindName()); }

}  // namespace

bool Reader::String(const Node& n, std::string* out) const {
  if (!n.is_scalar() || (!n.quoted && !style_.units && n.KindName() != "string")) {
    Report(style_.wrong_type, n, "expected a string, not " + Shown(n));
    return false;
  }
  *out = n.scalar;
  return true;
}

bool Reader::Name(const Node& n, std::string* out) const {
  if (!String(n, out)) return false;
  if (out->empty()) {
    Report(style_.invalid, n, "the name is empty");
    return false;
  }
  return true;
}

bool Reader::Bool(const Node& n, bool* out) const {
  if (!model::ScalarToBool(n, out)) {
    Report(style_.wrong_type, n, "expected true or false, not " + Shown(n));
    return false;
  }
  return true;
}

bool Reader::Number(const Node& n, double* out, const model::Dimension& dim) const {
  if (n.is_scalar() && !n.quoted && model::ScalarToDouble(n, out)) {
    if (!std::isfinite(*out)) {
      Report(style_.invalid, n, "the number must be finite");
      return false;
    }
    return true;
  }
  if (style_.units && n.is_scalar()) {
    model::QuantityParse q = model::ParseQuantity(n.scalar);
    if (q.ok && std::isfinite(q.quantity.value)) {
      if (q.quantity.has_unit && !(q.quantity.dim == dim)) {
        Report(style_.invalid, n,
               "expected " + WithArticle(model::DimensionName(dim)) + ", not " +
                   WithArticle(model::DimensionName(q.quantity.dim)));
        return false;
      }
      *out = q.quantity.value;
      return true;
    }
    Report(style_.invalid, n, "expected a number with an optional unit, not " + Quote(n.scalar));
    return false;
  }
  Report(style_.wrong_type, n, "expected a number, not " + Shown(n));
  return false;
}

bool Reader::Int(const Node& n, long* out) const {
  double d;
  if (!Number(n, &d)) return false;
  if (d != std::floor(d) || std::abs(d) > 1e15) {
    Report(style_.invalid, n, "expected an integer, not " + FormatDouble(d));
    return false;
  }
  *out = static_cast<long>(d);
  return true;
}

bool Reader::ExpectSequence(const Node& n) const {
  if (n.is_sequence()) return true;
  Report(style_.wrong_type, n, "expected an array, not " + Shown(n));
  return false;
}

bool Reader::Vec3(const Node& n, model::Vec3* out, const model::Dimension& dim) const {
  if (!ExpectSequence(n)) return false;
  if (n.size() != 3) {
    Report(style_.invalid, n, "expected 3 numbers, not " + std::to_string(n.size()));
    return false;
  }
  for (int i = 0; i < 3; ++i) {
    if (!Number(n.items[i], &(*out)[i], dim)) return false;
  }
  return true;
}

bool Reader::Direction(const Node& n, model::Vec3* out) const {
  if (!Vec3(n, out)) return false;
  double norm = out->norm();
  if (norm < 1e-12) {
    Report(style_.invalid, n, "the direction is zero");
    return false;
  }
  *out /= norm;
  return true;
}

bool Reader::Pose(const Node& n, model::Pose* out) const {
  if (style_.units) {
    ObjReader o(*this, n, {"position", "quaternion", "rpy", "axis", "angle"});
    if (!o.ok()) return false;
    model::Pose p;
    bool good = true;
    if (const Node* v = o.Get("position")) good &= Vec3(*v, &p.position, model::dim::kLength);
    int forms = (o.Get("quaternion") != nullptr) + (o.Get("rpy") != nullptr) +
                (o.Get("axis") != nullptr || o.Get("angle") != nullptr);
    if (forms > 1) {
      Report(style_.invalid, n,
             "give the rotation as one of 'rpy', 'axis' with 'angle', or 'quaternion'");
      return false;
    }
    if (const Node* q = o.Get("quaternion")) {
      if (!ExpectSequence(*q) || q->size() != 4) {
        if (q->is_sequence()) Report(style_.invalid, *q, "a quaternion has 4 numbers [x, y, z, w]");
        return false;
      }
      double c[4];
      for (int i = 0; i < 4; ++i) good &= Number(q->items[i], &c[i]);
      Eigen::Quaterniond quat(c[3], c[0], c[1], c[2]);
      if (good && quat.norm() < 1e-9) {
        Report(style_.invalid, *q, "the quaternion is zero");
        return false;
      }
      if (good) p.rotation = quat.normalized();
    } else if (const Node* r = o.Get("rpy")) {
      model::Vec3 rpy;
      good &= Vec3(*r, &rpy, model::dim::kAngle);
      if (good) p = model::Pose::FromRpy(p.position, rpy.x(), rpy.y(), rpy.z());
    } else if (o.Get("axis") || o.Get("angle")) {
      const Node* a = o.Required("axis");
      const Node* g = o.Required("angle");
      model::Vec3 axis;
      double angle = 0;
      if (!a || !g || !Direction(*a, &axis) || !Number(*g, &angle, model::dim::kAngle))
        return false;
      p = model::Pose::FromAxisAngle(p.position, axis, angle);
    }
    if (good) *out = p;
    return good;
  }
  ObjReader o(*this, n, {"position", "quaternion"});
  if (!o.ok()) return false;
  const Node* pos = o.Required("position");
  const Node* quat = o.Required("quaternion");
  if (!pos || !quat) return false;
  model::Pose p;
  if (!Vec3(*pos, &p.position)) return false;
  if (!ExpectSequence(*quat)) return false;
  if (quat->size() != 4) {
    Report(style_.invalid, *quat,
           "a quaternion has 4 numbers [x, y, z, w], not " + std::to_string(quat->size()));
    return false;
  }
  double c[4];
  for (int i = 0; i < 4; ++i) {
    if (!Number(quat->items[i], &c[i])) return false;
  }
  Eigen::Quaterniond q(c[3], c[0], c[1], c[2]);
  double norm = q.norm();
  if (std::abs(norm - 1) > 1e-6) {
    Report(style_.invalid, *quat,
           "the quaternion is not a unit quaternion (norm " + FormatSignificant(norm, 6) + ")");
    if (norm < 1e-9) return false;
  }
  p.rotation = q.normalized();
  *out = p;
  return true;
}

bool Reader::StringList(const Node& n, std::vector<std::string>* out) const {
  if (!ExpectSequence(n)) return false;
  bool good = true;
  for (const Node& item : n.items) {
    std::string s;
    if (String(item, &s)) {
      out->push_back(s);
    } else {
      good = false;
    }
  }
  return good;
}

ObjReader::ObjReader(const Reader& r, const Node& node, std::initializer_list<const char*> known)
    : r_(r), node_(node) {
  for (const char* k : known) known_.emplace_back(k);
  ok_ = node.is_mapping();
  if (!ok_) r.Report(r.style().wrong_type, node, "expected an object, not " + Shown(node));
}

ObjReader::~ObjReader() {
  if (!ok_) return;
  for (const Node& key : node_.keys) {
    bool found = false;
    for (const std::string& k : known_) found |= k == key.scalar;
    if (found) continue;
    std::string guess = ClosestMatch(key.scalar, known_);
    r_.Report(r_.style().unknown_key, key,
              "unknown key " + Quote(key.scalar) +
                  (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
  }
}

const Node* ObjReader::Get(std::string_view key) const { return ok_ ? node_.Find(key) : nullptr; }

const Node* ObjReader::Required(std::string_view key) const {
  if (!ok_) return nullptr;
  const Node* n = node_.Find(key);
  if (!n) r_.Report(r_.style().missing, node_, "missing field " + Quote(key));
  return n;
}

}  // namespace tcc::runtime
