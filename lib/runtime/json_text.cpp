#include "json_text.h"

#include <cmath>

#include "tcc/support/json_out.h"
#include "tcc/support/strings.h"

namespace tcc::runtime {

std::string JsonNumbers(const std::vector<double>& v) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) out += ",";
    out += JsonNumber(v[i]);
  }
  return out + "]";
}

std::string JsonStrings(const std::vector<std::string>& v) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) out += ",";
    out += JsonQuote(v[i]);
  }
  return out + "]";
}

std::vector<double> PoseNumbers(const model::Pose& p) {
  return {p.position.x(), p.position.y(), p.position.z(), p.rotation.x(),
          p.rotation.y(), p.rotation.z(), p.rotation.w()};
}

std::string ValueJson(const model::Value& v) {
  using model::ValueKind;
  switch (v.type.kind) {
    case ValueKind::kBool:
      return v.b ? "true" : "false";
    case ValueKind::kInt:
      return std::to_string(v.i);
    case ValueKind::kScalar:
      return JsonNumber(v.s);
    case ValueKind::kVec3:
      return JsonNumbers({v.v.x(), v.v.y(), v.v.z()});
    case ValueKind::kRotation: {
      Eigen::Quaterniond q(v.r);
      return JsonNumbers({q.x(), q.y(), q.z(), q.w()});
    }
    case ValueKind::kPose: {
      const model::Pose& p = v.pose;
      return "{\"position\":" + JsonNumbers({p.position.x(), p.position.y(), p.position.z()}) +
             ",\"quaternion\":" +
             JsonNumbers({p.rotation.x(), p.rotation.y(), p.rotation.z(), p.rotation.w()}) + "}";
    }
    case ValueKind::kString:
      return JsonQuote(v.str);
  }
  return "null";
}

std::string JsonObject(const std::map<std::string, std::string>& members) {
  std::string out = "{";
  bool first = true;
  for (const auto& [k, v] : members) {
    if (!first) out += ",";
    first = false;
    out += JsonQuote(k) + ":" + v;
  }
  return out + "}";
}

}  // namespace tcc::runtime
