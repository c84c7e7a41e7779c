// The writer for an output format.
#include "tcc/emit/formats.h"

#include "tcc/emit/assembly_graphs.h"
#include "tcc/emit/schedule.h"

namespace tcc::emit {

std::string LiaisonOutput(const model::Project& p, const model::LiaisonGraph& graph,
                          OutputFormat format) {
  switch (format) {
    case OutputFormat::kJson:
      return LiaisonJson(p, graph);
    case OutputFormat::kDot:
    case OutputFormat::kSvg:
      return LiaisonDot(p, graph);
    case OutputFormat::kText:
      break;
  }
  return LiaisonText(p, graph);
}

std::string PrecedenceOutput(const model::Project& p, const model::PrecedenceGraph& graph,
                             const std::vector<model::TaskGeometry>& geometry,
                             OutputFormat format) {
  switch (format) {
    case OutputFormat::kJson:
      return PrecedenceJson(p, graph, geometry);
    case OutputFormat::kDot:
    case OutputFormat::kSvg:
      return PrecedenceDot(p, graph);
    case OutputFormat::kText:
      break;
  }
  return PrecedenceText(p, graph, geometry);
}

std::string SequenceCountOutput(size_t tasks, const std::string& count, const std::string& why_not,
                                OutputFormat format) {
  return format == OutputFormat::kJson ? SequenceCountJson(tasks, count, why_not)
                                       : SequenceCountText(tasks, count, why_not);
}

std::string TaskGeometryOutput(const model::Project& project,
                               const std::vector<model::TaskGeometry>& geometry,
                               OutputFormat format) {
  return format == OutputFormat::kJson ? TaskGeometryJson(project, geometry)
                                       : TaskGeometryText(project, geometry);
}

std::string SequenceOutput(const model::Project& project, const model::Sequence& sequence,
                           OutputFormat format) {
  std::vector<std::string> names;
  for (const model::Task& t : project.tasks) names.push_back(t.name);
  return format == OutputFormat::kJson ? SequenceJson(sequence, names)
                                       : SequenceText(sequence, names);
}

std::string ScheduleOutput(const model::Schedule& schedule, OutputFormat format) {
  switch (format) {
    case OutputFormat::kJson:
      return ScheduleJson(schedule);
    case OutputFormat::kSvg:
      return GanttSvg(schedule);
    case OutputFormat::kText:
    case OutputFormat::kDot:
      break;
  }
  return ScheduleText(schedule);
}

std::string DispatchOutput(const std::vector<model::DispatchStep>& steps, OutputFormat format) {
  return format == OutputFormat::kJson ? DispatchJson(steps) : DispatchText(steps);
}

std::string InferOutput(const InferReport& report, OutputFormat format) {
  return format == OutputFormat::kJson ? InferJson(report) : InferText(report);
}

}  // namespace tcc::emit
