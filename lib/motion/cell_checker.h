// Whether the moving body at one tool pose keeps its clearance from the cell: every obstacle
// and the table (spec/motion.md "Validity"). No OMPL here: planner.cpp asks it per state.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tcc/collision/collision_mesh.h"
#include "tcc/collision/penetration.h"
#include "tcc/motion/planner.h"

namespace tcc::motion {

class CellChecker {
 public:
  CellChecker(const TransferProblem& problem, double margin);

  /// True when every piece of the body at \p tool is more than the margin from every obstacle
  /// and above the table by more than the margin. \p hits, when given, receives the names of
  /// what is too close (all of them; "the table" for the table).
  bool Valid(const model::Pose& tool, std::vector<std::string>* hits = nullptr);

  /// A lower bound of the distance from the body at \p tool to every obstacle and the table,
  /// at most \p cap, from boxes and spheres only (cheap): where it is large the body may move
  /// far before the next check.
  double ClearanceBound(const model::Pose& tool, double cap) const;

  /// The largest distance of a point of the body from the tool centre point: a turn by an
  /// angle a moves no point of the body farther than a * radius().
  double radius() const { return radius_; }
  /// The box around the obstacles in the cell frame (empty without any).
  const collision::Box& obstacle_bounds() const { return obstacle_bounds_; }
  size_t checks() const { return checks_; }

 private:
  struct Piece {
    std::string name;
    std::shared_ptr<const collision::CollisionMesh> mesh;
    model::Pose in_tool;
    std::vector<model::Vec3> corners;  // of the mesh's box, in the tool frame
  };
  struct Placed {
    std::string name;
    std::shared_ptr<const collision::CollisionMesh> mesh;
    model::Pose pose;
    collision::Box box;  // in the cell frame, inflated by the margin
  };
  bool AboveTable(const Piece& p, const model::Pose& pose) const;

  std::vector<Piece> pieces_;
  std::vector<Placed> obstacles_;
  collision::Box obstacle_bounds_;
  double table_ = 0, margin_ = 0, radius_ = 0;
  size_t checks_ = 0;
  collision::PlacedScratch scratch_;
};

}  // namespace tcc::motion
