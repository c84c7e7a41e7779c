// The interface the executor drives: a simulated cell (sim.h) or a robot controller
// (ur_backend.h). One call of Step() is one control cycle; everything is on one clock.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tcc/model/pose.h"
#include "tcc/model/value.h"

namespace tcc::runtime {

/// What the robot and its sensors report after each control cycle.
struct Sensors {
  double time = 0;  // s since the start of the run
  model::Pose tcp;  // the tool centre point in the cell frame
  model::Vec3 velocity = model::Vec3::Zero();
  /// The wrench the tool exerts on its surroundings, in the cell frame, about the TCP (pushing
  /// down on a surface gives a negative Fz, as in seed 001 Fig. 7).
  model::Vec3 force = model::Vec3::Zero(), torque = model::Vec3::Zero();
  bool wrench_valid = true;  // false while the force/torque sensor delivers no data
  bool collision = false;    // contact outside the expected contact
  std::string collision_with;
  bool in_contact = false;  // any contact of the held part
  bool force_mode = false;
  bool moving = false;
  double goal_distance = 0;      // distance of the TCP from the current motion goal (m)
  std::string gripper = "open";  // open, closed, failed
  std::string holding;           // the part held, "" when none
  std::string tool;              // the mounted tool, "" when none
};

/// The activity of a state: an atomic skill with its evaluated configuration (SI).
struct Activity {
  std::string skill;
  std::map<std::string, model::Value> config;
  std::string task, part, target;  // the task instance and its part and target part
  std::string path;                // the state's path, for messages
  /// The arm (the task's int parameter `hand`, 0 without one). The simulator has one moving
  /// arm: a part that another hand grips is held where it is (a second hand steadying it).
  long hand = 0;
  /// move_cartesian: the planned path's tool poses before the goal (bundle::State::via).
  std::vector<model::Pose> via;
};

enum class FaultKind {
  kTimeout,
  kCollision,
  kForceSpike,
  kSensorDropout,
  kGripperFail,
  kUserAbort
};
std::string_view FaultKindName(FaultKind kind);
bool ParseFaultKind(std::string_view text, FaultKind* kind);

/// The result of handing a whole compiled program to a controller that runs it by itself.
struct ProgramResult {
  bool ok = false;
  std::string message;  // what happened, for the user ("sent 2,345 bytes to ...")
  size_t bytes_sent = 0;
};

/// Whether Backend::Begin started the activity. Started or rejected is a closed set, so it is
/// an enum (it was an error text that was empty on success); the error itself is free text.
struct BeginResult {
  enum class Kind { kStarted, kRejected };
  Kind kind = Kind::kStarted;
  std::string error;  // kRejected: why, for the user

  static BeginResult Started() { return {}; }
  static BeginResult Rejected(std::string error) { return {Kind::kRejected, std::move(error)}; }
  bool started() const { return kind == Kind::kStarted; }
};

/// What one control cycle did to the current activity. Running or ended is a closed set, so it
/// is an enum (it was an outcome that was empty while running). The outcome an activity ends on
/// stays a string: it is one of the outcomes its atomic skill declares
/// (spec/std/skills/atomic.yaml), and the user's transitions name it as their event, like any
/// user-defined outcome.
struct StepResult {
  enum class Kind { kRunning, kEnded };
  Kind kind = Kind::kRunning;
  std::string outcome;  // kEnded: the outcome, never empty

  static StepResult Running() { return {}; }
  static StepResult Ended(std::string outcome) { return {Kind::kEnded, std::move(outcome)}; }
  bool running() const { return kind == Kind::kRunning; }
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string name() const = 0;

  /// True for a controller that runs the compiled program by itself (a UR robot running the
  /// bundle's URScript): the executor then calls RunProgram instead of driving each state.
  virtual bool runs_programs() const { return false; }
  virtual ProgramResult RunProgram() { return {}; }

  /// Starts an activity. A rejected one ends the state on `aborted`, with the error.
  virtual BeginResult Begin(const Activity& activity) = 0;
  /// One control cycle: advances the current activity (or the stop, or holding still) and the
  /// sensors. Ended, with its outcome, on the cycle the activity ends by itself; else running.
  virtual StepResult Step() = 0;
  /// The exit handler's part on the robot: decelerate to rest, end force mode, switch the
  /// tool off. Step() carries the stop on until stopped().
  virtual void BeginStop() = 0;
  virtual bool stopped() const = 0;

  virtual const Sensors& sensors() const = 0;
  /// Control period (s): 0.001 for the simulator's 1 kHz.
  virtual double dt() const = 0;

  /// Fault injection: collision, force_spike, sensor_dropout and gripper_fail act in the
  /// backend (timeout and user_abort are the executor's).
  virtual void Inject(FaultKind kind) = 0;
  /// Ends a sensor dropout (the exit handler restarts the sensor).
  virtual void ClearFaults() = 0;

  /// The current pose of a part in the cell frame, for expressions (`<part>.pose`).
  virtual std::optional<model::Pose> PartPose(std::string_view part) const = 0;
  /// A part that waits in a feeder (spec/runtime.md "Simulation"): presented to the gripper at
  /// its start pose but not yet in the cell, so not assembled whatever its pose says.
  virtual bool PartWaiting(std::string_view part) const {
    (void)part;
    return false;
  }
  /// Whether the robot has held or driven the part during the run.
  virtual bool PartHandled(std::string_view part) const {
    (void)part;
    return false;
  }
  /// The pose the last recognize activity found.
  virtual std::optional<model::Pose> recognized() const = 0;
};

}  // namespace tcc::runtime
