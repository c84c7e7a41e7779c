// The fuzzy inference engine: Mamdani, Takagi-Sugeno, Tsukamoto and hybrids, evaluated as
// fuzzylite 6's Engine::process does, with every output term tabulated once on its
// integration grid (spec/fuzzy.md "Evaluation").
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tcc/model/fuzzy.h"
#include "tcc/support/diagnostic_engine.h"

namespace tcc::infer {

/// Why a rule contributed to an evaluation, for `tcc infer --explain`.
struct FuzzyRuleActivation {
  size_t block = 0, rule = 0;  // indices into FuzzyEngine::rule_blocks and its rules
  double degree = 0;           // weight x antecedent degree
  bool fired = false;          // degree > 1e-6 (fuzzylite's Op::isGt(degree, 0))
};

/// A compiled engine. Holds its own copy of the model and the state fuzzylite keeps between
/// evaluations (current and previous output values, for `lock-previous`).
class FuzzyEvaluator {
 public:
  FuzzyEvaluator(FuzzyEvaluator&&) noexcept;
  FuzzyEvaluator& operator=(FuzzyEvaluator&&) noexcept;
  ~FuzzyEvaluator();

  const model::FuzzyEngine& engine() const;
  /// Sets input \p index (clamped into its range when the variable has lock-range).
  void SetInput(size_t index, double value);
  double input(size_t index) const;
  double output(size_t index) const;
  /// One evaluation: activates the enabled rule blocks in order, then defuzzifies the outputs
  /// in order.
  void Process();
  /// Forgets every value (inputs and outputs NaN, no previous outputs).
  void Restart();
  /// The rules of the last Process(), in block and rule order.
  const std::vector<FuzzyRuleActivation>& activations() const;

 private:
  struct State;
  explicit FuzzyEvaluator(std::unique_ptr<State> state);
  friend std::optional<FuzzyEvaluator> CompileFuzzyEngine(const model::FuzzyEngine&,
                                                          DiagnosticEngine&);
  std::unique_ptr<State> state_;
};

/// Checks that \p engine can be evaluated (every operator and defuzzifier its rules need;
/// fuzzy-engine-incomplete otherwise) and tabulates its output terms. The engine must have
/// been read without errors.
std::optional<FuzzyEvaluator> CompileFuzzyEngine(const model::FuzzyEngine& engine,
                                                 DiagnosticEngine& diags);

struct FuzzyEvaluation {
  std::map<std::string, double> outputs;   // by output variable name; NaN when undefined
  std::vector<FuzzyRuleActivation> fired;  // the rules that fired, in block and rule order
};

/// Evaluates \p engine once on named inputs (every input must be given; a missing or unknown
/// name is reported as fuzzy-unknown-variable at \p where). nullopt when it cannot be evaluated.
std::optional<FuzzyEvaluation> EvaluateFuzzyEngine(const model::FuzzyEngine& engine,
                                                   const std::map<std::string, double>& inputs,
                                                   const SourceLoc& where, DiagnosticEngine& diags);

/// Evaluates \p e on every point of fuzzylite's grid (`-values N -scope EachVariable`): input i
/// takes min + k * (max - min) / (N - 1) for k = 0..N-1, the last input fastest. \p visit gets
/// each point's inputs followed by its outputs.
void EvaluateGrid(FuzzyEvaluator& e, int n,
                  const std::function<void(std::span<const double>)>& visit);

/// Evaluates \p e at the first values, one per input (more are ignored); \p row gets those
/// inputs followed by the outputs.
void EvaluatePoint(FuzzyEvaluator& e, std::span<const double> values, std::vector<double>& row);

}  // namespace tcc::infer
