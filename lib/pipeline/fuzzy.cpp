// Composes load (rule bases, FLD data), infer (the fuzzy engine) and emit (FLD, FLL).
#include "tcc/pipeline/fuzzy.h"

#include <algorithm>

#include "tcc/emit/fuzzy.h"
#include "tcc/infer/fuzzy_engine.h"
#include "tcc/load/fuzzy.h"

namespace tcc::pipeline {

std::optional<std::string> RunFuzzyEval(const FuzzyEvalOptions& options, SourceManager& sources,
                                        DiagnosticEngine& diags) {
  std::optional<model::FuzzyEngine> engine = load::LoadFuzzyEngine(options.engine, sources, diags);
  if (!engine || diags.has_errors()) return std::nullopt;
  std::optional<std::vector<load::FldRow>> rows;
  if (!options.data.empty()) {
    rows = load::LoadFld(options.data, engine->inputs.size(), sources, diags);
    if (!rows) return std::nullopt;
  }
  std::optional<infer::FuzzyEvaluator> evaluator = infer::CompileFuzzyEngine(*engine, diags);
  if (!evaluator) return std::nullopt;
  std::string out = emit::FldHeader(*engine) + "\n";
  // Reserve the whole text up front: growing a string of megabytes by doubling costs page
  // faults and copies comparable to the evaluation itself.
  size_t columns = engine->inputs.size() + engine->outputs.size();
  size_t count = rows ? rows->size() : 1;
  if (!rows) {
    for (size_t i = 0; i < engine->inputs.size() && count < (size_t{1} << 26); ++i)
      count *= options.grid;
  }
  size_t estimate = std::min<size_t>(count, size_t{1} << 24) * columns * (options.decimals + 8);
  out.reserve(out.size() + std::min<size_t>(estimate, size_t{1} << 28));
  auto append = [&](std::span<const double> row) {
    emit::AppendFldRow(row, options.decimals, out);
  };
  if (!rows) {
    infer::EvaluateGrid(*evaluator, options.grid, append);
    return out;
  }
  std::vector<double> row;
  for (const load::FldRow& r : *rows) {
    if (r.blank) {
      out += "\n";
      continue;
    }
    infer::EvaluatePoint(*evaluator, r.values, row);
    append(row);
  }
  return out;
}

std::optional<std::string> RunFuzzyExport(const std::string& path, SourceManager& sources,
                                          DiagnosticEngine& diags) {
  std::optional<model::FuzzyEngine> engine = load::LoadFuzzyEngine(path, sources, diags);
  if (!engine || diags.has_errors()) return std::nullopt;
  return emit::WriteFll(*engine);
}

}  // namespace tcc::pipeline
