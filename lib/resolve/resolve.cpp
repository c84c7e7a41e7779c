// Parameter resolution: task instances of the workflow (sub-workflows expanded), and the
// value and provenance of every skill parameter (spec/resolve.md).
#include "tcc/resolve/resolve.h"

#include <cmath>
#include <functional>
#include <set>

#include "check_internal.h"
#include "scope.h"
#include "tcc/support/strings.h"

namespace tcc::resolve {

using model::ResolvedParam;
using model::TaskInstance;
using model::Value;
using model::ValueKind;

std::string SelectedProfile(const model::Project& project, const ResolveOptions& options) {
  if (!options.profile.empty()) return options.profile;
  if (!project.cell.controller.empty()) return project.cell.controller;
  return "sim";
}

bool CheckProgram(const model::Project& project, const ResolveOptions& options, DiagnosticEngine& diags) {
  bool ok = CheckAtomicSkills(project, diags);
  for (const model::Skill& s : project.skills) ok &= CheckSkill(s, project, diags);
  if (project.workflow) ok &= CheckWorkflow(*project.workflow, project, diags);
  for (const model::Workflow& w : project.workflows) ok &= CheckWorkflow(w, project, diags);
  ok &= CheckSubworkflowCycles(project, diags);
  std::string profile = SelectedProfile(project, options);
  if (!project.FindProfile(profile)) {
    std::vector<std::string> names;
    for (const auto& p : project.profiles) names.push_back(p.name);
    std::string guess = ClosestMatch(profile, names);
    Diagnostic& d = diags.Report(DiagCode::kUnknownProfile, project.cell.controller_loc,
                                 "unknown controller profile " + Quote(profile) + " (profiles: " + Join(names, ", ") + ")" +
                                     (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
    if (!guess.empty()) d.fix = FixHint{project.cell.controller_loc, guess};
    ok = false;
  }
  for (const model::Task& t : project.tasks) {
    if (!t.skill.empty() && !project.FindSkill(t.skill)) {
      std::vector<std::string> names;
      for (const auto& s : project.skills) names.push_back(s.name);
      std::string guess = ClosestMatch(t.skill, names);
      Diagnostic& d = diags.Report(DiagCode::kUnknownSkill, t.skill_loc, "task " + Quote(t.name) + " names unknown skill " + Quote(t.skill) +
                                                                             (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
      if (!guess.empty()) d.fix = FixHint{t.skill_loc, guess};
      ok = false;
    }
  }
  return ok;
}

namespace {

// A workflow being instantiated: sub-workflow calls nest, each with the bindings of its call.
struct Frame {
  const model::Workflow* wf = nullptr;
  std::string prefix;       // "" for the main workflow, "screw_a/" inside a call (instances)
  std::string flow_prefix;  // "" or "screw_a." (flow parameters: names usable in expressions)
  const Frame* parent = nullptr;
  const model::WorkflowNode* call = nullptr;  // the node that called this workflow
};

struct FlowState {
  model::Type type;
  std::string unit;
  std::optional<Value> value;
  bool runtime = false;
  std::vector<std::string> readers, writers;
  SourceLoc loc;
};

// Where a name used in a frame lands: a flow parameter path, a part, or a frame's pose.
struct Target {
  enum Kind { kNone, kFlow, kPart, kMaster, kFrame } kind = kNone;
  std::string path;  // flow path, part name or master name
  std::optional<model::Pose> pose;  // kFrame
};

class Resolver {
 public:
  Resolver(const model::Project& project, const std::map<std::string, model::TaskContext>& contexts,
           const ResolveOptions& options, DiagnosticEngine& diags)
      : project_(project), contexts_(contexts), diags_(diags), profile_(project.FindProfile(SelectedProfile(project, options))) {}

  model::ResolvedProgram Run() {
    if (project_.workflow) {
      // Pending instances keep pointers to their frame until ResolveInstance below, so every
      // frame, the main one included, is owned by the resolver rather than by a local.
      const Frame& main = NewFrame(Frame{&*project_.workflow, "", "", nullptr, nullptr});
      DeclareFlow(main);
      Expand(main);
      flat_.present = true;
      flat_.initial = EntryOf(main);
      Flatten(main);
    } else {
      for (const model::Task& t : project_.tasks) Instantiate(nullptr, nullptr, &t, t.name);
    }
    // Writers make flow parameters run-time values; resolve readers afterwards.
    for (Pending& p : pending_) ResolveInstance(p);
    model::ResolvedProgram out;
    out.workflow = std::move(flat_);
    for (Pending& p : pending_) out.instances.push_back(std::move(p.instance));
    for (auto& [path, f] : flow_) {
      model::ResolvedFlowParam r;
      r.path = path;
      r.type = f.type;
      r.unit = f.unit;
      r.value = f.value;
      r.runtime = f.runtime;
      r.readers = f.readers;
      r.writers = f.writers;
      out.flow.push_back(std::move(r));
    }
    return out;
  }

 private:
  struct Pending {
    TaskInstance instance;
    const model::Skill* skill = nullptr;
    const model::Task* task = nullptr;
    const model::WorkflowNode* node = nullptr;
    const Frame* frame = nullptr;
    std::set<std::string> placed;  // parts assembled before this instance runs
  };

  void DeclareFlow(const Frame& f) {
    for (const model::FlowParam& p : f.wf->params) {
      // Interface parameters bound at the call site are the caller's; the rest are local.
      if (f.call && FindBinding(f.call->bindings, p.name)) continue;
      FlowState s;
      s.type = p.type;
      s.unit = p.unit;
      s.loc = p.loc;
      if (p.value) {
        auto e = CheckIn(*p.value, Scope(), model::Dialect::kTcc, &p.type, "value of flow parameter " + Quote(p.name), diags_);
        if (e) {
          std::optional<Value> v = model::EvalExpr(*e, Scope().Lookup(), model::Dialect::kTcc);
          Value c;
          if (v && model::CoerceValue(*v, p.type, model::Dialect::kTcc, &c)) s.value = c;
        }
      }
      flow_[f.flow_prefix + p.name] = s;
    }
  }

  static const model::Binding* FindBinding(const std::vector<model::Binding>& list, std::string_view name) {
    for (const auto& b : list) {
      if (b.param == name) return &b;
    }
    return nullptr;
  }

  // Follows a name through sub-workflow call bindings to what it finally stands for. A part's
  // frames are where the part is at that point of the workflow: its start pose until a task
  // has assembled it (\p placed), its assembled pose after.
  Target Follow(const Frame& f, const std::string& name, const std::set<std::string>& placed = {}) const {
    if (f.call) {
      if (const model::Binding* b = FindBinding(f.call->bindings, name)) return Follow(*f.parent, b->source, placed);
      if (const model::Binding* b = FindBinding(f.call->models, name)) return Follow(*f.parent, b->source, placed);
    }
    Target t;
    if (f.wf->FindParam(name)) {
      t.kind = Target::kFlow;
      t.path = f.flow_prefix + name;
      return t;
    }
    for (const model::FlowModel& m : f.wf->models) {
      if (m.name != name) continue;
      t.kind = m.part.empty() ? Target::kMaster : Target::kPart;
      t.path = m.part.empty() ? m.master : m.part;
      return t;
    }
    size_t dot = name.find('.');
    if (dot != std::string::npos) {
      Target base = Follow(f, name.substr(0, dot), placed);
      std::string frame = name.substr(dot + 1);
      if (base.kind == Target::kNone && project_.FindPart(name.substr(0, dot)) >= 0) {
        base.kind = Target::kPart;
        base.path = name.substr(0, dot);
      }
      if (base.kind == Target::kPart) {
        const model::Part& part = project_.parts[project_.FindPart(base.path)];
        model::Pose at = part.start && !placed.count(part.name) ? *part.start : part.pose;
        if (frame == "origin") return Target{Target::kFrame, name, at};
        if (const model::Feature* feat = part.FindFeature(frame)) return Target{Target::kFrame, name, at * feat->frame};
      }
    }
    return t;
  }

  // The nodes in the order the workflow runs them: along the edges from the initial node
  // (then-branches before else-branches), unreachable ones last in the order written.
  static std::vector<const model::WorkflowNode*> RunOrder(const model::Workflow& wf) {
    std::vector<const model::WorkflowNode*> order;
    std::set<std::string> seen;
    std::vector<std::string> stack;
    for (const auto& n : wf.nodes) {
      if (n.kind == model::WorkflowNode::Kind::kInitial) stack.push_back(n.name);
    }
    while (!stack.empty()) {
      std::string name = stack.back();
      stack.pop_back();
      if (!seen.insert(name).second) continue;
      if (const model::WorkflowNode* n = wf.FindNode(name)) order.push_back(n);
      std::vector<std::string> next;
      for (const auto& e : wf.edges) {
        if (e.from == name) next.push_back(e.to);
      }
      for (auto it = next.rbegin(); it != next.rend(); ++it) stack.push_back(*it);
    }
    for (const auto& n : wf.nodes) {
      if (!seen.count(n.name)) order.push_back(&n);
    }
    return order;
  }

  // Frames live as long as the resolver: Pending::frame, children_ and Frame::parent point at them.
  const Frame& NewFrame(Frame f) {
    frames_.push_back(std::make_unique<Frame>(std::move(f)));
    return *frames_.back();
  }

  void Expand(const Frame& f) {
    for (const model::WorkflowNode* np : RunOrder(*f.wf)) {
      const model::WorkflowNode& n = *np;
      if (n.kind == model::WorkflowNode::Kind::kTask) {
        const model::Task* task = nullptr;
        if (!n.task.empty()) {
          int i = project_.FindTask(n.task);
          if (i < 0) continue;  // reported by the checks
          task = &project_.tasks[i];
        }
        Instantiate(&f, &n, task, f.prefix + n.name);
      } else if (n.kind == model::WorkflowNode::Kind::kSubworkflow) {
        const model::Workflow* sub = project_.FindWorkflow(n.workflow);
        if (!sub || depth_ > 32) continue;  // unknown, or a cycle (reported by the checks)
        const Frame& frame = NewFrame(Frame{sub, f.prefix + n.name + "/", f.flow_prefix + n.name + ".", &f, &n});
        children_[{&f, n.name}] = &frame;
        ++depth_;
        DeclareFlow(frame);
        Expand(frame);
        --depth_;
      }
    }
  }

  // ---- the flat workflow -----------------------------------------------------------------

  // The bundle node that running \p name in \p f starts at: sub-workflow calls enter the
  // sub-workflow, finals of a sub-workflow continue after the call, initials pass through.
  std::string FlatTarget(const Frame& f, const std::string& name, int depth = 0) const {
    const model::WorkflowNode* n = f.wf->FindNode(name);
    if (!n || depth > 64) return f.prefix + name;
    switch (n->kind) {
      case model::WorkflowNode::Kind::kInitial: return FlatTarget(f, Next(*f.wf, name, model::WorkflowEdge::When::kAlways), depth + 1);
      case model::WorkflowNode::Kind::kFinal:
        if (f.call) return FlatTarget(*f.parent, Next(*f.parent->wf, f.call->name, model::WorkflowEdge::When::kAlways), depth + 1);
        return f.prefix + name;
      case model::WorkflowNode::Kind::kSubworkflow: {
        auto it = children_.find({&f, name});
        if (it == children_.end()) return f.prefix + name;
        return EntryOf(*it->second, depth + 1);
      }
      default: return f.prefix + name;
    }
  }

  std::string EntryOf(const Frame& f, int depth = 0) const {
    for (const auto& n : f.wf->nodes) {
      if (n.kind == model::WorkflowNode::Kind::kInitial) return FlatTarget(f, n.name, depth);
    }
    return "";
  }

  static std::string Next(const model::Workflow& wf, const std::string& from, model::WorkflowEdge::When when) {
    for (const auto& e : wf.edges) {
      if (e.from == from && e.when == when) return e.to;
    }
    return "";
  }

  void Flatten(const Frame& f) {
    for (const model::WorkflowNode& n : f.wf->nodes) {
      model::FlatNode out;
      out.name = f.prefix + n.name;
      auto next = [&](model::WorkflowEdge::When w) {
        std::string to = Next(*f.wf, n.name, w);
        return to.empty() ? std::string() : FlatTarget(f, to);
      };
      switch (n.kind) {
        case model::WorkflowNode::Kind::kTask:
          out.kind = model::FlatNode::Kind::kTask;
          out.instance = f.prefix + n.name;
          out.next = next(model::WorkflowEdge::When::kAlways);
          break;
        case model::WorkflowNode::Kind::kDecision:
          out.kind = model::FlatNode::Kind::kDecision;
          out.condition = RenameCondition(f, n.condition);
          out.then_node = next(model::WorkflowEdge::When::kTrue);
          out.else_node = next(model::WorkflowEdge::When::kFalse);
          break;
        case model::WorkflowNode::Kind::kMerge:
          out.kind = model::FlatNode::Kind::kMerge;
          out.next = next(model::WorkflowEdge::When::kAlways);
          break;
        case model::WorkflowNode::Kind::kFinal:
          if (f.call) continue;  // a sub-workflow's end continues after its call
          out.kind = model::FlatNode::Kind::kFinal;
          out.outcome = n.outcome;
          break;
        case model::WorkflowNode::Kind::kSubworkflow: {
          auto it = children_.find({&f, n.name});
          if (it != children_.end()) Flatten(*it->second);
          continue;
        }
        case model::WorkflowNode::Kind::kInitial: continue;
      }
      flat_.nodes.push_back(std::move(out));
    }
  }

  // Flow parameters inside a sub-workflow are named by their path in the bundle.
  std::string RenameCondition(const Frame& f, const model::ExprText& text) {
    DiagnosticEngine quiet;  // checked with the workflow already
    auto e = model::ParseExpr(text, quiet);
    if (!e) return text.text;
    std::function<void(model::Expr&)> rename = [&](model::Expr& x) {
      if (x.kind == model::Expr::Kind::kVariable && x.name != "_RESULT") {
        Target t = Follow(f, x.name);
        if (t.kind == Target::kFlow) x.name = t.path;
      }
      for (auto& a : x.args) rename(*a);
    };
    rename(*e);
    return e->ToString();
  }

  void Instantiate(const Frame* f, const model::WorkflowNode* node, const model::Task* task, const std::string& path) {
    Pending p;
    p.frame = f;
    p.node = node;
    p.task = task;
    p.instance.path = path;
    p.instance.task = task ? task->name : "";
    p.instance.loc = node ? node->loc : task->loc;
    std::string skill = node && !node->skill.empty() ? node->skill : (task ? task->skill : "");
    const model::TaskContext* ctx = task ? FindContext(task->name) : nullptr;
    if (skill.empty() && ctx) {
      skill = ctx->skill;
      p.instance.selection_reason = ctx->selection_reason;
    }
    p.instance.skill = skill;
    p.placed = placed_;
    if (task && (task->type == model::TaskType::kInsert || task->type == model::TaskType::kPlace ||
                 task->type == model::TaskType::kPickAndPlace || task->type == model::TaskType::kScrew)) {
      placed_.insert(task->moving.part);
    }
    if (skill.empty()) {
      Diagnostic& d = diags_.Report(DiagCode::kNoSkillSelected, p.instance.loc,
                                    "no skill for " + Quote(path) + ": name one with 'skill:', or give the geometry a selection rule can use");
      if (ctx) {
        for (const auto& [loc, why] : ctx->rejected) d.notes.push_back({loc, why});
      }
    } else if (!(p.skill = project_.FindSkill(skill))) {
      if (!task || task->skill.empty()) {  // a task's own unknown skill is reported by the checks
        diags_.Report(DiagCode::kUnknownSkill, node ? node->ref_loc : p.instance.loc, "unknown skill " + Quote(skill));
      }
    }
    if (p.skill) {
      CheckProfileSupport(*p.skill);
      if (f && node) NoteFlowUse(p, *f, *node);
    }
    pending_.push_back(std::move(p));
  }

  const model::TaskContext* FindContext(const std::string& task) const {
    auto it = contexts_.find(task);
    return it == contexts_.end() ? nullptr : &it->second;
  }

  void NoteFlowUse(const Pending& p, const Frame& f, const model::WorkflowNode& node) {
    for (const model::Binding& b : node.bindings) {
      const model::ParamDecl* decl = p.skill->FindParam(b.param);
      Target t = Follow(f, b.source);
      if (t.kind != Target::kFlow) continue;
      auto it = flow_.find(t.path);
      if (it == flow_.end()) continue;
      std::string who = p.instance.path + "." + b.param;
      if (decl && decl->output) {
        it->second.writers.push_back(who);
        it->second.runtime = true;
      } else {
        it->second.readers.push_back(who);
      }
    }
  }

  void CheckProfileSupport(const model::Skill& skill) {
    if (!profile_ || !checked_skills_.insert(skill.name).second) return;
    for (const model::SkillNode& n : skill.nodes) {
      if (n.kind != model::SkillNode::Kind::kCall) continue;
      if (profile_->Implements(n.call) || profile_->FindCommand(n.call)) continue;
      if (!project_.FindAtomicSkill(n.call) && ProfilesWith(project_, n.call).empty()) continue;  // reported by the checks
      std::vector<std::string> have = ProfilesWith(project_, n.call);
      Diagnostic& d = diags_.Report(DiagCode::kUnknownCommand, n.call_loc,
                                    "skill " + Quote(skill.name) + " calls " + Quote(n.call) + ", which controller profile " +
                                        Quote(profile_->name) + " does not provide");
      d.notes.push_back({profile_->loc, have.empty() ? std::string("no shipped profile provides it")
                                                     : "profiles that provide it: " + Join(have, ", ")});
      if (project_.cell.controller_loc.valid()) d.notes.push_back({project_.cell.controller_loc, "the cell selects this profile"});
    }
  }

  // ---- parameters ----------------------------------------------------------------------

  void ResolveInstance(Pending& p) {
    if (!p.skill) return;
    const model::Skill& skill = *p.skill;
    model::Dialect dialect = DialectOf(skill);
    const model::TaskContext* ctx = p.task ? FindContext(p.task->name) : nullptr;

    // Values written in the YAML: the task's params, then the node's (more specific).
    std::map<std::string, const model::Argument*> explicit_values;
    auto take = [&](const std::vector<model::Argument>& args) {
      for (const model::Argument& a : args) {
        if (!skill.FindParam(a.name)) {
          std::vector<std::string> names;
          for (const auto& d : skill.params) names.push_back(d.name);
          std::string guess = ClosestMatch(a.name, names);
          Diagnostic& d = diags_.Report(DiagCode::kUnknownParam, a.loc, "skill " + Quote(skill.name) + " has no parameter " + Quote(a.name) +
                                                                            (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
          if (!guess.empty()) d.fix = FixHint{a.loc, guess};
          continue;
        }
        explicit_values[a.name] = &a;
      }
    };
    if (p.task) take(p.task->params);
    if (p.node) take(p.node->params);
    if (p.node) {
      for (const model::Binding& b : p.node->bindings) {
        const model::ParamDecl* d = skill.FindParam(b.param);
        if (!d) {
          diags_.Report(DiagCode::kUnknownParam, b.loc, "node " + Quote(p.node->name) + " binds " + Quote(b.param) +
                                                            ", which skill " + Quote(skill.name) + " does not declare");
          continue;
        }
        CheckBindingType(*d, b, *p.frame, p.placed);  // also when an explicit value shadows it
      }
    }

    // The scope values resolve in: the task context, then parameters as they resolve.
    Scope context_scope;
    if (ctx) {
      for (const auto& [name, cv] : ctx->symbols) context_scope.Add(name, model::Symbol{cv.value.type, cv.value, false, "task context"});
    }
    Scope params_scope(&context_scope);
    std::map<std::string, ResolvedParam> resolved;

    auto publish = [&](const ResolvedParam& r) {
      model::Symbol sym{r.type, std::nullopt, r.state == ResolvedParam::State::kRuntime, "parameter"};
      if (r.state == ResolvedParam::State::kValue) sym.value = r.value;
      params_scope.Add(r.name, sym);
    };

    // Pass 1: explicit values, flow bindings, inference.
    for (const model::ParamDecl& d : skill.params) {
      ResolvedParam r = Blank(d);
      if (auto it = explicit_values.find(d.name); it != explicit_values.end()) {
        SetFromExpr(r, it->second->value, context_scope, dialect, "explicit", it->second->value.loc);
        CheckOverride(d, *it->second, skill);
      } else if (const model::Binding* b = p.node ? FindBinding(p.node->bindings, d.name) : nullptr) {
        SetFromBinding(r, d, *b, *p.frame, p.placed);
      } else if (ctx) {
        for (const model::Argument& a : ctx->skill_params) {
          if (a.name != d.name) continue;
          std::string source = "inferred:" + a.value.text;
          if (auto it = ctx->symbols.find(a.value.text); it != ctx->symbols.end()) source = it->second.source;
          SetFromExpr(r, a.value, context_scope, dialect, source, a.value.loc);
        }
      }
      if (r.state != ResolvedParam::State::kMissing) {
        resolved[d.name] = r;
        publish(r);
      }
    }
    // Pass 2: derivation tables (their keys are resolved now), then defaults.
    for (const model::ParamDecl& d : skill.params) {
      if (resolved.count(d.name) || !d.derive) continue;
      ResolvedParam r = Blank(d);
      if (Derive(r, d, resolved, p)) {
        resolved[d.name] = r;
        publish(r);
      }
    }
    for (const model::ParamDecl& d : skill.params) {
      if (resolved.count(d.name) || !d.default_value || d.derive) continue;
      ResolvedParam r = Blank(d);
      SetFromExpr(r, *d.default_value, params_scope, dialect, "default", d.default_value->loc);
      resolved[d.name] = r;
      publish(r);
    }
    for (const model::ParamDecl& d : skill.params) {
      ResolvedParam r = resolved.count(d.name) ? resolved[d.name] : Blank(d);
      if (r.state == ResolvedParam::State::kMissing && !d.output) {
        if (d.teach) {
          r.state = ResolvedParam::State::kTaught;
          r.source = "teach";
        } else if (!d.derive) {
          Diagnostic& diag = diags_.Report(DiagCode::kMissingPrimaryParam, p.instance.loc,
                                           std::string(model::ParamSetName(d.set)) + " parameter " + Quote(d.name) + " of " +
                                               Quote(p.instance.path) + " (skill " + Quote(skill.name) +
                                               ") has no value: give it in 'params:', bind it to a flow parameter, or mark it 'teach: true'");
          diag.notes.push_back({d.loc, "declared here"});
        }
      }
      if (d.output) {
        r.state = ResolvedParam::State::kRuntime;
        r.source = "output";
        r.expr = d.name;
        if (const model::Binding* b = p.node ? FindBinding(p.node->bindings, d.name) : nullptr) {
          r.binding = b->source;
          r.source = "output:" + b->source;
        }
      }
      CheckRange(r, d, p.instance.path);
      p.instance.params.push_back(std::move(r));
    }
    ResolveModels(p);
    CheckModelPoses(p, params_scope, dialect);
  }

  // Consecutive tasks that share a model must agree on where it is: where one leaves it
  // (`end_pose`) is where the next expects it (`pose`), when both are known when compiling.
  void CheckModelPoses(const Pending& p, const Scope& scope, model::Dialect dialect) {
    for (const model::ResolvedModel& rm : p.instance.models) {
      const model::ModelInstance* m = p.skill->FindModel(rm.name);
      if (!m) continue;
      const model::Binding* binding = FindBinding(p.node->models, rm.name);
      SourceLoc at = binding ? binding->loc : p.instance.loc;
      auto eval = [&](const model::ExprText& e) -> std::optional<model::Pose> {
        if (e.empty()) return std::nullopt;
        DiagnosticEngine quiet;  // already checked with the skill
        model::Type pose{ValueKind::kPose, {}, false};
        auto x = CheckIn(e, scope, dialect, &pose, "pose", quiet);
        if (!x) return std::nullopt;
        std::optional<Value> v = model::EvalExpr(*x, scope.Lookup(), dialect);
        if (!v || v->type.kind != ValueKind::kPose) return std::nullopt;
        return v->pose;
      };
      if (std::optional<model::Pose> expected = eval(m->pose)) {
        auto it = model_end_.find(rm.bound);
        if (it != model_end_.end()) {
          const model::Pose& left = it->second.pose;
          double dist = (left.position - expected->position).norm();
          double angle = left.rotation.angularDistance(expected->rotation);
          if (dist > 1e-3 || angle > M_PI / 180) {
            Diagnostic& d = diags_.Report(
                DiagCode::kModelPoseMismatch, at,
                Quote(p.instance.path) + " expects " + Quote(rm.bound) + " " + FormatSignificant(dist * 1000, 4) + " mm and " +
                    FormatSignificant(angle * 180 / M_PI, 4) + " deg away from where " + Quote(it->second.by) + " leaves it");
            d.notes.push_back({it->second.loc, Quote(it->second.by) + " leaves it here"});
          }
        }
      }
      if (std::optional<model::Pose> end = eval(m->end_pose)) model_end_[rm.bound] = ModelEnd{*end, p.instance.path, at};
    }
  }

  static ResolvedParam Blank(const model::ParamDecl& d) {
    ResolvedParam r;
    r.name = d.name;
    r.type = d.type;
    r.unit = d.unit;
    r.set = d.set;
    r.hidden = d.hidden;
    r.output = d.output;
    return r;
  }

  // Evaluates \p text into \p r: a value when it folds, else a run-time expression.
  void SetFromExpr(ResolvedParam& r, const model::ExprText& text, const Scope& scope, model::Dialect dialect,
                   const std::string& source, const SourceLoc& loc) {
    auto e = CheckIn(text, scope, dialect, &r.type, "parameter " + Quote(r.name), diags_);
    r.source = source;
    r.loc = loc;
    if (!e) {
      r.state = ResolvedParam::State::kValue;  // the error is reported; do not also say "missing"
      return;
    }
    std::optional<Value> v = model::FoldExpr(e, scope.Lookup(), dialect);
    Value c;
    if (v && model::CoerceValue(*v, r.type, dialect, &c)) {
      r.state = ResolvedParam::State::kValue;
      r.value = c;
    } else {
      r.state = ResolvedParam::State::kRuntime;
      r.expr = e->ToString();
    }
  }

  void SetFromBinding(ResolvedParam& r, const model::ParamDecl& d, const model::Binding& b, const Frame& f,
                      const std::set<std::string>& placed) {
    Target t = Follow(f, b.source, placed);
    r.binding = b.source;
    r.loc = b.loc;
    r.source = "flow:" + b.source;
    if (t.kind == Target::kFrame) {
      r.state = ResolvedParam::State::kValue;
      r.value = Value::MakePose(*t.pose);
      return;
    }
    if (t.kind != Target::kFlow) {
      r.state = ResolvedParam::State::kValue;  // reported by the checks
      return;
    }
    auto it = flow_.find(t.path);
    if (it == flow_.end()) return;
    const FlowState& fs = it->second;
    if (!BindingTypesMatch(d.type, fs.type)) {
      r.state = ResolvedParam::State::kValue;  // reported by CheckBindingType
      return;
    }
    r.source = "flow:" + t.path;
    if (fs.runtime && !d.output) {
      r.state = ResolvedParam::State::kRuntime;
      r.expr = t.path;
    } else if (fs.value) {
      r.state = ResolvedParam::State::kValue;
      r.value = fs.value;
    }
  }

  static bool BindingTypesMatch(const model::Type& param, const model::Type& flow) {
    if (param.kind != flow.kind) return param.Accepts(flow);
    if (param.kind == ValueKind::kScalar || param.kind == ValueKind::kVec3) return param.dim == flow.dim;
    return true;
  }

  void CheckBindingType(const model::ParamDecl& d, const model::Binding& b, const Frame& f, const std::set<std::string>& placed) {
    Target t = Follow(f, b.source, placed);
    model::Type source_type;
    if (t.kind == Target::kFrame) {
      source_type = model::Type{ValueKind::kPose, {}, false};
    } else if (t.kind == Target::kFlow) {
      auto it = flow_.find(t.path);
      if (it == flow_.end()) return;
      source_type = it->second.type;
    } else {
      return;
    }
    if (BindingTypesMatch(d.type, source_type)) return;
    diags_.Report(DiagCode::kBindingTypeMismatch, b.loc,
                  "parameter " + Quote(d.name) + " is " + WithArticle(d.type.ToString()) + ", but " +
                      (t.kind == Target::kFrame ? "the frame " : "flow parameter ") + Quote(b.source) + " is " +
                      WithArticle(source_type.ToString()));
  }

  bool Derive(ResolvedParam& r, const model::ParamDecl& d, const std::map<std::string, ResolvedParam>& resolved, const Pending& p) {
    const model::Table* table = project_.FindTable(d.derive->table);
    if (!table) return false;  // reported by the checks
    auto key = resolved.find(d.derive->key);
    if (key == resolved.end() || key->second.state != ResolvedParam::State::kValue || !key->second.value) return false;
    const Value& kv = *key->second.value;
    std::string row_key = kv.type.kind == ValueKind::kString ? kv.str : kv.ToString();
    const model::TableRow* row = table->FindRow(row_key);
    if (!row) {
      r.state = ResolvedParam::State::kValue;  // reported (once per instance and row)
      if (!missing_rows_.insert(p.instance.path + "\n" + table->name + "\n" + row_key).second) return true;
      std::vector<std::string> keys;
      for (const auto& rr : table->rows) keys.push_back(rr.key);
      std::string guess = ClosestMatch(row_key, keys);
      Diagnostic& diag = diags_.Report(DiagCode::kMissingTableRow, key->second.loc.valid() ? key->second.loc : p.instance.loc,
                                       "table " + Quote(table->name) + " has no row " + Quote(row_key) + " (" + Quote(p.instance.path) +
                                           " derives " + Quote(d.name) + " from it); rows: " + Join(keys, ", ") +
                                           (guess.empty() ? "" : " (did you mean " + Quote(guess) + "?)"));
      diag.notes.push_back({table->loc, "the table"});
      return true;
    }
    auto v = row->values.find(d.derive->column);
    if (v == row->values.end()) return false;
    r.state = ResolvedParam::State::kValue;
    r.value = d.type.kind == ValueKind::kInt ? Value::Int(std::lround(v->second)) : Value::Scalar(v->second, d.type.dim);
    r.source = "table:" + table->name + " " + row->key;
    r.loc = row->loc;
    return true;
  }

  void CheckOverride(const model::ParamDecl& d, const model::Argument& a, const model::Skill& skill) {
    if (d.set == model::ParamSet::kInternal) {
      Diagnostic& diag = diags_.Report(DiagCode::kInternalOverride, a.loc,
                                       Quote(d.name) + " is an internal parameter of skill " + Quote(skill.name) +
                                           "; only the skill's author may change it");
      diag.notes.push_back({d.loc, "declared internal here"});
    } else if (d.set == model::ParamSet::kSecondary && (d.default_value || d.derive)) {
      diags_.Report(DiagCode::kSecondaryOverride, a.loc,
                    "overriding the secondary parameter " + Quote(d.name) + " of skill " + Quote(skill.name) +
                        (d.default_value ? " (default " + d.default_value->text + ")" : " (derived from table " + d.derive->table + ")"));
    }
  }

  void CheckRange(const ResolvedParam& r, const model::ParamDecl& d, const std::string& path) {
    if (r.state != ResolvedParam::State::kValue || !r.value || r.value->type.kind != ValueKind::kScalar) return;
    double v = r.value->s;
    std::string unit = d.unit.empty() ? model::SiUnitSymbol(d.type.dim) : d.unit;
    if ((d.min && v < *d.min - 1e-12 * std::abs(*d.min)) || (d.max && v > *d.max + 1e-12 * std::abs(*d.max))) {
      Diagnostic& diag = diags_.Report(DiagCode::kParamOutOfRange, r.loc.valid() ? r.loc : d.loc,
                                       Quote(d.name) + " of " + Quote(path) + " is " + FormatDouble(v) + " (SI), outside [" +
                                           (d.min ? FormatDouble(*d.min) : "-inf") + ", " + (d.max ? FormatDouble(*d.max) : "inf") + "]");
      diag.notes.push_back({d.loc, "the range is declared here"});
    }
  }

  void ResolveModels(Pending& p) {
    if (!p.node || !p.frame) return;
    for (const model::Binding& b : p.node->models) {
      if (!p.skill->FindModel(b.param)) {
        diags_.Report(DiagCode::kUnknownBinding, b.loc, "skill " + Quote(p.skill->name) + " has no model " + Quote(b.param));
        continue;
      }
      Target t = Follow(*p.frame, b.source);
      p.instance.models.push_back({b.param, t.path.empty() ? b.source : t.path});
    }
  }

  const model::Project& project_;
  const std::map<std::string, model::TaskContext>& contexts_;
  DiagnosticEngine& diags_;
  const model::ControllerProfile* profile_;
  std::vector<Pending> pending_;
  std::map<std::string, FlowState> flow_;
  std::vector<std::unique_ptr<Frame>> frames_;
  std::set<std::string> checked_skills_;
  std::set<std::string> missing_rows_;
  std::set<std::string> placed_;
  std::map<std::pair<const Frame*, std::string>, const Frame*> children_;
  model::FlatWorkflow flat_;
  struct ModelEnd {
    model::Pose pose;
    std::string by;
    SourceLoc loc;
  };
  std::map<std::string, ModelEnd> model_end_;
  int depth_ = 0;
};

}  // namespace

model::ResolvedProgram ResolveProgram(const model::Project& project,
                                      const std::map<std::string, model::TaskContext>& contexts,
                                      const ResolveOptions& options, DiagnosticEngine& diags) {
  Resolver r(project, contexts, options, diags);
  return r.Run();
}

}  // namespace tcc::resolve
