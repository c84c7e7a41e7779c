// tcc fuzzy eval|export ENGINE: evaluate a fuzzy rule base like the fuzzylite CLI (FLD out), or
// convert it to FLL.
#include <iostream>
#include <memory>

#include "tcc/pipeline/fuzzy.h"
#include "tcc/support/file_system.h"

#include "commands.h"

namespace tcc::tool {

namespace {

struct FuzzyCommandOptions {
  pipeline::FuzzyEvalOptions eval;
  std::string to = "fll";
  std::string output;
  DiagOutputOptions diag;
};

// Prints \p text to stdout or writes it to --output; returns the exit code.
int Deliver(const std::optional<std::string>& text, const FuzzyCommandOptions& o,
            const DiagnosticEngine& diags, const SourceManager& sources) {
  int code = EmitDiagnostics(o.diag, diags, sources);
  if (!text || code != kExitOk) return code == kExitOk ? kExitErrors : code;
  if (o.output.empty()) {
    std::cout << *text;
    std::cout.flush();
    return kExitOk;
  }
  std::string error = WriteFileAtomically(o.output, *text);
  if (!error.empty()) {
    std::cerr << "tcc: fatal error: cannot write '" << o.output << "': " << error << " [TCC0004]\n";
    return kExitUsage;
  }
  return kExitOk;
}

// With --format json or sarif the diagnostics are stdout's one document: the output needs -o.
bool OutputFits(const FuzzyCommandOptions& o) {
  if (!o.output.empty() || (o.diag.format != "json" && o.diag.format != "sarif")) return true;
  std::cerr << "tcc: error: --format " << o.diag.format
            << " writes the diagnostics to stdout; give -o FILE for the output\n";
  return false;
}

int RunEval(const FuzzyCommandOptions& o) {
  if (!OutputFits(o)) return kExitUsage;
  if (o.eval.data.empty() == (o.eval.grid == 0)) {
    std::cerr << "tcc: error: fuzzy eval needs exactly one of --data FILE.fld and --grid N\n";
    return kExitUsage;
  }
  DiagnosticEngine diags;
  if (!ConfigureEngine(o.diag, diags)) return kExitUsage;
  SourceManager sources;
  std::optional<std::string> fld = pipeline::RunFuzzyEval(o.eval, sources, diags);
  return Deliver(fld, o, diags, sources);
}

int RunExport(const FuzzyCommandOptions& o) {
  if (!OutputFits(o)) return kExitUsage;
  DiagnosticEngine diags;
  if (!ConfigureEngine(o.diag, diags)) return kExitUsage;
  SourceManager sources;
  std::optional<std::string> fll = pipeline::RunFuzzyExport(o.eval.engine, sources, diags);
  return Deliver(fll, o, diags, sources);
}

}  // namespace

void RegisterFuzzy(CLI::App& app, Commands& commands) {
  auto opts = std::make_shared<FuzzyCommandOptions>();
  CLI::App* fuzzy =
      app.add_subcommand("fuzzy", "evaluate or convert fuzzy rule bases (FLL, FIS, tcc YAML)");
  fuzzy->require_subcommand(1);

  CLI::App* eval = fuzzy->add_subcommand(
      "eval", "evaluate a rule base and print FLD exactly as `fuzzylite -of fld` does");
  eval->add_option("engine", opts->eval.engine,
                   "rule base: *.fll, *.fis, *.yaml or std:rulebases/...")
      ->required();
  eval->add_option("--data", opts->eval.data, "FLD file of input values (as fuzzylite -d)");
  eval->add_option(
          "--grid", opts->eval.grid,
          "N values per input variable, N^inputs rows (as fuzzylite -values N -scope EachVariable)")
      ->check(CLI::Range(1, 100000000));
  eval->add_option("--decimals", opts->eval.decimals,
                   "decimals of every number (default 3, as fuzzylite)")
      ->check(CLI::Range(0, 30));
  eval->add_option("-o,--output", opts->output, "write the FLD to this file instead of stdout");
  AddDiagOptions(eval, &opts->diag);
  eval->callback([opts, &commands] { commands.exit_code = RunEval(*opts); });

  CLI::App* exp = fuzzy->add_subcommand("export", "convert a rule base to another format");
  exp->add_option("engine", opts->eval.engine,
                  "rule base: *.fll, *.fis, *.yaml or std:rulebases/...")
      ->required();
  exp->add_option("--to", opts->to, "output format: fll")->check(CLI::IsMember({"fll"}));
  exp->add_option("-o,--output", opts->output, "write to this file instead of stdout");
  AddDiagOptions(exp, &opts->diag);
  exp->callback([opts, &commands] { commands.exit_code = RunExport(*opts); });
}

}  // namespace tcc::tool
