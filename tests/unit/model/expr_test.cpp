#include <cmath>
#include <map>

#include <catch2/catch.hpp>

#include "tcc/model/expr_lang.h"

#include "../diag_capture.h"

using namespace tcc;         // NOLINT(google-build-using-namespace): test file
using namespace tcc::model;  // NOLINT(google-build-using-namespace): test file

namespace {

struct Env {
  std::map<std::string, Symbol> symbols;
  tcc::testing::DiagCapture diags;
  Dialect dialect = Dialect::kTcc;

  SymbolLookup Lookup() {
    return [this](std::string_view n) -> const Symbol* {
      auto it = symbols.find(std::string(n));
      return it == symbols.end() ? nullptr : &it->second;
    };
  }
  void Add(const std::string& name, Value v) { symbols[name] = Symbol{v.type, v, false, "test"}; }
  void AddRuntime(const std::string& name, Type t) {
    symbols[name] = Symbol{t, std::nullopt, true, "test"};
  }

  // Parses and checks; returns the checked tree or nullptr.
  std::unique_ptr<Expr> Check(const std::string& text) {
    ExprText src{text, SourceLoc{1, 1, 1, static_cast<uint32_t>(text.size()), ""}};
    auto e = ParseExpr(src, diags);
    if (!e) return nullptr;
    CheckOptions o;
    o.dialect = dialect;
    for (auto& [k, v] : symbols) o.known_names.push_back(k);
    if (!CheckExpr(*e, src, Lookup(), o, diags)) return nullptr;
    return e;
  }
  std::optional<Value> Eval(const std::string& text) {
    auto e = Check(text);
    if (!e) return std::nullopt;
    return EvalExpr(*e, Lookup(), dialect);
  }
  DiagCode FirstCode() { return diags.Sorted().at(0).code; }
  uint32_t FirstColumn() { return diags.Sorted().at(0).loc.column; }
};

}  // namespace

TEST_CASE("expressions: arithmetic with units", "[model][expr]") {
  Env env;
  env.Add("d", Value::Scalar(0.01, dim::kLength));
  auto v = env.Eval("d + 5 mm");
  REQUIRE(v);
  CHECK(v->s == Approx(0.015));
  CHECK(v->type.dim == dim::kLength);
  v = env.Eval("d + 0.04");  // a bare number takes the other side's dimension
  REQUIRE(v);
  CHECK(v->s == Approx(0.05));
  v = env.Eval("2 N * 0.5 m");
  REQUIRE(v);
  CHECK(v->type.dim == dim::kTorque);
  v = env.Eval("(1 + 2) * 3 - 4 / 2");
  REQUIRE(v);
  CHECK(v->s == Approx(7));
}

TEST_CASE("expressions: unit errors point at the operator's operands", "[model][expr]") {
  Env env;
  env.Add("d", Value::Scalar(0.01, dim::kLength));
  CHECK_FALSE(env.Check("d + 2 s"));
  CHECK(env.FirstCode() == DiagCode::kExprUnitMismatch);
  CHECK(env.FirstColumn() == 1);
  env.diags.Expect(DiagCode::kExprUnitMismatch, "'+' adds a length and a time");
}

TEST_CASE("expressions: unknown names get a suggestion and a position", "[model][expr]") {
  Env env;
  env.Add("graspF", Value::MakePose(Pose{}));
  CHECK_FALSE(env.Check("xyz(grapsF)"));
  auto d = env.diags.Expect(DiagCode::kExprUnknownName, "unknown name 'grapsF'");
  CHECK(d.code == DiagCode::kExprUnknownName);
  CHECK(d.loc.column == 5);
  CHECK(d.message.find("did you mean 'graspF'") != std::string::npos);
}

TEST_CASE("expressions: syntax errors have a position", "[model][expr]") {
  Env env;
  CHECK_FALSE(env.Check("1 + * 2"));
  CHECK(env.FirstCode() == DiagCode::kExprSyntax);
  CHECK(env.FirstColumn() == 5);
  env.diags.Expect(DiagCode::kExprSyntax, "expected a value but found '*'");
  Env e2;
  CHECK_FALSE(e2.Check("[1, 2]"));
  e2.diags.Expect(DiagCode::kExprSyntax, "a vector has 3 elements");
  Env e3;
  CHECK_FALSE(e3.Check(std::string(500, '(') + "1" + std::string(500, ')')));
  e3.diags.Expect(DiagCode::kExprSyntax, "expression nests too deeply");
  Env e4;
  CHECK_FALSE(e4.Check("3 furlong"));
  e4.diags.Expect(DiagCode::kExprSyntax, "unknown unit 'furlong'");
}

TEST_CASE("expressions: the teachingPlugin's frame arithmetic", "[model][expr]") {
  Env env;
  env.dialect = Dialect::kTeaching;
  env.Add("pickF", Value::MakePose(Pose::FromRpy(Vec3(0.4, 0.2, 0.872), 0, 0, 0)));
  env.Add("graspF", Value::MakePose(Pose::FromRpy(Vec3(0, 0, 0.18), 0, -M_PI / 2, 0)));
  auto v = env.Eval("xyz(pickF) + rotFromRpy(rpy(pickF)) * xyz(graspF)");
  REQUIRE(v);
  CHECK(v->v.z() == Approx(1.052));
  // In the teaching dialect bare rpy literals are degrees.
  v = env.Eval("rpyFromRot(rotFromRpy([0, 0, 90]))");
  REQUIRE(v);
  CHECK(v->v.z() == Approx(M_PI / 2));
  v = env.Eval("[0, 0, 0.095, 0, 0, 90]");
  REQUIRE(v);
  CHECK(v->type.kind == ValueKind::kPose);
  CHECK(v->pose.ApplyDirection(Vec3::UnitX()).y() == Approx(1));
}

TEST_CASE("expressions: poses compose, invert and offset along their axes", "[model][expr]") {
  Env env;
  env.Add("F", Value::MakePose(Pose::FromRpy(Vec3(1, 0, 0), 0, 0, M_PI / 2)));
  auto v = env.Eval("along_x(F, 100 mm)");
  REQUIRE(v);
  CHECK(v->pose.position.y() == Approx(0.1));
  v = env.Eval("F * inv(F)");
  REQUIRE(v);
  CHECK(v->pose.position.norm() == Approx(0).margin(1e-12));
  v = env.Eval("F * [0.1 m, 0 m, 0 m]");
  REQUIRE(v);
  CHECK(v->v.y() == Approx(0.1));
  CHECK_FALSE(env.Check("F + F"));  // poses do not add in tcc
  CHECK(env.FirstCode() == DiagCode::kExprTypeMismatch);
  env.diags.Expect(DiagCode::kExprTypeMismatch, "poses do not add");
}

TEST_CASE("expressions: conditions", "[model][expr]") {
  Env env;
  env.Add("_RESULT", Value::Int(0));
  env.Add("cnt", Value::Int(2));
  auto v = env.Eval("_RESULT != 0 && cnt < 3");
  REQUIRE(v);
  CHECK_FALSE(v->b);
  v = env.Eval("!(_RESULT == 1) || false");
  REQUIRE(v);
  CHECK(v->b);
}

TEST_CASE("expressions: calls are checked", "[model][expr]") {
  Env env;
  env.Add("F", Value::MakePose(Pose{}));
  CHECK_FALSE(env.Check("xyz(F, F)"));
  CHECK(env.FirstCode() == DiagCode::kExprBadCall);
  env.diags.Expect(DiagCode::kExprBadCall, "xyz takes 1 argument, not 2");
  Env e2;
  CHECK_FALSE(e2.Check("frob(1)"));
  CHECK(e2.FirstCode() == DiagCode::kExprBadCall);
  e2.diags.Expect(DiagCode::kExprBadCall, "unknown function 'frob'");
  Env e3;
  e3.Add("d", Value::Scalar(1, dim::kTime));
  CHECK_FALSE(e3.Check("rotFromRpy([d, d, d])"));
  CHECK(e3.FirstCode() == DiagCode::kExprUnitMismatch);
  e3.diags.Expect(DiagCode::kExprUnitMismatch, "not a vec3 of time");
}

TEST_CASE("expressions: folding keeps what depends on run-time values", "[model][expr]") {
  Env env;
  env.Add("offset", Value::Scalar(0.05, dim::kLength));
  env.AddRuntime("wing_pose", Type{ValueKind::kPose, {}, false});
  auto e = env.Check("along_z(wing_pose, offset + 10 mm)");
  REQUIRE(e);
  auto v = FoldExpr(e, env.Lookup(), Dialect::kTcc);
  CHECK_FALSE(v);
  CHECK(e->ToString() == "along_z(wing_pose, 0.06)");
  auto c = env.Check("offset * 2");
  REQUIRE(c);
  REQUIRE(FoldExpr(c, env.Lookup(), Dialect::kTcc));
  CHECK(c->kind == Expr::Kind::kLiteral);
}

TEST_CASE("expressions print back in canonical form", "[model][expr]") {
  Env env;
  env.Add("a", Value::Int(1));
  env.Add("b", Value::Int(2));
  auto e = env.Check("a-(b-a)*(a+b)");
  REQUIRE(e);
  CHECK(e->ToString() == "a - (b - a) * (a + b)");
}
