// The writer for an output format: graphs, sequence counts, task geometry, sequences,
// schedules, dispatch replays and the infer report, each as text, JSON, DOT or SVG.
#pragma once

#include <string>
#include <vector>

#include "tcc/emit/infer_writer.h"
#include "tcc/model/geometry.h"
#include "tcc/model/graphs.h"
#include "tcc/model/project.h"
#include "tcc/model/schedule.h"

namespace tcc::emit {

enum class OutputFormat { kText, kJson, kDot, kSvg };

/// JSON node-link, DOT (also for kSvg) or text.
std::string LiaisonOutput(const model::Project& project, const model::LiaisonGraph& graph,
                          OutputFormat format);
std::string PrecedenceOutput(const model::Project& project, const model::PrecedenceGraph& graph,
                             const std::vector<model::TaskGeometry>& geometry, OutputFormat format);

/// The rest are JSON for kJson and text otherwise, but for the Gantt chart of a schedule (kSvg).
std::string SequenceCountOutput(size_t tasks, const std::string& count, const std::string& why_not,
                                OutputFormat format);
std::string TaskGeometryOutput(const model::Project& project,
                               const std::vector<model::TaskGeometry>& geometry,
                               OutputFormat format);
std::string SequenceOutput(const model::Project& project, const model::Sequence& sequence,
                           OutputFormat format);
std::string ScheduleOutput(const model::Schedule& schedule, OutputFormat format);
std::string DispatchOutput(const std::vector<model::DispatchStep>& steps, OutputFormat format);
std::string InferOutput(const InferReport& report, OutputFormat format);

}  // namespace tcc::emit
