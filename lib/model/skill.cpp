#include "tcc/model/skill.h"

#include <algorithm>

#include "tcc/model/table.h"
#include "tcc/model/workflow.h"

namespace tcc::model {

std::string_view ParamSetName(ParamSet s) {
  switch (s) {
    case ParamSet::kPrimary:
      return "primary";
    case ParamSet::kSecondary:
      return "secondary";
    case ParamSet::kInternal:
      return "internal";
  }
  return "secondary";
}

namespace {
template <typename T>
const T* FindByName(const std::vector<T>& v, std::string_view n) {
  auto it = std::find_if(v.begin(), v.end(), [&](const T& x) { return x.name == n; });
  return it == v.end() ? nullptr : &*it;
}
}  // namespace

const ParamDecl* AtomicSkill::FindParam(std::string_view n) const { return FindByName(params, n); }
const CommandSignature* ControllerProfile::FindCommand(std::string_view n) const {
  return FindByName(commands, n);
}
bool ControllerProfile::Implements(std::string_view atomic) const {
  return std::find(implements.begin(), implements.end(), atomic) != implements.end();
}
const ParamDecl* Skill::FindParam(std::string_view n) const { return FindByName(params, n); }
const SkillNode* Skill::FindNode(std::string_view n) const { return FindByName(nodes, n); }
const ModelInstance* Skill::FindModel(std::string_view n) const { return FindByName(models, n); }
const WorkflowNode* Workflow::FindNode(std::string_view n) const { return FindByName(nodes, n); }
const FlowParam* Workflow::FindParam(std::string_view n) const { return FindByName(params, n); }

const TableRow* Table::FindRow(std::string_view k) const {
  auto it = std::find_if(rows.begin(), rows.end(), [&](const TableRow& r) { return r.key == k; });
  return it == rows.end() ? nullptr : &*it;
}
const TableColumn* Table::FindColumn(std::string_view c) const { return FindByName(columns, c); }

}  // namespace tcc::model
