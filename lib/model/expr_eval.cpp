// Type checking, evaluation and constant folding of expressions. One table of built-in
// functions gives both the type rule and the evaluation of each function.
#include <cmath>
#include <numbers>

#include "tcc/model/expr_lang.h"
#include "tcc/support/strings.h"

namespace tcc::model {

namespace {

constexpr double kDeg = std::numbers::pi / 180;

Type Scalar(Dimension d = {}) { return Type{ValueKind::kScalar, d, false}; }
Type Vector(Dimension d = {}) { return Type{ValueKind::kVec3, d, false}; }
Type Of(ValueKind k) { return Type{k, Dimension{}, false}; }

bool IsNumeric(const Type& t) { return t.kind == ValueKind::kScalar || t.kind == ValueKind::kInt; }
bool IsBoolish(const Type& t) {
  return t.kind == ValueKind::kBool || t.kind == ValueKind::kInt ||
         (t.kind == ValueKind::kScalar && (t.poly || t.dim.dimensionless()));
}

// Dimensions of two operands that must agree; a bare number takes the other's dimension.
bool Unify(const Type& a, const Type& b, Dimension* dim, bool* poly) {
  if (a.poly && b.poly) {
    *dim = {};
    *poly = true;
    return true;
  }
  *poly = false;
  if (a.poly) {
    *dim = b.dim;
    return true;
  }
  if (b.poly) {
    *dim = a.dim;
    return true;
  }
  *dim = a.dim;
  return a.dim == b.dim;
}

double CoerceScalar(double x, bool poly, const Dimension& target, Dialect dialect) {
  if (poly && dialect == Dialect::kTeaching && target == dim::kAngle) return x * kDeg;
  return x;
}

Vec3 CoerceVec(const Vec3& v, bool poly, const Dimension& target, Dialect dialect) {
  return Vec3(CoerceScalar(v.x(), poly, target, dialect),
              CoerceScalar(v.y(), poly, target, dialect),
              CoerceScalar(v.z(), poly, target, dialect));
}

Eigen::Matrix3d RotFromRpy(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

Vec3 RpyFromRot(const Eigen::Matrix3d& m) {
  double pitch = std::asin(std::clamp(-m(2, 0), -1.0, 1.0));
  if (std::abs(m(2, 0)) < 1 - 1e-12)
    return Vec3(std::atan2(m(2, 1), m(2, 2)), pitch, std::atan2(m(1, 0), m(0, 0)));
  return Vec3(0, pitch, std::atan2(-m(0, 1), m(1, 1)));
}

Value PoseValue(const Vec3& p, const Eigen::Matrix3d& r) {
  return Value::MakePose(Pose{p, Eigen::Quaterniond(r).normalized()});
}

// ---- built-in functions -----------------------------------------------------------------

struct Builtin {
  const char* name;
  const char* signature;  // for messages
  // Type rule: the result type, or nullopt with *why set.
  std::optional<Type> (*type)(const std::vector<Type>& args, std::string* why);
  Value (*eval)(const std::vector<Value>& args, Dialect dialect);
};

bool Want(const std::vector<Type>& a, size_t n, std::string* why) {
  if (a.size() == n) return true;
  *why = "takes " + std::to_string(n) + " argument" + (n == 1 ? "" : "s") + ", not " +
         std::to_string(a.size());
  return false;
}

bool WantKind(const Type& t, ValueKind k, const Dimension* d, const char* what, std::string* why) {
  Type want{k, d ? *d : Dimension{}, false};
  if (t.kind == k && (!d || t.poly || t.dim == *d)) return true;
  if (k == ValueKind::kScalar && t.kind == ValueKind::kInt && (!d || d->dimensionless()))
    return true;
  *why = std::string("expects ") + what + " (" + want.ToString() + "), not " +
         WithArticle(t.ToString());
  return false;
}

const Dimension kLen = dim::kLength;
const Dimension kAng = dim::kAngle;

const std::vector<Builtin>& Builtins() {
  static const std::vector<Builtin> kBuiltins = {
      {"xyz", "xyz(pose) -> vec3 of length",
       [](const std::vector<Type>& a, std::string* why) -> std::optional<Type> {
         if (!Want(a, 1, why) || !WantKind(a[0], ValueKind::kPose, nullptr, "a pose", why))
           return std::nullopt;
         return Vector(kLen);
       },
       [](const std::vector<Value>& a, Dialect) {
         return Value::Vector(a[0].pose.position, kLen);
       }},
      {"rpy", "rpy(pose) -> vec3 of angle",
       [](const std::vector<Type>& a, std::string* why) -> std::optional<Type> {
         if (!Want(a, 1, why) || !WantKind(a[0], ValueKind::kPose, nullptr, "a pose", why))
           return std::nullopt;
         return Vector(kAng);
       },
       [](const std::vector<Value>& a, Dialect) {
         return Value::Vector(RpyFromRot(a[0].pose.rotation.toRotationMatrix()), kAng);
       }},
      {"rotFromRpy", "rotFromRpy(vec3 of angle) -> rotation",
       [](const std::vector<Type>& a, std::string* why) -> std::optional<Type> {
         if (!Want(a, 1, why) ||
             !WantKind(a[0], ValueKind::kVec3, &kAng, "roll, pitch, yaw angles", why))
           return std::nullopt;
         return Of(ValueKind::kRotation);
       },
       [](const std::vector<Value>& a, Dialect d) {
         return Value::Rotation(RotFromRpy(CoerceVec(a[0].v, a[0].type.poly, kAng, d)));
       }},
      {"rpyFromRot", "rpyFromRot(rotation) -> vec3 of angle",
       [](const std::vector<Type>& a, std::string* why) -> std::optional<Type> {
         if (!Want(a, 1, why) || !WantKind(a[0], ValueKind::kRotation, nullptr, "a rotation", why))
           return std::nullopt;
         return Vector(kAng);
       },
       [](const std::vector<Value>& a, Dialect) {
         return Value::Vector(RpyFromRot(a[0].r), kAng);
       }},
      {"pose", "pose(vec3 of length[, vec3 of angle | rotation]) -> pose",
       [](const std::vector<Type>& a, std::string* why) -> std::optional<Type> {
         if (a.empty() || a.size() > 2) {
           *why = "takes 1 or 2 arguments, not " + std::to_string(a.size());
           return std::nullopt;
         }
         if (!WantKind(a[0], ValueKind::kVec3, &kLen, "a position", why)) return std::nullopt;
         if (a.size() == 2 && a[1].kind != ValueKind::kRotation &&
             !WantKind(a[1], ValueKind::kVec3, &kAng, "roll, pitch, yaw angles or a rotation",
                       why)) {
           return std::nullopt;
         }
         return Of(ValueKind::kPose);
       },
       [](const std::vector<Value>& a, Dialect d) {
         Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
         if (a.size() == 2)
           r = a[1].type.kind == ValueKind::kRotation
                   ? a[1].r
                   : RotFromRpy(CoerceVec(a[1].v, a[1].type.poly, kAng, d));
         return PoseValue(a[0].v, r);
       }},
      {"inv", "inv(pose | rotation)",
       [](const std::vector<Type>& a, std::string* why) -> std::optional<Type> {
         if (!Want(a, 1, why)) return std::nullopt;
         if (a[0].kind != ValueKind::kPose && a[0].kind != ValueKind::kRotation) {
           *why = "expects a pose or a rotation, not " + WithArticle(a[0].ToString());
           return std::nullopt;
         }
         return a[0];
       },
       [](const std::vector<Value>& a, Dialect) {
         if (a[0].type.kind == ValueKind::kRotation) return Value::Rotation(a[0].r.transpose());
         return Value::MakePose(a[0].pose.Inverse());
       }},
      {"rot", "rot(pose) -> rotation",
       [](const std::vector<Type>& a, std::string* why) -> std::optional<Type> {
         if (!Want(a, 1, why) || !WantKind(a[0], ValueKind::kPose, nullptr, "a pose", why))
           return std::nullopt;
         return Of(ValueKind::kRotation);
       },
       [](const std::vector<Value>& a, Dialect) {
         return Value::Rotation(a[0].pose.rotation.toRotationMatrix());
       }},
      {"norm", "norm(vec3) -> scalar",
       [](const std::vector<Type>& a, std::string* why) -> std::optional<Type> {
         if (!Want(a, 1, why) || !WantKind(a[0], ValueKind::kVec3, nullptr, "a vector", why))
           return std::nullopt;
         return Type{ValueKind::kScalar, a[0].dim, a[0].poly};
       },
       [](const std::vector<Value>& a, Dialect) {
         return Value::Scalar(a[0].v.norm(), a[0].type.dim, a[0].type.poly);
       }},
      {"abs", "abs(scalar) -> scalar",
       [](const std::vector<Type>& a, std::string* why) -> std::optional<Type> {
         if (!Want(a, 1, why) || !WantKind(a[0], ValueKind::kScalar, nullptr, "a number", why))
           return std::nullopt;
         return a[0];
       },
       [](const std::vector<Value>& a, Dialect) {
         Value v = a[0];
         if (v.type.kind == ValueKind::kInt)
           v.i = std::labs(v.i);
         else
           v.s = std::abs(v.s);
         return v;
       }},
  };
  return kBuiltins;
}

// Offsets along a frame's own axes: along_x(F, d) = F * translation(d, 0, 0).
struct AxisOffset {
  const char* name;
  int axis;
};
constexpr AxisOffset kAxisOffsets[] = {{"along_x", 0}, {"along_y", 1}, {"along_z", 2}};

const Builtin* FindBuiltin(std::string_view name) {
  for (const Builtin& b : Builtins()) {
    if (name == b.name) return &b;
  }
  return nullptr;
}

const AxisOffset* FindAxisOffset(std::string_view name) {
  for (const AxisOffset& a : kAxisOffsets) {
    if (name == a.name) return &a;
  }
  return nullptr;
}

// ---- checking ---------------------------------------------------------------------------

class Checker {
 public:
  Checker(const ExprText& src, const SymbolLookup& lookup, const CheckOptions& options,
          DiagnosticEngine& diags)
      : src_(src), lookup_(lookup), options_(options), diags_(diags) {}

  bool Check(Expr& e) {
    if (e.kind == Expr::Kind::kLiteral) {
      e.type = e.value.type;
      return true;
    }
    bool ok = true;
    for (auto& a : e.args) ok &= Check(*a);
    if (!ok) return false;
    switch (e.kind) {
      case Expr::Kind::kVariable:
        return CheckVariable(e);
      case Expr::Kind::kUnary:
        return CheckUnary(e);
      case Expr::Kind::kBinary:
        return CheckBinary(e);
      case Expr::Kind::kCall:
        return CheckCall(e);
      case Expr::Kind::kVector:
        return CheckVector(e);
      default:
        return true;
    }
  }

 private:
  bool Fail(DiagCode code, const Expr& e, const std::string& msg) {
    diags_.Report(code, ExprLoc(src_, e.offset, e.length), msg + " in " + Quote(src_.text));
    return false;
  }

  bool CheckVariable(Expr& e) {
    const Symbol* s = lookup_(e.name);
    if (!s) {
      std::string guess = ClosestMatch(e.name, options_.known_names);
      Diagnostic& d =
          diags_.Report(DiagCode::kExprUnknownName, ExprLoc(src_, e.offset, e.length),
                        "unknown name " + Quote(e.name) + " in " + Quote(src_.text) +
                            (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
      if (!guess.empty()) d.fix = FixHint{ExprLoc(src_, e.offset, e.length), guess};
      return false;
    }
    e.type = s->type;
    return true;
  }

  bool CheckUnary(Expr& e) {
    const Type& t = e.args[0]->type;
    if (e.name == "!") {
      if (!IsBoolish(t))
        return Fail(DiagCode::kExprTypeMismatch, e,
                    "'!' needs a boolean, not " + WithArticle(t.ToString()));
      e.type = Of(ValueKind::kBool);
      return true;
    }
    if (!IsNumeric(t) && t.kind != ValueKind::kVec3) {
      return Fail(DiagCode::kExprTypeMismatch, e,
                  "'-' needs a number or a vector, not " + WithArticle(t.ToString()));
    }
    e.type = t;
    return true;
  }

  bool CheckBinary(Expr& e) {
    const Type& a = e.args[0]->type;
    const Type& b = e.args[1]->type;
    const std::string& op = e.name;
    auto mismatch = [&]() {
      return Fail(DiagCode::kExprTypeMismatch, e,
                  "'" + op + "' cannot combine " + WithArticle(a.ToString()) + " and " +
                      WithArticle(b.ToString()));
    };
    Dimension d;
    bool poly;
    if (op == "&&" || op == "||") {
      if (!IsBoolish(a) || !IsBoolish(b)) return mismatch();
      e.type = Of(ValueKind::kBool);
      return true;
    }
    if (op == "==" || op == "!=" || op == "<" || op == "<=" || op == ">" || op == ">=") {
      bool ordered = op != "==" && op != "!=";
      if (IsNumeric(a) && IsNumeric(b)) {
        if (a.kind == ValueKind::kScalar && b.kind == ValueKind::kScalar &&
            !Unify(a, b, &d, &poly)) {
          return Fail(DiagCode::kExprUnitMismatch, e,
                      "'" + op + "' compares " + WithArticle(a.ToString()) + " with " +
                          WithArticle(b.ToString()));
        }
      } else if (ordered || a.kind != b.kind ||
                 (a.kind != ValueKind::kBool && a.kind != ValueKind::kString)) {
        return mismatch();
      }
      e.type = Of(ValueKind::kBool);
      return true;
    }
    if (op == "+" || op == "-") {
      if (a.kind == ValueKind::kInt && b.kind == ValueKind::kInt) {
        e.type = Of(ValueKind::kInt);
        return true;
      }
      if ((IsNumeric(a) && IsNumeric(b)) ||
          (a.kind == ValueKind::kVec3 && b.kind == ValueKind::kVec3)) {
        Type ta = a.kind == ValueKind::kInt ? Type{ValueKind::kScalar, {}, true} : a;
        Type tb = b.kind == ValueKind::kInt ? Type{ValueKind::kScalar, {}, true} : b;
        if (!Unify(ta, tb, &d, &poly)) {
          return Fail(DiagCode::kExprUnitMismatch, e,
                      "'" + op + "' adds " + WithArticle(a.ToString()) + " and " +
                          WithArticle(b.ToString()));
        }
        e.type = Type{a.kind == ValueKind::kVec3 ? ValueKind::kVec3 : ValueKind::kScalar, d, poly};
        return true;
      }
      if (a.kind == ValueKind::kPose && b.kind == ValueKind::kPose &&
          options_.dialect == Dialect::kTeaching) {
        e.type = Of(ValueKind::kPose);  // the teachingPlugin adds frames component-wise
        return true;
      }
      if (a.kind == ValueKind::kPose && b.kind == ValueKind::kPose) {
        return Fail(DiagCode::kExprTypeMismatch, e,
                    "poses do not add; compose them with '*' (or offset with along_x/y/z)");
      }
      return mismatch();
    }
    if (op == "*") {
      if (a.kind == ValueKind::kInt && b.kind == ValueKind::kInt) {
        e.type = Of(ValueKind::kInt);
        return true;
      }
      auto num = [](const Type& t) {
        return t.kind == ValueKind::kInt ? Type{ValueKind::kScalar, {}, true} : t;
      };
      Type ta = num(a), tb = num(b);
      if (ta.kind == ValueKind::kScalar && tb.kind == ValueKind::kScalar) {
        e.type = Type{ValueKind::kScalar, ta.dim * tb.dim, ta.poly && tb.poly};
        return true;
      }
      if (ta.kind == ValueKind::kScalar && tb.kind == ValueKind::kVec3) {
        e.type = Type{ValueKind::kVec3, ta.dim * tb.dim, ta.poly && tb.poly};
        return true;
      }
      if (ta.kind == ValueKind::kVec3 && tb.kind == ValueKind::kScalar) {
        e.type = Type{ValueKind::kVec3, ta.dim * tb.dim, ta.poly && tb.poly};
        return true;
      }
      if (a.kind == ValueKind::kRotation && b.kind == ValueKind::kVec3) {
        e.type = b;
        return true;
      }
      if (a.kind == ValueKind::kRotation && b.kind == ValueKind::kRotation) {
        e.type = a;
        return true;
      }
      if (a.kind == ValueKind::kPose && b.kind == ValueKind::kPose) {
        e.type = a;
        return true;
      }
      if (a.kind == ValueKind::kPose && b.kind == ValueKind::kVec3) {
        if (!b.poly && !(b.dim == kLen))
          return Fail(
              DiagCode::kExprUnitMismatch, e,
              "a pose transforms points (vec3 of length), not " + WithArticle(b.ToString()));
        e.type = Vector(kLen);
        return true;
      }
      return mismatch();
    }
    if (op == "/") {
      auto num = [](const Type& t) {
        return t.kind == ValueKind::kInt ? Type{ValueKind::kScalar, {}, true} : t;
      };
      Type ta = num(a), tb = num(b);
      if ((ta.kind == ValueKind::kScalar || ta.kind == ValueKind::kVec3) &&
          tb.kind == ValueKind::kScalar) {
        e.type = Type{ta.kind, ta.dim / tb.dim, ta.poly && tb.poly};
        return true;
      }
      return mismatch();
    }
    return mismatch();
  }

  bool CheckCall(Expr& e) {
    std::vector<Type> types;
    for (auto& a : e.args) types.push_back(a->type);
    std::string why;
    if (const AxisOffset* off = FindAxisOffset(e.name)) {
      (void)off;
      if (!Want(types, 2, &why) ||
          !WantKind(types[0], ValueKind::kPose, nullptr, "a frame", &why) ||
          !WantKind(types[1], ValueKind::kScalar, &kLen, "a distance", &why)) {
        return Fail(DiagCode::kExprBadCall, e, e.name + "(frame, distance) " + why);
      }
      e.type = Of(ValueKind::kPose);
      return true;
    }
    const Builtin* b = FindBuiltin(e.name);
    if (!b) {
      std::string guess = ClosestMatch(e.name, BuiltinFunctionNames());
      return Fail(DiagCode::kExprBadCall, e,
                  "unknown function " + Quote(e.name) +
                      (guess.empty() ? "" : " (did you mean " + Quote(guess) + "?)"));
    }
    std::optional<Type> t = b->type(types, &why);
    if (!t) {
      DiagCode code =
          why.find("expects") != std::string::npos && why.find(" of ") != std::string::npos
              ? DiagCode::kExprUnitMismatch
              : DiagCode::kExprBadCall;
      return Fail(code, e, std::string(b->signature) + ": " + e.name + " " + why);
    }
    e.type = *t;
    return true;
  }

  bool CheckVector(Expr& e) {
    if (e.args.size() == 6) {  // [x, y, z, R, P, Y]: a teachingPlugin frame
      for (size_t i = 0; i < 6; ++i) {
        const Type& t = e.args[i]->type;
        Dimension want = i < 3 ? kLen : kAng;
        if (!IsNumeric(t) || (!t.poly && t.kind == ValueKind::kScalar && !(t.dim == want))) {
          return Fail(DiagCode::kExprUnitMismatch, *e.args[i],
                      std::string("frame element ") + std::to_string(i + 1) + " must be " +
                          (i < 3 ? "a length" : "an angle") + ", not " + WithArticle(t.ToString()));
        }
      }
      e.type = Of(ValueKind::kPose);
      return true;
    }
    Dimension d{};
    bool poly = true;
    for (auto& a : e.args) {
      Type t = a->type.kind == ValueKind::kInt ? Type{ValueKind::kScalar, {}, true} : a->type;
      if (t.kind != ValueKind::kScalar) {
        return Fail(DiagCode::kExprTypeMismatch, *a,
                    "vector elements must be numbers, not " + WithArticle(t.ToString()));
      }
      Dimension nd;
      bool np;
      if (!Unify(Type{ValueKind::kScalar, d, poly}, t, &nd, &np)) {
        return Fail(DiagCode::kExprUnitMismatch, *a,
                    "vector elements mix " + DimensionName(d) + " and " + DimensionName(t.dim));
      }
      d = nd;
      poly = np;
    }
    e.type = Type{ValueKind::kVec3, d, poly};
    return true;
  }

  const ExprText& src_;
  const SymbolLookup& lookup_;
  const CheckOptions& options_;
  DiagnosticEngine& diags_;
};

// ---- evaluation -------------------------------------------------------------------------

class Evaluator {
 public:
  Evaluator(const SymbolLookup& lookup, Dialect dialect, std::string* error)
      : lookup_(lookup), dialect_(dialect), error_(error) {}

  std::optional<Value> Eval(const Expr& e) {
    switch (e.kind) {
      case Expr::Kind::kLiteral:
        return e.value;
      case Expr::Kind::kVariable: {
        const Symbol* s = lookup_(e.name);
        if (!s || !s->value) return std::nullopt;
        return s->value;
      }
      default:
        break;
    }
    std::vector<Value> args;
    for (const auto& a : e.args) {
      std::optional<Value> v = Eval(*a);
      if (!v) return std::nullopt;
      args.push_back(std::move(*v));
    }
    switch (e.kind) {
      case Expr::Kind::kUnary:
        return Unary(e, args[0]);
      case Expr::Kind::kBinary:
        return Binary(e, args[0], args[1]);
      case Expr::Kind::kCall:
        return Call(e, args);
      case Expr::Kind::kVector:
        return VectorValue(e, args);
      default:
        return std::nullopt;
    }
  }

 private:
  std::optional<Value> Fail(const std::string& msg) {
    if (error_) *error_ = msg;
    return std::nullopt;
  }

  double Num(const Value& v, const Dimension& target) const {
    if (v.type.kind == ValueKind::kInt) return static_cast<double>(v.i);
    if (v.type.kind == ValueKind::kBool) return v.b ? 1 : 0;
    return CoerceScalar(v.s, v.type.poly, target, dialect_);
  }

  std::optional<Value> Unary(const Expr& e, const Value& a) {
    if (e.name == "!") return Value::Bool(!Truthy(a));
    Value r = a;
    if (a.type.kind == ValueKind::kInt)
      r.i = -a.i;
    else if (a.type.kind == ValueKind::kVec3)
      r.v = -a.v;
    else
      r.s = -a.s;
    return r;
  }

  static bool Truthy(const Value& v) {
    switch (v.type.kind) {
      case ValueKind::kBool:
        return v.b;
      case ValueKind::kInt:
        return v.i != 0;
      case ValueKind::kScalar:
        return v.s != 0;
      default:
        return true;
    }
  }

  std::optional<Value> Binary(const Expr& e, const Value& a, const Value& b) {
    const std::string& op = e.name;
    const Type& t = e.type;
    if (op == "&&") return Value::Bool(Truthy(a) && Truthy(b));
    if (op == "||") return Value::Bool(Truthy(a) || Truthy(b));
    if (op == "==" || op == "!=" || op == "<" || op == "<=" || op == ">" || op == ">=") {
      bool eq;
      if (a.type.kind == ValueKind::kString) {
        eq = a.str == b.str;
        return Value::Bool(op == "==" ? eq : !eq);
      }
      if (a.type.kind == ValueKind::kBool && b.type.kind == ValueKind::kBool) {
        eq = a.b == b.b;
        return Value::Bool(op == "==" ? eq : !eq);
      }
      Dimension d = !a.type.poly ? a.type.dim : b.type.dim;
      double x = Num(a, d), y = Num(b, d);
      if (op == "==") return Value::Bool(x == y);
      if (op == "!=") return Value::Bool(x != y);
      if (op == "<") return Value::Bool(x < y);
      if (op == "<=") return Value::Bool(x <= y);
      if (op == ">") return Value::Bool(x > y);
      return Value::Bool(x >= y);
    }
    if (t.kind == ValueKind::kInt) {
      if (op == "+") return Value::Int(a.i + b.i);
      if (op == "-") return Value::Int(a.i - b.i);
      if (op == "*") return Value::Int(a.i * b.i);
    }
    if (op == "+" || op == "-") {
      double sign = op == "+" ? 1 : -1;
      if (t.kind == ValueKind::kScalar)
        return Value::Scalar(Num(a, t.dim) + sign * Num(b, t.dim), t.dim, t.poly);
      if (t.kind == ValueKind::kVec3) {
        return Value::Vector(CoerceVec(a.v, a.type.poly, t.dim, dialect_) +
                                 sign * CoerceVec(b.v, b.type.poly, t.dim, dialect_),
                             t.dim, t.poly);
      }
      // Teaching dialect: frames add component-wise in [x, y, z, R, P, Y].
      Vec3 pa = a.pose.position, pb = b.pose.position;
      Vec3 ra = RpyFromRot(a.pose.rotation.toRotationMatrix()),
           rb = RpyFromRot(b.pose.rotation.toRotationMatrix());
      return PoseValue(pa + sign * pb, RotFromRpy(ra + sign * rb));
    }
    if (op == "*") {
      if (t.kind == ValueKind::kScalar)
        return Value::Scalar(Num(a, a.type.dim) * Num(b, b.type.dim), t.dim, t.poly);
      if (a.type.kind == ValueKind::kRotation && b.type.kind == ValueKind::kVec3)
        return Value::Vector(a.r * b.v, b.type.dim, b.type.poly);
      if (a.type.kind == ValueKind::kRotation) return Value::Rotation(a.r * b.r);
      if (a.type.kind == ValueKind::kPose && b.type.kind == ValueKind::kPose)
        return Value::MakePose(a.pose * b.pose);
      if (a.type.kind == ValueKind::kPose) return Value::Vector(a.pose.Apply(b.v), kLen);
      if (a.type.kind == ValueKind::kVec3)
        return Value::Vector(a.v * Num(b, b.type.dim), t.dim, t.poly);
      return Value::Vector(b.v * Num(a, a.type.dim), t.dim, t.poly);
    }
    if (op == "/") {
      double den = Num(b, b.type.dim);
      if (den == 0) return Fail("division by zero in " + e.ToString());
      if (t.kind == ValueKind::kVec3) return Value::Vector(a.v / den, t.dim, t.poly);
      return Value::Scalar(Num(a, a.type.dim) / den, t.dim, t.poly);
    }
    return std::nullopt;
  }

  std::optional<Value> Call(const Expr& e, const std::vector<Value>& args) {
    if (const AxisOffset* off = FindAxisOffset(e.name)) {
      Vec3 d = Vec3::Zero();
      d[off->axis] = Num(args[1], kLen);
      return Value::MakePose(args[0].pose * Pose{d, Eigen::Quaterniond::Identity()});
    }
    const Builtin* b = FindBuiltin(e.name);
    if (!b) return std::nullopt;
    return b->eval(args, dialect_);
  }

  std::optional<Value> VectorValue(const Expr& e, const std::vector<Value>& args) {
    if (args.size() == 6) {
      Vec3 p(Num(args[0], kLen), Num(args[1], kLen), Num(args[2], kLen));
      Vec3 r(Num(args[3], kAng), Num(args[4], kAng), Num(args[5], kAng));
      return PoseValue(p, RotFromRpy(r));
    }
    const Type& t = e.type;
    Vec3 v(Num(args[0], t.dim), Num(args[1], t.dim), Num(args[2], t.dim));
    return Value::Vector(v, t.dim, t.poly);
  }

  const SymbolLookup& lookup_;
  Dialect dialect_;
  std::string* error_;
};

}  // namespace

bool CheckExpr(Expr& expr, const ExprText& source, const SymbolLookup& lookup,
               const CheckOptions& options, DiagnosticEngine& diags) {
  Checker c(source, lookup, options, diags);
  return c.Check(expr);
}

std::unique_ptr<Expr> CheckedExpr(const ExprText& text, const SymbolLookup& lookup,
                                  const CheckOptions& options, DiagnosticEngine& diags) {
  if (text.literal) {
    auto e = std::make_unique<Expr>();
    e->kind = Expr::Kind::kLiteral;
    e->value = *text.literal;
    e->type = text.literal->type;
    return e;
  }
  std::unique_ptr<Expr> e = ParsedExpr(text, diags);
  if (!e || !CheckExpr(*e, text, lookup, options, diags)) return nullptr;
  return e;
}

std::optional<Value> EvalExpr(const Expr& expr, const SymbolLookup& lookup, Dialect dialect,
                              std::string* error) {
  Evaluator ev(lookup, dialect, error);
  return ev.Eval(expr);
}

std::optional<Value> FoldExpr(std::unique_ptr<Expr>& expr, const SymbolLookup& lookup,
                              Dialect dialect) {
  std::optional<Value> v = EvalExpr(*expr, lookup, dialect);
  if (v) {
    if (expr->kind != Expr::Kind::kLiteral) {
      auto lit = std::make_unique<Expr>();
      lit->kind = Expr::Kind::kLiteral;
      lit->value = *v;
      lit->type = expr->type;
      lit->offset = expr->offset;
      lit->length = expr->length;
      // A folded bare number stays dimension-polymorphic only if the expression was.
      lit->value.type = expr->type;
      expr = std::move(lit);
    }
    return v;
  }
  for (auto& a : expr->args) FoldExpr(a, lookup, dialect);
  return std::nullopt;
}

const std::vector<std::string>& BuiltinFunctionNames() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> v;
    for (const Builtin& b : Builtins()) v.push_back(b.name);
    for (const AxisOffset& a : kAxisOffsets) v.push_back(a.name);
    return v;
  }();
  return kNames;
}

bool CoerceValue(const Value& in, const Type& target, Dialect dialect, Value* out) {
  if (!target.Accepts(in.type)) return false;
  Value v = in;
  switch (target.kind) {
    case ValueKind::kScalar:
      v = Value::Scalar(in.type.kind == ValueKind::kInt
                            ? static_cast<double>(in.i)
                            : CoerceScalar(in.s, in.type.poly, target.dim, dialect),
                        target.dim);
      break;
    case ValueKind::kVec3:
      v = Value::Vector(CoerceVec(in.v, in.type.poly, target.dim, dialect), target.dim);
      break;
    case ValueKind::kInt:
      if (in.type.kind == ValueKind::kScalar) v = Value::Int(static_cast<long>(std::llround(in.s)));
      break;
    case ValueKind::kBool:
      if (in.type.kind != ValueKind::kBool) v = Value::Bool(in.AsNumber().value_or(0) != 0);
      break;
    default:
      break;
  }
  *out = v;
  return true;
}

}  // namespace tcc::model
