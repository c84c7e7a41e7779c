// The robot's reach and limits (spec/format.md "Robot models"): each robot agent's model,
// then every task instance's folded state machine against the robots that may run it.
//
// Reach is a sphere of the model's `reach` around the base origin, holding the tool flange:
// a state's `goal` is the tool centre point with the tool's z axis pointing into the work, so
// the flange is `tool_length` back along -z; a task frame (`task_frame`, `station`) points
// out of the surface towards the tool, so the flange is `tool_length` along its +z. It is an
// outer bound: a target inside the sphere may still be out of the arm's joint limits.
#include "tcc/resolve/robot_limits.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "tcc/support/number_format.h"
#include "tcc/support/strings.h"

namespace tcc::resolve {

namespace {

using model::Agent;
using model::RobotModel;

// Below the table by less than this (m) is on it: a part's frame lying on the table.
constexpr double kTableTolerance = 1e-6;
// Over a limit by less than this fraction is at it (rounding of folded values).
constexpr double kLimitTolerance = 1e-9;

std::string Mm(double metres) { return LengthMm(metres); }

std::string Num(double v) { return FormatSignificant(TidyNumber(v), 4); }

std::string PointMm(const model::Vec3& p) { return tcc::PointMm(p.x(), p.y(), p.z()); }

std::string ModelNames(const model::Project& project) {
  std::vector<std::string> names;
  for (const RobotModel& r : project.robots) names.push_back(r.name);
  return Join(names, ", ");
}

// What a robot agent is called in messages: "robot 'arm' (UR5e)".
std::string RobotName(const Agent& a) {
  return "robot " + Quote(a.name) + (a.model.empty() ? "" : " (" + a.model + ")");
}

// One violation of a limit by a state of a task instance on one robot.
struct Finding {
  DiagCode code;
  std::string state;  // the state's name; empty: the task as a whole
  std::string text;   // what is wrong, after "task 'x', state 's': "
  double excess = 0;  // how far over the limit, relative: the worst of a kind is reported
  SourceLoc loc;      // where the offending value was written, if known
  std::vector<DiagNote> notes;
};

struct Robot {
  const Agent* agent = nullptr;
  const RobotModel* model = nullptr;
};

class TaskChecker {
 public:
  TaskChecker(const model::Project& project, const model::TaskInstance& inst, const Robot& robot)
      : project_(project), inst_(inst), agent_(*robot.agent), model_(*robot.model) {}

  std::vector<Finding> Run() {
    if (inst_.fsm) Fsm(*inst_.fsm, "");
    Payload();
    return std::move(findings_);
  }

 private:
  void Fsm(const bundle::Fsm& fsm, const std::string& prefix) {
    for (const bundle::State& s : fsm.states) {
      std::string name = prefix + s.name;
      if (s.kind == bundle::State::Kind::kBlock && s.fsm) Fsm(*s.fsm, name + "/");
      if (s.kind != bundle::State::Kind::kSkill) continue;
      const model::AtomicSkill* atomic = project_.FindAtomicSkill(s.skill);
      bool force_controlled = atomic && std::find(atomic->inputs.begin(), atomic->inputs.end(),
                                                  "wrench") != atomic->inputs.end();
      for (const auto& [key, v] : s.config) Config(name, key, v, force_controlled);
    }
    // A reconfiguration sets the next state's values: check them as that state's.
    for (const bundle::Transition& t : fsm.transitions) {
      const bundle::State* to = fsm.FindState(t.to);
      const model::AtomicSkill* atomic = to && to->kind == bundle::State::Kind::kSkill
                                             ? project_.FindAtomicSkill(to->skill)
                                             : nullptr;
      bool force_controlled = atomic && std::find(atomic->inputs.begin(), atomic->inputs.end(),
                                                  "wrench") != atomic->inputs.end();
      for (const auto& [key, v] : t.configure) Config(prefix + t.to, key, v, force_controlled);
    }
  }

  void Config(const std::string& state, const std::string& key, const bundle::BValue& v,
              bool force_controlled) {
    if (!v.constant) return;  // a run-time value: the runner checks it
    const model::Value& c = *v.constant;
    if (c.type.kind == model::ValueKind::kPose) {
      Target(state, key, c.pose);
      return;
    }
    if (c.type.kind != model::ValueKind::kScalar) return;
    if (c.type.dim == model::dim::kVelocity && model_.tcp_speed) {
      Limit(DiagCode::kSpeedOverLimit, state, key, c.s, *model_.tcp_speed, "m/s", "tool speed");
    } else if (c.type.dim == model::dim::kAcceleration && model_.tcp_acceleration) {
      Limit(DiagCode::kAccelerationOverLimit, state, key, c.s, *model_.tcp_acceleration, "m/s^2",
            "tool acceleration");
    } else if (c.type.dim == model::dim::kForce && force_controlled && model_.force) {
      Limit(DiagCode::kForceOverLimit, state, key, std::abs(c.s), *model_.force, "N",
            "force limit");
    }
  }

  void Limit(DiagCode code, const std::string& state, const std::string& key, double value,
             double limit, const char* unit, const char* what) {
    if (value <= limit * (1 + kLimitTolerance)) return;
    Finding f;
    f.code = code;
    f.state = state;
    f.text = Quote(key) + " is " + Num(value) + " " + unit + ", over the " + what + " of " +
             RobotName(agent_) + ", " + Num(limit) + " " + unit;
    f.excess = value / limit - 1;
    f.loc = ValueSource(value);
    f.notes.push_back({model_.loc, std::string("the ") + what + " of " + Quote(model_.name) +
                                       " is " + Num(limit) + " " + unit + " here"});
    findings_.push_back(std::move(f));
  }

  // Where a folded value was written: the instance's parameter of the same value, when the
  // user gave it (explicitly or through a flow parameter).
  SourceLoc ValueSource(double value) const {
    for (const model::ResolvedParam& p : inst_.params) {
      if (p.state != model::ResolvedParam::State::kValue || !p.value || !p.loc.valid()) continue;
      if (p.source != "explicit" && p.source.rfind("flow:", 0) != 0) continue;
      if (p.value->type.kind != model::ValueKind::kScalar) continue;
      double s = std::abs(p.value->s);
      if (std::abs(s - value) <= 1e-9 * std::max(1.0, value)) return p.loc;
    }
    return {};
  }

  void Target(const std::string& state, const std::string& key, const model::Pose& pose) {
    const model::Vec3 z = pose.rotation * model::Vec3::UnitZ();
    // A goal is the tool centre point, its z into the work; other frames point out of it.
    const bool tcp = key == "goal";
    const model::Vec3 flange = pose.position + (tcp ? -1.0 : 1.0) * agent_.tool_length * z;
    const model::Vec3 base = agent_.base.position;
    if (model_.reach) {
      double d = (flange - base).norm();
      if (d > *model_.reach * (1 + kLimitTolerance)) {
        Finding f;
        f.code = DiagCode::kOutOfReach;
        f.state = state;
        std::string where = agent_.tool_length > 0
                                ? "with the " + Mm(agent_.tool_length) + " tool its flange is "
                                : "it is ";
        f.text = "the " + key + " at " + PointMm(pose.position) + " is out of reach: " + where +
                 Mm(d) + " from the base of " + RobotName(agent_) + ", whose reach is " +
                 Mm(*model_.reach);
        f.excess = d / *model_.reach - 1;
        f.notes.push_back({agent_.base_loc.valid() ? agent_.base_loc : agent_.loc,
                           Quote(agent_.name) + " has its base at " + PointMm(base) +
                               (agent_.base_loc.valid() ? "" : " (no 'base:': the cell origin)")});
        findings_.push_back(std::move(f));
      }
    }
    const double table = project_.cell.table_height;
    if (pose.position.z() < table - kTableTolerance) {
      Finding f;
      f.code = DiagCode::kBelowTable;
      f.state = state;
      f.text = "the " + key + " at " + PointMm(pose.position) + " is " +
               Mm(table - pose.position.z()) + " below the table (z = " + Mm(table) + ")";
      f.excess = table - pose.position.z();
      const model::Cell& cell = project_.cell;
      if (cell.table_loc.valid()) {
        f.notes.push_back({cell.table_loc, "the table's height is given here"});
      } else {
        f.notes.push_back({cell.loc.valid() ? cell.loc : agent_.loc,
                           "the cell gives no 'table: {height}', so the table is at z = 0"});
      }
      findings_.push_back(std::move(f));
    }
  }

  // The part the task carries, against the payload.
  void Payload() {
    if (!model_.payload || inst_.task.empty()) return;
    int ti = project_.FindTask(inst_.task);
    if (ti < 0) return;
    const model::Task& task = project_.tasks[ti];
    using T = model::TaskType;
    if (task.type != T::kInsert && task.type != T::kPlace && task.type != T::kScrew &&
        task.type != T::kPickAndPlace && task.type != T::kHold)
      return;
    if (!task.moving.valid()) return;
    const model::Part& part = project_.parts[task.moving.part_index];
    std::optional<double> mass = PartMass(project_, part);
    if (!mass || *mass <= *model_.payload * (1 + kLimitTolerance)) return;
    Finding f;
    f.code = DiagCode::kPayloadExceeded;
    f.state = GraspedIn();
    f.text = "part " + Quote(part.name) + " weighs " + Num(*mass) +
             " kg, more than the payload of " + RobotName(agent_) + ", " + Num(*model_.payload) +
             " kg";
    f.excess = *mass / *model_.payload - 1;
    if (part.mass_loc.valid()) {
      f.notes.push_back({part.mass_loc, "the mass of " + Quote(part.name) + " is given here"});
    } else {
      f.notes.push_back({part.material_loc.valid() ? part.material_loc : part.loc,
                         "the mass of " + Quote(part.name) + " is its CAD volume " +
                             Num(part.cad.volume * 1e6) + " cm^3 times the density of " +
                             Quote(part.material) + " (give 'mass:' if that is wrong)"});
    }
    f.notes.push_back({model_.loc, "the payload of " + Quote(model_.name) + " is " +
                                       Num(*model_.payload) + " kg here"});
    findings_.push_back(std::move(f));
  }

  // The state the part is first carried in: the one entered when the gripper closes.
  std::string GraspedIn() const {
    if (!inst_.fsm) return "";
    for (const bundle::Transition& t : inst_.fsm->transitions) {
      for (const bundle::Call& c : t.calls) {
        auto a = c.args.find("action");
        if (c.call == "gripper" && a != c.args.end() && a->second.text == "close") return t.to;
      }
    }
    return "";
  }

  const model::Project& project_;
  const model::TaskInstance& inst_;
  const Agent& agent_;
  const RobotModel& model_;
  std::vector<Finding> findings_;
};

// The robots that may run an instance; empty `complete` means one of them has no model, so
// nothing can be concluded.
std::vector<Robot> Candidates(const model::Project& project, const model::Task* task,
                              bool* complete) {
  std::vector<Robot> out;
  *complete = true;
  for (const Agent& a : project.cell.agents) {
    if (a.kind != Agent::Kind::kRobot) continue;
    if (task) {
      if (!task->agent.empty() && task->agent != a.name) continue;
      std::string type(model::TaskTypeName(task->type));
      if (!a.can.empty() && std::find(a.can.begin(), a.can.end(), type) == a.can.end()) continue;
    }
    const RobotModel* m = a.model.empty() ? nullptr : project.FindRobot(a.model);
    if (!m) {
      *complete = false;
      continue;
    }
    out.push_back({&a, m});
  }
  return out;
}

void Report(const model::TaskInstance& inst, const Robot& robot, std::vector<Finding> findings,
            DiagnosticEngine& diags) {
  // One error per kind: the worst state, naming the other states that break the same limit.
  std::map<DiagCode, std::vector<Finding>> by_code;
  for (Finding& f : findings) by_code[f.code].push_back(std::move(f));
  for (auto& [code, list] : by_code) {
    std::stable_sort(list.begin(), list.end(),
                     [](const Finding& a, const Finding& b) { return a.excess > b.excess; });
    const Finding& worst = list.front();
    std::vector<std::string> others;
    for (size_t i = 1; i < list.size(); ++i) {
      std::string q = Quote(list[i].state);
      if (!list[i].state.empty() && list[i].state != worst.state &&
          std::find(others.begin(), others.end(), q) == others.end())
        others.push_back(q);
    }
    std::string msg = "task " + Quote(inst.path) +
                      (worst.state.empty() ? "" : ", state " + Quote(worst.state)) + ": " +
                      worst.text;
    if (!others.empty()) msg += " (also in " + Join(others, ", ") + ")";
    SourceLoc loc = worst.loc.valid() ? worst.loc : inst.loc;
    Diagnostic& d = diags.Report(code, loc, msg);
    d.notes = worst.notes;
    d.notes.push_back({robot.agent->loc, Quote(robot.agent->name) + " is defined here"});
  }
}

}  // namespace

bool CheckRobotModels(const model::Project& project, DiagnosticEngine& diags) {
  bool ok = true;
  for (const Agent& a : project.cell.agents) {
    if (a.kind != Agent::Kind::kRobot) continue;
    if (a.model.empty()) {
      diags.Report(DiagCode::kRobotLimitsUnchecked, a.loc,
                   "the reach and limits of robot " + Quote(a.name) +
                       " are not checked: give it a 'model:'" +
                       (project.robots.empty() ? "" : " (" + ModelNames(project) + ")") +
                       " and a 'base:'");
      continue;
    }
    if (project.FindRobot(a.model)) continue;
    std::vector<std::string> names;
    for (const RobotModel& r : project.robots) names.push_back(r.name);
    std::string guess = ClosestMatch(a.model, names);
    if (guess.empty()) {
      // Case slips ("ur5e") are far from the name in edit distance.
      for (const std::string& n : names) {
        if (n.size() == a.model.size() &&
            std::equal(n.begin(), n.end(), a.model.begin(), [](char x, char y) {
              return std::tolower(static_cast<unsigned char>(x)) ==
                     std::tolower(static_cast<unsigned char>(y));
            }))
          guess = n;
      }
    }
    Diagnostic& d =
        diags.Report(DiagCode::kUnknownRobotModel, a.model_loc,
                     "robot " + Quote(a.name) + " names unknown robot model " + Quote(a.model) +
                         (names.empty() ? "; no robot models are defined (--no-std "
                                          "leaves out the standard library's)"
                                        : " (models: " + Join(names, ", ") + ")") +
                         (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
    if (!guess.empty()) d.fix = FixHint{a.model_loc, guess};
    ok = false;
  }
  return ok;
}

std::optional<double> PartMass(const model::Project& project, const model::Part& part) {
  if (part.mass) return part.mass;
  if (!part.cad.present || !(part.cad.volume > 0) || part.material.empty()) return std::nullopt;
  const model::Table* t = project.FindTable("material_density");
  if (!t) return std::nullopt;
  const model::TableRow* row = t->FindRow(part.material);
  if (!row) return std::nullopt;
  auto it = row->values.find("density");
  if (it == row->values.end()) return std::nullopt;
  return part.cad.volume * it->second;
}

void CheckRobotLimits(const model::Project& project, const model::ResolvedProgram& program,
                      DiagnosticEngine& diags) {
  for (const model::TaskInstance& inst : program.instances) {
    const model::Task* task = nullptr;
    if (!inst.task.empty()) {
      int ti = project.FindTask(inst.task);
      if (ti >= 0) task = &project.tasks[ti];
    }
    bool complete = true;
    std::vector<Robot> robots = Candidates(project, task, &complete);
    if (!complete || robots.empty()) continue;
    std::vector<std::vector<Finding>> per_robot;
    bool someone_can = false;
    for (const Robot& r : robots) {
      per_robot.push_back(TaskChecker(project, inst, r).Run());
      if (per_robot.back().empty()) someone_can = true;
    }
    if (someone_can) continue;
    for (size_t i = 0; i < robots.size(); ++i) Report(inst, robots[i], per_robot[i], diags);
  }
}

}  // namespace tcc::resolve
