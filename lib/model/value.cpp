#include "tcc/model/value.h"

#include <cmath>

#include "tcc/support/strings.h"

namespace tcc::model {

std::string_view ValueKindName(ValueKind k) {
  switch (k) {
    case ValueKind::kBool:
      return "bool";
    case ValueKind::kInt:
      return "int";
    case ValueKind::kScalar:
      return "scalar";
    case ValueKind::kVec3:
      return "vec3";
    case ValueKind::kRotation:
      return "rotation";
    case ValueKind::kPose:
      return "pose";
    case ValueKind::kString:
      return "string";
  }
  return "scalar";
}

bool ParseValueKind(std::string_view s, ValueKind* k) {
  if (s == "bool")
    *k = ValueKind::kBool;
  else if (s == "int")
    *k = ValueKind::kInt;
  else if (s == "scalar" || s == "double")
    *k = ValueKind::kScalar;
  else if (s == "vec3")
    *k = ValueKind::kVec3;
  else if (s == "rotation")
    *k = ValueKind::kRotation;
  else if (s == "pose" || s == "frame")
    *k = ValueKind::kPose;
  else if (s == "string")
    *k = ValueKind::kString;
  else
    return false;
  return true;
}

std::string Type::ToString() const {
  switch (kind) {
    case ValueKind::kScalar:
      if (poly) return "number";
      return dim.dimensionless() ? "scalar" : DimensionName(dim);
    case ValueKind::kVec3:
      if (poly || dim.dimensionless()) return "vec3";
      return "vec3 of " + DimensionName(dim);
    default:
      return std::string(ValueKindName(kind));
  }
}

bool Type::Accepts(const Type& from) const {
  if (kind == ValueKind::kScalar && from.kind == ValueKind::kInt) return dim.dimensionless();
  if (kind == ValueKind::kInt && from.kind == ValueKind::kScalar)
    return from.poly || from.dim.dimensionless();
  if (kind == ValueKind::kBool &&
      (from.kind == ValueKind::kInt || from.kind == ValueKind::kScalar)) {
    return from.poly || from.dim.dimensionless();  // teachingPlugin conditions: 0 is false
  }
  if (kind != from.kind) return false;
  if (kind == ValueKind::kScalar || kind == ValueKind::kVec3) return from.poly || dim == from.dim;
  return true;
}

Value Value::Bool(bool x) {
  Value v;
  v.type.kind = ValueKind::kBool;
  v.b = x;
  return v;
}
Value Value::Int(long x) {
  Value v;
  v.type.kind = ValueKind::kInt;
  v.i = x;
  return v;
}
Value Value::Scalar(double x, Dimension d, bool poly) {
  Value v;
  v.type = Type{ValueKind::kScalar, d, poly};
  v.s = x;
  return v;
}
Value Value::Vector(const Vec3& x, Dimension d, bool poly) {
  Value v;
  v.type = Type{ValueKind::kVec3, d, poly};
  v.v = x;
  return v;
}
Value Value::Rotation(const Eigen::Matrix3d& m) {
  Value v;
  v.type.kind = ValueKind::kRotation;
  v.r = m;
  return v;
}
Value Value::MakePose(const Pose& p) {
  Value v;
  v.type.kind = ValueKind::kPose;
  v.pose = p;
  return v;
}
Value Value::String(std::string s) {
  Value v;
  v.type.kind = ValueKind::kString;
  v.str = std::move(s);
  return v;
}

namespace {
std::string Vec(const Vec3& v) {
  return "[" + FormatDouble(v.x()) + ", " + FormatDouble(v.y()) + ", " + FormatDouble(v.z()) + "]";
}
// Roll-pitch-yaw with R = Rz(y) Ry(p) Rx(r).
Vec3 Rpy(const Eigen::Matrix3d& m) {
  double pitch = std::asin(std::clamp(-m(2, 0), -1.0, 1.0));
  double roll, yaw;
  if (std::abs(m(2, 0)) < 1 - 1e-12) {
    roll = std::atan2(m(2, 1), m(2, 2));
    yaw = std::atan2(m(1, 0), m(0, 0));
  } else {  // gimbal lock: put everything in yaw
    roll = 0;
    yaw = std::atan2(-m(0, 1), m(1, 1));
  }
  return Vec3(roll, pitch, yaw);
}
// Rounds away noise below 1e-12 so printed values are stable across platforms.
Vec3 Clean(Vec3 v) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(v[i]) < 1e-12) v[i] = 0;
  }
  return v;
}
}  // namespace

std::string Value::ToString() const {
  switch (type.kind) {
    case ValueKind::kBool:
      return b ? "true" : "false";
    case ValueKind::kInt:
      return std::to_string(i);
    case ValueKind::kScalar:
      return FormatDouble(std::abs(s) < 1e-15 ? 0 : s);
    case ValueKind::kVec3:
      return Vec(Clean(v));
    case ValueKind::kRotation:
      return "rotFromRpy(" + Vec(Clean(Rpy(r))) + ")";
    case ValueKind::kPose:
      return "pose(" + Vec(Clean(pose.position)) + ", " +
             Vec(Clean(Rpy(pose.rotation.toRotationMatrix()))) + ")";
    case ValueKind::kString: {
      std::string out = "\"";
      for (char c : str) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
      }
      return out + "\"";
    }
  }
  return "";
}

std::optional<double> Value::AsNumber() const {
  switch (type.kind) {
    case ValueKind::kBool:
      return b ? 1.0 : 0.0;
    case ValueKind::kInt:
      return static_cast<double>(i);
    case ValueKind::kScalar:
      return s;
    default:
      return std::nullopt;
  }
}

}  // namespace tcc::model
