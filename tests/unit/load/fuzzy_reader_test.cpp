// Rule-base readers: FLL, FIS (parameter orders, implicit resolution), tcc YAML, FLD data, and
// the positions of their errors.
#include <catch2/catch.hpp>

#include "tcc/load/fuzzy.h"

#include "../diag_capture.h"

using tcc::DiagCode;
using tcc::model::FuzzyExpression;
using tcc::model::FuzzyHedge;
using tcc::model::FuzzyTermKind;

namespace {

struct Result {
  tcc::SourceManager sources;
  tcc::testing::DiagCapture diags;
  std::optional<tcc::model::FuzzyEngine> engine;

  // The one error. These tests are about errors: Errors() consumes every diagnostic, so the
  // warnings (an empty rule block...) are left out on purpose, not by forgetting them.
  const tcc::Diagnostic& Only() {
    std::vector<tcc::Diagnostic> errors = Errors();
    REQUIRE(errors.size() == 1);
    only = errors[0];
    return only;
  }
  std::vector<tcc::Diagnostic> Errors() {
    std::vector<tcc::Diagnostic> out;
    for (const tcc::Diagnostic& d : diags.TakeAll()) {
      if (d.severity >= tcc::Severity::kError) out.push_back(d);
    }
    return out;
  }
  tcc::Diagnostic only;
};

std::unique_ptr<Result> Read(const std::string& name, const std::string& text) {
  auto r = std::make_unique<Result>();
  tcc::FileId f = r->sources.AddBuffer(name, text);
  r->engine =
      tcc::load::ReadFuzzyEngine(tcc::load::FuzzyFormatFromPath(name), r->sources, f, r->diags);
  return r;
}

const char* kFll = R"(# a comment line
Engine: tipper
description: service and food
InputVariable: service
  description: waiting time [s]
  enabled: true
  range: 0.000 10.000
  lock-range: false
  term: poor Gaussian 0 1.5
  term: good Gaussian 5 1.5 0.5
InputVariable: food
  range: 0 10
  term: rancid Trapezoid 0 0 1 3
  term: delicious Trapezoid 7 9 10 10
OutputVariable: tip
  range: 0 30
  aggregation: Maximum
  defuzzifier: Centroid 200
  default: nan
  term: cheap Triangle 0 5 10
  term: generous Triangle 20 25 30
  term: table Discrete 0 0 15 1 30 0
RuleBlock: main
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if service is poor or food is rancid and service is not very good then tip is cheap
  rule: if (service is good or food is delicious) then tip is generous with 0.5  # why
)";

}  // namespace

TEST_CASE("FLL: variables, terms, operators and rule trees") {
  auto r = Read("tipper.fll", kFll);
  REQUIRE(r->engine);
  const tcc::model::FuzzyEngine& e = *r->engine;
  CHECK(e.name == "tipper");
  CHECK(e.description == "service and food");
  REQUIRE(e.inputs.size() == 2);
  CHECK(e.inputs[0].unit == "s");
  CHECK(e.inputs[0].maximum == 10);
  CHECK(e.inputs[0].terms[1].height == 0.5);
  CHECK(e.inputs[1].lock_range == false);
  REQUIRE(e.outputs.size() == 1);
  CHECK(e.outputs[0].defuzzifier == tcc::model::DefuzzifierKind::kCentroid);
  CHECK(e.outputs[0].resolution == 200);
  CHECK(std::isnan(e.outputs[0].default_value));
  CHECK(e.outputs[0].terms[2].parameters.size() == 6);
  REQUIRE(e.rule_blocks.size() == 1);
  const auto& rules = e.rule_blocks[0].rules;
  REQUIRE(rules.size() == 2);
  // `and` binds tighter than `or`.
  CHECK(rules[0].antecedent.kind == FuzzyExpression::Kind::kOr);
  CHECK(rules[0].antecedent.operands[1].kind == FuzzyExpression::Kind::kAnd);
  const auto& hedged = rules[0].antecedent.operands[1].operands[1].proposition;
  CHECK(hedged.hedges == std::vector<FuzzyHedge>{FuzzyHedge::kNot, FuzzyHedge::kVery});
  CHECK(hedged.term == 1);
  CHECK(rules[1].weight == 0.5);
  CHECK(rules[1].text == "if (service is good or food is delicious) then tip is generous with 0.5");
  CHECK(rules[1].loc.line == 29);
  CHECK(rules[1].loc.column == 9);
}

TEST_CASE("FLL: an unknown variable in a rule is an error at its column, with a did-you-mean") {
  auto r = Read("e.fll",
                "InputVariable: service\n  range: 0 1\n  term: poor Ramp 1 0\n"
                "OutputVariable: tip\n  range: 0 1\n  term: low Ramp 1 0\n"
                "RuleBlock:\n  rule: if servce is poor then tip is low\n");
  const tcc::Diagnostic& d = r->Only();
  CHECK(d.code == DiagCode::kFuzzyUnknownVariable);
  CHECK(d.loc.line == 8);
  CHECK(d.loc.column == 12);
  CHECK(d.loc.length == 6);
  CHECK(d.message == "unknown variable 'servce'; did you mean 'service'?");
  REQUIRE(d.fix);
  CHECK(d.fix->replacement == "service");
}

TEST_CASE("FLL: an unknown term names the variable and suggests the closest term") {
  auto r = Read("e.fll",
                "InputVariable: x\n  range: 0 1\n  term: high Ramp 0 1\n"
                "OutputVariable: y\n  range: 0 1\n  term: low Ramp 1 0\n"
                "RuleBlock:\n  rule: if x is hihg then y is low\n");
  const tcc::Diagnostic& d = r->Only();
  CHECK(d.code == DiagCode::kFuzzyUnknownTerm);
  CHECK(d.loc.column == 17);
  CHECK(d.message == "variable 'x' has no term 'hihg'; did you mean 'high'?");
}

TEST_CASE("FLL: syntax errors point at the offending token") {
  struct Case {
    std::string line;
    DiagCode code;
    uint32_t column;
  };
  const std::string head =
      "InputVariable: x\n  range: 0 1\n  term: high Ramp 0 1\n"
      "OutputVariable: y\n  range: 0 1\n  term: low Ramp 1 0\nRuleBlock:\n";
  for (const Case& c : std::vector<Case>{
           {"  rule: if x is high y is low", DiagCode::kFuzzyRuleSyntax, 22},
           {"  rule: when x is high then y is low", DiagCode::kFuzzyRuleSyntax, 9},
           {"  rule: if x is high then y is low with lots", DiagCode::kFuzzyRuleSyntax, 41},
           {"  rule: if x high then y is low", DiagCode::kFuzzyRuleSyntax, 14},
           {"  rule: if x is high then x is high", DiagCode::kFuzzyUnknownVariable, 27},
           {"  rules: if x is high then y is low", DiagCode::kFuzzyUnknownKey, 3},
           {"  conjunction: Minimun", DiagCode::kFuzzyUnknownType, 16},
           {"  just words", DiagCode::kFuzzySyntax, 3},
       }) {
    auto r = Read("e.fll", head + c.line + "\n");
    INFO(c.line);
    const tcc::Diagnostic& d = r->Only();
    CHECK(d.code == c.code);
    CHECK(d.loc.line == 8);
    CHECK(d.loc.column == c.column);
  }
}

TEST_CASE("FLL: term types and parameter counts") {
  auto r = Read("e.fll",
                "InputVariable: x\n  range: 0 1\n  term: a Triangel 0 1 2\n"
                "  term: b Triangle 0 1\n  term: c Gaussian 0 one\n  term: d Discrete 1 0 0 1\n");
  std::vector<tcc::Diagnostic> all = r->Errors();
  REQUIRE(all.size() == 4);
  CHECK(all[0].code == DiagCode::kFuzzyUnknownType);
  CHECK(all[0].message == "unknown term type 'Triangel'; did you mean 'Triangle'?");
  CHECK(all[1].code == DiagCode::kFuzzyTermParameters);
  CHECK(all[1].message ==
        "Triangle term 'b' takes 3 parameters (vertex a, b, c) and an optional height, not 2");
  CHECK(all[2].loc.column == 22);
  CHECK(all[3].message.find("increasing order") != std::string::npos);
}

TEST_CASE("FLL: duplicate names, bad ranges, formulas") {
  auto r = Read("e.fll",
                "InputVariable: x\n  range: 1 0\n  term: t Ramp 0 1\n  term: t Ramp 1 0\n"
                "OutputVariable: x\n  range: 0 1\n  term: f Function sin(x) + z\n");
  std::vector<tcc::Diagnostic> all = r->diags.TakeAll();
  REQUIRE(all.size() == 5);  // range, duplicate term, duplicate variable, formula, no rule blocks
  CHECK(all[0].code == DiagCode::kFuzzyNoRules);
  CHECK(all[1].code == DiagCode::kFuzzyInvalidRange);
  CHECK(all[2].code == DiagCode::kFuzzyDuplicateName);
  CHECK(all[3].code == DiagCode::kFuzzyDuplicateName);
  CHECK(all[4].code == DiagCode::kFuzzyFormula);
  CHECK(all[4].loc.column == 29);
}

TEST_CASE("formulas follow fuzzylite's precedence") {
  auto r = Read("e.fll",
                "InputVariable: a\n  range: 0 1\nOutputVariable: y\n  range: 0 1\n"
                "  term: f Function 1 + 2 * a ^ 2 ^ 3 and ~a\nRuleBlock:\n");
  REQUIRE(r->engine);
  r->diags.Expect(DiagCode::kFuzzyNoRules, "has no rules");
  const tcc::model::FuzzyFormula& f = r->engine->outputs[0].terms[0].function;
  REQUIRE(f.name == "and");
  CHECK(f.args[0].name == "+");
  CHECK(f.args[0].args[1].name == "*");
  const tcc::model::FuzzyFormula& pow = f.args[0].args[1].args[1];
  CHECK(pow.name == "^");
  CHECK(pow.args[1].name == "^");  // right-associative
  CHECK(f.args[1].kind == tcc::model::FuzzyFormula::Kind::kUnary);
}

TEST_CASE("FIS: MATLAB parameter orders, implicit resolution 100, rule codes") {
  auto r = Read("t.fis", R"([System]
Name='tipper'
Type='mamdani'
AndMethod='min'
OrMethod='max'
ImpMethod='prod'
AggMethod='max'
DefuzzMethod='centroid'

[Input1]
Name='service'
Range=[0 10]
NumMFs=2
MF1='poor':'gaussmf',[1.5 0]
MF2='good':'gbellmf',[2 4 5]

[Output1]
Name='tip'
Range=[0 30]
NumMFs=2
MF1='cheap':'sigmf',[-1 5]
MF2='generous':'trimf',[20 25 30]

[Rules]
-1.2, 1 (0.5) : 1
2, 2 (1) : 2
)");
  REQUIRE(r->engine);
  const auto& e = *r->engine;
  CHECK(e.inputs[0].terms[0].parameters == std::vector<double>{0, 1.5});   // Gaussian c sigma
  CHECK(e.inputs[0].terms[1].parameters == std::vector<double>{5, 2, 4});  // Bell c a b
  CHECK(e.outputs[0].terms[0].parameters == std::vector<double>{5, -1});   // Sigmoid c a
  CHECK(e.outputs[0].terms[1].kind == FuzzyTermKind::kTriangle);
  CHECK(e.outputs[0].resolution == 100);
  CHECK(e.outputs[0].aggregation == tcc::model::SNormKind::kMaximum);
  CHECK(e.rule_blocks[0].implication == tcc::model::TNormKind::kAlgebraicProduct);
  const auto& rule = e.rule_blocks[0].rules[0];
  CHECK(rule.text == "if service is not very poor then tip is cheap with 0.5");
  CHECK(rule.antecedent.proposition.hedges ==
        std::vector<FuzzyHedge>{FuzzyHedge::kNot, FuzzyHedge::kVery});
}

TEST_CASE("FIS: a rule naming a missing membership function") {
  auto r = Read("t.fis",
                "[System]\nName='x'\n[Input1]\nName='a'\nRange=[0 1]\nMF1='m':'trimf',[0 0.5 1]\n"
                "[Output1]\nName='y'\nRange=[0 1]\nMF1='m':'trimf',[0 0.5 1]\n"
                "[Rules]\n3, 1 (1) : 1\n");
  const tcc::Diagnostic& d = r->Only();
  CHECK(d.code == DiagCode::kFisRule);
  CHECK(d.loc.line == 12);
  CHECK(d.loc.column == 1);
}

TEST_CASE("YAML rule bases: units, quantities, rule positions") {
  auto r = Read("rb.yaml", R"(tcc: 1
rulebase: peg
inputs:
  clearance:
    unit: mm
    range: [0.01 mm, 500 um]
    terms:
      tight: Gaussian 0.02 0.01
      loose: {type: Gaussian, parameters: [0.3, 0.1]}
outputs:
  force:
    unit: N
    range: [-60, 0]
    aggregation: Maximum
    defuzzifier: Centroid 500
    terms:
      high: Gaussian -40 5
rule_blocks:
  main:
    implication: Minimum
    rules:
      - if clearance is tight then force is high
      - "if clearance is lose then force is high"
)");
  REQUIRE(r->engine);
  const auto& e = *r->engine;
  CHECK(e.inputs[0].unit == "mm");
  CHECK(e.inputs[0].minimum == Approx(0.01));
  CHECK(e.inputs[0].maximum == Approx(0.5));
  CHECK(e.inputs[0].terms[1].parameters == std::vector<double>{0.3, 0.1});
  CHECK(e.outputs[0].resolution == 500);
  const tcc::Diagnostic& d = r->Only();
  CHECK(d.code == DiagCode::kFuzzyUnknownTerm);
  CHECK(d.loc.line == 23);
  CHECK(d.loc.column == 26);
}

TEST_CASE("FLD input data: header, comments, blank lines, extra columns") {
  tcc::SourceManager sources;
  tcc::testing::DiagCapture diags;
  tcc::FileId f = sources.AddBuffer("d.fld", "a b y\n# comment\n1 2 99\n\n3.5 -4e-1\n");
  auto rows = tcc::load::ReadFld(sources, f, 2, diags);
  REQUIRE(rows);
  REQUIRE(rows->size() == 3);
  CHECK((*rows)[0].values == std::vector<double>{1, 2});
  CHECK((*rows)[1].blank);
  CHECK((*rows)[2].values == std::vector<double>{3.5, -0.4});

  tcc::FileId bad = sources.AddBuffer("bad.fld", "a b\n1 2\n1\n1 x\n");
  CHECK_FALSE(tcc::load::ReadFld(sources, bad, 2, diags));
  std::vector<tcc::Diagnostic> all = diags.TakeAll();
  REQUIRE(all.size() == 2);
  CHECK(all[0].loc.line == 3);
  CHECK(all[1].loc.line == 4);
  CHECK(all[1].loc.column == 3);
}
