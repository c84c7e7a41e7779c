#include "tcc/runtime/taught.h"

#include <map>

#include "tcc/support/strings.h"

#include "json_text.h"

namespace tcc::runtime {

namespace {

std::string WithUnit(double x, const std::string& unit) {
  std::string s = FormatDouble(x);
  return unit.empty() || unit == "1" || x == 0 ? s : s + " " + unit;
}

}  // namespace

std::string YamlValue(const model::Value& v, const std::string& unit_hint) {
  using model::ValueKind;
  std::string unit = unit_hint.empty() ? model::SiUnitSymbol(v.type.dim) : unit_hint;
  if (v.type.dim.dimensionless()) unit.clear();
  switch (v.type.kind) {
    case ValueKind::kBool:
      return v.b ? "true" : "false";
    case ValueKind::kInt:
      return std::to_string(v.i);
    case ValueKind::kScalar:
      return WithUnit(v.s, unit);
    case ValueKind::kVec3:
      return "[" + WithUnit(v.v.x(), unit) + ", " + WithUnit(v.v.y(), unit) + ", " +
             WithUnit(v.v.z(), unit) + "]";
    case ValueKind::kRotation: {
      Eigen::Quaterniond q(v.r);
      return "{quaternion: [" + FormatDouble(q.x()) + ", " + FormatDouble(q.y()) + ", " +
             FormatDouble(q.z()) + ", " + FormatDouble(q.w()) + "]}";
    }
    case ValueKind::kPose: {
      const model::Pose& p = v.pose;
      return "{position: [" + WithUnit(p.position.x(), "m") + ", " + WithUnit(p.position.y(), "m") +
             ", " + WithUnit(p.position.z(), "m") + "], quaternion: [" +
             FormatDouble(p.rotation.x()) + ", " + FormatDouble(p.rotation.y()) + ", " +
             FormatDouble(p.rotation.z()) + ", " + FormatDouble(p.rotation.w()) + "]}";
    }
    case ValueKind::kString:
      return JsonQuote(v.str);
  }
  return "null";
}

std::string RenderTaught(const Bundle& bundle, const std::vector<TaughtValue>& taught) {
  std::map<std::string, std::map<std::string, std::string>> by_task;
  for (const TaughtValue& t : taught) by_task[t.task][t.param] = YamlValue(t.value, t.unit);
  std::string out = "# Parameters taught with tcc-run --teach (bundle '" + bundle.name + "'" +
                    (bundle.source_hash.empty() ? "" : ", " + bundle.source_hash) + ").\n" +
                    "# Merge each task's params into tasks.<task>.params of the workflow YAML\n" +
                    "# (spec/runtime.md \"Teach-in\"), then compile again.\n";
  if (by_task.empty()) return out + "tasks: {}\n";
  out += "tasks:\n";
  for (const auto& [task, params] : by_task) {
    out += "  " + task + ":\n    params:\n";
    for (const auto& [name, value] : params) out += "      " + name + ": " + value + "\n";
  }
  return out;
}

}  // namespace tcc::runtime
