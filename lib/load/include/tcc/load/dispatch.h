// Reading execution events for `tcc plan --dispatch` (spec/plan.md "Dispatch"): JSON lines of
// `{"event", "task", "agent", "time"}`.
#pragma once

#include <string>
#include <vector>

#include "tcc/model/schedule.h"
#include "tcc/support/diagnostic_engine.h"
#include "tcc/support/source_manager.h"

namespace tcc::load {

/// Reads the events file \p path (as given on the command line): every line that is not blank
/// is one JSON object, parsed on its own with its own line numbers. Lines that are not events
/// (dispatch-bad-event: not an object, unknown or missing keys, an event other than `done` or
/// `takeover`) are reported and left out. Whether the task, the agent and the time fit the
/// plan is the replay's to check. An unreadable file is a fatal diagnostic.
std::vector<model::DispatchEvent> LoadDispatchEvents(const std::string& path,
                                                     SourceManager& sources,
                                                     DiagnosticEngine& diags);

}  // namespace tcc::load
