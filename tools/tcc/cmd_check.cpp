// tcc check FILE...: load and validate workflows (like a compiler's -fsyntax-only).
#include <iostream>
#include <memory>

#include "tcc/emit/summary_writer.h"
#include "tcc/pipeline/check.h"

#include "commands.h"

namespace tcc::tool {

void RegisterCheck(CLI::App& app, Commands& commands) {
  auto opts = std::make_shared<CheckCommandOptions>();
  CLI::App* cmd =
      app.add_subcommand("check", "load and validate workflow files; print diagnostics");
  cmd->add_option("files", opts->files, "workflow files (workflow.yaml)")->required();
  cmd->add_flag("-v,--verbose", opts->verbose, "also print a summary of what was loaded");
  cmd->add_flag(
      "--no-assembly", opts->no_assembly,
      "skip the assembly checks (overlaps, directions, precedence): load and validate only");
  cmd->add_option("--project-root", opts->project_root,
                  "folder that referenced files must stay inside (default: each file's folder)");
  AddDiagOptions(cmd, &opts->diag);
  cmd->callback([opts, &commands] { commands.exit_code = RunCheckCommand(*opts); });
}

int RunCheckCommand(const CheckCommandOptions& opts) {
  DiagnosticEngine diags;
  if (!ConfigureEngine(opts.diag, diags)) return kExitUsage;
  SourceManager sources;
  pipeline::CheckOptions options;
  options.load.project_root = opts.project_root;
  options.assembly = !opts.no_assembly;
  std::vector<pipeline::CheckedProject> results =
      pipeline::RunCheck(opts.files, options, sources, diags);
  int code = EmitDiagnostics(opts.diag, diags, sources);
  if (opts.verbose && opts.diag.format == "text") {
    for (const auto& r : results) {
      if (r.project) std::cout << emit::ProjectSummary(*r.project);
    }
  }
  return code;
}

}  // namespace tcc::tool
