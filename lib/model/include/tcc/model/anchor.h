// Anchoring data (spec/anchor.md): the part ontology, part templates, layout regions and the
// world model of perceived parts (seed 002).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tcc/model/pose.h"
#include "tcc/support/source_loc.h"

namespace tcc::model {

struct OntologyNode {
  std::string name;
  SourceLoc loc;
  int parent = -1;            // -1 for a root
  std::vector<int> children;  // in definition order
};

/// An is-a forest of part types. Leaves are the concrete types parts are perceived as.
struct Ontology {
  std::vector<OntologyNode> nodes;  // pre-order, in definition order

  bool empty() const { return nodes.empty(); }
  int Find(std::string_view name) const;  // -1 when absent
  bool IsLeaf(int node) const { return nodes[node].children.empty(); }
  /// is_a(node, ancestor) of seed 002: true when equal or \p ancestor is above \p node.
  bool IsA(int node, int ancestor) const;
  /// The names of the leaves at or below \p node, in definition order.
  std::vector<std::string> LeavesUnder(int node) const;
};

/// Where a part is or goes: a precise pose, an axis-aligned area (a rectangle in the plane
/// z = center.z) or an axis-aligned volume of the cell layout.
struct Location {
  enum class Kind { kNone, kPose, kArea, kVolume };
  Kind kind = Kind::kNone;
  Pose pose;                   // kPose
  Vec3 center = Vec3::Zero();  // kArea, kVolume
  Vec3 size = Vec3::Zero();    // extents along x, y (and z for a volume)
  double clearance = 0;        // between placed footprints and to the border (goals)
  std::string layout_name;     // the `layout:` entry it came from, or empty
  SourceLoc loc;

  bool is_region() const { return kind == Kind::kArea || kind == Kind::kVolume; }
  /// The point distances are measured to: the pose's position or the region's centre.
  Vec3 Reference() const { return kind == Kind::kPose ? pose.position : center; }
  /// is_at of seed 002 for a position: inside the rectangle (x, y) or the box; a precise pose
  /// accepts any position (the distance decides).
  bool Contains(const Vec3& p) const;
};

struct LayoutRegion {
  std::string name;
  SourceLoc loc;
  Location location;
};

/// A part template p = (type, location) of seed 002, bound to a part of the project.
struct PartTemplate {
  std::string name;
  SourceLoc loc;
  std::string type;  // an ontology node (any level)
  SourceLoc type_loc;
  Location location;  // where the part is expected
  std::string part;   // the part it stands for (default: the template's name)
  SourceLoc part_loc;
  std::optional<Location> goal;  // where the part goes; areas get poses from the grid planner
  /// Footprint (x, y) for the grid planner; 0 = from the part's mesh or CAD bounding box.
  double footprint_x = 0, footprint_y = 0;
  SourceLoc footprint_loc;
};

/// A part state: a concrete (leaf) type and a precise pose, as perceived.
struct PerceivedPart {
  std::string name;
  SourceLoc loc;
  std::string type;
  SourceLoc type_loc;
  Pose pose;
  SourceLoc pose_loc;
};

struct WorldModel {
  std::string path;  // display path of the world file
  SourceLoc loc;
  std::vector<PerceivedPart> parts;  // in file order
};

/// A footprint (x by y, metres) to place on a grid.
struct Footprint {
  double x = 0, y = 0;
};

/// How one template is anchored (lib/plan Anchor, spec/anchor.md).
struct TemplateAnchor {
  int perceived = -1;        // index into the world's parts, -1 when not served
  double distance = 0;       // to the template location's reference point
  std::optional<Pose> goal;  // the placement (area goals) or the goal pose
  Footprint footprint;       // used by the grid planner (area goals only)
};

/// The anchoring of a project's templates to the parts of a world file.
struct Anchoring {
  bool complete = false;
  double cost = 0;                        // total distance, when complete
  std::vector<TemplateAnchor> templates;  // parallel to Project::templates
  /// When incomplete: the templates some maximum matching leaves out, the perceived parts
  /// they can use between them, and how many of them cannot be served.
  std::vector<int> unserved;
  std::vector<int> usable;
  int shortfall = 0;
};

}  // namespace tcc::model
