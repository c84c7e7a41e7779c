#include "tcc/emit/resolved_writer.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "tcc/emit/values.h"
#include "tcc/support/strings.h"

namespace tcc::emit {

namespace {

std::string Unit(const model::ResolvedParam& p) {
  if (!p.unit.empty()) return p.unit;
  if (p.type.kind == model::ValueKind::kScalar || p.type.kind == model::ValueKind::kVec3)
    return model::SiUnitSymbol(p.type.dim);
  return "";
}

nlohmann::json ParamJson(const model::ResolvedParam& p) {
  nlohmann::json j;
  j["name"] = p.name;
  j["type"] = std::string(model::ValueKindName(p.type.kind));
  std::string unit = Unit(p);
  if (!unit.empty()) j["unit"] = model::SiUnitSymbol(p.type.dim);
  j["set"] = std::string(model::ParamSetName(p.set));
  j["source"] = p.source;
  switch (p.state) {
    case model::ResolvedParam::State::kValue:
      if (p.value) j["value"] = ValueJson(*p.value)["value"];
      break;
    case model::ResolvedParam::State::kRuntime:
      j["expr"] = p.expr;
      break;
    case model::ResolvedParam::State::kTaught:
      j["teach"] = true;
      break;
    case model::ResolvedParam::State::kMissing:
      j["missing"] = true;
      break;
  }
  if (!p.binding.empty()) j["binding"] = p.binding;
  if (p.hidden) j["hidden"] = true;
  if (p.output) j["output"] = true;
  return j;
}

// Poses for people: millimetres and degrees.
std::string PoseText(const model::Pose& pose) {
  model::Value v = model::Value::MakePose(pose);
  Eigen::Matrix3d m = pose.rotation.toRotationMatrix();
  double pitch = std::asin(std::clamp(-m(2, 0), -1.0, 1.0));
  double roll = std::atan2(m(2, 1), m(2, 2)), yaw = std::atan2(m(1, 0), m(0, 0));
  auto mm = [](double x) { return FormatSignificant(std::abs(x) < 1e-9 ? 0 : x * 1000, 6); };
  auto deg = [](double x) { return FormatSignificant(std::abs(x) < 1e-9 ? 0 : x * 180 / M_PI, 6); };
  return "[" + mm(pose.position.x()) + ", " + mm(pose.position.y()) + ", " + mm(pose.position.z()) +
         "] mm, rpy [" + deg(roll) + ", " + deg(pitch) + ", " + deg(yaw) + "] deg";
}

// The value as a user reads it: in the declared display unit when there is one.
std::string Display(const model::ResolvedParam& p) {
  switch (p.state) {
    case model::ResolvedParam::State::kValue: {
      if (!p.value) return "(error)";
      const model::Value& v = *p.value;
      if (v.type.kind == model::ValueKind::kScalar && !p.unit.empty()) {
        double scale;
        model::Dimension d;
        size_t off, len;
        if (model::ParseUnit(p.unit, &scale, &d, &off, &len) && scale != 0)
          return FormatSignificant(v.s / scale, 6);
      }
      if (v.type.kind == model::ValueKind::kPose) return PoseText(v.pose);
      return v.ToString();
    }
    case model::ResolvedParam::State::kRuntime:
      return "at run time: " + p.expr;
    case model::ResolvedParam::State::kTaught:
      return "taught at run time";
    case model::ResolvedParam::State::kMissing:
      return "(missing)";
  }
  return "";
}

}  // namespace

nlohmann::json ResolvedParamJson(const model::ResolvedParam& p) { return ParamJson(p); }
std::string ResolvedParamDisplay(const model::ResolvedParam& p) { return Display(p); }

std::string WriteResolvedJson(const model::ResolvedProgram& program,
                              const ResolvedWriteOptions& options) {
  nlohmann::json instances = nlohmann::json::array();
  for (const model::TaskInstance& t : program.instances) {
    nlohmann::json params = nlohmann::json::array();
    for (const model::ResolvedParam& p : t.params) {
      if (p.hidden && !options.show_hidden) continue;
      params.push_back(ParamJson(p));
    }
    nlohmann::json j = {{"path", t.path}, {"skill", t.skill}, {"params", params}};
    if (!t.task.empty()) j["task"] = t.task;
    if (!t.selection_reason.empty()) j["selection"] = t.selection_reason;
    if (!t.models.empty()) {
      nlohmann::json models = nlohmann::json::object();
      for (const auto& m : t.models) models[m.name] = m.bound;
      j["models"] = models;
    }
    instances.push_back(j);
  }
  nlohmann::json flow = nlohmann::json::array();
  for (const model::ResolvedFlowParam& f : program.flow) {
    nlohmann::json j = {{"name", f.path},
                        {"type", std::string(model::ValueKindName(f.type.kind))},
                        {"runtime", f.runtime},
                        {"readers", f.readers},
                        {"writers", f.writers}};
    if (f.value) j["value"] = ValueJson(*f.value)["value"];
    flow.push_back(j);
  }
  nlohmann::json doc = {{"instances", instances}, {"flow", flow}};
  if (!options.profile.empty()) doc["profile"] = options.profile;
  return doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string WriteResolvedText(const model::ResolvedProgram& program,
                              const ResolvedWriteOptions& options) {
  std::string out;
  for (const model::TaskInstance& t : program.instances) {
    out += t.path + "  (skill " + (t.skill.empty() ? std::string("?") : t.skill);
    if (!t.selection_reason.empty()) out += ": " + t.selection_reason;
    out += ")\n";
    std::vector<std::vector<std::string>> rows = {{"parameter", "value", "unit", "set", "source"}};
    for (const model::ResolvedParam& p : t.params) {
      if (p.hidden && !options.show_hidden) continue;
      rows.push_back({p.name, Display(p),
                      p.state == model::ResolvedParam::State::kValue
                          ? (p.unit.empty() ? Unit(p) : p.unit)
                          : "",
                      std::string(model::ParamSetName(p.set)), p.source});
    }
    std::vector<size_t> w(5, 0);
    for (const auto& r : rows) {
      for (size_t i = 0; i < 5; ++i) w[i] = std::max(w[i], r[i].size());
    }
    for (const auto& r : rows) {
      std::string line = "  ";
      for (size_t i = 0; i < 5; ++i)
        line += r[i] + (i < 4 ? std::string(w[i] - r[i].size() + 2, ' ') : "");
      while (!line.empty() && line.back() == ' ') line.pop_back();
      out += line + "\n";
    }
    for (const auto& m : t.models) out += "  model " + m.name + " = " + m.bound + "\n";
    out += "\n";
  }
  if (!program.flow.empty()) {
    out += "flow parameters\n";
    for (const model::ResolvedFlowParam& f : program.flow) {
      out += "  " + f.path + ": " + std::string(model::ValueKindName(f.type.kind));
      if (f.runtime)
        out += ", written at run time by " + Join(f.writers, ", ");
      else if (f.value)
        out += " = " + f.value->ToString();
      if (!f.readers.empty()) out += "; read by " + Join(f.readers, ", ");
      out += "\n";
    }
  }
  return out;
}

}  // namespace tcc::emit
