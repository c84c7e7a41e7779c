#include "tcc/model/node.h"

#include <charconv>
#include <cmath>

#include "tcc/support/number_format.h"

namespace tcc::model {

const Node* Node::Find(std::string_view key) const {
  for (size_t i = 0; i < keys.size(); ++i) {
    if (keys[i].scalar == key) return &items[i];
  }
  return nullptr;
}

std::string Node::KindName() const {
  switch (kind) {
    case Kind::kNull:
      return "null";
    case Kind::kSequence:
      return "sequence";
    case Kind::kMapping:
      return "mapping";
    case Kind::kScalar: {
      if (quoted) return "string";
      bool b;
      double d;
      if (ScalarToBool(*this, &b)) return "boolean";
      if (ScalarToDouble(*this, &d)) return "number";
      if (ScalarIsNull(*this)) return "null";
      return "string";
    }
  }
  return "value";
}

bool ScalarIsNull(const Node& n) {
  if (n.is_null()) return true;
  if (!n.is_scalar() || n.quoted) return false;
  return n.scalar == "~" || n.scalar == "null" || n.scalar == "Null" || n.scalar == "NULL" ||
         n.scalar.empty();
}

bool ScalarToBool(const Node& n, bool* value) {
  if (!n.is_scalar() || n.quoted) return false;
  const std::string& s = n.scalar;
  if (s == "true" || s == "True" || s == "TRUE") {
    *value = true;
    return true;
  }
  if (s == "false" || s == "False" || s == "FALSE") {
    *value = false;
    return true;
  }
  return false;
}

bool ScalarToDouble(const Node& n, double* value) {
  if (!n.is_scalar() || n.quoted) return false;
  std::string_view s = n.scalar;
  if (s == ".inf" || s == ".Inf" || s == ".INF" || s == "+.inf" || s == "+.Inf" || s == "+.INF") {
    *value = HUGE_VAL;
    return true;
  }
  if (s == "-.inf" || s == "-.Inf" || s == "-.INF") {
    *value = -HUGE_VAL;
    return true;
  }
  if (s == ".nan" || s == ".NaN" || s == ".NAN") {
    *value = std::nan("");
    return true;
  }
  return ParseDecimal(s, value);
}

}  // namespace tcc::model
