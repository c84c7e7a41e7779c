// The names run-time expressions may read (spec/runtime.md "Expressions"): the task's
// parameters, the flow parameters, `_RESULT`, the robot's sensors and the parts' poses.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tcc/model/expr_lang.h"
#include "tcc/runtime/bundle.h"

#include "node_read.h"

namespace tcc::runtime {

/// Names with their types (values unknown until the run).
struct SymbolTable {
  std::map<std::string, model::Symbol> symbols;
  model::SymbolLookup Lookup() const;
  std::vector<std::string> Names() const;
};

/// The scope of a task instance (\p task), or of the workflow's decisions (nullptr).
SymbolTable ScopeTypes(const Bundle& bundle, const Task* task);

/// The run-time names every scope has, with their types: tcp, force, torque, gripper_closed,
/// holding, time; `<part>.pose`, `.start`, `.assembled`, `.<feature>`.
void AddRuntimeSymbols(const Bundle& bundle, SymbolTable* table);

/// Parses \p text (located at \p loc) and checks it against \p table, wanting a value that
/// \p want accepts. Problems are reported as bad-expression at their characters; nullptr then.
std::shared_ptr<const model::Expr> CheckRuntimeExpr(const std::string& text, const SourceLoc& loc,
                                                    const model::Type& want,
                                                    const SymbolTable& table, const Reader& r);

}  // namespace tcc::runtime
