// Anchoring part templates to perceived parts (seed 002): feasible pairs by ontology type and
// location, the least-distance complete assignment, and grid placement of area goals.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tcc/model/anchor.h"
#include "tcc/model/project.h"
#include "tcc/plan/assignment.h"
#include "tcc/support/diagnostic_engine.h"

namespace tcc::plan {

/// Why a perceived part can or cannot serve a template.
enum class PairFit { kFits, kWrongType, kOutside };

/// The satisfies() of seed 002: the perceived leaf type is-a the template's type node and
/// the pose is at the template's location (inside an area or volume; anywhere for a pose).
/// \p perceived_type and \p template_type are ontology node indices (-1: unknown, no fit).
PairFit Satisfies(const model::Ontology& ontology, int perceived_type, const model::Vec3& position,
                  int template_type, const model::Location& location);

/// Rows = templates, columns = perceived parts: the distance between the perceived position
/// and the template location's reference point, kForbidden for pairs that do not fit.
CostMatrix AnchorCosts(const model::Ontology& ontology,
                       const std::vector<model::PartTemplate>& templates,
                       const model::WorldModel& world);

struct GridPlacement {
  int columns = 0, rows = 0;           // of the grid the region holds
  double cell_x = 0, cell_y = 0;       // the uniform cell: the largest footprint
  std::vector<model::Vec3> positions;  // one per footprint
};

/// Grid placement in an area or volume (its floor, z = bottom): uniform cells of the largest
/// footprint, `clearance` apart and from the border, filled row by row from the region's
/// (-x, -y) corner in the order given. Footprints never overlap and keep the clearance.
/// nullopt when they do not all fit.
std::optional<GridPlacement> PlaceOnGrid(const model::Location& region,
                                         const std::vector<model::Footprint>& footprints);

/// Checks the world's types against the ontology, solves the assignment and places the area
/// goals. Reports anchor-incomplete (one error per unserved template, with notes on what was
/// perceived near it), type, footprint and placement errors; nullopt when the world's types
/// are wrong. An incomplete anchoring is returned (complete = false) after its errors.
std::optional<model::Anchoring> Anchor(const model::Project& project,
                                       const model::WorldModel& world, DiagnosticEngine& diags);

/// A copy of \p project in which each anchored template's part starts at the perceived pose
/// (`start`, with the world file's location) and is assembled at its goal pose, when it has
/// one (`pose`: a precise goal or the grid placement).
model::Project ApplyAnchoring(const model::Project& project, const model::WorldModel& world,
                              const model::Anchoring& anchoring);

}  // namespace tcc::plan
