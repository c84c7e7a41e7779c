// tcc plan FILE: the assembly's liaison or precedence graph, the number of feasible sequences,
// a sequence, the plan's STN, a schedule (JSON, text, Gantt SVG), or a dispatch replay.
#include <array>
#include <iostream>
#include <memory>

#include "tcc/model/units.h"
#include "tcc/pipeline/plan.h"
#include "tcc/pipeline/transfers.h"

#include "commands.h"

namespace tcc::tool {

namespace {

// A length option ("50 mm", "0.05"; bare numbers are metres).
CLI::Option* AddLength(CLI::App* cmd, const std::string& name, double* value,
                       const std::string& help) {
  return cmd->add_option_function<std::string>(
      name,
      [value, name](const std::string& text) {
        model::QuantityParse q = model::ParseQuantity(text);
        if (!q.ok || (q.quantity.has_unit && !(q.quantity.dim == model::dim::kLength)) ||
            !(q.quantity.value >= 0)) {
          throw CLI::ValidationError(
              name, "must be a non-negative length such as '50 mm', not '" + text + "'");
        }
        *value = q.quantity.value;
      },
      help);
}

// Analyses, then runs \p plan (which may report more), then prints diagnostics and output.
using PlanStep = std::function<std::string(const pipeline::AssemblyAnalysis&, SourceManager&,
                                           DiagnosticEngine&)>;
int RunAnalysisAndPlan(const AssemblyCommandOptions& o, const PlanStep& plan);

}  // namespace

void AddAssemblyOptions(CLI::App* cmd, AssemblyCommandOptions* o) {
  cmd->add_option("file", o->file, "workflow file (workflow.yaml)")->required();
  cmd->add_option("--project-root", o->project_root,
                  "folder that referenced files must stay inside (default: the file's folder)");
  AddLength(cmd, "--approach", &o->analysis.inference.approach_distance,
            "approach distance swept beyond the insertion length (default 50 mm)");
  AddLength(cmd, "--contact-tolerance", &o->analysis.geometry.contact_tolerance,
            "meshes this close are in contact (liaison edges; default 0.1 mm)");
  cmd->add_option("-j,--jobs", o->analysis.geometry.threads,
                  "threads for the geometry (default: one per core)");
  AddLength(cmd, "--tolerance", &o->analysis.geometry.tolerance,
            "moving parts are shrunk by this before sweeps; shallower overlaps are ignored "
            "(default 0.01 mm)");
  cmd->add_flag("--stats", o->stats, "print the geometry's work counters to stderr");
  AddTextDiagOptions(cmd, &o->diag);
}

int RunAssemblyCommand(
    const AssemblyCommandOptions& o,
    const std::function<std::string(const pipeline::AssemblyAnalysis&)>& render) {
  return RunAnalysisAndPlan(
      o, [&](const pipeline::AssemblyAnalysis& a, SourceManager&, DiagnosticEngine&) {
        return a.project ? render(a) : std::string();
      });
}

namespace {

int RunAnalysisAndPlan(const AssemblyCommandOptions& o, const PlanStep& plan) {
  DiagnosticEngine diags;
  if (!ConfigureEngine(o.diag, diags)) return kExitUsage;
  SourceManager sources;
  pipeline::AssemblyOptions options = o.analysis;
  options.load.project_root = o.project_root;
  pipeline::AssemblyAnalysis analysis =
      pipeline::AnalyzeAssemblyFile(o.file, options, sources, diags);
  std::string out;
  if (analysis.project) out = plan(analysis, sources, diags);
  int code = EmitDiagnostics(o.diag, diags, sources);
  if (o.stats && analysis.project) {
    const model::GeometryFacts& f = analysis.facts;
    std::cerr << "geometry: " << analysis.project->parts.size() << " parts, " << f.broad_phase_pairs
              << " broad-phase pairs, " << f.contacts.size() << " contacts, " << f.sweeps
              << " sweeps, " << f.narrow_phase_pairs << " triangle pairs tested\n";
    std::cerr << "time:";
    for (const auto& [phase, seconds] : analysis.timings)
      std::cerr << " " << phase << " " << seconds << " s,";
    for (const auto& [phase, seconds] : f.timings)
      std::cerr << " " << phase << " " << seconds << " s,";
    std::cerr << "\n";
  }
  std::cout << out;
  std::cout.flush();
  return code;
}

}  // namespace

void RegisterPlan(CLI::App& app, Commands& commands) {
  auto opts = std::make_shared<AssemblyCommandOptions>();
  auto graph = std::make_shared<std::string>();
  auto sequences = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>("text");
  auto cost = std::make_shared<std::string>();
  auto dispatch = std::make_shared<std::string>();
  auto flags = std::make_shared<std::array<bool, 3>>();  // sequence, stn, schedule
  auto no_transfers = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "plan", "assembly planning: graphs, feasible sequences, sequence, STN, schedule, dispatch");
  AddAssemblyOptions(cmd, opts.get());
  CLI::Option* g =
      cmd->add_option("--graph", *graph, "print a graph: liaison or precedence (the default)")
          ->check(CLI::IsMember({"liaison", "precedence"}));
  CLI::Option* s = cmd->add_option("--sequences", *sequences,
                                   "count: print the number of feasible sequences (up to 25 tasks)")
                       ->check(CLI::IsMember({"count"}));
  CLI::Option* seq = cmd->add_flag("--sequence", (*flags)[0],
                                   "print the task sequence (optimal for --cost; default order "
                                   "without)");
  CLI::Option* stn =
      cmd->add_flag("--stn", (*flags)[1], "print the plan's STN (the `tcc stn solve` input)");
  CLI::Option* sch =
      cmd->add_flag("--schedule", (*flags)[2], "print the schedule: agents, start and end windows");
  CLI::Option* d = cmd->add_option("--dispatch", *dispatch,
                                   "replay execution events (JSON lines) and print the windows "
                                   "after each");
  cmd->add_option("--cost", *cost,
                  "what the sequence minimises: tool_changes, travel or makespan (the default "
                  "for --schedule, --stn, --dispatch)")
      ->check(CLI::IsMember({"tool_changes", "travel", "makespan"}));
  std::vector<CLI::Option*> modes = {g, s, seq, stn, sch, d};
  for (CLI::Option* a : modes)
    for (CLI::Option* b : modes)
      if (a != b) a->excludes(b);
  cmd->add_flag("--no-transfers", *no_transfers,
                "do not plan transfers: --sequences count counts, and --sequence chooses from, "
                "every order the precedence graph allows (faster)");
  cmd->add_option("--format", *format,
                  "output format: text (default), json (NetworkX node-link for graphs), dot "
                  "(graphs) or svg (a Gantt chart of --schedule)")
      ->check(CLI::IsMember({"text", "json", "dot", "svg"}));
  cmd->callback([opts, graph, sequences, format, cost, dispatch, flags, no_transfers, &commands] {
    pipeline::OutputFormat f = *format == "json"  ? pipeline::OutputFormat::kJson
                               : *format == "dot" ? pipeline::OutputFormat::kDot
                               : *format == "svg" ? pipeline::OutputFormat::kSvg
                                                  : pipeline::OutputFormat::kText;
    auto [want_sequence, want_stn, want_schedule] = *flags;
    bool planning = want_sequence || want_stn || want_schedule || !dispatch->empty();
    auto usage = [&](const std::string& message) {
      std::cerr << "tcc: error: " << message << "\n";
      commands.exit_code = kExitUsage;
    };
    if (f == pipeline::OutputFormat::kSvg && !want_schedule)
      return usage("--format svg is for --schedule (a Gantt chart)");
    if (f == pipeline::OutputFormat::kDot && (planning || !sequences->empty()))
      return usage("--format dot is for --graph");
    if (!cost->empty() && !planning)
      return usage("--cost needs --sequence, --stn, --schedule or --dispatch");
    plan::PlanOptions so;
    so.cost = *cost == "tool_changes" ? plan::SequenceObjective::kToolChanges
              : *cost == "travel"     ? plan::SequenceObjective::kTravel
              : *cost == "makespan" || (!want_sequence && cost->empty())
                  ? plan::SequenceObjective::kMakespan
                  : plan::SequenceObjective::kNone;
    if (planning) {
      std::string events = *dispatch;
      commands.exit_code = RunAnalysisAndPlan(
          *opts,
          [&](const pipeline::AssemblyAnalysis& a, SourceManager& sources,
              DiagnosticEngine& diags) -> std::string {
            plan::PlanOptions po = so;
            if (!*no_transfers) {
              // An order whose transfers are feasible (spec/motion.md), when the program
              // resolves; `tcc check` reports what does not.
              std::string why;
              if (std::optional<model::ResolvedProgram> program =
                      pipeline::ResolveForTransfers(a, sources, &why))
                po = pipeline::WithFeasibleTransfers(a, *program, so, diags);
            }
            if (!events.empty()) return pipeline::RunDispatch(a, po, events, f, sources, diags);
            if (want_sequence) {
              std::optional<model::Sequence> q = pipeline::PlanSequence(a, po, diags);
              return q ? pipeline::RenderSequence(a, *q, f) : "";
            }
            if (want_stn) {
              std::optional<model::Stn> n = pipeline::PlanStn(a, po, diags);
              return n ? pipeline::RenderStn(*n) : "";
            }
            std::optional<model::Schedule> sc = pipeline::PlanSchedule(a, po, diags);
            return sc ? pipeline::RenderSchedule(*sc, f) : "";
          });
      return;
    }
    if (!sequences->empty()) {
      bool transfers = !*no_transfers;
      commands.exit_code =
          RunAnalysisAndPlan(*opts, [&](const pipeline::AssemblyAnalysis& a, SourceManager& sources,
                                        DiagnosticEngine& diags) {
            return pipeline::RenderSequenceCount(a, transfers, sources, diags, f);
          });
      return;
    }
    pipeline::GraphKind kind =
        *graph == "liaison" ? pipeline::GraphKind::kLiaison : pipeline::GraphKind::kPrecedence;
    commands.exit_code = RunAssemblyCommand(*opts, [&](const pipeline::AssemblyAnalysis& a) {
      return pipeline::RenderGraph(a, kind, f);
    });
  });
}

}  // namespace tcc::tool
