#include "tcc/emit/infer_writer.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "tcc/emit/assembly_graphs.h"
#include "tcc/emit/resolved_writer.h"
#include "tcc/emit/values.h"
#include "tcc/support/strings.h"

namespace tcc::emit {

namespace {

const model::TaskInstance* FirstInstance(const InferReport& r, const std::string& task) {
  if (!r.program) return nullptr;
  for (const model::TaskInstance& i : r.program->instances) {
    if (i.task == task) return &i;
  }
  return nullptr;
}

const model::TaskSelection* SelectionOf(const InferReport& r, const std::string& task) {
  if (!r.selections) return nullptr;
  auto it = r.selections->find(task);
  return it == r.selections->end() ? nullptr : &it->second;
}

// The rule-base output a fuzzy-inferred parameter came from, if it did.
bool FromInference(const model::ResolvedParam& p) { return p.source.rfind("fuzzy:", 0) == 0; }

// The rule-base output variable a parameter's value came from (its context symbol is the
// parameter's name in the shipped selection rules); empty when it cannot tell.
std::string OutputFor(const model::InferenceTrace& t, const std::string& param) {
  for (const auto& [out, symbol] : t.outputs) {
    if (symbol == param) return out;
  }
  return "";
}

bool Concludes(const model::FiredRule& f, const std::string& out) {
  return out.empty() || std::find(f.outputs.begin(), f.outputs.end(), out) != f.outputs.end();
}

nlohmann::json InferenceJson(const model::InferenceTrace& t, const std::string& param) {
  std::string out = OutputFor(t, param);
  nlohmann::json j;
  j["rulebase"] = t.rulebase;
  nlohmann::json in = nlohmann::json::object();
  for (const auto& i : t.inputs) in[i.variable] = {{"value", Clean(i.value)}, {"unit", i.unit}};
  j["inputs"] = in;
  nlohmann::json rules = nlohmann::json::array();
  for (const model::FiredRule& f : t.fired) {
    if (!Concludes(f, out)) continue;
    rules.push_back(
        {{"block", f.block}, {"rule", f.rule + 1}, {"degree", Clean(f.degree)}, {"text", f.text}});
  }
  j["fired"] = rules;
  return j;
}

nlohmann::json SkillJson(const InferReport& r, const model::Task& task,
                         const model::TaskInstance* inst) {
  nlohmann::json j;
  std::string skill = inst ? inst->skill : task.skill;
  std::string reason = inst ? inst->selection_reason : "";
  if (!inst && r.contexts) {
    if (auto it = r.contexts->find(task.name); it != r.contexts->end() && skill.empty()) {
      skill = it->second.skill;
      reason = it->second.selection_reason;
    }
  }
  j["name"] = skill.empty() ? nlohmann::json() : nlohmann::json(skill);
  j["reason"] = !task.skill.empty() ? std::string("given in the task ('skill:')") : reason;
  const model::TaskSelection* sel = SelectionOf(r, task.name);
  if (r.explain && sel) {
    nlohmann::json c = nlohmann::json::array();
    for (const model::CandidateTrial& t : sel->trials) {
      nlohmann::json e = {{"skill", t.skill},
                          {"when", t.when},
                          {"result", std::string(model::CandidateResultName(t.result))}};
      if (!t.detail.empty()) e["detail"] = t.detail;
      c.push_back(e);
    }
    j["candidates"] = c;
  }
  return j;
}

nlohmann::json ParametersJson(const InferReport& r, const model::Task& task,
                              const model::TaskInstance* inst) {
  nlohmann::json params = nlohmann::json::object();
  if (!inst) return params;
  const model::TaskSelection* sel = SelectionOf(r, task.name);
  for (const model::ResolvedParam& p : inst->params) {
    if (p.hidden) continue;
    nlohmann::json j = ResolvedParamJson(p);
    j.erase("name");
    if (r.explain && FromInference(p) && sel && sel->inference)
      j["inference"] = InferenceJson(*sel->inference, p.name);
    params[p.name] = j;
  }
  return params;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

std::string Pad(std::string s, size_t n) {
  if (s.size() < n) s.resize(n, ' ');
  return s + " ";
}

}  // namespace

std::string InferJson(const InferReport& r) {
  nlohmann::json j = nlohmann::json::parse(TaskGeometryJson(*r.project, *r.geometry));
  for (const model::Task& task : r.project->tasks) {
    const model::TaskInstance* inst = FirstInstance(r, task.name);
    nlohmann::json& t = j["tasks"][task.name];
    t["skill"] = SkillJson(r, task, inst);
    t["parameters"] = ParametersJson(r, task, inst);
  }
  if (!r.program) j["resolved"] = false;
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string InferText(const InferReport& r) {
  std::string geometry = TaskGeometryText(*r.project, *r.geometry);
  // The geometry text has one block per task, in task order, each starting at column 0.
  std::vector<std::string> blocks;
  for (const std::string& line : Lines(geometry)) {
    if (!line.empty() && line[0] != ' ') blocks.emplace_back();
    if (!blocks.empty()) blocks.back() += line + "\n";
  }
  std::string s;
  for (size_t i = 0; i < r.project->tasks.size(); ++i) {
    const model::Task& task = r.project->tasks[i];
    const model::TaskInstance* inst = FirstInstance(r, task.name);
    if (i < blocks.size()) s += blocks[i];
    nlohmann::json skill = SkillJson(r, task, inst);
    s += "  skill             " +
         (skill["name"].is_null() ? std::string("(none)") : skill["name"].get<std::string>());
    std::string reason = skill["reason"].get<std::string>();
    s += reason.empty() ? "\n" : " (" + reason + ")\n";
    if (skill.contains("candidates")) {
      for (const auto& c : skill["candidates"]) {
        s += "    candidate " + c["skill"].get<std::string>() + " when " +
             c["when"].get<std::string>() + ": " + c["result"].get<std::string>() +
             (c.contains("detail") ? " (" + c["detail"].get<std::string>() + ")" : "") + "\n";
      }
    }
    if (!inst) continue;
    const model::TaskSelection* sel = SelectionOf(r, task.name);
    for (const model::ResolvedParam& p : inst->params) {
      if (p.hidden || p.set == model::ParamSet::kInternal) continue;
      std::string unit = p.unit.empty() && p.type.kind == model::ValueKind::kScalar
                             ? model::SiUnitSymbol(p.type.dim)
                             : p.unit;
      s += "  " + Pad(p.name, 16) +
           Pad(ResolvedParamDisplay(p) + (unit.empty() ? "" : " " + unit), 36) + p.source + "\n";
      if (r.explain && FromInference(p) && sel && sel->inference) {
        const model::InferenceTrace& t = *sel->inference;
        std::vector<std::string> in;
        for (const auto& x : t.inputs)
          in.push_back(x.variable + " = " + FormatSignificant(x.value, 6) +
                       (x.unit.empty() ? "" : " " + x.unit));
        s += "    inputs: " + Join(in, ", ") + "\n";
        for (const model::FiredRule& f : t.fired) {
          if (!Concludes(f, OutputFor(t, p.name))) continue;
          s += "    rule " + std::to_string(f.rule + 1) + " (" + FormatSignificant(f.degree, 4) +
               "): " + f.text + "\n";
        }
      }
    }
  }
  return s;
}

}  // namespace tcc::emit
