// The HTML report of `tcc compile` (spec/report.md): one self-contained page (no scripts, no
// network) with the sequence, the schedule's Gantt chart, the parameter tables with their
// provenance, the graphs as inline SVG, the robot's transfers (a table and a drawing of their
// paths), and the diagnostics.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "tcc/model/geometry.h"
#include "tcc/model/graphs.h"
#include "tcc/model/inference.h"
#include "tcc/model/project.h"
#include "tcc/model/resolved.h"

namespace tcc::emit {

/// One transfer (spec/report.md "Transfers"): a move of the robot that lib/motion plans.
struct ReportTransfer {
  enum class Kind {
    kStraight,    // the straight line was free
    kPlanned,     // the path goes around something
    kNotPlanned,  // an end is known only at run time
  };
  int step = 0;  // the task's place in the order, from 1
  std::string task, state;
  std::string part;  // the part carried, empty for an empty gripper
  Kind kind = Kind::kNotPlanned;
  size_t via = 0;                          // poses between the start and the goal
  double length = 0, straight_length = 0;  // of the tool's path and of the straight line (m)
  std::vector<model::Vec3> points;         // the tool positions (cell frame), start to goal
};

struct ReportInput {
  const model::Project* project = nullptr;
  const model::ResolvedProgram* program = nullptr;
  const model::LiaisonGraph* liaison = nullptr;
  const model::PrecedenceGraph* precedence = nullptr;
  const std::map<std::string, model::TaskSelection>* selections = nullptr;
  std::string source_hash;
  std::string profile;
  /// The Gantt chart (SVG) of the schedule; empty: `schedule_note` says why there is none.
  std::string schedule_svg;
  std::string schedule_note;
  /// The transfers in the order they run; none: the section says so.
  std::vector<ReportTransfer> transfers;
  /// The diagnostics of the run as text (no colour), empty when there were none.
  std::string diagnostics;
};

std::string WriteReportHtml(const ReportInput& input);

}  // namespace tcc::emit
