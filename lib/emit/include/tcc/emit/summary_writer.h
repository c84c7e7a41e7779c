// A few lines saying what was loaded (`make demo`, `tcc check -v`).
#pragma once

#include <string>

#include "tcc/model/project.h"

namespace tcc::emit {

/// The project's name and files, its parts (features, mesh sizes), tasks and cell.
std::string ProjectSummary(const model::Project& project);

}  // namespace tcc::emit
