// The subcommands of the tcc driver. Each registers its options and a callback that runs it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "tcc/pipeline/plan.h"

#include "diag_output.h"

namespace tcc::tool {

struct Commands {
  int exit_code = kExitOk;
};

struct CheckCommandOptions {
  std::vector<std::string> files;
  std::string project_root;
  std::string profile;
  std::string world;
  bool verbose = false;
  bool no_assembly = false;
  bool no_std = false;
  bool no_transfers = false;
  DiagOutputOptions diag;
};
int RunCheckCommand(const CheckCommandOptions& options);

/// Shared by `tcc plan` and `tcc infer`.
struct AssemblyCommandOptions {
  std::string file;
  std::string project_root;
  pipeline::AssemblyOptions analysis;
  bool stats = false;
  DiagOutputOptions diag;
};
void AddAssemblyOptions(CLI::App* cmd, AssemblyCommandOptions* options);
/// Analyses the file, prints the diagnostics (stderr) and \p render's output (stdout); returns
/// the exit code.
int RunAssemblyCommand(const AssemblyCommandOptions& options,
                       const std::function<std::string(const pipeline::AssemblyAnalysis&)>& render);

void RegisterAnchor(CLI::App& app, Commands& commands);
void RegisterCheck(CLI::App& app, Commands& commands);
void RegisterPlan(CLI::App& app, Commands& commands);
void RegisterInfer(CLI::App& app, Commands& commands);
void RegisterSchema(CLI::App& app, Commands& commands);
void RegisterResolve(CLI::App& app, Commands& commands);
void RegisterCompile(CLI::App& app, Commands& commands);
void RegisterStn(CLI::App& app, Commands& commands);
void RegisterFuzzy(CLI::App& app, Commands& commands);
void RegisterTeaching(CLI::App& app, Commands& commands);

}  // namespace tcc::tool
