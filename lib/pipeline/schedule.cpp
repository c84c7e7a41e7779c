// `tcc plan --sequence | --schedule | --stn | --dispatch`: the plan (lib/plan) of the analysis,
// dispatch events read by lib/load, and the writers of lib/emit.
#include "tcc/emit/schedule.h"

#include "tcc/load/dispatch.h"
#include "tcc/pipeline/plan.h"

namespace tcc::pipeline {

namespace {

std::optional<model::Plan> BuildPlan(const AssemblyAnalysis& a, plan::PlanOptions options,
                                     bool with_schedule, DiagnosticEngine& diags) {
  if (!a.project) return std::nullopt;
  options.schedule = with_schedule;
  return plan::BuildPlan(*a.project, a.precedence, a.inference.tasks, options, diags);
}

}  // namespace

std::optional<model::Sequence> PlanSequence(const AssemblyAnalysis& a,
                                            const plan::PlanOptions& options,
                                            DiagnosticEngine& diags) {
  std::optional<model::Plan> b = BuildPlan(a, options, false, diags);
  if (!b) return std::nullopt;
  return b->sequence;
}

std::optional<model::Schedule> PlanSchedule(const AssemblyAnalysis& a,
                                            const plan::PlanOptions& options,
                                            DiagnosticEngine& diags) {
  std::optional<model::Plan> b = BuildPlan(a, options, true, diags);
  if (!b) return std::nullopt;
  return b->schedule;
}

std::optional<model::Stn> PlanStn(const AssemblyAnalysis& a, const plan::PlanOptions& options,
                                  DiagnosticEngine& diags) {
  std::optional<model::Plan> b = BuildPlan(a, options, true, diags);
  if (!b) return std::nullopt;
  return b->stn;
}

std::string RunDispatch(const AssemblyAnalysis& a, const plan::PlanOptions& options,
                        const std::string& events_path, OutputFormat format, SourceManager& sources,
                        DiagnosticEngine& diags) {
  std::optional<model::Plan> b = BuildPlan(a, options, true, diags);
  if (!b) return "";
  std::vector<model::DispatchEvent> events = load::LoadDispatchEvents(events_path, sources, diags);
  std::optional<std::vector<model::DispatchStep>> steps =
      plan::ReplayDispatch(*a.project, *b, events, diags);
  if (!steps) return "";
  return emit::DispatchOutput(*steps, format);
}

std::string RenderSequence(const AssemblyAnalysis& a, const model::Sequence& sequence,
                           OutputFormat format) {
  return a.project ? emit::SequenceOutput(*a.project, sequence, format) : "";
}

std::string RenderSchedule(const model::Schedule& schedule, OutputFormat format) {
  return emit::ScheduleOutput(schedule, format);
}

std::string RenderStn(const model::Stn& stn) { return emit::StnJson(stn); }

}  // namespace tcc::pipeline
