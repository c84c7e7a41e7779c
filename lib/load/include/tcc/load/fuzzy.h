// Reading fuzzy rule bases (fuzzylite FLL, MATLAB FIS, tcc YAML; spec/fuzzy.md) and FLD data.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tcc/model/fuzzy.h"
#include "tcc/model/selection.h"
#include "tcc/support/diagnostic_engine.h"
#include "tcc/support/source_manager.h"

namespace tcc::load {

enum class FuzzyFormat { kUnknown, kFll, kFis, kYaml };

/// The format implied by a file name's extension (.fll, .fis, .yaml/.yml), else kUnknown.
FuzzyFormat FuzzyFormatFromPath(std::string_view path);

/// Each reader reports every problem it finds (syntax errors at line and column; a rule naming
/// an unknown variable or term is an error with a did-you-mean) and returns nullopt only when
/// nothing usable could be read. Callers must check diags.has_errors() before evaluating.
std::optional<model::FuzzyEngine> ReadFll(const SourceManager& sources, FileId file,
                                          DiagnosticEngine& diags);

/// MATLAB FIS, read as fuzzylite's FisImporter reads it: reversed parameter orders
/// (gaussmf [sigma c] -> Gaussian c sigma, ...) and integral defuzzifiers at resolution 100.
std::optional<model::FuzzyEngine> ReadFis(const SourceManager& sources, FileId file,
                                          DiagnosticEngine& diags);

/// The tcc YAML rule-base form (`fuzzy: 1`).
std::optional<model::FuzzyEngine> ReadFuzzyYaml(const SourceManager& sources, FileId file,
                                                DiagnosticEngine& diags);

/// Dispatches on \p format.
std::optional<model::FuzzyEngine> ReadFuzzyEngine(FuzzyFormat format, const SourceManager& sources,
                                                  FileId file, DiagnosticEngine& diags);

/// One line of FLD input data: the input values, or none for a blank line (which fuzzylite
/// echoes as a blank output line).
struct FldRow {
  std::vector<double> values;
  bool blank = false;
};

/// Reads FLD input data as `fuzzylite -d` does: `#` lines are skipped, a first line that is not
/// numeric is the header, extra columns are ignored; a row with fewer than \p inputs numbers
/// or a token that is not a number is an error (fld-syntax).
std::optional<std::vector<FldRow>> ReadFld(const SourceManager& sources, FileId file, size_t inputs,
                                           DiagnosticEngine& diags);

/// Reads a rule base by its extension (.fll, .fis, .yaml). `std:rulebases/x.fll` names a file of
/// the standard library compiled into tcc. An unreadable file is a fatal diagnostic.
std::optional<model::FuzzyEngine> LoadFuzzyEngine(const std::string& path, SourceManager& sources,
                                                  DiagnosticEngine& diags);

/// The rule base a selection candidate's `infer:` names, its path relative to the file that
/// names it (\p sources knows it by spec.loc).
std::optional<model::FuzzyEngine> LoadRuleBase(const model::InferSpec& spec, SourceManager& sources,
                                               DiagnosticEngine& diags);

/// Reads the FLD data file \p path (`std:` as for LoadFuzzyEngine) with ReadFld.
std::optional<std::vector<FldRow>> LoadFld(const std::string& path, size_t inputs,
                                           SourceManager& sources, DiagnosticEngine& diags);

}  // namespace tcc::load
