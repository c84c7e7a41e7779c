// tcc compile FILE -o DIR: the main job.
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tcc/pipeline/compile.h"

#include "commands.h"

namespace tcc::tool {

namespace {
// The stages --stop-after accepts: CLI11 rejects any other value, listing these names.
const std::vector<std::pair<std::string, pipeline::StopAfter>> kStopStages = {
    {"load", pipeline::StopAfter::kLoad},
    {"check", pipeline::StopAfter::kCheck},
    {"resolve", pipeline::StopAfter::kResolve}};

pipeline::StopAfter StopStage(const std::string& name) {
  for (const auto& [stage_name, stage] : kStopStages) {
    if (stage_name == name) return stage;
  }
  return pipeline::StopAfter::kNone;  // the option was not given
}

std::vector<std::string> StopStageNames() {
  std::vector<std::string> names;
  for (const auto& stage : kStopStages) names.push_back(stage.first);
  return names;
}

struct CompileCommandOptions {
  std::string file;
  std::string output = "out";
  std::string emit;
  std::string stop_after;
  std::string profile;
  std::string world;
  bool no_std = false;
  bool no_transfers = false;
  DiagOutputOptions diag;
};

int RunCompileCommand(const CompileCommandOptions& o) {
  DiagnosticEngine diags;
  if (!ConfigureEngine(o.diag, diags)) return kExitUsage;
  pipeline::CompileOptions options;
  options.output_dir = o.output;
  options.check.stop_after = StopStage(o.stop_after);
  options.check.profile = o.profile;
  options.check.world = o.world;
  options.check.load.load_prelude = !o.no_std;
  options.check.plan_transfers = !o.no_transfers;
  std::stringstream list(o.emit);
  for (std::string item; std::getline(list, item, ',');) {
    if (item.empty()) continue;
    if (item != "bundle" && item != "urscript" && item != "dot" && item != "gltf" &&
        item != "report") {
      std::cerr << "tcc: error: --emit: unknown output '" << item
                << "' (bundle, urscript, dot, gltf, report)\n";
      return kExitUsage;
    }
    options.emit.insert(item);
  }
  SourceManager sources;
  pipeline::CompileResult r = pipeline::RunCompile(o.file, options, sources, diags);
  int code = EmitDiagnostics(o.diag, diags, sources);
  if (code == kExitOk && !r.stopped && !o.diag.quiet) {
    // With --format json or sarif, stdout is that document alone; the list goes to stderr.
    bool document = o.diag.format == "json" || o.diag.format == "sarif";
    std::ostream& out = document ? std::cerr : std::cout;
    out << "wrote " << r.written.size() << " file(s) to " << o.output << "/:\n";
    for (const std::string& w : r.written) {
      if (w.rfind("meshes/", 0) == 0) continue;
      out << "  " << w << "\n";
    }
  }
  return code;
}
}  // namespace

void RegisterCompile(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<CompileCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compile",
      "run the whole pipeline and write the outputs:\n"
      "  DIR/bundle.json    the skill bundle tcc-run executes (spec/bundle.md), with DIR/meshes/\n"
      "  DIR/<name>.script  the URScript program for a Universal Robots arm\n"
      "  DIR/graphs/*.dot   liaison and precedence graphs, the workflow, every composed skill\n"
      "  DIR/scene.glb      a glTF 2.0 scene of the parts, start layout and assembled\n"
      "  DIR/report.html    one self-contained report: sequence, schedule, parameters, graphs\n"
      "Outputs are written to temporary files and renamed; nothing is written when there are "
      "errors.");
  cmd->add_option("file", o->file, "workflow file")->required();
  cmd->add_option("-o,--output", o->output, "output folder (created if needed; default: out)");
  cmd->add_option(
      "--emit", o->emit,
      "comma-separated outputs to write: bundle,urscript,dot,gltf,report (default: all)");
  cmd->add_option("--stop-after", o->stop_after,
                  "stop after a stage and write nothing: load, check, resolve")
      ->check(CLI::IsMember(StopStageNames()));
  cmd->add_option("--profile", o->profile, "controller profile (default: the cell's)");
  cmd->add_option("--world", o->world,
                  "world file the part templates are anchored to (default: the workflow's world:)");
  cmd->add_flag("--no-std", o->no_std, "do not load the standard library");
  cmd->add_flag("--no-transfers", o->no_transfers,
                "do not plan the transfers between tasks: they stay straight lines, unchecked");
  AddDiagOptions(cmd, &o->diag);
  cmd->callback([o, &commands] { commands.exit_code = RunCompileCommand(*o); });
}

}  // namespace tcc::tool
