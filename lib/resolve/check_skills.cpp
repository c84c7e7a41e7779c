// Static checks of skills: state-machine structure, calls against atomic skills and
// command signatures, events, expressions, parameter declarations (spec/resolve.md).
#include "tcc/support/strings.h"

#include "check_internal.h"
#include "fsm_check.h"
#include "scope.h"

namespace tcc::resolve {

namespace {

using model::Skill;
using model::SkillNode;
using model::Type;
using model::ValueKind;

const char* kReserved[] = {"aborted", "preempted"};

bool IsReserved(std::string_view s) { return s == kReserved[0] || s == kReserved[1]; }

// The type a command argument of a teachingPlugin-style signature takes.
Type CommandArgType(const model::CommandArg& a) {
  if (a.type == "int") return Type{ValueKind::kInt, {}, false};
  if (a.type == "string") return Type{ValueKind::kString, {}, false};
  if (a.length == 3) return Type{ValueKind::kVec3, {}, true};
  if (a.length == 6) return Type{ValueKind::kPose, {}, false};
  return Type{ValueKind::kScalar, {}, true};
}

// Any dimension is fine for a raw double argument: the controller takes plain numbers.
bool CommandAccepts(const model::CommandArg& a, const Type& t) {
  if (a.type == "int")
    return t.kind == ValueKind::kInt ||
           (t.kind == ValueKind::kScalar && (t.poly || t.dim.dimensionless()));
  if (a.type == "string") return t.kind == ValueKind::kString;
  if (a.length == 1) return t.kind == ValueKind::kScalar || t.kind == ValueKind::kInt;
  if (a.length == 3) return t.kind == ValueKind::kVec3;
  if (a.length == 6) return t.kind == ValueKind::kPose;
  return t.kind == ValueKind::kVec3 || t.kind == ValueKind::kScalar;
}

struct Callee {
  const model::AtomicSkill* atomic = nullptr;
  const model::CommandSignature* command = nullptr;
};

Callee FindCallee(const model::Project& project, std::string_view name) {
  Callee c;
  c.atomic = project.FindAtomicSkill(name);
  if (!c.atomic) {
    for (const model::ControllerProfile& p : project.profiles) {
      if ((c.command = p.FindCommand(name))) break;
    }
  }
  return c;
}

std::vector<std::string> CalleeNames(const model::Project& project) {
  std::vector<std::string> names;
  for (const auto& a : project.atomic_skills) names.push_back(a.name);
  for (const auto& s : project.skills) names.push_back(s.name);
  for (const auto& p : project.profiles) {
    for (const auto& c : p.commands) names.push_back(c.name);
  }
  return names;
}

class SkillChecker {
 public:
  SkillChecker(const Skill& skill, const model::Project& project, DiagnosticEngine& diags)
      : skill_(skill),
        project_(project),
        diags_(diags),
        scope_(SkillScope(skill, project)),
        dialect_(DialectOf(skill)),
        what_("skill " + Quote(skill.name)) {}

  bool Run() {
    CheckStructure();
    CheckParams();
    CheckModels();
    for (const SkillNode& n : skill_.nodes) CheckNode(n);
    for (const model::SkillTransition& t : skill_.transitions) CheckTransition(t);
    return ok_;
  }

 private:
  void CheckStructure() {
    std::vector<FsmNode> nodes;
    for (const SkillNode& n : skill_.nodes) {
      FsmNode f{n.name, n.loc, FsmNode::Kind::kOther};
      switch (n.kind) {
        case SkillNode::Kind::kInitial:
          f.kind = FsmNode::Kind::kInitial;
          break;
        case SkillNode::Kind::kFinal:
          f.kind = FsmNode::Kind::kFinal;
          break;
        case SkillNode::Kind::kDecision:
          f.kind = FsmNode::Kind::kDecision;
          break;
        case SkillNode::Kind::kMerge:
          f.kind = FsmNode::Kind::kMerge;
          break;
        default:
          break;
      }
      nodes.push_back(f);
      if (IsReserved(n.name)) {
        diags_.Report(DiagCode::kReservedOutcome, n.loc,
                      Quote(n.name) + " is a reserved outcome; name the state differently");
        ok_ = false;
      }
      if (n.kind == SkillNode::Kind::kFinal && IsReserved(n.outcome)) {
        diags_.Report(
            DiagCode::kReservedOutcome, n.loc,
            "final state " + Quote(n.name) + " uses the reserved outcome " + Quote(n.outcome));
        ok_ = false;
      }
    }
    std::vector<FsmEdge> edges;
    for (const model::SkillTransition& t : skill_.transitions)
      edges.push_back({t.from, t.to, t.on, t.loc});
    FsmRules rules{what_, /*implicit_initial=*/true, /*event_exits=*/true,
                   /*forbid_implicit_merge=*/false};
    ok_ &= CheckFsm(nodes, edges, rules, diags_);
  }

  void CheckParams() {
    for (const model::ParamDecl& p : skill_.params) {
      if (p.default_value) {
        ok_ &= CheckIn(*p.default_value, scope_, dialect_, &p.type,
                       "default of parameter " + Quote(p.name), diags_) != nullptr;
      }
      if (p.derive) CheckDerivation(p);
    }
  }

  void CheckDerivation(const model::ParamDecl& p) {
    const model::Table* table = project_.FindTable(p.derive->table);
    if (!table) {
      std::vector<std::string> names;
      for (const auto& t : project_.tables) names.push_back(t.name);
      std::string guess = ClosestMatch(p.derive->table, names);
      diags_.Report(DiagCode::kUnknownTable, p.derive->loc,
                    "parameter " + Quote(p.name) + " derives from unknown table " +
                        Quote(p.derive->table) +
                        (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
      ok_ = false;
      return;
    }
    const model::TableColumn* col = table->FindColumn(p.derive->column);
    if (!col) {
      std::vector<std::string> names;
      for (const auto& c : table->columns) names.push_back(c.name);
      diags_.Report(DiagCode::kUnknownTable, p.derive->loc,
                    "table " + Quote(table->name) + " has no column " + Quote(p.derive->column) +
                        " (it has " + Join(names, ", ") + ")");
      ok_ = false;
    } else if (!(col->dim == p.type.dim)) {
      diags_.Report(DiagCode::kUnitMismatch, p.derive->loc,
                    "column " + Quote(col->name) + " of table " + Quote(table->name) + " is " +
                        WithArticle(model::DimensionName(col->dim)) + ", but parameter " +
                        Quote(p.name) + " is " + WithArticle(model::DimensionName(p.type.dim)));
      ok_ = false;
    }
    const model::ParamDecl* key = skill_.FindParam(p.derive->key);
    if (!key) {
      diags_.Report(DiagCode::kUnknownParam, p.derive->loc,
                    "parameter " + Quote(p.name) + " derives from " + Quote(p.derive->key) +
                        ", which skill " + Quote(skill_.name) + " does not declare");
      ok_ = false;
    }
  }

  void CheckModels() {
    for (const model::ModelInstance& m : skill_.models) {
      if (!m.master.empty() && !project_.FindMaster(m.master)) {
        std::vector<std::string> names;
        for (const auto& ms : project_.masters) names.push_back(ms.name);
        std::string guess = ClosestMatch(m.master, names);
        diags_.Report(DiagCode::kUnknownBinding, m.loc,
                      "model " + Quote(m.name) + " instantiates unknown model master " +
                          Quote(m.master) +
                          (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
        ok_ = false;
      }
      Type pose{ValueKind::kPose, {}, false};
      if (!m.pose.empty())
        ok_ &= CheckIn(m.pose, scope_, dialect_, &pose, "pose of model " + Quote(m.name), diags_) !=
               nullptr;
      if (!m.end_pose.empty())
        ok_ &= CheckIn(m.end_pose, scope_, dialect_, &pose, "end pose of model " + Quote(m.name),
                       diags_) != nullptr;
    }
  }

  void CheckNode(const SkillNode& n) {
    if (n.kind == SkillNode::Kind::kDecision) {
      Type b{ValueKind::kBool, {}, false};
      ok_ &= CheckIn(n.condition, scope_, dialect_, &b, "condition of " + Quote(n.name), diags_) !=
             nullptr;
      return;
    }
    for (const model::ModelAction& a : n.model_actions) {
      if (!skill_.FindModel(a.model)) {
        std::vector<std::string> names;
        for (const auto& m : skill_.models) names.push_back(m.name);
        diags_.Report(DiagCode::kUnknownBinding, a.loc,
                      "model action names unknown model " + Quote(a.model) + " of " + what_ +
                          (names.empty() ? "" : " (it has " + Join(names, ", ") + ")"));
        ok_ = false;
      }
      if (!a.target.empty()) {
        Type i{ValueKind::kInt, {}, false};
        ok_ &= CheckIn(a.target, scope_, dialect_, &i, "target of the model action", diags_) !=
               nullptr;
      }
    }
    if (n.transfer && (n.kind != SkillNode::Kind::kCall || n.call != "move_cartesian")) {
      diags_.Report(DiagCode::kInvalidValue, n.loc,
                    "state " + Quote(n.name) + " of " + what_ +
                        " is marked 'transfer: true', but only a move_cartesian state can be a "
                        "transfer (a move through free space, spec/motion.md)");
      ok_ = false;
    }
    ok_ &= CheckActionBlock(skill_, n, project_, diags_);
    if (n.kind != SkillNode::Kind::kCall) return;
    Callee c = FindCallee(project_, n.call);
    if (!c.atomic && !c.command) {
      if (const Skill* callee = CalledSkill(project_, n.call)) {
        ok_ &= CheckSkillCall(skill_, n, *callee, project_, diags_);
        return;
      }
      std::string guess = ClosestMatch(n.call, CalleeNames(project_));
      Diagnostic& d = diags_.Report(
          DiagCode::kUnknownCommand, n.call_loc,
          "state " + Quote(n.name) + " calls " + Quote(n.call) +
              ", which is neither an atomic skill, a skill nor a command of any controller "
              "profile" +
              (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
      if (!guess.empty()) d.fix = FixHint{n.call_loc, guess};
      ok_ = false;
      return;
    }
    if (c.atomic)
      CheckAtomicCall(n, *c.atomic);
    else
      CheckCommandCall(n, *c.command);
  }

  void CheckAtomicCall(const SkillNode& n, const model::AtomicSkill& a) {
    std::vector<std::string> names;
    for (const auto& p : a.params) names.push_back(p.name);
    for (const model::Argument& arg : n.args) {
      const model::ParamDecl* p = a.FindParam(arg.name);
      if (!p) {
        ReportNoSuchParam(arg, "atomic skill " + Quote(a.name), names, diags_);
        ok_ = false;
        continue;
      }
      ok_ &= CheckIn(arg.value, scope_, dialect_, &p->type,
                     "argument " + Quote(arg.name) + " of " + Quote(a.name), diags_) != nullptr;
    }
    for (const model::ParamDecl& p : a.params) {
      if (p.set != model::ParamSet::kPrimary || p.default_value || p.output) continue;
      bool given = false;
      for (const auto& arg : n.args) given |= arg.name == p.name;
      for (const auto& t : skill_.transitions) {
        if (t.to != n.name) continue;
        for (const auto& c : t.configure) given |= c.name == p.name;
      }
      if (!given) {
        diags_.Report(DiagCode::kCommandArgMismatch, n.call_loc,
                      "state " + Quote(n.name) + " calls " + Quote(a.name) +
                          " without its primary parameter " + Quote(p.name));
        ok_ = false;
      }
    }
  }

  void CheckCommandCall(const SkillNode& n, const model::CommandSignature& c) {
    for (const model::Argument& arg : n.args) {
      const model::CommandArg* sig = nullptr;
      for (const auto& a : c.args) {
        if (a.name == arg.name) sig = &a;
      }
      if (!sig) {
        std::vector<std::string> names;
        for (const auto& a : c.args) names.push_back(a.name);
        diags_.Report(
            DiagCode::kCommandArgMismatch, arg.loc,
            "command " + Quote(c.name) + " has no argument " + Quote(arg.name) +
                (names.empty() ? " (it takes none)" : " (it takes " + Join(names, ", ") + ")"));
        ok_ = false;
        continue;
      }
      Type want = CommandArgType(*sig);
      auto e = CheckIn(arg.value, scope_, dialect_, nullptr, "argument " + Quote(arg.name), diags_);
      if (!e) {
        ok_ = false;
        continue;
      }
      if (!CommandAccepts(*sig, e->type)) {
        diags_.Report(DiagCode::kCommandArgMismatch, arg.value.loc,
                      "argument " + Quote(arg.name) + " of " + Quote(c.name) + " is " + sig->type +
                          "[" + std::to_string(sig->length) + "], but " + Quote(arg.value.text) +
                          " is " + WithArticle(e->type.ToString()));
        ok_ = false;
      }
      if (sig->out && e->kind != model::Expr::Kind::kVariable) {
        diags_.Report(DiagCode::kCommandArgMismatch, arg.value.loc,
                      "argument " + Quote(arg.name) + " of " + Quote(c.name) +
                          " is an output: it must name a parameter to write");
        ok_ = false;
      }
      (void)want;
    }
    for (const model::CommandArg& a : c.args) {
      bool given = false;
      for (const auto& arg : n.args) given |= arg.name == a.name;
      if (!given) {
        diags_.Report(DiagCode::kCommandArgMismatch, n.call_loc,
                      "state " + Quote(n.name) + " calls " + Quote(c.name) +
                          " without its argument " + Quote(a.name));
        ok_ = false;
      }
    }
  }

  void CheckTransition(const model::SkillTransition& t) {
    const SkillNode* from = skill_.FindNode(t.from);
    const SkillNode* to = skill_.FindNode(t.to);
    if (from && from->kind == SkillNode::Kind::kCall && !t.on.empty() && !IsReserved(t.on)) {
      Callee c = FindCallee(project_, from->call);
      const Skill* callee = c.atomic || c.command ? nullptr : CalledSkill(project_, from->call);
      std::vector<std::string> outcomes = StateOutcomes(project_, *from);
      bool known = std::find(outcomes.begin(), outcomes.end(), t.on) != outcomes.end();
      if ((c.atomic || callee) && !known) {
        std::string guess = ClosestMatch(t.on, outcomes);
        diags_.Report(DiagCode::kUnknownEvent, t.loc,
                      "state " + Quote(from->name) + " (" + Quote(from->call) + ") never " +
                          (c.atomic ? "raises " : "ends on ") + Quote(t.on) + "; its " +
                          (c.atomic ? "events" : "outcomes") + " are " + Join(outcomes, ", ") +
                          (guess.empty() ? "" : " (did you mean " + Quote(guess) + "?)"));
        ok_ = false;
      } else if (c.command && !known) {
        diags_.Report(
            DiagCode::kUnknownEvent, t.loc,
            "command " + Quote(c.command->name) +
                " raises no events: continue with 'next' and branch on _RESULT in a decision");
        ok_ = false;
      }
    }
    for (const model::TransitionCall& call : t.calls) {
      const model::AtomicSkill* a = project_.FindAtomicSkill(call.call);
      if (!a) {
        diags_.Report(DiagCode::kUnknownCommand, call.loc,
                      "transition call " + Quote(call.call) + " is not an atomic skill");
        ok_ = false;
        continue;
      }
      for (const model::Argument& arg : call.args) {
        const model::ParamDecl* p = a->FindParam(arg.name);
        if (!p) {
          diags_.Report(DiagCode::kCommandArgMismatch, arg.loc,
                        Quote(call.call) + " has no parameter " + Quote(arg.name));
          ok_ = false;
          continue;
        }
        ok_ &= CheckIn(arg.value, scope_, dialect_, &p->type, "argument " + Quote(arg.name),
                       diags_) != nullptr;
      }
    }
    if (!t.configure.empty() && to) {
      const model::AtomicSkill* a =
          to->kind == SkillNode::Kind::kCall ? project_.FindAtomicSkill(to->call) : nullptr;
      for (const model::Argument& arg : t.configure) {
        const model::ParamDecl* p = a ? a->FindParam(arg.name) : nullptr;
        if (!p) {
          diags_.Report(DiagCode::kCommandArgMismatch, arg.loc,
                        "the next state " + Quote(t.to) + " has no parameter " + Quote(arg.name) +
                            " to configure");
          ok_ = false;
          continue;
        }
        ok_ &= CheckIn(arg.value, scope_, dialect_, &p->type, "configured " + Quote(arg.name),
                       diags_) != nullptr;
      }
    }
  }

  const Skill& skill_;
  const model::Project& project_;
  DiagnosticEngine& diags_;
  Scope scope_;
  model::Dialect dialect_;
  std::string what_;
  bool ok_ = true;
};

}  // namespace

bool CheckSkill(const Skill& skill, const model::Project& project, DiagnosticEngine& diags) {
  SkillChecker c(skill, project, diags);
  return c.Run();
}

bool CheckAtomicSkills(const model::Project& project, DiagnosticEngine& diags) {
  bool ok = true;
  for (const model::AtomicSkill& a : project.atomic_skills) {
    // Monitor settings are expressions over the skill's configuration.
    Scope scope;
    for (const model::ParamDecl& p : a.params)
      scope.Add(p.name, model::Symbol{p.type, std::nullopt, false, "parameter"});
    for (const model::MonitorDecl& m : a.monitors) {
      for (const model::Argument& arg : m.args) {
        ok &= CheckIn(arg.value, scope, model::Dialect::kTcc, nullptr,
                      "monitor setting " + Quote(arg.name), diags) != nullptr;
      }
    }
    for (const std::string& e : a.events) {
      if (IsReserved(e)) {
        diags.Report(DiagCode::kReservedOutcome, a.loc,
                     "atomic skill " + Quote(a.name) + " declares the reserved event " + Quote(e));
        ok = false;
      }
    }
  }
  return ok;
}

std::vector<std::string> ProfilesWith(const model::Project& project, std::string_view call) {
  std::vector<std::string> out;
  for (const model::ControllerProfile& p : project.profiles) {
    if (p.Implements(call) || p.FindCommand(call)) out.push_back(p.name);
  }
  return out;
}

void ReportNoSuchParam(const model::Argument& arg, const std::string& callee,
                       const std::vector<std::string>& names, DiagnosticEngine& diags) {
  std::string guess = ClosestMatch(arg.name, names);
  Diagnostic& d = diags.Report(DiagCode::kCommandArgMismatch, arg.loc,
                               callee + " has no parameter " + Quote(arg.name) +
                                   (guess.empty() ? " (it has " + Join(names, ", ") + ")"
                                                  : "; did you mean " + Quote(guess) + "?"));
  if (!guess.empty()) d.fix = FixHint{arg.loc, guess};
}

}  // namespace tcc::resolve
