#include "tcc/runtime/skills.h"

#include <algorithm>

namespace tcc::runtime {

namespace {

using model::Dimension;
using model::Type;
using model::ValueKind;
namespace dim = model::dim;

Type Scalar(Dimension d) { return Type{ValueKind::kScalar, d, false}; }
Type Kind(ValueKind k) { return Type{k, Dimension{}, false}; }
const Dimension kDamping{0, -1, 1, 0};  // (m/s)/N = s/kg

std::vector<SkillInfo> MakeSkills() {
  const Type pose = Kind(ValueKind::kPose);
  const Type str = Kind(ValueKind::kString);
  const Type direction{ValueKind::kVec3, Dimension{}, false};
  std::vector<SkillInfo> s = {
      {"move_cartesian",
       "straight-line Cartesian motion with velocity and acceleration limits",
       {{"goal", pose, true, "the TCP goal in the cell frame"},
        {"speed", Scalar(dim::kVelocity), false, "m/s (default: the robot's max_speed)"},
        {"acceleration", Scalar(dim::kAcceleration), false,
         "m/s^2 (default: the robot's max_acceleration)"},
        {"tolerance", Scalar(dim::kLength), false, "m, for `reached` (default 0.0001)"},
        {"timeout", Scalar(dim::kTime), false, "s, for the `timeout` monitor the compiler writes"}},
       {"reached", "force_exceeded"},
       true},
      {"guarded_cartesian",
       "Cartesian motion that stops on contact",
       {{"goal", pose, true, "the TCP goal in the cell frame"},
        {"speed", Scalar(dim::kVelocity), false, "m/s (default 0.01)"},
        {"acceleration", Scalar(dim::kAcceleration), false, "m/s^2"},
        {"force_threshold", Scalar(dim::kForce), true,
         "N: contact when the force along `axis` reaches it"},
        {"axis", direction, false, "in the task frame (default [0, 0, 1])"},
        {"task_frame", pose, false, "the frame `axis` is given in (default: the cell frame)"},
        {"timeout", Scalar(dim::kTime), false, "s, for the `timeout` monitor the compiler writes"}},
       {"contact", "reached", "force_exceeded"},
       true},
      {"cylinder_insert",
       "damping force control along the task frame's z with dither torques about x and y",
       {{"task_frame", pose, true, "the insertion frame (z along the cylinder axis)"},
        {"insertion_force", Scalar(dim::kForce), true,
         "N along the task frame's z (negative pushes along -z)"},
        {"insertion_length", Scalar(dim::kLength), true, "m travelled for `inserted`"},
        {"dither_amplitude", Scalar(dim::kTorque), false, "N*m (default 0)"},
        {"dither_frequency", Scalar(dim::kFrequency), false, "Hz (default 2)"},
        {"damping", Scalar(kDamping), false, "(m/s)/N (default 0.002)"},
        {"timeout", Scalar(dim::kTime), false, "s for `timeout` (jammed)"},
        {"max_force", Scalar(dim::kForce), false,
         "N for `force_exceeded` (default: the robot's max_force)"}},
       {"inserted", "timeout", "force_exceeded"},
       true},
      {"screw_in",
       "turns the screwdriver until the torque reaches the threshold",
       {{"torque", Scalar(dim::kTorque), true, "N*m for `tightened`"},
        {"speed", Scalar(dim::kAngularVelocity), false, "rad/s (default 2*pi)"},
        {"timeout", Scalar(dim::kTime), false, "s for `timeout`"},
        {"task_frame", pose, false, "screw axis along z (default: the TCP)"},
        {"pitch", Scalar(dim::kLength), false, "m per turn (default 0.0007)"}},
       {"tightened", "timeout"},
       true},
      {"press",
       "force control along the task frame's z up to a force",
       {{"task_frame", pose, true, "the press frame"},
        {"force", Scalar(dim::kForce), true,
         "N pressed against z (a magnitude: the tool pushes along -z)"},
        {"timeout", Scalar(dim::kTime), false, "s for `timeout`"},
        {"damping", Scalar(kDamping), false, "(m/s)/N (default 0.002)"}},
       {"pressed", "timeout", "force_exceeded"},
       true},
      {"gripper",
       "opens or closes the gripper (closing grasps the part at the TCP)",
       {{"action", str, true, "open or close"},
        {"width", Scalar(dim::kLength), false, "m"},
        {"force", Scalar(dim::kForce), false, "N"}},
       {"done", "failed"},
       false},
      {"tool_change",
       "mounts a tool of the cell",
       {{"tool", str, true, "the tool's name"}, {"station", pose, false, "the tool station"}},
       {"done", "failed"},
       false},
      {"wait_user",
       "asks the user to continue",
       {{"message", str, true, "the question"}},
       {"continue", "abort"},
       false},
      {"recognize",
       "finds a part's pose (simulation: its true pose plus seeded noise)",
       {{"part", str, true, "the part"},
        {"noise", Scalar(dim::kLength), false, "m, standard deviation per axis (default 0)"},
        {"result", str, false, "the task parameter the pose is written to (default `result`)"}},
       {"found", "not_found"},
       false},
  };
  std::sort(s.begin(), s.end(),
            [](const SkillInfo& a, const SkillInfo& b) { return a.name < b.name; });
  return s;
}

}  // namespace

const ConfigKey* SkillInfo::FindKey(std::string_view key) const {
  for (const ConfigKey& k : config) {
    if (k.name == key) return &k;
  }
  return nullptr;
}

const std::vector<SkillInfo>& AtomicSkills() {
  static const std::vector<SkillInfo> kSkills = MakeSkills();
  return kSkills;
}

const SkillInfo* FindAtomicSkill(std::string_view name) {
  for (const SkillInfo& s : AtomicSkills()) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::vector<std::string> AtomicSkillNames() {
  std::vector<std::string> names;
  for (const SkillInfo& s : AtomicSkills()) names.push_back(s.name);
  return names;
}

const std::vector<std::string>& DialogOutcomes() {
  static const std::vector<std::string> kOutcomes = {"continue", "repeat", "abort"};
  return kOutcomes;
}

std::vector<std::string> DialogChoices(const State& dialog) {
  return dialog.choices.empty() ? DialogOutcomes() : dialog.choices;
}

std::string DialogDefault(const State& dialog) {
  return dialog.dialog_default.empty() ? "abort" : dialog.dialog_default;
}

}  // namespace tcc::runtime
