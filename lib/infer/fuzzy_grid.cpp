// A compiled engine evaluated point after point: on fuzzylite's grid, or on given inputs.
#include <algorithm>

#include "tcc/infer/fuzzy_engine.h"

namespace tcc::infer {

// fuzzylite's grid (-values N -scope EachVariable): min + k * range / (N - 1), last input fastest.
void EvaluateGrid(FuzzyEvaluator& e, int n,
                  const std::function<void(std::span<const double>)>& visit) {
  const model::FuzzyEngine& engine = e.engine();
  size_t inputs = engine.inputs.size();
  int resolution = n - 1;
  std::vector<int> k(inputs, 0);
  std::vector<double> row(inputs + engine.outputs.size());
  for (;;) {
    for (size_t i = 0; i < inputs; ++i) {
      const model::FuzzyVariable& v = engine.inputs[i];
      row[i] = v.minimum + k[i] * (v.maximum - v.minimum) / std::max(1, resolution);
      e.SetInput(i, row[i]);
    }
    e.Process();
    for (size_t o = 0; o < engine.outputs.size(); ++o) row[inputs + o] = e.output(o);
    visit(row);
    size_t pos = inputs;
    while (pos > 0 && k[pos - 1] == resolution) k[--pos] = 0;
    if (pos == 0) return;
    ++k[pos - 1];
  }
}

void EvaluatePoint(FuzzyEvaluator& e, std::span<const double> values, std::vector<double>& row) {
  const model::FuzzyEngine& engine = e.engine();
  size_t inputs = engine.inputs.size();
  row.resize(inputs + engine.outputs.size());
  for (size_t i = 0; i < inputs; ++i) {
    row[i] = values[i];
    e.SetInput(i, values[i]);
  }
  e.Process();
  for (size_t o = 0; o < engine.outputs.size(); ++o) row[inputs + o] = e.output(o);
}

}  // namespace tcc::infer
