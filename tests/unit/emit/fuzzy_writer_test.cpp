// FLD numbers as fuzzylite prints them, and FLL export that reads back to the same engine.
#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include "tcc/emit/fuzzy.h"
#include "tcc/infer/fuzzy_engine.h"
#include "tcc/load/fuzzy.h"

#include "../diag_capture.h"

using tcc::emit::FormatFuzzyliteNumber;

TEST_CASE("numbers as fuzzylite's Op::str with -decimals") {
  CHECK(FormatFuzzyliteNumber(0.1234567, 3) == "0.123");
  CHECK(FormatFuzzyliteNumber(-31.0984, 9) == "-31.098400000");
  CHECK(FormatFuzzyliteNumber(-0.0004, 3) == "0.000");  // never "-0.000"
  CHECK(FormatFuzzyliteNumber(-0.0, 3) == "0.000");
  CHECK(FormatFuzzyliteNumber(1e-10, 9) == "0.000000000");
  CHECK(FormatFuzzyliteNumber(-2e-9, 9) == "-0.000000002");
  CHECK(FormatFuzzyliteNumber(-1.25, 1) == "-1.2");  // round half to even, as printf
  CHECK(FormatFuzzyliteNumber(2.5, 0) == "2");
  CHECK(FormatFuzzyliteNumber(std::nan(""), 3) == "nan");
  CHECK(FormatFuzzyliteNumber(std::numeric_limits<double>::infinity(), 3) == "inf");
  CHECK(FormatFuzzyliteNumber(-std::numeric_limits<double>::infinity(), 3) == "-inf");
  double row[] = {1, std::nan(""), -0.5};
  CHECK(tcc::emit::FldRow(row, 2) == "1.00 nan -0.50\n");
}

TEST_CASE("FLL export reads back to an engine that evaluates identically") {
  const char* fll = R"(Engine: round_trip
InputVariable: x
  description: a length [mm]
  range: 0 0.1
  lock-range: true
  term: low Gaussian 0.01 0.0123456789
  term: mid Discrete 0 0 0.05 1 0.1 0 0.5
InputVariable: z
  range: -1 1
  term: f Function fabs(z) * 2
OutputVariable: y
  range: -60 0
  aggregation: Maximum
  defuzzifier: Bisector 321
  default: -1
  lock-previous: true
  term: a Triangle -50 -30 -10 0.8
  term: b Sigmoid -20 0.5
OutputVariable: w
  range: 0 1
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  term: c Linear 1 2 0.5
RuleBlock: rb
  conjunction: AlgebraicProduct
  disjunction: EinsteinSum
  implication: Minimum
  rule: if x is low or x is mid and z is f then y is a with 0.75
  rule: if x is very mid then y is b and w is c
)";
  tcc::SourceManager sources;
  tcc::testing::DiagCapture diags;
  auto first = tcc::load::ReadFll(sources, sources.AddBuffer("a.fll", fll), diags);
  REQUIRE(first);
  std::string text = tcc::emit::WriteFll(*first);
  auto second = tcc::load::ReadFll(sources, sources.AddBuffer("b.fll", text), diags);
  REQUIRE(second);
  CHECK(diags.size() == 0);
  CHECK(tcc::emit::WriteFll(*second) == text);
  CHECK(second->inputs[0].unit == "mm");
  CHECK(second->inputs[0].terms[0].parameters[1] == 0.0123456789);
  CHECK(second->inputs[0].terms[1].height == 0.5);
  CHECK(second->outputs[0].resolution == 321);
  auto a = tcc::infer::CompileFuzzyEngine(*first, diags);
  auto b = tcc::infer::CompileFuzzyEngine(*second, diags);
  REQUIRE(a);
  REQUIRE(b);
  for (double x : {0.0, 0.02, 0.05, 0.09}) {
    for (double z : {-0.5, 0.3}) {
      a->SetInput(0, x);
      a->SetInput(1, z);
      b->SetInput(0, x);
      b->SetInput(1, z);
      a->Process();
      b->Process();
      for (size_t o = 0; o < 2; ++o) {
        if (std::isnan(a->output(o))) {
          CHECK(std::isnan(b->output(o)));
        } else {
          CHECK(a->output(o) == b->output(o));
        }
      }
    }
  }
}
