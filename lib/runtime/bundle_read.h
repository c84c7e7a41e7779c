// The bundle reader's parts (schema level), shared by bundle_read.cpp and fsm_read.cpp.
#pragma once

#include "tcc/runtime/bundle.h"

#include "node_read.h"

namespace tcc::runtime {

class BundleReader {
 public:
  explicit BundleReader(DiagnosticEngine& diags) : r_(diags, kBundleStyle) {}
  const Reader& r() const { return r_; }

  void Top(const Node& root, Bundle* b);
  /// A typed value object (or a shorthand: a bare number, string, bool, [x, y, z] or pose).
  bool Value(const Node& n, BValue* out) const;
  bool Param(const Node& n, runtime::Param* out) const;
  void Task(const Node& n, runtime::Task* out) const;
  void Fsm(const Node& n, runtime::Fsm* out, int depth) const;

 private:
  void Part(const Node& n, runtime::Part* out) const;
  void Cylinder(const Node& n, runtime::Cylinder* out) const;
  void Tool(const Node& n, runtime::Tool* out) const;
  void Robot(const Node& n, runtime::Robot* out) const;
  void Controller(const Node& n, Bundle* b) const;
  void Agent(const Node& n, bundle::Agent* out) const;
  void Schedule(const Node& n, Bundle* b) const;
  void Workflow(const Node& n, runtime::Workflow* out) const;
  void WorkflowNode(const Node& n, runtime::WorkflowNode* out) const;
  void State(const Node& n, runtime::State* out, int depth) const;
  void Monitor(const Node& n, runtime::Monitor* out) const;
  void Transition(const Node& n, runtime::Transition* out) const;
  void Calls(const Node& n, std::vector<Call>* out) const;
  void Conditions(const Node& n, std::vector<Condition>* out, const char* default_outcome) const;
  void Config(const Node& n, runtime::Config* out) const;
  bool TypeOf(const Node& type_node, const Node* unit_node, model::Type* out) const;

  Reader r_;
};

/// Nested blocks deeper than this are refused (a recursion guard for hostile input).
inline constexpr int kMaxBlockDepth = 16;

}  // namespace tcc::runtime
