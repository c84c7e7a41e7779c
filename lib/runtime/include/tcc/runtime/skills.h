// The atomic skills the runner implements (spec/bundle.md "Atomic skills"): their
// configuration keys with types, and the outcomes their activities end on by themselves.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "tcc/model/value.h"
#include "tcc/runtime/bundle.h"

namespace tcc::runtime {

struct ConfigKey {
  std::string name;
  model::Type type;
  bool required = false;
  std::string summary;
};

struct SkillInfo {
  std::string name;
  std::string summary;
  std::vector<ConfigKey> config;
  /// Outcomes the activity ends on without a monitor (its built-in observers and its
  /// completion), besides the reserved ones.
  std::vector<std::string> outcomes;
  bool moves = false;  // a motion: collision and force safety observers apply

  const ConfigKey* FindKey(std::string_view key) const;
};

/// Every atomic skill, sorted by name.
const std::vector<SkillInfo>& AtomicSkills();
const SkillInfo* FindAtomicSkill(std::string_view name);
std::vector<std::string> AtomicSkillNames();

/// The outcomes of a dialog state.
const std::vector<std::string>& DialogOutcomes();
/// The answers a dialog state offers (its `choices`, or every dialog outcome) and the one
/// --auto gives (its `default`, or abort).
std::vector<std::string> DialogChoices(const State& dialog);
std::string DialogDefault(const State& dialog);

}  // namespace tcc::runtime
