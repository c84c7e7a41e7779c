// Skill selection rules (spec/std/selection.yaml, spec/skills.md "Selection"): per task type,
// candidate composed skills with applicability predicates over the task context, and where
// each skill parameter comes from.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tcc/model/expr.h"
#include "tcc/model/skill.h"
#include "tcc/support/source_loc.h"

namespace tcc::model {

/// Process-parameter inference for a candidate: a fuzzy rule base, its inputs as expressions
/// over the task context, and which context symbols its outputs become.
struct InferSpec {
  std::string rulebase;  // a file reference (std:rulebases/peg_in_hole.fll)
  SourceLoc loc;
  std::vector<Argument> inputs;  // rule-base input -> context expression
  std::vector<std::pair<std::string, std::string>> outputs;  // rule-base output -> context symbol
};

struct SkillCandidate {
  std::string skill;
  SourceLoc loc;
  ExprText when;  // a boolean expression over the task context
  std::string why;
  std::optional<InferSpec> infer;
  std::vector<Argument> params;  // skill parameter -> context expression
};

struct SelectionRule {
  std::string task_type;
  SourceLoc loc;
  std::vector<SkillCandidate> candidates;
};

}  // namespace tcc::model
