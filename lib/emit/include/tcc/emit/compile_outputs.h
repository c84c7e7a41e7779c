// What `tcc compile` writes beyond the bundle itself (spec/bundle.md): the plan's schedule
// (spec/plan.md) as the bundle carries it, and the graphs.
#pragma once

#include <string>
#include <vector>

#include "tcc/emit/bundle_writer.h"
#include "tcc/model/graphs.h"
#include "tcc/model/project.h"
#include "tcc/model/resolved.h"
#include "tcc/model/schedule.h"

namespace tcc::emit {

/// Adds the plan's order (when the YAML gives no workflow: the scheduled instances, then the
/// others in their own order), its agents and windows to \p in, by instance path.
void AddSchedule(const model::Schedule& schedule, const model::ResolvedProgram& program,
                 BundleInput& in);

/// The DOT files under graphs/: the liaison and precedence graphs, the workflow (its instances
/// in \p order) and every skill the program uses.
std::vector<BundleFile> GraphFiles(const model::Project& project,
                                   const model::ResolvedProgram& program,
                                   const model::LiaisonGraph& liaison,
                                   const model::PrecedenceGraph& precedence,
                                   const std::vector<std::string>& order);

}  // namespace tcc::emit
