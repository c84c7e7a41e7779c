// `tcc anchor`'s output (spec/anchor.md): the assignment of templates to perceived parts, its
// cost and the placements of area goals, or, when incomplete, the unserved templates.
#pragma once

#include <string>

#include "tcc/model/anchor.h"
#include "tcc/model/project.h"

namespace tcc::emit {

/// JSON with `complete`, `cost`, `world`, `assignment` and `placements` (or `unserved`,
/// `usable` and `shortfall`).
std::string AnchoringJson(const model::Project& project, const model::WorldModel& world,
                          const model::Anchoring& anchoring);

/// The same as a table.
std::string AnchoringText(const model::Project& project, const model::WorldModel& world,
                          const model::Anchoring& anchoring);

}  // namespace tcc::emit
