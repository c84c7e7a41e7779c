// The transfers (spec/motion.md) where the pipeline's stages meet them: the plan commands ask
// which orders have feasible transfers, and check and compile take an order that has them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tcc/model/resolved.h"
#include "tcc/motion/transfers.h"
#include "tcc/pipeline/plan.h"
#include "tcc/plan/assembly_plan.h"
#include "tcc/support/diagnostic_engine.h"
#include "tcc/support/source_manager.h"

namespace tcc::pipeline {

/// Reports \p from's diagnostics again into \p to, in their order.
void ReplayDiagnostics(const DiagnosticEngine& from, DiagnosticEngine& to);

/// The program of an analysed project, resolved without reporting anything (`tcc check`
/// reports), so that the plan commands can ask about transfers. nullopt when it does not
/// resolve, with the reason in \p why_not.
std::optional<model::ResolvedProgram> ResolveForTransfers(const AssemblyAnalysis& analysis,
                                                          SourceManager& sources,
                                                          std::string* why_not);

/// `tcc plan --sequences count`: with \p transfers, the orders whose every transfer is
/// feasible; else (or when that cannot be counted, which a note says) the orders the
/// precedence graph allows.
std::string RenderSequenceCount(const AssemblyAnalysis& analysis, bool transfers,
                                SourceManager& sources, DiagnosticEngine& diags,
                                OutputFormat format);

/// \p options with `order` set when the order the plan would take has an impossible transfer
/// and another order has none (a note says which and why). Unchanged when the plan's order is
/// feasible, when the program has a workflow (its order is the user's), or when no order is
/// feasible (`tcc check` then names what is in the way).
plan::PlanOptions WithFeasibleTransfers(const AssemblyAnalysis& analysis,
                                        const model::ResolvedProgram& program,
                                        const plan::PlanOptions& options, DiagnosticEngine& diags);

}  // namespace tcc::pipeline
