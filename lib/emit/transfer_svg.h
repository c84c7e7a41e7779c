// The report's drawing of the transfers (spec/report.md "Transfers"): a top view and a side
// view of the cell with the parts' footprints and the tool's paths. Private to lib/emit.
#pragma once

#include <string>
#include <vector>

#include "tcc/emit/report_writer.h"
#include "tcc/model/project.h"

namespace tcc::emit {

/// An inline SVG, or an empty string when no transfer has a path to draw.
std::string TransfersSvg(const model::Project& project,
                         const std::vector<ReportTransfer>& transfers);

}  // namespace tcc::emit
