// Typed values of the expression language (spec/expressions.md): scalars with dimensions,
// vectors, rotations, poses, booleans, integers and strings, and the operations on them.
// Shared by compile-time folding (lib/resolve) and run-time evaluation (lib/runtime).
#pragma once

#include <optional>
#include <string>

#include "tcc/model/pose.h"
#include "tcc/model/units.h"

namespace tcc::model {

enum class ValueKind { kBool, kInt, kScalar, kVec3, kRotation, kPose, kString };

std::string_view ValueKindName(
    ValueKind k);  // "bool", "int", "scalar", "vec3", "rotation", "pose", "string"
bool ParseValueKind(std::string_view s, ValueKind* k);  // also accepts "frame" (= pose), "double"

/// A static type: a kind plus, for scalars and vectors, a dimension. `poly` marks a bare
/// numeric literal whose dimension adapts to its context (`x + 0.04` with x a length).
struct Type {
  ValueKind kind = ValueKind::kScalar;
  Dimension dim;
  bool poly = false;

  bool operator==(const Type& o) const { return kind == o.kind && dim == o.dim && poly == o.poly; }
  /// "length", "vec3 of length", "pose", "int".
  std::string ToString() const;
  /// True when a value of type \p from may be stored where this type is expected.
  bool Accepts(const Type& from) const;
};

struct Value {
  Type type;
  bool b = false;
  long i = 0;
  double s = 0;           // scalar, SI
  Vec3 v = Vec3::Zero();  // vec3, SI
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  Pose pose;
  std::string str;

  static Value Bool(bool x);
  static Value Int(long x);
  static Value Scalar(double x, Dimension d = {}, bool poly = false);
  static Value Vector(const Vec3& x, Dimension d = {}, bool poly = false);
  static Value Rotation(const Eigen::Matrix3d& m);
  static Value MakePose(const Pose& p);
  static Value String(std::string s);

  /// The one text form used in outputs: "0.1", "[0, 0, 0.1]", "pose([x, y, z], [r, p, y])"
  /// (rpy in radians), true/false, quoted strings.
  std::string ToString() const;
  /// As a number for conditions and integer arguments (bool -> 0/1, int, scalar).
  std::optional<double> AsNumber() const;
};

}  // namespace tcc::model
