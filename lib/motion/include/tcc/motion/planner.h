// One transfer as a motion-planning problem (spec/motion.md): a rigid body (the gripper, the
// wrist and the part it carries, fixed to each other) moves in SE(3) from one tool pose to
// another among the cell's parts, above the table, keeping a clearance margin. OMPL plans it;
// its headers stay in planner.cpp.
#pragma once

#include <string>
#include <vector>

#include "tcc/collision/tool_volumes.h"
#include "tcc/model/part.h"
#include "tcc/model/pose.h"

namespace tcc::motion {

/// A piece of the moving body: a mesh at a fixed pose in the tool frame.
struct BodyPiece {
  std::string name;  // "gripper", "wrist", or the carried part
  const model::Mesh* mesh = nullptr;
  model::Pose in_tool;
};

/// Something the body must not come near: a part where it is at that step.
struct Obstacle {
  std::string name;
  const model::Mesh* mesh = nullptr;
  model::Pose pose;
};

struct TransferProblem {
  model::Pose start, goal;  // tool poses in the cell frame
  std::vector<BodyPiece> body;
  std::vector<Obstacle> obstacles;
  double table_height = 0;  // z of the work surface: no point of the body may be below it
};

struct PlannerOptions {
  /// The clearance every point of the body keeps from every obstacle and the table (m).
  double margin = 0.005;
  /// The seed of the planner's random numbers: the same seed, the same path.
  unsigned seed = 1;
  /// RRT-Connect stops after this many iterations (a count, not a time, so that a slow
  /// machine finds the same path).
  int max_iterations = 1000;
  /// How far up the search space reaches above the highest of the start, the goal and the
  /// obstacles (m).
  double headroom = 0.4;
};

struct TransferPath {
  enum class Status { kFound, kStartBlocked, kGoalBlocked, kNoPath };
  Status status = Status::kNoPath;
  /// The tool poses from start to goal, both included (two for a straight line).
  std::vector<model::Pose> poses;
  bool straight = false;  // the straight line was free: no planning was needed
  /// kStartBlocked, kGoalBlocked: what the body touches there; kNoPath: what the straight
  /// line runs into. Obstacle names, and "the table"; sorted, without repeats.
  std::vector<std::string> blocking;
  double seconds = 0;  // planning time
  size_t checks = 0;   // body poses checked for collision
  double length = 0;   // of the path's tool positions (m)
  double straight_length = 0;
};

/// The path of one transfer. Never throws; deterministic for a given options.seed.
TransferPath PlanTransfer(const TransferProblem& problem, const PlannerOptions& options);

/// A straight move that is not a transfer (into or out of contact), checked where it can be:
/// when both its ends keep the margin, the whole line must (kBlocked, with what it runs into
/// in \p hits, else kFree); when an end does not (the move ends in the contact it is for),
/// kNotChecked — the assembly analysis sweeps those (spec/geometry.md).
enum class StraightMove { kFree, kBlocked, kNotChecked };
StraightMove CheckStraightMove(const TransferProblem& problem, const PlannerOptions& options,
                               std::vector<std::string>* hits);

/// A move into or out of contact (an end does not keep the margin), checked with the parts it
/// is for left out of \p problem's obstacles: what it crosses on its straight way (touching is
/// allowed, the table included); empty when nothing.
std::vector<std::string> ContactMoveHits(TransferProblem problem);

/// The lowest z of the body's points with the tool at \p tool (+inf for a body without
/// points): a move that ends with it under the table is an error too.
double BodyBottom(const std::vector<BodyPiece>& body, const model::Pose& tool);

using collision::DefaultToolVolumes;
using collision::ToolVolumes;

}  // namespace tcc::motion
