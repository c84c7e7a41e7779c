// `tcc plan` and `tcc infer`: load a workflow, derive the task motions and geometric
// parameters (lib/infer), sweep them (lib/geometry), build the assembly graphs, and plan the
// assembly (lib/plan); lib/emit writes the results.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tcc/emit/formats.h"
#include "tcc/geometry/assembly.h"
#include "tcc/infer/task_geometry.h"
#include "tcc/load/project_loader.h"
#include "tcc/model/graphs.h"
#include "tcc/model/project.h"
#include "tcc/model/schedule.h"
#include "tcc/model/stn.h"
#include "tcc/plan/assembly_plan.h"
#include "tcc/support/diagnostic_engine.h"
#include "tcc/support/source_manager.h"

namespace tcc::pipeline {

struct AssemblyOptions {
  load::LoadOptions load;
  geometry::GeometryOptions geometry;
  infer::GeometryInferenceOptions inference;
};

struct AssemblyAnalysis {
  std::optional<model::Project> project;  // nullopt: the workflow could not be read cleanly
  infer::GeometryInference inference;     // motions and per-task geometric parameters
  model::GeometryFacts facts;
  model::LiaisonGraph liaison;
  model::PrecedenceGraph precedence;
  /// Wall seconds per stage (for `--stats` only).
  std::vector<std::pair<std::string, double>> timings;
};

/// Analyses the assembly of the loaded \p a.project (motions, geometry, graphs).
void AnalyzeLoadedAssembly(AssemblyAnalysis& a, const AssemblyOptions& options,
                           DiagnosticEngine& diags);

/// Loads \p path and analyses its assembly; everything found goes to \p diags. A project that
/// does not load cleanly is not analysed (`project` is then empty); the graphs are built even
/// when the analysis reports errors (a cycle shows in the graph).
AssemblyAnalysis AnalyzeAssemblyFile(const std::string& path, const AssemblyOptions& options,
                                     SourceManager& sources, DiagnosticEngine& diags);

enum class GraphKind { kLiaison, kPrecedence };
using emit::OutputFormat;  // lib/emit writes every format

/// The graph in the chosen format (DOT, JSON node-link, or text).
std::string RenderGraph(const AssemblyAnalysis& analysis, GraphKind kind, OutputFormat format);

/// The number of feasible sequences (`tcc plan --sequences count`), in the chosen format
/// (text or JSON).
std::string RenderSequenceCount(const AssemblyAnalysis& analysis, OutputFormat format);

/// `tcc infer`: tasks.<task>.geometry (text or JSON).
std::string RenderTaskGeometry(const AssemblyAnalysis& analysis, OutputFormat format);

// ---- sequences and schedules (spec/plan.md): plan::BuildPlan on the analysis -----------------

/// The sequence of the assembly tasks for options.cost (the plan without its schedule).
/// nullopt after errors.
std::optional<model::Sequence> PlanSequence(const AssemblyAnalysis& analysis,
                                            const plan::PlanOptions& options,
                                            DiagnosticEngine& diags);

/// Agents, earliest and latest windows of every task. nullopt after errors.
std::optional<model::Schedule> PlanSchedule(const AssemblyAnalysis& analysis,
                                            const plan::PlanOptions& options,
                                            DiagnosticEngine& diags);

/// The plan's STN (events origin, <task>.start, <task>.end) for the allocation PlanSchedule
/// chooses; in the `tcc stn solve` input format with RenderStn.
std::optional<model::Stn> PlanStn(const AssemblyAnalysis& analysis,
                                  const plan::PlanOptions& options, DiagnosticEngine& diags);

/// Text or JSON.
std::string RenderSequence(const AssemblyAnalysis& analysis, const model::Sequence& sequence,
                           OutputFormat format);
/// Text, JSON or a Gantt chart (SVG).
std::string RenderSchedule(const model::Schedule& schedule, OutputFormat format);
/// The `tcc stn solve` input JSON.
std::string RenderStn(const model::Stn& stn);

/// `tcc plan FILE --dispatch EVENTS.jsonl`: replays execution events (`done`, `takeover`)
/// on the plan's STN and renders the windows after each (text or JSON). Malformed events
/// (dispatch-bad-event) and events the plan cannot absorb (dispatch-refused) are reported;
/// a refused event changes nothing. Empty when no plan could be made.
std::string RunDispatch(const AssemblyAnalysis& analysis, const plan::PlanOptions& options,
                        const std::string& events_path, OutputFormat format, SourceManager& sources,
                        DiagnosticEngine& diags);

}  // namespace tcc::pipeline
