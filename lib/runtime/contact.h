// Contact forces for the simulator: spring-damper forces from mesh penetration (lib/collision;
// with an AABB broad phase, only the moving part against its neighbours), and an analytic model
// of a mating peg/hole cylinder pair (chamfer, walls, bottom, friction) where the meshes are
// too coarse for a 0.05 mm clearance.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tcc/model/bundle.h"
#include "tcc/model/part.h"
#include "tcc/model/pose.h"

namespace tcc::runtime {

using model::Pose;
using model::Vec3;

struct ContactParams {
  double stiffness = 2e5;         // N/m
  double damping = 300;           // N*s/m, on the penetration rate
  double friction = 0.1;          // Coulomb coefficient on wall and chamfer normal forces
  double loose_clearance = 5e-4;  // m radial: under it a fit is tight (tight_entry)
  double slip_velocity = 1e-3;    // m/s: friction is regularised below it
  /// N*m/rad: how stiffly the tool holds a peg's tilt. A torque about an axis across the bore
  /// tilts the peg until the walls stop it (at 2 * clearance / engaged length); the walls take
  /// the rest of the torque as two opposed normal forces at the ends of the engaged length.
  double tool_rotational_stiffness = 100;
  double chamfer = 5e-4;           // m: default entry chamfer of holes
  double align_cos = 0.996194698;  // cos 5 deg: axes closer than this mate analytically
  double capture_margin = 2e-3;    // m
};

/// A cylinder in a body's frame: along `frame`'s z from z0 to z1.
struct CylinderGeom {
  Pose frame;
  double radius = 0, z0 = 0, z1 = 0;
  bool hole = false, blind = false;
  double chamfer = 0;
  /// Shafts: how far the body's mesh reaches from this axis (+inf without a mesh). A shaft no
  /// wider than the bore it is aligned in has no mesh contact outside the bore to find.
  double extent = std::numeric_limits<double>::infinity();
};

/// A bundle part's cylinder in the part's frame (spec/bundle.md "Cylinders"); a hole without a
/// chamfer of its own gets the default one.
CylinderGeom CylinderOf(const bundle::Part& part, const bundle::Cylinder& c,
                        const ContactParams& params);

struct ContactBody {
  std::string name;
  const model::Mesh* mesh = nullptr;  // nullptr: no mesh (cylinders only, or nothing)
  std::vector<CylinderGeom> cylinders;
  /// The robot's tool (gripper and wrist volumes): it moves with the TCP and meets the parts,
  /// but no part's contact counts it.
  bool tool = false;
};

struct ContactPoint {
  Vec3 point;   // cell frame
  Vec3 normal;  // unit, the direction of the force on the moving body
  double depth = 0;
  int other = -1;  // the body touched
  int id = 0;      // stable across cycles, for the damping term
};

/// The peg/hole geometry in the hole's frame, for one mating pair: contacts (world frame) and
/// what friction needs. `active` is false when the pair is not aligned and near (the meshes
/// take over).
struct MatingResult {
  bool active = false;
  std::vector<ContactPoint> points;
  double engaged = 0;         // length of peg inside the bore beyond the chamfer (m)
  double off_axis = 0;        // the peg axis's largest distance from the hole's, at its ends (m)
  bool entered = false;       // the peg reaches past the hole's entry
  double clearance = 0;       // radial (m)
  Vec3 axis = Vec3::UnitZ();  // the hole's axis (into the hole) in the cell frame
};
MatingResult MateCylinders(const CylinderGeom& peg, const Pose& peg_body, const CylinderGeom& hole,
                           const Pose& hole_body, const ContactParams& params);

/// How far the peg's leading end is past the hole's entry (m), and the hole's depth, when the
/// pair is aligned and near; nullopt otherwise. For screws, whose threads the contact model
/// does not resolve.
std::optional<double> PegDepth(const CylinderGeom& peg, const Pose& peg_body,
                               const CylinderGeom& hole, const Pose& hole_body,
                               const ContactParams& params);

struct ContactResult {
  Vec3 force = Vec3::Zero();   // on the moving body, cell frame
  Vec3 torque = Vec3::Zero();  // about the reference point
  bool touching = false;
  double max_depth = 0;
  std::vector<int> others;  // bodies touched
  /// Sum of k * n * n^T over the contacts (cell frame): what the force controller's implicit
  /// step needs to stay stable for any damping.
  Eigen::Matrix3d stiffness = Eigen::Matrix3d::Zero();
  /// The friction force's derivative by the velocity (cell frame, N*s/m): the same step needs it
  /// so that friction that changes sign with the velocity does not make it chatter.
  Eigen::Matrix3d friction_slope = Eigen::Matrix3d::Zero();
  bool mated = false;  // an analytic pair is active
  /// An active pair with a tight fit (radial clearance under ContactParams::loose_clearance)
  /// whose peg has crossed the hole's entry: a part that falls does not slide in by itself.
  bool tight_entry = false;
  double engaged = 0;  // of the deepest active pair
  /// The part of the applied torque the bore walls take (cell frame, on the walls): what a
  /// force/torque sensor at the wrist measures of the dither.
  Vec3 wall_torque = Vec3::Zero();
  /// The bore walls' normal forces (N, summed): what their friction is proportional to.
  double wall_normal = 0;
};

class ContactModel {
 public:
  ContactModel(std::vector<ContactBody> bodies, const ContactParams& params);
  ~ContactModel();
  ContactModel(const ContactModel&) = delete;
  ContactModel& operator=(const ContactModel&) = delete;

  void SetPose(int body, const Pose& pose);
  const Pose& pose(int body) const;
  const std::string& name(int body) const;
  int size() const;

  /// Contact of body \p moving (already at its new pose, moving with \p velocity) with the
  /// others (but \p ignore); torques about \p ref. Without \p record a trial pose: no dampers,
  /// and the contacts' history is left as it was. \p applied_torque is the torque the tool puts on
  /// the moving body (the dither, cell frame): in a bore, the walls take what the tool's compliance
  /// does not, as a couple over the engaged length (ContactParams::tool_rotational_stiffness).
  ContactResult Compute(int moving, const Vec3& velocity, const Vec3& ref, double dt,
                        const Vec3& applied_torque = Vec3::Zero(), int ignore = -1,
                        bool record = true);
  /// The height of a body's lowest point in the cell frame (the table test): its mesh's
  /// lowest vertex (its cylinders' ends without a mesh); +inf for a body with neither.
  double Bottom(int body) const;
  /// Whether \p point (cell frame) is inside the closed mesh of \p body (false without one).
  bool Inside(int body, const Vec3& point) const;
  /// Whether the mesh of \p body touches or crosses the mesh of another body (no analytic
  /// model: what a screw's head or tip runs into).
  bool MeshTouches(int body);
  /// Whether \p body has a mesh.
  bool HasMesh(int body) const;
  /// Forget damping history (a new activity, a grasp or a release).
  void ResetHistory();
  /// Mesh pairs tested so far (for the benchmark's cost report), and how many of them needed
  /// the exact penetration test (the others were proven apart by a known gap).
  size_t narrow_phase_calls() const;
  size_t penetration_tests() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tcc::runtime
