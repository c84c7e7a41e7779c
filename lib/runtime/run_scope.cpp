#include "run_scope.h"

namespace tcc::runtime {

namespace {

using model::Value;
using model::ValueKind;

std::optional<Value> Coerced(const Value& v, const model::Type& t) {
  Value out;
  if (!model::CoerceValue(v, t, model::Dialect::kTcc, &out)) return std::nullopt;
  return out;
}

}  // namespace

void RunScope::SetTask(const Task* task) {
  task_ = task;
  values_.clear();
  result_.reset();
  if (!task) return;
  for (const runtime::Param& p : task->params) {
    if (p.value && p.value->constant) values_[p.name] = *p.value->constant;
  }
}

std::optional<Value> RunScope::Param(const std::string& name, std::string* error) {
  const runtime::Param* p = task_ ? task_->FindParam(name) : nullptr;
  if (!p) return std::nullopt;
  if (!p->binding.empty()) {
    auto f = flow_.find(p->binding);
    if (f != flow_.end()) return f->second;
    auto own = values_.find(name);
    if (own != values_.end()) return own->second;
    if (error) *error = "flow parameter '" + p->binding + "' has no value yet";
    return std::nullopt;
  }
  auto it = values_.find(name);
  if (it != values_.end()) return it->second;
  if (p->value && p->value->is_expr()) {
    if (!evaluating_.insert(name).second) {
      if (error) *error = "parameter '" + name + "' depends on itself";
      return std::nullopt;
    }
    std::optional<Value> v = Eval(*p->value, error);
    evaluating_.erase(name);
    return v;
  }
  if (error)
    *error = "parameter '" + name + "' has no value" +
             (p->teach ? " (it is taught: run with --teach)" : "");
  return std::nullopt;
}

std::string RunScope::SetParam(const std::string& name, const Value& v) {
  const runtime::Param* p = task_ ? task_->FindParam(name) : nullptr;
  Value stored = v;
  if (p) {
    if (std::optional<Value> c = Coerced(v, p->type)) stored = *c;
  }
  values_[name] = stored;
  if (p && !p->binding.empty()) {
    flow_[p->binding] = stored;
    return p->binding;
  }
  return "";
}

std::optional<Value> RunScope::Runtime(std::string_view name) const {
  const Sensors& s = backend_.sensors();
  if (name == "tcp") return Value::MakePose(s.tcp);
  if (name == "force") return Value::Vector(s.force, model::dim::kForce);
  if (name == "torque") return Value::Vector(s.torque, model::dim::kTorque);
  if (name == "gripper_closed") return Value::Bool(s.gripper == "closed");
  if (name == "holding") return Value::String(s.holding);
  if (name == "time") return Value::Scalar(s.time, model::dim::kTime);
  if (name == "last_outcome") return Value::String(last_outcome_);
  if (name == "_RESULT") {
    if (result_) return result_;
    return std::nullopt;
  }
  size_t dot = name.find('.');
  if (dot == std::string_view::npos) return std::nullopt;
  const Part* part = bundle_.FindPart(name.substr(0, dot));
  if (!part) return std::nullopt;
  std::string_view what = name.substr(dot + 1);
  if (what == "start") return Value::MakePose(part->start);
  if (what == "assembled") return Value::MakePose(part->assembled);
  std::optional<model::Pose> now = backend_.PartPose(part->name);
  if (!now) return std::nullopt;
  if (what == "pose") return Value::MakePose(*now);
  auto f = part->features.find(std::string(what));
  if (f == part->features.end()) return std::nullopt;
  return Value::MakePose(*now * f->second);
}

const model::Symbol* RunScope::Lookup(std::string_view name) {
  std::string key(name);
  std::optional<Value> v;
  if (task_ && task_->FindParam(key)) {
    v = Param(key);
  } else if (const runtime::Param* f = bundle_.FindFlow(key)) {
    auto it = flow_.find(key);
    if (it != flow_.end()) {
      v = it->second;
    } else if (f->value && f->value->constant) {
      v = f->value->constant;
    }
  } else {
    v = Runtime(name);
  }
  model::Symbol& sym = cache_[key];
  sym.value = v;
  if (v) sym.type = v->type;
  return &sym;
}

std::optional<Value> RunScope::Eval(const BValue& b, std::string* error) {
  if (b.constant) return Coerced(*b.constant, b.type).value_or(*b.constant);
  if (!b.expr) {
    if (error) *error = "expression '" + b.expr_text + "' was not checked";
    return std::nullopt;
  }
  std::string why;
  std::optional<Value> v = model::EvalExpr(
      *b.expr, [this](std::string_view n) { return Lookup(n); }, model::Dialect::kTcc, &why);
  if (!v) {
    if (error)
      *error = "cannot evaluate '" + b.expr_text + "'" +
               (why.empty() ? ": a name has no value yet" : ": " + why);
    return std::nullopt;
  }
  if (std::optional<Value> c = Coerced(*v, b.type)) return c;
  return v;
}

}  // namespace tcc::runtime
