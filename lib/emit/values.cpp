#include "tcc/emit/values.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "tcc/support/number_format.h"
#include "tcc/support/strings.h"

namespace tcc::emit {

double Clean(double x) { return TidyNumber(x); }

nlohmann::json PoseJson(const model::Pose& pose) {
  Eigen::Quaterniond q = pose.rotation.normalized();
  if (q.w() < 0) q.coeffs() *= -1;  // one of the two equal quaternions, always the same one
  return {
      {"position", {Clean(pose.position.x()), Clean(pose.position.y()), Clean(pose.position.z())}},
      {"quaternion", {Clean(q.x()), Clean(q.y()), Clean(q.z()), Clean(q.w())}}};
}

nlohmann::json ValueJson(const model::Value& v, const std::string& unit) {
  nlohmann::json j;
  j["type"] = std::string(model::ValueKindName(v.type.kind));
  switch (v.type.kind) {
    case model::ValueKind::kBool:
      j["value"] = v.b;
      break;
    case model::ValueKind::kInt:
      j["value"] = v.i;
      break;
    case model::ValueKind::kScalar:
      j["value"] = Clean(v.s);
      break;
    case model::ValueKind::kVec3:
      j["value"] = {Clean(v.v.x()), Clean(v.v.y()), Clean(v.v.z())};
      break;
    case model::ValueKind::kRotation:
      j["value"] =
          PoseJson(model::Pose{model::Vec3::Zero(), Eigen::Quaterniond(v.r)})["quaternion"];
      break;
    case model::ValueKind::kPose:
      j["value"] = PoseJson(v.pose);
      break;
    case model::ValueKind::kString:
      j["value"] = v.str;
      break;
  }
  if (v.type.kind == model::ValueKind::kScalar || v.type.kind == model::ValueKind::kVec3) {
    std::string u = model::SiUnitSymbol(v.type.dim);
    if (!u.empty()) j["unit"] = u;
  }
  (void)unit;
  return j;
}

}  // namespace tcc::emit
