// The engine on small FLL engines (fuzzylite semantics: rule weights, hedges, the 1e-6 firing
// threshold, default and lock-previous, lock-range, chained outputs, Takagi-Sugeno and
// Tsukamoto), and the shipped peg-in-hole rule base against seed 001's Table II.
#include "tcc/infer/fuzzy_engine.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include "tcc/load/fuzzy.h"

#include "../diag_capture.h"

using tcc::infer::CompileFuzzyEngine;
using tcc::infer::FuzzyEvaluator;

namespace {

struct Loaded {
  tcc::SourceManager sources;
  tcc::testing::DiagCapture diags;
  std::optional<tcc::model::FuzzyEngine> engine;
};

std::unique_ptr<Loaded> Load(const std::string& fll) {
  auto l = std::make_unique<Loaded>();
  tcc::FileId f = l->sources.AddBuffer("t.fll", fll);
  l->engine = tcc::load::ReadFll(l->sources, f, l->diags);
  return l;
}

FuzzyEvaluator Compile(const std::string& fll) {
  auto l = Load(fll);
  REQUIRE(l->engine);
  REQUIRE(l->diags.error_count() == 0);
  std::optional<FuzzyEvaluator> e = CompileFuzzyEngine(*l->engine, l->diags);
  REQUIRE(e);
  return std::move(*e);
}

double Eval(FuzzyEvaluator& e, std::vector<double> in, size_t out = 0) {
  for (size_t i = 0; i < in.size(); ++i) e.SetInput(i, in[i]);
  e.Process();
  return e.output(out);
}

// A Takagi-Sugeno output reports the degree of the one rule that fires.
const char* kDegree = R"(Engine: degree
InputVariable: x
  range: 0 1
  term: low Ramp 1 0
  term: high Ramp 0 1
OutputVariable: y
  range: 0 1
  defuzzifier: WeightedSum TakagiSugeno
  default: -1
  term: one Constant 1
RuleBlock:
  rule: if x is %s then y is one %s
)";

std::string Degree(const std::string& antecedent, const std::string& with = "") {
  char buf[1024];
  std::snprintf(buf, sizeof buf, kDegree, antecedent.c_str(), with.c_str());
  return buf;
}

}  // namespace

TEST_CASE("a rule fires with weight times antecedent, hedges right to left") {
  FuzzyEvaluator e = Compile(Degree("high", "with 0.5"));
  CHECK(Eval(e, {0.8}) == Approx(0.4));
  FuzzyEvaluator v = Compile(Degree("very high"));
  CHECK(Eval(v, {0.5}) == Approx(0.25));
  FuzzyEvaluator nv = Compile(Degree("not very high"));  // not(very(0.5))
  CHECK(Eval(nv, {0.5}) == Approx(0.75));
  FuzzyEvaluator sw = Compile(Degree("somewhat high"));
  CHECK(Eval(sw, {0.25}) == Approx(0.5));
  FuzzyEvaluator any = Compile(Degree("any"));
  CHECK(Eval(any, {0.3}) == 1);
}

TEST_CASE("rules below 1e-6 do not fire: the output takes its default") {
  FuzzyEvaluator below = Compile(Degree("high", "with 0.0000009"));
  CHECK(Eval(below, {1}) == -1);
  REQUIRE(below.activations().size() == 1);
  CHECK(below.activations()[0].degree == Approx(9e-7));
  CHECK_FALSE(below.activations()[0].fired);
  FuzzyEvaluator above = Compile(Degree("high", "with 0.000002"));
  CHECK(Eval(above, {1}) == Approx(2e-6));
  // Within 1e-6 of a vertex counts as the vertex: Ramp 0 1 is 0 at 5e-7.
  CHECK(Eval(above, {5e-7}) == -1);
}

TEST_CASE("lock-previous keeps the last valid value, lock-range clamps") {
  FuzzyEvaluator e = Compile(R"(Engine: lock
InputVariable: x
  range: 0 1
  lock-range: true
  term: high Ramp 0 1
OutputVariable: y
  range: 0 0.5
  lock-range: true
  defuzzifier: WeightedAverage TakagiSugeno
  default: nan
  lock-previous: true
  term: lin Linear 1 0
RuleBlock:
  rule: if x is high then y is lin
)");
  CHECK(Eval(e, {0.3}) == Approx(0.3));
  CHECK(Eval(e, {0}) == Approx(0.3));    // no rule fires: previous value
  CHECK(Eval(e, {0.9}) == Approx(0.5));  // clamped into [0, 0.5]
  CHECK(Eval(e, {7}) == Approx(0.5));    // the input is clamped to 1 first
  e.Restart();
  e.SetInput(0, 0);
  e.Process();
  CHECK(std::isnan(e.output(0)));
}

TEST_CASE("conjunction, disjunction and parentheses") {
  const char* fll = R"(Engine: ops
InputVariable: a
  range: 0 1
  term: t Ramp 0 1
InputVariable: b
  range: 0 1
  term: t Ramp 0 1
OutputVariable: y
  range: 0 1
  defuzzifier: WeightedSum TakagiSugeno
  default: 0
  term: one Constant 1
RuleBlock:
  conjunction: AlgebraicProduct
  disjunction: Maximum
  rule: if (a is t or b is t) and a is t then y is one
)";
  FuzzyEvaluator e = Compile(fll);
  CHECK(Eval(e, {0.5, 0.8}) == Approx(0.8 * 0.5));
  CHECK(Eval(e, {0.9, 0.2}) == Approx(0.81));
}

TEST_CASE("Mamdani: centroid of clipped terms, Maximum versus AlgebraicSum aggregation") {
  std::string fll = R"(Engine: m
InputVariable: x
  range: 0 1
  term: low Triangle 0 0 1
  term: high Triangle 0 1 1
OutputVariable: y
  range: 0 10
  aggregation: AGG
  defuzzifier: Centroid 500
  term: small Triangle 0 2.5 5
  term: big Triangle 5 7.5 10
RuleBlock:
  implication: Minimum
  rule: if x is low then y is small
  rule: if x is high then y is big
  rule: if x is high then y is big with 0.5
)";
  auto with = [&](const std::string& agg) {
    std::string s = fll;
    s.replace(s.find("AGG"), 3, agg);
    return s;
  };
  FuzzyEvaluator max = Compile(with("Maximum"));
  CHECK(Eval(max, {0.5}) == Approx(5).margin(1e-9));  // symmetric clips
  CHECK(Eval(max, {1}) == Approx(7.5).margin(1e-9));
  // Maximum ignores the weaker second `big` rule; AlgebraicSum adds it, pulling right.
  FuzzyEvaluator sum = Compile(with("AlgebraicSum"));
  CHECK(Eval(sum, {0.5}) > Eval(max, {0.5}) + 0.1);
}

TEST_CASE("chained outputs: a later rule reads an earlier rule's conclusion") {
  FuzzyEvaluator e = Compile(R"(Engine: chain
InputVariable: x
  range: 0 1
  term: high Ramp 0 1
OutputVariable: p
  range: 0 1
  aggregation: Maximum
  defuzzifier: Centroid 100
  term: high Ramp 0 1
OutputVariable: q
  range: 0 1
  defuzzifier: WeightedSum TakagiSugeno
  default: 0
  term: one Constant 1
RuleBlock:
  implication: Minimum
  rule: if x is high then p is high
  rule: if p is high then q is one
)");
  CHECK(Eval(e, {0.4}, 1) == Approx(0.4));
}

TEST_CASE("Tsukamoto: the weighted average of the inverted terms") {
  FuzzyEvaluator e = Compile(R"(Engine: ts
InputVariable: x
  range: 0 1
  term: low Ramp 1 0
  term: high Ramp 0 1
OutputVariable: y
  range: 0 10
  defuzzifier: WeightedAverage Automatic
  term: up Ramp 0 10
  term: down Ramp 10 0
RuleBlock:
  rule: if x is high then y is up
  rule: if x is low then y is down
)");
  // x = 0.25: up at w = 0.25 -> 2.5, down at w = 0.75 -> 2.5.
  CHECK(Eval(e, {0.25}) == Approx(2.5));
  CHECK(Eval(e, {1}) == Approx(10));
}

TEST_CASE("compiling reports what the rules need") {
  auto l = Load(R"(Engine: incomplete
InputVariable: a
  range: 0 1
  term: t Ramp 0 1
OutputVariable: y
  range: 0 1
  defuzzifier: Centroid 100
  term: t Ramp 0 1
RuleBlock:
  rule: if a is t and a is t then y is t
)");
  REQUIRE(l->engine);
  CHECK_FALSE(CompileFuzzyEngine(*l->engine, l->diags));
  // No conjunction, no aggregation, no implication.
  CHECK(l->diags.error_count() == 3);
  l->diags.Expect(tcc::DiagCode::kFuzzyEngineIncomplete, "has no conjunction");
  l->diags.Expect(tcc::DiagCode::kFuzzyEngineIncomplete, "but no aggregation");
  l->diags.Expect(tcc::DiagCode::kFuzzyEngineIncomplete, "has no implication");
}

TEST_CASE("EvaluateFuzzyEngine: named inputs, outputs and the fired rules") {
  auto l = Load(Degree("high"));
  REQUIRE(l->engine);
  auto r = tcc::infer::EvaluateFuzzyEngine(*l->engine, {{"x", 0.7}}, tcc::SourceLoc{}, l->diags);
  REQUIRE(r);
  CHECK(r->outputs.at("y") == Approx(0.7));
  REQUIRE(r->fired.size() == 1);
  CHECK(r->fired[0].degree == Approx(0.7));
  CHECK_FALSE(tcc::infer::EvaluateFuzzyEngine(*l->engine, {{"z", 1}}, tcc::SourceLoc{}, l->diags));
  l->diags.Expect(tcc::DiagCode::kFuzzyUnknownVariable, "has no input variable 'z'");
  l->diags.Expect(tcc::DiagCode::kFuzzyUnknownVariable, "no value for input variable 'x'");
}

namespace {

std::unique_ptr<Loaded> LoadPegInHole() {
  std::ifstream in(std::string(TCC_SOURCE_DIR) + "/spec/std/rulebases/peg_in_hole.fll");
  std::stringstream ss;
  ss << in.rdbuf();
  auto l = Load(ss.str());
  REQUIRE(l->engine);
  REQUIRE(l->diags.error_count() == 0);
  return l;
}

}  // namespace

TEST_CASE("peg_in_hole reproduces seed 001's Table II within 5% (aim 1%)") {
  auto l = LoadPegInHole();
  struct Row {
    double length, diameter, clearance, force, dither;
  };
  for (const Row& row : {Row{192, 61, 0.1, -31.1, 1.13}, Row{192, 75.5, 0.08, -33.5, 1.33}}) {
    auto r = tcc::infer::EvaluateFuzzyEngine(
        *l->engine,
        {{"length", row.length}, {"diameter", row.diameter}, {"clearance", row.clearance}},
        tcc::SourceLoc{}, l->diags);
    REQUIRE(r);
    INFO("(" << row.length << " mm, " << row.diameter << " mm, " << row.clearance << " mm)");
    CHECK(r->outputs.at("insertion_force") == Approx(row.force).epsilon(0.01));
    CHECK(r->outputs.at("dither_amplitude") == Approx(row.dither).epsilon(0.02));
    CHECK(r->outputs.at("insertion_force") == Approx(row.force).epsilon(0.05));
    CHECK(r->outputs.at("dither_amplitude") == Approx(row.dither).epsilon(0.05));
  }
}

TEST_CASE("peg_in_hole trends: smaller clearance, more dither; longer peg, less force") {
  auto l = LoadPegInHole();
  std::optional<FuzzyEvaluator> e = CompileFuzzyEngine(*l->engine, l->diags);
  REQUIRE(e);
  for (double d : {20.0, 40.0, 61.0, 75.5, 90.0}) {
    for (double len : {50.0, 100.0, 192.0, 300.0, 400.0}) {
      double previous = HUGE_VAL;
      for (double c : {0.02, 0.05, 0.08, 0.1, 0.15, 0.2, 0.3, 0.4, 0.48}) {
        double dither = Eval(*e, {len, d, c}, 1);
        INFO("dither at length " << len << ", diameter " << d << ", clearance " << c);
        CHECK(dither <= previous + 1e-3);  // flat within 0.001 N*m at most, never rising
        previous = dither;
      }
    }
    for (double c : {0.02, 0.05, 0.08, 0.1, 0.15, 0.2, 0.3, 0.4, 0.48}) {
      double previous = -HUGE_VAL;
      for (double len : {50.0, 100.0, 192.0, 300.0, 400.0}) {
        double force = Eval(*e, {len, d, c}, 0);  // negative: a larger value pushes less
        INFO("force at length " << len << ", diameter " << d << ", clearance " << c);
        CHECK(force >= previous - 0.02);
        previous = force;
      }
    }
  }
  // Over the whole range the effects are large, not just monotonic.
  CHECK(Eval(*e, {192, 61, 0.02}, 1) > Eval(*e, {192, 61, 0.3}, 1) + 0.4);
  CHECK(Eval(*e, {400, 61, 0.1}, 0) > Eval(*e, {50, 61, 0.1}, 0) + 3);
}
