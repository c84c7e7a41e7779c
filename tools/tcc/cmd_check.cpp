// tcc check FILE...: every check of `tcc compile`, without the outputs (like a compiler's
// -fsyntax-only); one summary line per clean file.
#include <iostream>
#include <memory>

#include "tcc/emit/summary_writer.h"
#include "tcc/pipeline/check.h"

#include "commands.h"

namespace tcc::tool {

void RegisterCheck(CLI::App& app, Commands& commands) {
  auto opts = std::make_shared<CheckCommandOptions>();
  CLI::App* cmd =
      app.add_subcommand("check",
                         "run every check of `tcc compile` without writing anything: print the "
                         "diagnostics and, for each file without errors, one summary line");
  cmd->add_option("files", opts->files, "workflow files (workflow.yaml)")->required();
  cmd->add_flag("-v,--verbose", opts->verbose, "also print a summary of what was loaded");
  cmd->add_flag(
      "--no-assembly", opts->no_assembly,
      "skip the assembly checks (overlaps, directions, precedence): load and validate only");
  cmd->add_option("--project-root", opts->project_root,
                  "folder that referenced files must stay inside (default: each file's folder)");
  cmd->add_option("--profile", opts->profile, "controller profile (default: the cell's)");
  cmd->add_option("--world", opts->world,
                  "world file the part templates are anchored to (default: the workflow's world:)");
  cmd->add_flag("--no-std", opts->no_std, "do not load the standard library");
  cmd->add_flag("--no-transfers", opts->no_transfers,
                "do not plan the transfers between tasks (faster; nothing checks them)");
  AddDiagOptions(cmd, &opts->diag);
  cmd->callback([opts, &commands] { commands.exit_code = RunCheckCommand(*opts); });
}

int RunCheckCommand(const CheckCommandOptions& opts) {
  DiagnosticEngine diags;
  if (!ConfigureEngine(opts.diag, diags)) return kExitUsage;
  SourceManager sources;
  pipeline::CheckOptions options;
  options.load.project_root = opts.project_root;
  options.load.load_prelude = !opts.no_std;
  options.report_assembly = !opts.no_assembly;
  options.plan_transfers = !opts.no_transfers;
  options.profile = opts.profile;
  options.world = opts.world;
  std::vector<pipeline::CheckedProject> results =
      pipeline::RunCheck(opts.files, options, sources, diags);
  int code = EmitDiagnostics(opts.diag, diags, sources);
  // The result goes to stdout, the diagnostics to stderr; with --format json or sarif, stdout
  // is that one document.
  if (opts.diag.format == "text" || opts.diag.format == "github") {
    for (const pipeline::CheckedProject& r : results) {
      if (opts.verbose && r.project()) std::cout << emit::ProjectSummary(*r.project());
      if (!opts.diag.quiet && r.clean()) std::cout << pipeline::CheckSummary(r) << "\n";
    }
  }
  return code;
}

}  // namespace tcc::tool
