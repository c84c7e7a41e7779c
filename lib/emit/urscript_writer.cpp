// URScript emission: a library of helper functions (one per atomic skill), then each task
// instance's skill as a state machine over integer state ids, driven by the helpers' outcome
// codes (the index of the event in the atomic skill's `events`).
#include "tcc/emit/urscript_writer.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <set>

#include "tcc/model/bundle.h"
#include "tcc/support/strings.h"

namespace tcc::emit {

namespace {

using model::Value;

std::string Num(double x) { return FormatDouble(std::abs(x) < 1e-12 ? 0 : x); }

std::string PoseLiteral(const model::Pose& p) {
  model::Vec3 rv = p.RotationVector();
  return "p[" + Num(p.position.x()) + ", " + Num(p.position.y()) + ", " + Num(p.position.z()) +
         ", " + Num(rv.x()) + ", " + Num(rv.y()) + ", " + Num(rv.z()) + "]";
}

// The blend radius at a planned transfer's via poses (m): at most the planner's clearance.
constexpr double kTransferBlend = 0.005;

std::string Literal(const Value& v) {
  switch (v.type.kind) {
    case model::ValueKind::kBool:
      return v.b ? "True" : "False";
    case model::ValueKind::kInt:
      return std::to_string(v.i);
    case model::ValueKind::kScalar:
      return Num(v.s);
    case model::ValueKind::kVec3:
      return "[" + Num(v.v.x()) + ", " + Num(v.v.y()) + ", " + Num(v.v.z()) + "]";
    case model::ValueKind::kPose:
      return PoseLiteral(v.pose);
    case model::ValueKind::kRotation:
      return PoseLiteral(model::Pose{model::Vec3::Zero(), Eigen::Quaterniond(v.r)});
    case model::ValueKind::kString: {
      std::string out = "\"";
      for (char c : v.str) out += (c == '"' ? '\'' : c);
      return out + "\"";
    }
  }
  return "0";
}

std::string Ident(std::string s) {
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return s;
}

// The helpers: what each atomic skill does on the arm. Each returns the index of the event it
// ends on, in the order of the atomic skill's `events` (spec/std/skills/atomic.yaml).
const char* kLibrary =
    R"(  # --- tcc helpers: one per atomic skill; each returns the index of its outcome event
  global tcc_goal = p[0, 0, 0, 0, 0, 0]
  global tcc_vel = 0.1
  global tcc_acc = 0.5
  global tcc_moving = False
  thread tcc_mover():
    movel(tcc_goal, a=tcc_acc, v=tcc_vel)
    tcc_moving = False
  end
  def tcc_move(goal, v, a, timeout):
    # events: reached, collision, timeout (a protective stop ends the program on collision)
    movel(goal, a=a, v=v)
    return 0
  end
  def tcc_guarded(goal, v, a, threshold, timeout):
    # events: contact, reached, timeout
    global tcc_goal
    global tcc_vel
    global tcc_acc
    global tcc_moving
    tcc_goal = goal
    tcc_vel = v
    tcc_acc = a
    tcc_moving = True
    zero_ftsensor()
    thrd = run tcc_mover()
    t = 0
    r = 2
    while t < timeout:
      if force() > threshold:
        r = 0
        break
      end
      if not tcc_moving:
        r = 1
        break
      end
      t = t + get_steptime()
      sync()
    end
    kill thrd
    stopl(2.0)
    return r
  end
  def tcc_insert(frame, f, dither, freq, depth, timeout):
    # events: inserted, timeout, force_exceeded. Force set-point along the task frame's z,
    # compliant in x and y, dither torques about x and y (seed 001).
    # inserted: seated (within 1 mm of depth, the force within 5% of f for 0.1 s), or
    # 0.5 mm past depth with nothing stopping the part (a through hole).
    zero_ftsensor()
    start = get_actual_tcp_pose()
    t = 0
    r = 1
    seated = 0
    while t < timeout:
      tx = dither * sin(6.283185307 * freq * t)
      ty = dither * cos(6.283185307 * freq * t)
      force_mode(frame, [1, 1, 1, 1, 1, 0], [0, 0, f, tx, ty, 0], 2, [0.005, 0.005, 0.05, 0.1, 0.1, 0.1])
      d = point_dist(get_actual_tcp_pose(), start)
      if d >= depth - 0.001 and force() >= 0.95 * norm(f):
        seated = seated + get_steptime()
      else:
        seated = 0
      end
      if seated >= 0.1 or (d >= depth + 0.0005 and force() < 0.95 * norm(f)):
        r = 0
        break
      end
      if force() > 4 * norm(f):
        r = 2
        break
      end
      t = t + get_steptime()
      sync()
    end
    end_force_mode()
    stopl(1.0)
    return r
  end
  def tcc_press(frame, f, timeout):
    # events: pressed, timeout
    zero_ftsensor()
    t = 0
    r = 1
    while t < timeout:
      force_mode(frame, [0, 0, 1, 0, 0, 0], [0, 0, -f, 0, 0, 0], 2, [0.01, 0.01, 0.02, 0.1, 0.1, 0.1])
      if force() >= f:
        r = 0
        break
      end
      t = t + get_steptime()
      sync()
    end
    end_force_mode()
    stopl(1.0)
    return r
  end
  def tcc_screw(frame, torque, speed, timeout):
    # events: tightened, timeout. The screwdriver runs while its output is on; the wrench about
    # the tool axis tells when the torque is reached.
    zero_ftsensor()
    set_standard_digital_out(TCC_SCREWDRIVER_OUT, True)
    t = 0
    r = 1
    while t < timeout:
      force_mode(frame, [0, 0, 1, 0, 0, 0], [0, 0, -5, 0, 0, 0], 2, [0.01, 0.01, 0.01, 0.1, 0.1, 0.1])
      w = get_tcp_force()
      if norm(w[5]) >= torque:
        r = 0
        break
      end
      t = t + get_steptime()
      sync()
    end
    set_standard_digital_out(TCC_SCREWDRIVER_OUT, False)
    end_force_mode()
    stopl(1.0)
    return r
  end
  def tcc_gripper(close):
    # events: done, failed
    if close:
      set_standard_digital_out(TCC_GRIPPER_OPEN_OUT, False)
      set_standard_digital_out(TCC_GRIPPER_CLOSE_OUT, True)
    else:
      set_standard_digital_out(TCC_GRIPPER_CLOSE_OUT, False)
      set_standard_digital_out(TCC_GRIPPER_OPEN_OUT, True)
    end
    sleep(TCC_GRIPPER_WAIT)
    return 0
  end
  def tcc_tool_change(station):
    # events: done, failed
    movel(station, a=0.5, v=0.1)
    popup("tcc: change the tool at its station, then continue", "tcc", False, False, blocking=True)
    return 0
  end
  def tcc_ask(message):
    # events: continue, repeat, abort: the operator types the number of an answer the message
    # lists; the caller takes anything else as the dialog's default
    return request_integer_from_primary_client(message)
  end
  def tcc_unsupported(what):
    popup(what, "tcc: not available on this controller", False, True, blocking=True)
    halt
  end
)";

// Translates a residual (run-time) expression to URScript; empty when it cannot.
class ExprToUr {
 public:
  explicit ExprToUr(std::function<std::string(const std::string&)> variable)
      : variable_(std::move(variable)) {}

  std::string operator()(const model::Expr& e) {
    switch (e.kind) {
      case model::Expr::Kind::kLiteral:
        return Literal(e.value);
      case model::Expr::Kind::kVariable:
        return variable_(e.name);
      case model::Expr::Kind::kBinary: {
        std::string a = (*this)(*e.args[0]), b = (*this)(*e.args[1]);
        if (a.empty() || b.empty()) return "";
        if (e.name == "*" && e.args[0]->type.kind == model::ValueKind::kPose &&
            e.args[1]->type.kind == model::ValueKind::kPose) {
          return "pose_trans(" + a + ", " + b + ")";
        }
        bool numbers = e.args[0]->type.kind != model::ValueKind::kPose &&
                       e.args[1]->type.kind != model::ValueKind::kPose &&
                       e.args[0]->type.kind != model::ValueKind::kVec3 &&
                       e.args[1]->type.kind != model::ValueKind::kVec3;
        if (numbers)
          return "(" + a + " " +
                 (e.name == "&&"   ? "and"
                  : e.name == "||" ? "or"
                                   : e.name) +
                 " " + b + ")";
        return "";
      }
      case model::Expr::Kind::kUnary: {
        std::string a = (*this)(*e.args[0]);
        if (a.empty() || e.args[0]->type.kind == model::ValueKind::kPose) return "";
        return e.name == "!" ? "(not " + a + ")" : "(-" + a + ")";
      }
      case model::Expr::Kind::kCall: {
        if (e.name == "inv" && e.args[0]->type.kind == model::ValueKind::kPose) {
          std::string a = (*this)(*e.args[0]);
          return a.empty() ? "" : "pose_inv(" + a + ")";
        }
        if (e.name == "along_x" || e.name == "along_y" || e.name == "along_z") {
          std::string f = (*this)(*e.args[0]), d = (*this)(*e.args[1]);
          if (f.empty() || d.empty()) return "";
          std::string off = e.name == "along_x"   ? "p[" + d + ", 0, 0, 0, 0, 0]"
                            : e.name == "along_y" ? "p[0, " + d + ", 0, 0, 0, 0]"
                                                  : "p[0, 0, " + d + ", 0, 0, 0]";
          return "pose_trans(" + f + ", " + off + ")";
        }
        return "";
      }
      default:
        return "";
    }
  }

 private:
  std::function<std::string(const std::string&)> variable_;
};

class ProgramWriter {
 public:
  ProgramWriter(const UrScriptInput& in, DiagnosticEngine& diags) : in_(in), diags_(diags) {}

  std::string Write() {
    const model::Project& project = *in_.project;
    out_ = "# URScript program generated by tcc from " +
           project.entry_path.substr(project.entry_path.find_last_of('/') + 1) + " (" +
           in_.source_hash +
           ").\n# Poses are p[x, y, z, rx, ry, rz] in metres and rotation vectors; do not edit, "
           "recompile.\n";
    out_ += "def tcc_" + Ident(project.name) + "():\n";
    IoMapping();
    out_ += kLibrary;
    out_ += "  # --- flow parameters\n";
    for (const model::ResolvedFlowParam& f : in_.program->flow) {
      out_ += "  global " + FlowName(f.path) + " = " +
              (f.value ? Literal(*f.value) : DefaultLiteral(f.type)) + "\n";
    }
    std::map<std::string, const model::TaskInstance*> by_path;
    for (const auto& i : in_.program->instances) by_path[i.path] = &i;
    out_ += "  # --- the program\n";
    for (const std::string& path : in_.order) {
      auto it = by_path.find(path);
      if (it != by_path.end()) Task(*it->second);
    }
    out_ += "  textmsg(\"tcc: done\")\nend\ntcc_" + Ident(project.name) + "()\n";
    return out_;
  }

 private:
  // Digital outputs of the gripper and the screwdriver: from the cell's tool settings
  // (`settings: {close_output: 0, open_output: 1, wait: 0.5 s}`, `{run_output: 2}`).
  void IoMapping() {
    double close = 0, open = 1, wait = 0.5, run = 2;
    for (const model::Tool& t : in_.project->cell.tools) {
      auto setting = [&](const char* key, double* out) {
        if (const model::Node* n = t.settings.Find(key)) {
          double v;
          if (model::ScalarToDouble(*n, &v))
            *out = v;
          else if (n->is_scalar()) {
            model::QuantityParse q = model::ParseQuantity(n->scalar);
            if (q.ok) *out = q.quantity.value;
          }
        }
      };
      if (t.kind == "gripper") {
        setting("close_output", &close);
        setting("open_output", &open);
        setting("wait", &wait);
      } else if (t.kind == "screwdriver") {
        setting("run_output", &run);
      }
    }
    out_ += "  # --- I/O mapping (cell.tools settings)\n";
    out_ += "  TCC_GRIPPER_CLOSE_OUT = " + Num(close) + "\n  TCC_GRIPPER_OPEN_OUT = " + Num(open) +
            "\n";
    out_ += "  TCC_GRIPPER_WAIT = " + Num(wait) + "\n  TCC_SCREWDRIVER_OUT = " + Num(run) + "\n";
  }

  static std::string FlowName(const std::string& path) { return "tcc_f_" + Ident(path); }

  static std::string DefaultLiteral(const model::Type& t) {
    switch (t.kind) {
      case model::ValueKind::kPose:
        return "p[0, 0, 0, 0, 0, 0]";
      case model::ValueKind::kVec3:
        return "[0, 0, 0]";
      case model::ValueKind::kBool:
        return "False";
      case model::ValueKind::kString:
        return "\"\"";
      default:
        return "0";
    }
  }

  // An instance parameter as URScript: its value, or its run-time expression.
  std::string ParamText(const model::TaskInstance& inst, const std::string& name) {
    const model::ResolvedParam* p = inst.Find(name);
    if (!p) return "";
    if (p->state == model::ResolvedParam::State::kValue && p->value) return Literal(*p->value);
    if (p->state == model::ResolvedParam::State::kRuntime) {
      // Run-time values are flow parameters (or expressions over them).
      bool flow = false;
      for (const auto& f : in_.program->flow) flow |= f.path == p->expr;
      if (flow) return FlowName(p->expr);
    }
    return "";
  }

  // A state's configuration value as URScript: its constant, or its checked residual
  // expression (lib/resolve, task_fsm.cpp) translated; *ok turns false when that has no form.
  std::string Config(const model::TaskInstance& inst, const bundle::State& state,
                     const std::string& name, bool* ok) {
    auto it = state.config.find(name);
    if (it == state.config.end()) return "0";  // configured by a transition, or not at all
    const bundle::BValue& v = it->second;
    if (v.constant) return Literal(*v.constant);
    if (!v.expr) return "0";  // reported when the program was resolved
    ExprToUr translate([&](const std::string& n) { return ParamText(inst, n); });
    std::string t = translate(*v.expr);
    if (t.empty()) *ok = false;
    return t.empty() ? "0" : t;
  }

  // The atomic skill or command a state runs.
  static std::string CallName(const bundle::State& s) {
    switch (s.kind) {
      case bundle::State::Kind::kSkill:
        return s.skill;
      case bundle::State::Kind::kDialog:
        return "wait_user";
      case bundle::State::Kind::kCommand:
        return s.command;
      default:
        return "";
    }
  }

  // A state machine of the task, or a block's nested one inside it.
  struct Level {
    const bundle::Fsm* fsm = nullptr;
    std::string prefix;  // "" for the task's, "block/" inside a block
    const Level* parent = nullptr;
    const bundle::State* block = nullptr;  // the block whose activity this is
  };

  // URScript runs a block's nested states as states of the task's loop; its own observers and
  // conditions have no URScript form (the helpers observe only their atomic skill's monitors).
  bool HasOwnObservers(const bundle::State& s) const {
    if (!s.preconditions.empty() || !s.postconditions.empty()) return true;
    size_t atomic = 0;
    if (const model::AtomicSkill* a = in_.project->FindAtomicSkill(CallName(s))) {
      for (const model::MonitorDecl& m : a->monitors)
        atomic += m.kind != "done" && m.kind != "failed" && m.kind != "answer";
    }
    return s.monitors.size() > atomic;
  }

  void Collect(const bundle::Fsm& fsm, const std::string& prefix, const Level* parent,
               const bundle::State* block, std::vector<std::unique_ptr<Level>>* out) {
    out->push_back(std::make_unique<Level>(Level{&fsm, prefix, parent, block}));
    const Level* me = out->back().get();
    for (const bundle::State& s : fsm.states) {
      if (s.kind == bundle::State::Kind::kBlock && s.fsm && !HasOwnObservers(s) &&
          out->size() < 64) {
        Collect(*s.fsm, prefix + s.name + "/", me, &s, out);
      }
    }
  }

  static bool Expanded(const bundle::State& s, const std::map<std::string, int>& ids,
                       const Level& level) {
    return s.kind == bundle::State::Kind::kBlock && !ids.count(level.prefix + s.name);
  }

  void Task(const model::TaskInstance& inst) {
    out_ += "  textmsg(\"tcc: " + inst.path + " (" + inst.skill + ")\")\n";
    if (!inst.fsm) return;
    const bundle::Fsm& fsm = *inst.fsm;
    std::vector<std::unique_ptr<Level>> levels;
    Collect(fsm, "", nullptr, nullptr, &levels);
    // An id per state that runs (a block whose nested states run has none of its own).
    std::map<std::string, const Level*> child;  // block path -> its nested level
    for (const auto& l : levels) {
      if (l->block) child[l->parent->prefix + l->block->name] = l.get();
    }
    std::map<std::string, int> ids;
    int next = 1;
    for (const auto& l : levels) {
      for (const bundle::State& s : l->fsm->states) {
        if (s.kind == bundle::State::Kind::kBlock && child.count(l->prefix + s.name)) continue;
        ids[l->prefix + s.name] = next++;
      }
    }
    std::function<int(const Level&, const std::string&, int)> entry =
        [&](const Level& l, const std::string& name, int depth) -> int {
      auto c = child.find(l.prefix + name);
      if (c != child.end() && depth < 64)
        return entry(*c->second, c->second->fsm->initial, depth + 1);
      auto it = ids.find(l.prefix + name);
      return it == ids.end() ? 0 : it->second;
    };
    std::set<int> finals, failures;
    int success_final = 0;
    for (const bundle::State& s : fsm.states) {
      if (s.kind == bundle::State::Kind::kFinal) {
        finals.insert(ids[s.name]);
        if (s.outcome != "success") failures.insert(ids[s.name]);
        if (s.outcome == "success" && !success_final) success_final = ids[s.name];
      }
    }
    // An outcome that no transition takes ends the skill on it, a failure (spec/runtime.md, as
    // tcc-run does). Without a failure final state, one more id stands for that end: jumping to
    // an id the loop neither runs nor stops at would spin forever.
    if (!finals.empty() && failures.empty()) {
      finals.insert(next);
      failures.insert(next);
    }
    const int failure = failures.empty() ? 0 : *failures.begin();
    // Leaving a nested level on an outcome: the block's exit handler, then the block's
    // transition on it, or the enclosing block ends on it in turn.
    std::function<int(const Level&, const std::string&, std::string*, int)> leave =
        [&](const Level& l, const std::string& outcome, std::string* code, int depth) -> int {
      if (!l.parent || depth > 64) {
        return outcome == "success" && success_final ? success_final : failure;
      }
      *code += ExitCalls(*l.block, "      ");
      if (const bundle::Transition* tr = l.parent->fsm->FindTransition(l.block->name, outcome)) {
        *code += GripperCalls(tr->calls, "      ");
        return entry(*l.parent, tr->to, 0);
      }
      return leave(*l.parent, outcome, code, depth + 1);
    };
    std::string cond = "tcc_s != " + Join(Strings(finals), " and tcc_s != ");
    out_ += "  tcc_s = " + std::to_string(entry(*levels.front(), fsm.initial, 0)) + "\n";
    out_ += "  while " + (finals.empty() ? std::string("False") : cond) + ":\n";
    bool first_branch = true;
    for (const auto& lp : levels) {
      const Level& level = *lp;
      for (const bundle::State& s : level.fsm->states) {
        if (Expanded(s, ids, level)) continue;
        if (s.kind == bundle::State::Kind::kFinal && !level.parent) continue;
        const int id = ids[level.prefix + s.name];
        out_ += std::string(first_branch ? "    if" : "    elif") +
                " tcc_s == " + std::to_string(id) + ":\n";
        first_branch = false;
        std::string call = CallName(s);
        out_ += "      # " + level.prefix + s.name + (call.empty() ? "" : " (" + call + ")") + "\n";
        if (s.kind == bundle::State::Kind::kFinal) {
          // The end of a nested state machine: its block ends on the final's outcome.
          std::string code;
          int to = leave(level, s.outcome, &code, 0);
          out_ += code + "      tcc_s = " + std::to_string(to) + "\n";
          continue;
        }
        if (s.kind == bundle::State::Kind::kDecision) {
          // The decision follows the outcome of the state before it.
          out_ +=
              "      tcc_s = " + std::to_string(entry(level, s.otherwise, 0)) +
              "\n      if tcc_r == 0:\n        tcc_s = " + std::to_string(entry(level, s.then, 0)) +
              "\n      end\n";
          continue;
        }
        Call(inst, s, call);
        out_ += ExitCalls(s, "      ");
        const model::AtomicSkill* atomic = in_.project->FindAtomicSkill(call);
        std::vector<std::string> events =
            atomic ? atomic->events : std::vector<std::string>{"done"};
        if (s.kind == bundle::State::Kind::kBlock) events.clear();  // unsupported: halted
        out_ += "      tcc_s = " + std::to_string(failure) + "\n";
        for (size_t i = 0; i < events.size(); ++i) {
          const bundle::Transition* tr = level.fsm->FindTransition(s.name, events[i]);
          std::string code;
          int to = 0;
          if (tr) {
            code = GripperCalls(tr->calls, "        ");
            to = entry(level, tr->to, 0);
          } else if (level.parent) {
            std::string inner;
            to = leave(level, events[i], &inner, 0);
            for (size_t k = 0; k < inner.size();) {  // one level deeper (inside the if)
              size_t e = inner.find('\n', k);
              code += "  " + inner.substr(k, e - k + 1);
              k = e + 1;
            }
          } else {
            continue;
          }
          out_ += "      if tcc_r == " + std::to_string(i) + ":\n" + code +
                  "        tcc_s = " + std::to_string(to) + "\n      end\n";
        }
      }
    }
    if (!first_branch) out_ += "    end\n";
    out_ += "  end\n";
    if (!failures.empty()) {
      out_ += "  if tcc_s == " + Join(Strings(failures), " or tcc_s == ") + ":\n";
      out_ += "    popup(\"tcc: " + inst.path +
              " failed\", \"tcc\", False, True, blocking=True)\n    halt\n  end\n";
    }
  }

  static std::string GripperCalls(const std::vector<bundle::Call>& calls,
                                  const std::string& indent) {
    std::string out;
    for (const bundle::Call& c : calls) {
      if (c.call != "gripper") continue;
      auto action = c.args.find("action");
      bool close = action != c.args.end() && action->second.text == "close";
      out += indent + "tcc_gripper(" + (close ? "True" : "False") + ")\n";
    }
    return out;
  }

  // The exit handler: after the helper returns, however it ended (a protective stop halts the
  // program before).
  static std::string ExitCalls(const bundle::State& s, const std::string& indent) {
    std::string out;
    for (const bundle::Call& c : s.exit_calls) {
      if (c.call == "gripper") {
        out += GripperCalls({c}, indent);
      } else if (c.call == "retract") {
        auto d = c.args.find("distance");
        const double distance = d != c.args.end() ? d->second.number : 0;
        // Back along the tool's z (it points into the part), at the exit handler's speed.
        out += indent + "movel(pose_trans(get_actual_tcp_pose(), p[0, 0, " + Num(-distance) +
               ", 0, 0, 0]), a=0.5, v=0.05)\n";
      }
    }
    return out.empty() ? "" : indent + "# exit handler of " + s.name + "\n" + out;
  }

  static std::vector<std::string> Strings(const std::set<int>& s) {
    std::vector<std::string> v;
    for (int i : s) v.push_back(std::to_string(i));
    return v;
  }

  void Call(const model::TaskInstance& inst, const bundle::State& s, const std::string& name) {
    if (s.kind == bundle::State::Kind::kBlock || HasOwnObservers(s)) {
      diags_.Report(Severity::kNote, DiagCode::kStageNotAvailable, s.loc,
                    "the URScript program stops at '" + inst.path + "/" + s.name +
                        "': its own monitors and conditions have no URScript form (the bundle "
                        "runs them in tcc-run)");
      out_ += "      tcc_r = tcc_unsupported(\"observers of " + inst.path + "/" + s.name + "\")\n";
      return;
    }
    const model::AtomicSkill* a = in_.project->FindAtomicSkill(name);
    if (!a) {
      out_ += "      tcc_r = tcc_unsupported(\"command " + name + "\")\n";
      return;
    }
    bool ok = true;
    auto c = [&](const char* param) { return Config(inst, s, param, &ok); };
    std::string call;
    if (a->name == "move_cartesian" && !s.via.empty()) {
      // A planned transfer (spec/motion.md): through its via poses, blending at each by at
      // most the planner's 5 mm clearance, so the blended path keeps clear of what it avoids.
      auto goal = s.config.find("goal");
      for (size_t i = 0; i < s.via.size(); ++i) {
        // Blend by less than half the shorter neighbouring segment, so blends do not overlap.
        double shortest = kTransferBlend / 0.4;
        if (i > 0)
          shortest = std::min(shortest, (s.via[i].position - s.via[i - 1].position).norm());
        if (i + 1 < s.via.size())
          shortest = std::min(shortest, (s.via[i + 1].position - s.via[i].position).norm());
        else if (goal != s.config.end() && goal->second.constant)
          shortest =
              std::min(shortest, (goal->second.constant->pose.position - s.via[i].position).norm());
        out_ += "      movel(" + PoseLiteral(s.via[i]) + ", a=" + c("acceleration") +
                ", v=" + c("speed") + ", r=" + Num(0.4 * shortest) + ")\n";
      }
    }
    if (a->name == "move_cartesian")
      call = "tcc_move(" + c("goal") + ", " + c("speed") + ", " + c("acceleration") + ", " +
             c("timeout") + ")";
    else if (a->name == "guarded_cartesian")
      call = "tcc_guarded(" + c("goal") + ", " + c("speed") + ", " + c("acceleration") + ", " +
             c("force_threshold") + ", " + c("timeout") + ")";
    else if (a->name == "cylinder_insert")
      call = "tcc_insert(" + c("task_frame") + ", " + c("insertion_force") + ", " +
             c("dither_amplitude") + ", " + c("dither_frequency") + ", " + c("insertion_length") +
             ", " + c("timeout") + ")";
    else if (a->name == "press")
      call = "tcc_press(" + c("task_frame") + ", " + c("force") + ", " + c("timeout") + ")";
    else if (a->name == "screw_in")
      call = "tcc_screw(" + c("task_frame") + ", " + c("torque") + ", " + c("speed") + ", " +
             c("timeout") + ")";
    else if (a->name == "gripper")
      call = "tcc_gripper(" + std::string(c("action") == "\"close\"" ? "True" : "False") + ")";
    else if (a->name == "tool_change")
      call = "tcc_tool_change(" + c("station") + ")";
    else if (a->name == "wait_user")
      return Dialog(s, *a);
    else {
      if (!reported_.count(a->name)) {
        reported_.insert(a->name);
        diags_.Report(Severity::kNote, DiagCode::kStageNotAvailable, s.loc,
                      "the URScript program stops at '" + inst.path + "': a UR arm cannot run " +
                          Quote(a->name) + " (the bundle runs it in tcc-run's simulation)");
      }
      call = "tcc_unsupported(\"" + a->name + " in " + inst.path + "\")";
    }
    if (!ok) {
      diags_.Report(Severity::kNote, DiagCode::kStageNotAvailable, s.loc,
                    "a run-time value of '" + inst.path + "' state " + Quote(s.name) +
                        " has no URScript form; the program stops there");
      call = "tcc_unsupported(\"run-time value in " + inst.path + "/" + s.name + "\")";
    }
    out_ += "      tcc_r = " + call + "\n";
  }

  // A dialog: the operator types the number of an answer; anything else is the default.
  void Dialog(const bundle::State& s, const model::AtomicSkill& a) {
    std::vector<std::string> choices = s.choices;
    if (choices.empty()) choices = a.events;
    std::string fallback = s.dialog_default.empty() ? "abort" : s.dialog_default;
    std::vector<std::string> listed, tests;
    int fallback_index = -1;
    for (size_t i = 0; i < a.events.size(); ++i) {
      if (std::find(choices.begin(), choices.end(), a.events[i]) == choices.end()) continue;
      listed.push_back(std::to_string(i) + " = " + a.events[i]);
      tests.push_back("tcc_r != " + std::to_string(i));
      if (a.events[i] == fallback) fallback_index = static_cast<int>(i);
    }
    out_ += "      tcc_r = tcc_ask(" +
            Literal(Value::String(s.dialog + " (" + Join(listed, ", ") + ")")) + ")\n";
    if (!tests.empty() && fallback_index >= 0) {
      out_ += "      if " + Join(tests, " and ") +
              ":\n        tcc_r = " + std::to_string(fallback_index) + "\n      end\n";
    }
  }

  const UrScriptInput& in_;
  DiagnosticEngine& diags_;
  std::string out_;
  std::set<std::string> reported_;
};

}  // namespace

std::string WriteUrScript(const UrScriptInput& input, DiagnosticEngine& diags) {
  ProgramWriter w(input, diags);
  return w.Write();
}

}  // namespace tcc::emit
