// What one ResolveProgram call shares between its parts: workflow_flatten.cpp (sub-workflow
// frames and the flat workflow), task_instances.cpp (an instance per task node),
// flow_bindings.cpp (flow parameters and what names stand for), param_values.cpp (the value
// of every parameter) and model_bindings.cpp (the models a skill works on). Private to
// lib/resolve.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "tcc/model/project.h"
#include "tcc/model/resolved.h"
#include "tcc/resolve/resolve.h"
#include "tcc/support/diagnostic_engine.h"

#include "scope.h"

namespace tcc::resolve::resolver {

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
  std::optional<model::Value> value;
  bool runtime = false;
  std::vector<std::string> readers, writers;
  SourceLoc loc;
};

// Where a name used in a frame lands: a flow parameter path, a part, or a frame's pose.
struct Target {
  enum Kind { kNone, kFlow, kPart, kMaster, kFrame } kind = kNone;
  std::string path;                 // flow path, part name or master name
  std::optional<model::Pose> pose;  // kFrame
};

// A task instance whose parameters are resolved once every instance exists.
struct Pending {
  model::TaskInstance instance;
  const model::Skill* skill = nullptr;
  const model::Task* task = nullptr;
  const model::WorkflowNode* node = nullptr;
  const Frame* frame = nullptr;
  std::set<std::string> placed;  // parts assembled before this instance runs
};

// Where a task leaves a model, for the next task that uses it.
struct ModelEnd {
  model::Pose pose;
  std::string by;
  SourceLoc loc;
};

struct ResolverState {
  ResolverState(const model::Project& p, const std::map<std::string, model::TaskContext>& c,
                const ResolveOptions& options, DiagnosticEngine& d)
      : project(p), contexts(c), diags(d), profile(p.FindProfile(SelectedProfile(p, options))) {}

  const model::Project& project;
  const std::map<std::string, model::TaskContext>& contexts;
  DiagnosticEngine& diags;
  const model::ControllerProfile* profile;
  std::vector<Pending> pending;
  std::map<std::string, FlowState> flow;
  // Frames live as long as the resolver: Pending::frame, children and Frame::parent point at
  // them.
  std::vector<std::unique_ptr<Frame>> frames;
  std::set<std::string> checked_skills;
  std::set<std::string> missing_rows;
  std::set<std::string> placed;
  std::map<std::pair<const Frame*, std::string>, const Frame*> children;
  model::FlatWorkflow flat;
  std::map<std::string, ModelEnd> model_end;
  int depth = 0;
};

// workflow_flatten.cpp
const Frame& NewFrame(ResolverState& s, Frame f);
/// Instantiates the task nodes of \p f, and frames for its sub-workflow calls, in run order.
void Expand(ResolverState& s, const Frame& f);
/// The flat node that running \p f starts at.
std::string EntryOf(const ResolverState& s, const Frame& f, int depth = 0);
/// Appends the nodes of \p f, sub-workflows inlined, to s.flat.
void Flatten(ResolverState& s, const Frame& f);

// task_instances.cpp
void Instantiate(ResolverState& s, const Frame* f, const model::WorkflowNode* node,
                 const model::Task* task, const std::string& path);
const model::TaskContext* FindContext(const ResolverState& s, const std::string& task);

// flow_bindings.cpp
void DeclareFlow(ResolverState& s, const Frame& f);
const model::Binding* FindBinding(const std::vector<model::Binding>& list, std::string_view name);
Target Follow(const ResolverState& s, const Frame& f, const std::string& name,
              const std::set<std::string>& placed = {});
/// Records which instances read and write the flow parameters \p node binds.
void NoteFlowUse(ResolverState& s, const Pending& p, const Frame& f,
                 const model::WorkflowNode& node);
void SetFromBinding(ResolverState& s, model::ResolvedParam& r, const model::ParamDecl& d,
                    const model::Binding& b, const Frame& f, const std::set<std::string>& placed);
void CheckBindingType(ResolverState& s, const model::ParamDecl& d, const model::Binding& b,
                      const Frame& f, const std::set<std::string>& placed);

// param_values.cpp
void ResolveInstance(ResolverState& s, Pending& p);

// model_bindings.cpp
void ResolveModels(ResolverState& s, Pending& p);
void CheckModelPoses(ResolverState& s, const Pending& p, const Scope& scope,
                     model::Dialect dialect);

// task_fsm.cpp
/// \p instance's skill as the runner runs it, every value checked and folded.
bundle::Fsm ResolveTaskFsm(const model::Project& project, const model::Skill& skill,
                           const model::TaskInstance& instance, DiagnosticEngine& diags);

}  // namespace tcc::resolve::resolver
