// Writers for `tcc stn solve` (spec/stn.md): the schedules or the negative cycle of an STN, and
// its minimal dispatchable network, as JSON or text.
#pragma once

#include <string>

#include "tcc/model/stn.h"

namespace tcc::emit {

/// `{"consistent": true, "earliest": {event: s}, "latest": {...}}` (keys sorted; null when
/// unbounded), or `{"consistent": false, "negative_cycle", "cycle_constraints",
/// "cycle_weight"}`.
std::string StnSolutionJson(const model::Stn& stn, const model::StnSolution& solution);
/// A table of windows, or the cycle's edges with the bounds behind them.
std::string StnSolutionText(const model::Stn& stn, const model::StnSolution& solution);

/// The network in the `tcc stn solve` input format (`{"events", "constraints"}`), its edges
/// merged into one constraint per pair of events.
std::string DispatchableJson(const model::Stn& stn, const model::DispatchableStn& network);
/// One line per pair of events, `min <= t(to) - t(from) <= max`.
std::string DispatchableText(const model::Stn& stn, const model::DispatchableStn& network);

}  // namespace tcc::emit
