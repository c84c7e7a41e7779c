// The simulator's backend class (private; sim.h has the factory).
#pragma once

#include <random>

#include "tcc/runtime/sim.h"

#include "contact.h"
#include "motion.h"

namespace tcc::runtime {

/// Simulation constants (spec/runtime.md "Simulation").
struct SimConstants {
  double feeder_clearance =
      0.05;  // m: a part from the feeder joins the cell this far from its start
  double grasp_tolerance =
      0.005;                   // m: a closing gripper grasps a part whose grasp point is this near
  double gripper_time = 0.25;  // s
  double tool_change_time = 1.0;    // s
  double recognize_time = 0.5;      // s
  double angular_speed = 1.5;       // rad/s for the rotation part of moves
  double angular_acceleration = 3;  // rad/s^2
  double stop_deceleration = 10;    // m/s^2 in exit handlers (a protective stop)
  double guarded_speed = 0.01;      // m/s default of guarded_cartesian
  double damping = 0.002;           // (m/s)/N default of the force controller
  double dither_frequency = 2;      // Hz
  double screw_run_torque = 0.05;   // N*m while the screw runs down
  double screw_seat_stiffness = 5;  // N*m/rad once seated
  double screw_pitch = 7e-4;        // m per turn
  double screw_turns = 5;           // turns to seat when the geometry gives no depth
  double table_height = 0;          // m: the work surface (the plane z = 0 of the cell)
  // cylinder_insert: the fingers hold the part with this axial stiffness, and the walls' friction
  // holds it with static friction this many times the kinetic one (stick-slip).
  double grasp_stiffness = 1e4;  // N/m
  double static_friction = 1.3;  // static / kinetic coefficient
  double seat_band = 0.05;       // cylinder_insert: seated when the force is this near the
  double seat_time = 0.1;        //   commanded for this long (s), near the length (1 mm)
  double drop_step = 2.5e-4;     // m: a released part falls in steps of this until it rests
  double drop_limit = 1.0;       // m: at most this far
  double hole_probe = 1.5e-3;    // m beyond a screw's shank: the ring that finds a hole
  double spike_factor = 1.5;     // force_spike: this times the robot's max_force
  double spike_time = 0.005;     // s
};

class SimBackend : public Backend {
 public:
  SimBackend(const Bundle& bundle, const SimOptions& options);

  std::string name() const override { return "sim"; }
  BeginResult Begin(const Activity& activity) override;
  StepResult Step() override;
  void BeginStop() override;
  bool stopped() const override { return mode_ != Mode::kStop; }
  const Sensors& sensors() const override { return s_; }
  double dt() const override { return dt_; }
  void Inject(FaultKind kind) override;
  void ClearFaults() override;
  std::optional<model::Pose> PartPose(std::string_view part) const override;
  bool PartWaiting(std::string_view part) const override;
  bool PartHandled(std::string_view part) const override;
  std::optional<model::Pose> recognized() const override { return recognized_; }
  SimStats stats() const;

 private:
  enum class Mode { kIdle, kMove, kForce, kScrew, kTimed, kStop };
  int PartIndex(std::string_view name) const;
  void SetTcp(const model::Pose& p);
  void ForceStep(double t);
  void ScrewStep();
  void StopStep();
  void UpdateSensors(double t);
  StepResult Completion(double t);
  std::string FinishTimed();
  std::string Grip(bool close);
  bool InFeeder(size_t part, bool in_world) const;
  static model::Pose FeederPose(const model::Pose& pose);
  double SeatTravel() const;
  /// How far the TCP is outside \p part's mesh's bounding box (0 inside; +inf without a mesh).
  double TcpOutsideBox(int part) const;
  /// The first hole of another part that a shaft of \p part is aligned with and reaches into:
  /// the two cylinders and how deep the shaft's end is past the hole's entry.
  struct Mate {
    const Cylinder* shaft = nullptr;
    const Cylinder* hole = nullptr;
    double depth = 0;
  };
  std::optional<Mate> ShaftInHole(int part) const;
  void Drop(int part);
  void AddTable(int body, ContactResult* result) const;
  int ScrewAtBit() const;
  bool InHole(int screw) const;
  double Gaussian();
  static std::string Str(const Activity& a, const char* key);
  static double Num(const Activity& a, const char* key, double fallback);

  const Bundle& bundle_;
  SimOptions options_;
  SimConstants k_;
  double dt_;
  ContactModel contact_;
  std::vector<model::Pose> part_pose_;
  std::vector<bool> missing_;
  int held_ = -1;
  std::vector<bool> in_feeder_;  // see InFeeder
  std::vector<int> steadied_;    // parts another hand holds in place (Activity::hand)
  std::vector<bool> handled_;    // held or driven by the robot at some time
  model::Pose grip_;             // the held part in the TCP frame
  Sensors s_;
  size_t cycles_ = 0;

  Mode mode_ = Mode::kIdle;
  Activity act_;
  bool act_done_ = false;
  double act_start_ = 0;
  model::Vec3 start_position_ = model::Vec3::Zero();
  model::Vec3 vel_ = model::Vec3::Zero();
  std::optional<model::Pose> goal_;
  PathMove move_;
  bool guarded_ = false;
  double threshold_ = 0;
  model::Vec3 axis_ = model::Vec3::UnitZ();  // guarded: the force axis; force skills: task z
  model::Pose task_frame_;
  double f_des_ = 0, damping_ = 0, dither_amp_ = 0, dither_freq_ = 0, length_ = 0;
  double timeout_ = 0, max_force_ = 0;
  ContactResult contact_result_;
  // cylinder_insert with the part in a bore: the part trails its rigid grasp by lag_ along the
  // insertion axis (the fingers' compliance), and sticks or slips (SlipStep).
  bool compliant_ = false;
  double lag_ = 0;
  void SlipStep();
  void EndCompliance();
  Vec3 contact_dither_ = Vec3::Zero();  // the tool's dither torque this cycle (cell frame)
  std::pair<double, double> AxialLoad(double lag, bool record);
  ContactResult slip_contact_;  // SlipStep's contacts where the part is this cycle
  bool slip_fresh_ = false;
  double seated_since_ = -1;  // cylinder_insert: when the force came within seat_band
  // Screwing.
  double screw_angle_ = 0, screw_speed_ = 0, seat_angle_ = -1, seat_travel_ = 0, pitch_ = 0;
  double travelled_ = 0;
  // The tool carries held_ without gripping it: the bit a screw, a press the part it pushes.
  bool driven_ = false;
  bool screw_in_hole_ = false;  // the screw's tip is in a hole, so its thread bites
  bool table_contact_ = false;
  int tool_ = -1;             // the tool's body in the contact model (after the parts)
  std::string tool_touches_;  // the part the gripper or wrist touches this cycle, "" when none
  // Timed activities (gripper, tool change, recognize).
  double timed_end_ = 0;
  // Faults.
  double phantom_until_ = -1, spike_until_ = -1;
  bool dropout_ = false, gripper_fail_ = false;
  std::optional<model::Pose> recognized_;
  std::mt19937_64 rng_;
};

}  // namespace tcc::runtime
