// The executor's post-conditions (spec/runtime.md "Goals"): a task that ended on success has
// left its part assembled, seated and tightened; a workflow that ended on success has assembled
// every part it handles. Measured on the backend's parts, so a success means the product is
// built, not that the state machines ran out.
#include <cmath>

#include "tcc/support/number_format.h"
#include "tcc/support/strings.h"

#include "executor_impl.h"
#include "goals.h"
#include "json_text.h"

namespace tcc::runtime {

namespace {

// The task types whose part ends where the product has it.
bool Assembles(const Task& task) {
  return task.type == "insert" || task.type == "place" || task.type == "press" ||
         task.type == "screw" || task.type == "pick_and_place";
}

}  // namespace

double Executor::Tolerance(const Task* task, const char* param, double fallback) {
  if (!task || !task->FindParam(param)) return fallback;
  const Task* saved = task_;
  scope_.SetTask(task);
  std::optional<model::Value> v = scope_.Param(param);
  scope_.SetTask(saved);
  std::optional<double> n = v ? v->AsNumber() : std::nullopt;
  return n && *n > 0 ? *n : fallback;
}

std::optional<Outcome> Executor::CheckTaskGoal(const Task& task) {
  std::vector<std::string> failures;
  Event e(now(), "goal");
  e.Text("task", task.name);
  if (record_.screwed) {
    e.Number("torque", record_.torque).Number("required_torque", record_.required);
    if (!record_.tightened) {
      failures.push_back("the screw was not tightened (" + FormatSignificant(record_.torque, 3) +
                         " N*m of " + FormatSignificant(record_.required, 3) + " N*m)");
    }
  }
  const Part* part = task.part.empty() ? nullptr : bundle_.FindPart(task.part);
  int last = part ? LastTaskOf(bundle_, part->name) : -1;
  bool own = last >= 0 && &bundle_.tasks[static_cast<size_t>(last)] == &task;
  bool measured = part && !part->fixed && Assembles(task) && own;
  if (measured) {
    std::optional<model::Pose> pose = backend_.PartPose(part->name);
    e.Text("part", part->name);
    if (backend_.PartWaiting(part->name)) {
      failures.push_back(Quote(part->name) + " was never taken from its feeder");
    } else if (pose) {
      const double tol = Tolerance(&task, "tolerance", kPositionTolerance);
      const double angle_tol = Tolerance(&task, "angle_tolerance", kAngleTolerance);
      PartError err = MeasurePart(*part, *pose);
      e.Number("position_error", err.position).Number("angle_error", err.angle);
      e.Number("tolerance", tol).Number("angle_tolerance", angle_tol);
      if (err.position > tol || err.angle > angle_tol) {
        failures.push_back(Quote(part->name) + " is " + DescribeError(err) +
                           " from its assembled pose (tolerance " + FormatFixed(tol * 1e3, 2) +
                           " mm, " + FormatFixed(angle_tol * 180 / std::numbers::pi, 2) + " deg)");
      }
      const Part* target = task.target.empty() ? nullptr : bundle_.FindPart(task.target);
      std::optional<model::Pose> target_pose =
          target ? backend_.PartPose(target->name) : std::nullopt;
      if (target && target_pose) {
        std::optional<double> want =
            SeatedDepth(*part, part->assembled, *target, target->assembled);
        std::optional<double> got = SeatedDepth(*part, *pose, *target, *target_pose);
        if (want) {
          e.Number("seated_depth_required", *want);
          if (got) e.Number("seated_depth", *got);
          if (!got || *got < *want - tol) {
            failures.push_back(Quote(part->name) + " is not seated in " + Quote(target->name) +
                               ": " +
                               (got ? FormatFixed(*got * 1e3, 2) + " mm deep"
                                    : std::string("it is not in the hole")) +
                               ", seated is " + FormatFixed(*want * 1e3, 2) + " mm");
          }
        }
      }
    }
  }
  e.Flag("ok", failures.empty());
  if (!failures.empty()) e.Text("reason", Join(failures, "; "));
  if (measured || record_.screwed) Emit(e);
  if (failures.empty()) return std::nullopt;
  Outcome o;
  o.name = "failure";
  o.reason = "post-condition of " + task.name + ": " + Join(failures, "; ");
  return o;
}

std::optional<std::string> Executor::CheckAssembly() {
  std::vector<std::string> failures;
  for (const Part& p : bundle_.parts) {
    if (p.fixed) continue;
    int last = LastTaskOf(bundle_, p.name);
    if (last < 0 && !backend_.PartHandled(p.name)) continue;  // the program leaves it alone
    if (backend_.PartWaiting(p.name)) {
      failures.push_back(Quote(p.name) + " is still in its feeder");
      continue;
    }
    std::optional<model::Pose> pose = backend_.PartPose(p.name);
    if (!pose) continue;  // the backend cannot see it
    const Task* task = last >= 0 ? &bundle_.tasks[static_cast<size_t>(last)] : nullptr;
    const double tol = Tolerance(task, "tolerance", kPositionTolerance);
    const double angle_tol = Tolerance(task, "angle_tolerance", kAngleTolerance);
    PartError err = MeasurePart(p, *pose);
    if (err.position > tol || err.angle > angle_tol) {
      failures.push_back(Quote(p.name) + " is " + DescribeError(err) + " from its assembled pose");
    }
  }
  if (failures.empty()) return std::nullopt;
  return "the product is not assembled: " + Join(failures, "; ");
}

}  // namespace tcc::runtime
