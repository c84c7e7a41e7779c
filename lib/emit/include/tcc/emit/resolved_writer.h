// `tcc resolve` output: the resolved parameter table of every task instance.
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "tcc/model/resolved.h"

namespace tcc::emit {

struct ResolvedWriteOptions {
  bool show_hidden = false;  // hidden parameters stay out of user-facing views by default
  std::string profile;
};

std::string WriteResolvedJson(const model::ResolvedProgram& program,
                              const ResolvedWriteOptions& options);
/// One parameter as `tcc resolve --format json` writes it.
nlohmann::json ResolvedParamJson(const model::ResolvedParam& p);

/// One parameter's value as a user reads it (in its display unit; poses in mm and degrees).
std::string ResolvedParamDisplay(const model::ResolvedParam& p);

std::string WriteResolvedText(const model::ResolvedProgram& program,
                              const ResolvedWriteOptions& options);

}  // namespace tcc::emit
