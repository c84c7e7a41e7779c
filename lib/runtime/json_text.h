// Writing JSON text by hand: values of the expression language (strings and numbers as
// tcc/support/json_out.h writes them). (Sorted keys are the caller's job: std::map gives them.)
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "tcc/model/value.h"
#include "tcc/support/json_out.h"  // JsonQuote, JsonNumber

namespace tcc::runtime {

std::string JsonNumbers(const std::vector<double>& v);
std::string JsonStrings(const std::vector<std::string>& v);
/// scalar -> number, vec3 -> [x, y, z], pose -> {"position", "quaternion"}, ...
std::string ValueJson(const model::Value& v);
/// An object from already formatted members, keys sorted.
std::string JsonObject(const std::map<std::string, std::string>& members);

/// [x, y, z, qx, qy, qz, qw]
std::vector<double> PoseNumbers(const model::Pose& p);

}  // namespace tcc::runtime
