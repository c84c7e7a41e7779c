// PlanTransfers: the cell step by step. Each instance's state machine is followed along its
// nominal path (the first exit of each state that does not end in a failure, through nested
// blocks), so the tool's pose is the goal of the last move, a closing gripper takes the task's
// part where it is and an opening one leaves it (at its assembled pose, for an assembly task).
// Every state marked `transfer` on that path is planned from the tool's pose to its goal with
// the gripper, the wrist and the part held, against every other part where it is then.
#include "tcc/motion/transfers.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <tuple>

#include "tcc/collision/collision_mesh.h"
#include "tcc/collision/penetration.h"
#include "tcc/support/number_format.h"
#include "tcc/support/strings.h"

namespace tcc::motion {

namespace {

using model::Pose;

// Below the table by less than this (m) is on it (a part set down on the table).
constexpr double kTableTolerance = 1e-4;

std::string Mm(double metres) { return LengthMm(metres); }

std::string PointMm(const model::Vec3& p) { return tcc::PointMm(p.x(), p.y(), p.z()); }

// The nominal exit of a state: its first transition that does not lead to a failure.
const bundle::Transition* NominalExit(const bundle::Fsm& fsm, const std::string& from) {
  for (const bundle::Transition& t : fsm.transitions) {
    if (t.from != from || t.on == bundle::kAborted || t.on == bundle::kPreempted) continue;
    const bundle::State* to = fsm.FindState(t.to);
    if (!to) continue;
    if (to->kind == bundle::State::Kind::kFinal && to->outcome != "success") continue;
    return &t;
  }
  return nullptr;
}

// The gripper action of a transition's or an exit handler's calls: +1 close, -1 open, 0 none.
int GripperAction(const std::vector<bundle::Call>& calls) {
  int action = 0;
  for (const bundle::Call& c : calls) {
    auto a = c.args.find("action");
    if (c.call != "gripper" || a == c.args.end()) continue;
    action = a->second.text == "close" ? 1 : a->second.text == "open" ? -1 : action;
  }
  return action;
}

const model::Mesh* MeshOf(const model::Project& project, const model::Part& part) {
  if (!part.mesh || part.mesh->mesh_index < 0) return nullptr;
  return &project.meshes[part.mesh->mesh_index];
}

bool IsAssemblyTask(const model::Task& task) {
  using T = model::TaskType;
  return task.type == T::kInsert || task.type == T::kPlace || task.type == T::kScrew ||
         task.type == T::kPress;
}

// The cache keeps a prepared mesh only while someone holds it: a walk holds every mesh it may
// plan with, so that each transfer does not prepare them again.
using Prepared = std::vector<std::shared_ptr<const collision::CollisionMesh>>;
Prepared Prepare(const model::Project& project) {
  Prepared out;
  for (const model::Part& p : project.parts) {
    if (const model::Mesh* m = MeshOf(project, p))
      out.push_back(collision::MeshCache::Shared().Get(*m));
  }
  const ToolVolumes& tool = DefaultToolVolumes();
  out.push_back(collision::MeshCache::Shared().Get(tool.gripper));
  out.push_back(collision::MeshCache::Shared().Get(tool.wrist));
  return out;
}

class Walker {
 public:
  Walker(const model::Project& project, const TransferOptions& options, DiagnosticEngine& diags)
      : project_(project), options_(options), diags_(diags), tcp_(options.home) {
    for (const model::Part& p : project.parts) {
      poses_.push_back(p.start ? *p.start : p.pose);
      // A part that is not fixed and has no `start:` is nowhere tcc knows of until it is
      // assembled (its assembled pose stands in for where it is picked): not an obstacle.
      present_.push_back(p.fixed || p.start.has_value());
    }
  }

  void Instance(model::TaskInstance& inst, int step, int steps) {
    const model::Task* task =
        inst.task.empty() ? nullptr : &project_.tasks[project_.FindTask(inst.task)];
    int part = task && task->moving.valid() ? task->moving.part_index : -1;
    // A human's task, or one the other arm does (`hand` other than 0: it holds a part where
    // it is, as tcc-run's one moving arm assumes): the tool does not move.
    const model::ResolvedParam* hand = inst.Find("hand");
    const bool other_arm = hand && hand->value &&
                           hand->value->type.kind == model::ValueKind::kInt && hand->value->i != 0;
    if (options_.by_human.count(inst.path) || other_arm || !inst.fsm) {
      if (part >= 0 && task && IsAssemblyTask(*task)) Put(part, project_.parts[part].pose);
      return;
    }
    task_reported_ = false;
    part_ = part;
    target_ = task && task->target && task->target->valid() ? task->target->part_index : -1;
    Walk(inst, *inst.fsm, task, step, steps, 0);
    // An assembly task leaves its part assembled and not held, whatever its state machine
    // says (a press closes the gripper on the part and retracts); a hold keeps its part.
    if (part >= 0 && task && IsAssemblyTask(*task)) {
      Put(part, project_.parts[part].pose);
      if (held_ == part) held_ = -1;
    }
  }

  std::vector<Transfer> take() { return std::move(transfers_); }

  // Follows \p fsm's nominal path; a block's nested state machine is its activity.
  void Walk(model::TaskInstance& inst, bundle::Fsm& fsm, const model::Task* task, int step,
            int steps, int depth) {
    const int part = part_;
    std::string state = fsm.initial;
    // A state machine's nominal path visits each state once; the bound stops a loop.
    for (size_t n = 0; n <= fsm.states.size() && !state.empty(); ++n) {
      bundle::State* s = nullptr;
      for (bundle::State& x : fsm.states) {
        if (x.name == state) s = &x;
      }
      if (!s || s->kind == bundle::State::Kind::kFinal) break;
      if (s->kind == bundle::State::Kind::kSkill) Activity(inst, *s, step, steps);
      if (s->kind == bundle::State::Kind::kBlock && s->fsm && depth < 16)
        Walk(inst, *s->fsm, task, step, steps, depth + 1);
      const bundle::Transition* exit = NominalExit(fsm, s->name);
      if (!exit) break;
      // The exit handler's calls run before the transition's.
      int g = GripperAction(s->exit_calls);
      if (int t = GripperAction(exit->calls)) g = t;
      if (g > 0 && part >= 0 && held_ < 0) {
        held_ = part;
        grip_ = tcp_.Inverse() * poses_[part];
        // Taken where the tool's pose is known only at run time: how it holds the part is
        // not known, so the part is not part of the moving body.
        grip_known_ = tcp_known_;
      } else if (g < 0 && held_ >= 0) {
        Put(held_, task && IsAssemblyTask(*task) && held_ == part ? project_.parts[held_].pose
                   : grip_known_ && tcp_known_                    ? tcp_ * grip_
                                                                  : project_.parts[held_].pose);
        held_ = -1;
      }
      state = exit->to;
    }
  }
  void Place(int part, const Pose& pose) { Put(part, pose); }
  void SetTool(const Pose& tcp) { tcp_ = tcp; }
  const Pose& tool() const { return tcp_; }

 private:
  std::optional<Pose> Goal(const bundle::State& s) const {
    auto it = s.config.find("goal");
    if (it == s.config.end() || !it->second.constant ||
        it->second.constant->type.kind != model::ValueKind::kPose)
      return std::nullopt;
    return it->second.constant->pose;
  }

  void Activity(const model::TaskInstance& inst, bundle::State& s, int step, int steps) {
    const bool move = s.skill == "move_cartesian" || s.skill == "guarded_cartesian";
    if (!move) return;
    std::optional<Pose> goal = Goal(s);
    if (s.transfer && s.skill == "move_cartesian") {
      Transfer& t = transfers_.emplace_back();
      t.task = inst.path;
      t.state = s.name;
      t.step = step;
      if (held_ >= 0) t.part = project_.parts[held_].name;
      if (task_reported_) {
        // A transfer of this task already failed: the rest would start from where the tool
        // never gets.
      } else if (!goal || !tcp_known_) {
        diags_
            .Report(Severity::kNote, DiagCode::kTransferNotPlanned, inst.loc,
                    "the transfer '" + s.name + "' of task '" + inst.path +
                        "' is not planned: where it " + (goal ? "starts" : "goes") +
                        " is known only at run time, so it moves in a straight line")
            .notes.push_back({s.loc, "the state '" + s.name + "' is a transfer here"});
      } else {
        t.planned = true;
        t.problem = Problem(*goal);
        t.path = PlanTransfer(t.problem, options_.planner);
        Report(inst, s, t, steps);
        if (t.path.status == TransferPath::Status::kFound && t.path.poses.size() > 2)
          s.via.assign(t.path.poses.begin() + 1, t.path.poses.end() - 1);
      }
    }
    if (goal && !s.transfer) {
      CheckAboveTable(inst, s, *goal);
      if (tcp_known_ && !reported_) CheckStraight(inst, s, *goal, step, steps, part_, target_);
    }
    if (goal) {
      tcp_ = *goal;
      tcp_known_ = true;
    } else {
      tcp_known_ = false;
    }
  }

  // A move that is not a transfer (into contact, out of it) may touch the table, not go under.
  void CheckAboveTable(const model::TaskInstance& inst, const bundle::State& s, const Pose& goal) {
    reported_ = false;
    TransferProblem p = Problem(goal);
    const double table = project_.cell.table_height;
    const double bottom = BodyBottom(p.body, goal);
    if (bottom >= table - kTableTolerance) return;
    reported_ = true;
    if (task_reported_) return;  // one finding per task: the first
    task_reported_ = true;
    Diagnostic& d = diags_.Report(
        DiagCode::kTransferEndBlocked, inst.loc,
        "the move '" + s.name + "' of task '" + inst.path + "' ends with " +
            (held_ >= 0 && grip_known_ ? "the gripper or '" + project_.parts[held_].name + "'"
                                       : "the gripper") +
            " " + Mm(table - bottom) + " below the table: the tool goes to " +
            PointMm(goal.position));
    d.notes.push_back({s.loc, "the state '" + s.name + "' is here"});
    TableNote(d);
  }

  // ", reaching 97 mm below the table" when the body at \p tool is under it.
  std::string Under(const Pose& tool) const {
    const double table = project_.cell.table_height;
    const double bottom = BodyBottom(Problem(tool).body, tool);
    if (bottom >= table - kTableTolerance) return "";
    return ", reaching " + Mm(table - bottom) + " below the table";
  }

  // A move between two clear poses that is not a transfer (from above the place down to
  // the approach): the straight line must stay clear, as a transfer's would.
  void CheckStraight(const model::TaskInstance& inst, const bundle::State& s, const Pose& goal,
                     int step, int steps, int part, int target) {
    std::vector<std::string> hits;
    StraightMove m = CheckStraightMove(Problem(goal), options_.planner, &hits);
    if (m == StraightMove::kNotChecked) {
      // Into or out of the contact it is for: without the parts it touches there (the task's
      // part and target, what the held part touches where it is assembled), nothing may be
      // crossed on the way.
      std::set<int> exempt = {part, target};
      if (held_ >= 0) {
        for (int c : AssembledContacts(held_)) exempt.insert(c);
      }
      TransferProblem p = Problem(goal);
      std::vector<Obstacle> kept;
      for (const Obstacle& o : p.obstacles) {
        if (!exempt.count(project_.FindPart(o.name))) kept.push_back(o);
      }
      p.obstacles = std::move(kept);
      hits = ContactMoveHits(std::move(p));
      if (hits.empty()) return;
    } else if (m == StraightMove::kFree) {
      return;
    }
    reported_ = true;
    if (task_reported_) return;  // one finding per task: the first
    task_reported_ = true;
    std::vector<std::string> quoted;
    for (const std::string& b : hits) quoted.push_back(b == "the table" ? b : "'" + b + "'");
    std::string what = held_ >= 0 && grip_known_ ? "carrying '" + project_.parts[held_].name + "'"
                                                 : "the empty gripper";
    Diagnostic& d =
        diags_.Report(DiagCode::kTransferEndBlocked, inst.loc,
                      "the move '" + s.name + "' of task '" + inst.path + "' (step " +
                          std::to_string(step) + " of " + std::to_string(steps) + ", " + what +
                          ") runs into " + Join(quoted, ", ") + " on its straight way from " +
                          PointMm(tcp_.position) + " to " + PointMm(goal.position));
    d.notes.push_back({s.loc, "the state '" + s.name + "' is here"});
    PartNotes(d, hits);
  }

  void TableNote(Diagnostic& d) const {
    const model::Cell& cell = project_.cell;
    if (cell.table_loc.valid()) {
      d.notes.push_back({cell.table_loc, "the table's height is given here"});
    } else if (cell.loc.valid()) {
      d.notes.push_back(
          {cell.loc, "the cell gives no 'table: {height}', so the table is at z = 0"});
    } else {
      d.message += " (there is no 'cell:' with a 'table: {height}', so the table is at z = 0)";
    }
  }

  // The parts \p part touches (within 0.1 mm) where it is assembled, the others where they are.
  const std::set<int>& AssembledContacts(int part) {
    auto it = contacts_.find(part);
    if (it != contacts_.end()) return it->second;
    std::set<int>& out = contacts_[part];
    const model::Mesh* mesh = MeshOf(project_, project_.parts[part]);
    if (!mesh) return out;
    auto a = collision::MeshCache::Shared().Get(*mesh);
    collision::PlacedScratch scratch;
    for (size_t j = 0; j < project_.parts.size(); ++j) {
      const model::Mesh* other = MeshOf(project_, project_.parts[j]);
      if (static_cast<int>(j) == part || !other || !present_[j]) continue;
      auto b = collision::MeshCache::Shared().Get(*other);
      double d =
          collision::PlacedDistance(*a, project_.parts[part].pose, *b, poses_[j], 1e-4, scratch);
      if (d <= 1e-4) out.insert(static_cast<int>(j));
    }
    return out;
  }

  void Put(int part, const Pose& pose) {
    poses_[part] = pose;
    present_[part] = true;
  }

  TransferProblem Problem(const Pose& goal) const {
    TransferProblem p;
    p.start = tcp_;
    p.goal = goal;
    p.table_height = project_.cell.table_height;
    const ToolVolumes& tool = DefaultToolVolumes();
    p.body.push_back({"the gripper", &tool.gripper, Pose{}});
    p.body.push_back({"the wrist", &tool.wrist, Pose{}});
    if (held_ >= 0 && grip_known_) {
      const model::Part& part = project_.parts[held_];
      if (const model::Mesh* m = MeshOf(project_, part)) p.body.push_back({part.name, m, grip_});
    }
    for (size_t i = 0; i < project_.parts.size(); ++i) {
      if (static_cast<int>(i) == held_ || !present_[i]) continue;
      const model::Part& part = project_.parts[i];
      if (const model::Mesh* m = MeshOf(project_, part))
        p.obstacles.push_back({part.name, m, poses_[i]});
    }
    return p;
  }

  void Report(const model::TaskInstance& inst, const bundle::State& s, const Transfer& t,
              int steps) {
    using St = TransferPath::Status;
    const bool start_reported = reported_;
    reported_ = t.path.status == St::kGoalBlocked;
    if (t.path.status == St::kFound) return;
    // The move before ended where it should not, and said so: not again here.
    if (t.path.status == St::kStartBlocked && start_reported) return;
    if (task_reported_) return;  // one finding per task: the first
    task_reported_ = true;
    std::string what = "the transfer '" + s.name + "' of task '" + inst.path + "' (step " +
                       std::to_string(t.step) + " of " + std::to_string(steps) + ", " +
                       (t.part.empty() ? "the empty gripper" : "carrying '" + t.part + "'") + ")";
    std::vector<std::string> quoted;
    for (const std::string& b : t.path.blocking)
      quoted.push_back(b == "the table" ? b : "'" + b + "'");
    std::string blocking = quoted.empty() ? "nothing it touches" : Join(quoted, ", ");
    Diagnostic* d = nullptr;
    const Pose& end = t.path.status == St::kStartBlocked ? tcp_ : *Goal(s);
    switch (t.path.status) {
      case St::kStartBlocked:
      case St::kGoalBlocked: {
        std::string where = t.path.status == St::kStartBlocked ? "starts" : "ends";
        d = &diags_.Report(
            DiagCode::kTransferEndBlocked, inst.loc,
            what + " " + where + " in collision: with the tool at " + PointMm(end.position) + ", " +
                (t.part.empty() ? "the gripper" : "the gripper or the part") + " is within " +
                Mm(options_.planner.margin) + " of " + blocking + Under(end));
        break;
      }
      case St::kNoPath:
        d = &diags_.Report(DiagCode::kTransferImpossible, inst.loc,
                           what + " has no collision-free path from " + PointMm(tcp_.position) +
                               " to " + PointMm(end.position) + "; in the way: " + blocking);
        break;
      case St::kFound:
        return;
    }
    d->notes.push_back({s.loc, "the state '" + s.name + "' is a transfer here"});
    PartNotes(*d, t.path.blocking);
  }

  // A note at each part in the way: fixed, assembled, or still where it starts.
  void PartNotes(Diagnostic& d, const std::vector<std::string>& blocking) const {
    for (const std::string& b : blocking) {
      if (b == "the table") {
        TableNote(d);
        continue;
      }
      int i = project_.FindPart(b);
      if (i < 0) continue;
      const model::Part& part = project_.parts[i];
      bool at_start = !part.fixed && part.start && poses_[i].position == part.start->position &&
                      poses_[i].rotation.coeffs() == part.start->rotation.coeffs();
      d.notes.push_back({part.loc, "'" + b + "' is " +
                                       (part.fixed ? "fixed"
                                        : at_start ? "still where it starts"
                                                   : "assembled") +
                                       " at this step"});
    }
  }

  const model::Project& project_;
  const TransferOptions& options_;
  DiagnosticEngine& diags_;
  std::vector<Pose> poses_;    // every part where it is now
  std::vector<bool> present_;  // and whether it is there (see the constructor)
  Pose tcp_;
  bool tcp_known_ = true;
  bool reported_ = false;                  // the tool's pose was reported as blocked
  int part_ = -1, target_ = -1;            // the current task's part and target part
  std::map<int, std::set<int>> contacts_;  // AssembledContacts, by part
  bool task_reported_ = false;             // this task has a finding
  int held_ = -1;
  Pose grip_;               // the held part in the tool frame
  bool grip_known_ = true;  // grip_ is known at compile time
  std::vector<Transfer> transfers_;
  Prepared prepared_ = Prepare(project_);
};

}  // namespace

std::vector<Transfer> PlanTransfers(const model::Project& project, model::ResolvedProgram& program,
                                    const std::vector<std::string>& order,
                                    const TransferOptions& options, DiagnosticEngine& diags) {
  Walker walker(project, options, diags);
  int step = 0;
  for (const std::string& path : order) {
    ++step;
    for (model::TaskInstance& inst : program.instances) {
      if (inst.path == path) walker.Instance(inst, step, static_cast<int>(order.size()));
    }
  }
  return walker.take();
}

struct OrderFeasibility::Impl {
  const model::Project& project;
  model::ResolvedProgram program;  // a copy: the walks write paths into its states
  TransferOptions options;
  std::vector<int> instance;     // per task: its instance in `program`, or -1
  std::map<int, Pose> end_tool;  // per task: where its instance leaves the tool
  std::map<std::tuple<uint64_t, int, int>, bool> memo;
  size_t walks = 0;
  Prepared prepared = Prepare(project);

  Impl(const model::Project& p, const model::ResolvedProgram& prog, const TransferOptions& o)
      : project(p), program(prog), options(o), instance(p.tasks.size(), -1) {
    for (size_t i = 0; i < program.instances.size(); ++i) {
      const std::string& task = program.instances[i].task;
      int t = task.empty() ? -1 : project.FindTask(task);
      if (t >= 0 && instance[t] < 0) instance[t] = static_cast<int>(i);
    }
  }

  Pose EndTool(int task) {
    auto it = end_tool.find(task);
    if (it != end_tool.end()) return it->second;
    DiagnosticEngine quiet;
    Walker w(project, options, quiet);
    if (instance[task] >= 0) w.Instance(program.instances[instance[task]], 1, 1);
    return end_tool[task] = w.tool();
  }

  bool Walk(uint64_t done, int last, int next) {
    if (instance[next] < 0) return true;
    ++walks;
    DiagnosticEngine quiet;
    Walker w(project, options, quiet);
    for (size_t t = 0; t < project.tasks.size() && t < 64; ++t) {
      const model::Task& task = project.tasks[t];
      if (!(done >> t & 1) || !task.moving.valid() || !IsAssemblyTask(task)) continue;
      w.Place(task.moving.part_index, project.parts[task.moving.part_index].pose);
    }
    if (last >= 0) w.SetTool(EndTool(last));
    w.Instance(program.instances[instance[next]], 1, 1);
    return quiet.error_count() == 0;
  }
};

OrderFeasibility::OrderFeasibility(const model::Project& project,
                                   const model::ResolvedProgram& program,
                                   const TransferOptions& options)
    : impl_(std::make_unique<Impl>(project, program, options)) {}

OrderFeasibility::~OrderFeasibility() = default;

bool OrderFeasibility::Feasible(uint64_t done, int last, int next) {
  auto key = std::make_tuple(done, last, next);
  auto it = impl_->memo.find(key);
  if (it != impl_->memo.end()) return it->second;
  return impl_->memo[key] = impl_->Walk(done, last, next);
}

size_t OrderFeasibility::walks() const { return impl_->walks; }

namespace {

// The graph's tasks as positions 0..n-1 with their predecessors as bit masks over positions.
struct Dag {
  std::vector<int> task;       // position -> task index
  std::vector<uint64_t> need;  // position -> positions that must come first
  uint64_t TaskMask(uint64_t positions) const {
    uint64_t m = 0;
    for (size_t i = 0; i < task.size(); ++i)
      if (positions >> i & 1) m |= uint64_t{1} << task[i];
    return m;
  }
};

std::optional<Dag> MakeDag(const model::PrecedenceGraph& g, std::string* why) {
  if (!g.acyclic()) {
    *why = "the precedence graph has a cycle";
    return std::nullopt;
  }
  if (g.tasks.size() > 63) {
    *why = "more than 63 tasks";
    return std::nullopt;
  }
  Dag d;
  d.task = g.tasks;
  d.need.assign(d.task.size(), 0);
  for (const model::PrecedenceEdge& e : g.edges) {
    auto a = std::find(d.task.begin(), d.task.end(), e.before);
    auto b = std::find(d.task.begin(), d.task.end(), e.after);
    if (a == d.task.end() || b == d.task.end()) continue;
    d.need[b - d.task.begin()] |= uint64_t{1} << (a - d.task.begin());
  }
  for (int t : d.task) {
    if (t >= 64) {
      *why = "a task index beyond 63";
      return std::nullopt;
    }
  }
  return d;
}

}  // namespace

std::optional<uint64_t> CountFeasibleOrders(const model::PrecedenceGraph& precedence,
                                            OrderFeasibility& feasibility, size_t max_walks,
                                            std::string* why) {
  std::optional<Dag> dag = MakeDag(precedence, why);
  if (!dag) return std::nullopt;
  const size_t n = dag->task.size();
  const size_t start = feasibility.walks();
  // Orders of the set S (positions) ending with `last` (position; n for the empty set).
  std::map<std::pair<uint64_t, size_t>, uint64_t> ways{{{0, n}, 1}};
  for (size_t size = 0; size < n; ++size) {
    std::map<std::pair<uint64_t, size_t>, uint64_t> next;
    for (const auto& [key, count] : ways) {
      const auto [set, last] = key;
      for (size_t j = 0; j < n; ++j) {
        if ((set >> j & 1) || (dag->need[j] & ~set)) continue;
        int last_task = last == n ? -1 : dag->task[last];
        if (!feasibility.Feasible(dag->TaskMask(set), last_task, dag->task[j])) continue;
        if (feasibility.walks() - start > max_walks) {
          *why = "checking the transfers would take more than " + std::to_string(max_walks) +
                 " task walks";
          return std::nullopt;
        }
        next[{set | uint64_t{1} << j, j}] += count;
      }
    }
    ways = std::move(next);
  }
  uint64_t total = 0;
  for (const auto& [key, count] : ways) total += count;
  return total;
}

std::vector<int> FeasibleOrder(const model::PrecedenceGraph& precedence,
                               OrderFeasibility& feasibility, const std::vector<int>& preferred,
                               size_t max_walks) {
  std::string why;
  std::optional<Dag> dag = MakeDag(precedence, &why);
  if (!dag) return {};
  const size_t n = dag->task.size();
  // Positions in the preferred order first, then the rest in graph order.
  std::vector<size_t> rank;
  for (int t : preferred) {
    auto it = std::find(dag->task.begin(), dag->task.end(), t);
    if (it != dag->task.end()) rank.push_back(it - dag->task.begin());
  }
  for (size_t i = 0; i < n; ++i)
    if (std::find(rank.begin(), rank.end(), i) == rank.end()) rank.push_back(i);
  const size_t start = feasibility.walks();
  std::set<std::pair<uint64_t, size_t>> dead;  // (set, last) with no feasible completion
  std::vector<size_t> order;
  std::function<bool(uint64_t, size_t)> extend = [&](uint64_t set, size_t last) {
    if (order.size() == n) return true;
    if (dead.count({set, last}) || feasibility.walks() - start > max_walks) return false;
    for (size_t j : rank) {
      if ((set >> j & 1) || (dag->need[j] & ~set)) continue;
      int last_task = last == n ? -1 : dag->task[last];
      if (!feasibility.Feasible(dag->TaskMask(set), last_task, dag->task[j])) continue;
      order.push_back(j);
      if (extend(set | uint64_t{1} << j, j)) return true;
      order.pop_back();
    }
    dead.insert({set, last});
    return false;
  };
  if (!extend(0, n)) return {};
  std::vector<int> out;
  out.reserve(order.size());
  for (size_t j : order) out.push_back(dag->task[j]);
  return out;
}

}  // namespace tcc::motion
