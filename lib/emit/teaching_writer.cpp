// The teachingPlugin's current task format from tcc skills: the inverse of
// lib/load/teaching_reader.cpp (spec/teaching.md "Mapping").
#include "tcc/emit/teaching_writer.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "tcc/support/strings.h"

#include "number_text.h"
#include "yaml_out.h"

namespace tcc::emit {

namespace {

using model::ExprText;
using model::Skill;
using model::SkillNode;
using model::ValueKind;

// '|' is the plugin's newline escape.
std::string Escape(std::string s) {
  std::replace(s.begin(), s.end(), '\n', '|');
  return s;
}

YamlNode Int(long v) { return YamlNode::Plain(std::to_string(v)); }
YamlNode Double(double v) { return YamlNode::Plain(FormatSignificant(v, 9)); }

YamlNode Numbers(const std::vector<double>& v) {
  YamlNode seq = YamlNode::Sequence();
  for (double x : v) seq.Push(Double(x));
  return seq;
}

// x, y, z in metres and roll, pitch, yaw in degrees (R = Rz Ry Rx).
std::vector<double> PoseNumbers(const model::Pose& p) {
  Eigen::Matrix3d r = p.rotation.normalized().toRotationMatrix();
  double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  double roll = std::atan2(r(2, 1), r(2, 2));
  double yaw = std::atan2(r(1, 0), r(0, 0));
  if (std::abs(r(2, 0)) > 1 - 1e-12) {  // gimbal lock: put the whole turn into yaw
    roll = 0;
    yaw = std::atan2(-r(0, 1), r(1, 1));
  }
  auto deg = [](double a) {
    double d = a * 180 / M_PI;
    return std::abs(d) < 1e-12 ? 0.0 : d;
  };
  return {p.position.x(), p.position.y(), p.position.z(), deg(roll), deg(pitch), deg(yaw)};
}

class TaskWriter {
 public:
  TaskWriter(const Skill& skill, const std::vector<model::ModelMaster>& masters,
             const model::ControllerProfile& profile, DiagnosticEngine& diags)
      : s_(skill),
        masters_(masters),
        profile_(profile),
        diags_(diags),
        what_("skill " + Quote(skill.name)) {}

  std::optional<YamlNode> Write() {
    if (!s_.teaching_dialect) {
      Unsupported(s_.loc, what_ +
                              " is written in tcc's own dialect (SI units, radians, tcc "
                              "functions); only skills with "
                              "'dialect: teaching' keep their meaning in the plugin");
      return std::nullopt;
    }
    YamlNode task = YamlNode::Mapping();
    task.Add("taskName", YamlNode::Quoted(s_.display_name.empty() ? s_.name : s_.display_name));
    task.Add("comment", YamlNode::Quoted(Escape(s_.description)));
    if (!s_.initialize.empty()) task.Add("initialize", YamlNode::Quoted(Escape(s_.initialize)));
    if (!s_.keywords.empty()) Dropped(s_.loc, "the keywords of " + what_);
    task.Add("models", Models());
    AssignIds();
    task.Add("states", States());
    task.Add("transitions", Transitions());
    task.Add("parameters", Params());
    task.Add("files", Attachments(s_.files));
    task.Add("images", Attachments(s_.images));
    task.Add("model_master", Masters());
    if (!ok_) return std::nullopt;
    return task;
  }

 private:
  void Unsupported(const SourceLoc& loc, std::string msg) {
    diags_.Report(DiagCode::kTeachingExportUnsupported, loc, std::move(msg));
    ok_ = false;
  }
  void Dropped(const SourceLoc& loc, const std::string& what) {
    diags_.Report(
        DiagCode::kTeachingExportDropped, loc,
        "the export leaves out " + what + "; the teachingPlugin task format has no field for this");
  }

  // The numbers of a constant: a plain number, a list of numbers, or a pose written in YAML.
  std::optional<std::vector<double>> Constant(const ExprText& e, size_t count,
                                              const std::string& what) {
    std::vector<double> v;
    if (e.literal && e.literal->type.kind == ValueKind::kPose) {
      v = PoseNumbers(e.literal->pose);
    } else if (auto n = ParseNumberText(e.text); n && n->bracketed == (count > 1)) {
      v = n->values;
    }
    if (v.size() != count) {
      Unsupported(e.loc, what + " is " + Quote(e.text) + "; the plugin needs " +
                             (count == 1 ? std::string("a number")
                                         : std::to_string(count) + " numbers [x, y, z, R, P, Y]") +
                             " here, not an expression");
      return std::nullopt;
    }
    return v;
  }

  const model::ModelMaster* FindMaster(const std::string& name) const {
    for (const auto& m : masters_) {
      if (m.name == name) return &m;
    }
    return nullptr;
  }

  YamlNode Models() {
    YamlNode seq = YamlNode::Sequence();
    for (const model::ModelInstance& inst : s_.models) {
      YamlNode& m = seq.Push(YamlNode::Mapping());
      m.Add("name", YamlNode::Quoted(inst.name));
      m.Add("master_name", YamlNode::Quoted(inst.master));
      m.Add("type", YamlNode::Plain(inst.kind == "work" ? "Work"
                                    : inst.kind == "ee" ? "E.E."
                                                        : "Env."));
      std::vector<double> pos(6, 0.0);
      if (!inst.pose.empty()) {
        if (auto v = Constant(inst.pose, 6, "the pose of model " + Quote(inst.name))) pos = *v;
      }
      m.Add("pos", Numbers(pos));
      if (inst.hidden) m.Add("hide", YamlNode::Bool(true));
      if (!inst.end_pose.empty()) Dropped(inst.loc, "the end pose of model " + Quote(inst.name));
      if (!FindMaster(inst.master))
        Unsupported(inst.loc, "model " + Quote(inst.name) + " names unknown model master " +
                                  Quote(inst.master));
      if (std::find(master_order_.begin(), master_order_.end(), inst.master) ==
          master_order_.end()) {
        master_order_.push_back(inst.master);
      }
    }
    return seq;
  }

  // Imported states are named s<id>; other states get the next free ids in order.
  void AssignIds() {
    std::set<long> used;
    for (const SkillNode& n : s_.nodes) {
      const std::string& name = n.name;
      size_t digits = name.size() > 1 && name[1] == '-' ? 2 : 1;
      if (name.size() <= digits || name[0] != 's' || name.size() > 12 ||
          !std::all_of(name.begin() + static_cast<long>(digits), name.end(),
                       [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
        continue;
      }
      long id = std::stol(name.substr(1));
      if (std::to_string(id) == name.substr(1) && used.insert(id).second) ids_[name] = id;
    }
    long next = used.empty() ? 1 : std::max(1L, *used.rbegin() + 1);
    for (const SkillNode& n : s_.nodes) {
      if (!ids_.count(n.name)) ids_[n.name] = next++;
    }
  }

  YamlNode States() {
    YamlNode seq = YamlNode::Sequence();
    for (size_t i = 0; i < s_.nodes.size(); ++i) {
      const SkillNode& n = s_.nodes[i];
      YamlNode& m = seq.Push(YamlNode::Mapping());
      m.Add("id", Int(ids_[n.name]));
      int type = 5;
      switch (n.kind) {
        case SkillNode::Kind::kInitial:
          type = 1;
          break;
        case SkillNode::Kind::kFinal:
          type = 2;
          break;
        case SkillNode::Kind::kDecision:
          type = 3;
          break;
        case SkillNode::Kind::kMerge:
          type = 6;
          break;
        case SkillNode::Kind::kCall:
          type = 5;
          break;
      }
      m.Add("type", Int(type));
      // No editor position: the plugin generator's grid, four states a row.
      std::vector<double> pos = n.layout.size() == 2
                                    ? n.layout
                                    : std::vector<double>{120.0 * static_cast<double>(i % 4),
                                                          140.0 * static_cast<double>(i / 4)};
      m.Add("pos", Numbers(pos));
      if (n.kind == SkillNode::Kind::kCall) Command(n, m);
      if (n.kind == SkillNode::Kind::kDecision)
        m.Add("condition", YamlNode::Quoted(Escape(n.condition.text)));
      if (n.kind == SkillNode::Kind::kFinal && n.outcome != "success")
        Dropped(n.loc, "the outcome " + Quote(n.outcome) + " of state " + Quote(n.name));
      // The plugin's states have no action block around the command.
      if (!n.exit_calls.empty() || !n.monitors.empty() || !n.preconditions.empty() ||
          !n.postconditions.empty() || !n.dialog_default.empty()) {
        Dropped(n.loc,
                "the exit handler, monitors, conditions and default of state " + Quote(n.name));
      }
    }
    return seq;
  }

  void Command(const SkillNode& n, YamlNode& m) {
    const model::CommandSignature* sig = profile_.FindCommand(n.call);
    if (!sig) {
      Unsupported(n.call_loc, "state " + Quote(n.name) + " calls " + Quote(n.call) +
                                  ", which is not a command of controller profile " +
                                  Quote(profile_.name) +
                                  "; the plugin runs controller commands only");
      return;
    }
    m.Add("cmd_name", YamlNode::Quoted(n.call));
    m.Add("disp_name", YamlNode::Quoted(!n.display_name.empty()      ? n.display_name
                                        : !sig->display_name.empty() ? sig->display_name
                                                                     : n.call));
    YamlNode& args = m.Add("arguments", YamlNode::Sequence());
    for (const model::CommandArg& a : sig->args) {
      auto it = std::find_if(n.args.begin(), n.args.end(),
                             [&](const model::Argument& x) { return x.name == a.name; });
      if (it == n.args.end()) {
        Unsupported(n.call_loc, "state " + Quote(n.name) + " calls " + Quote(n.call) +
                                    " without its argument " + Quote(a.name));
        continue;
      }
      YamlNode& am = args.Push(YamlNode::Mapping());
      am.Add("name", YamlNode::Quoted(a.name));
      am.Add("value", YamlNode::Quoted(Escape(it->value.text)));
    }
    for (const model::Argument& arg : n.args) {
      if (std::none_of(sig->args.begin(), sig->args.end(),
                       [&](const auto& a) { return a.name == arg.name; })) {
        Unsupported(arg.loc, "command " + Quote(n.call) + " of profile " + Quote(profile_.name) +
                                 " has no argument " + Quote(arg.name));
      }
    }
    if (n.model_actions.empty()) return;
    YamlNode& acts = m.Add("model_actions", YamlNode::Sequence());
    for (const model::ModelAction& a : n.model_actions) {
      YamlNode& am = acts.Push(YamlNode::Mapping());
      am.Add("action",
             YamlNode::Quoted(a.kind == model::ModelAction::Kind::kAttach ? "attach" : "detach"));
      am.Add("model", YamlNode::Quoted(a.model));
      if (!a.target.empty()) am.Add("target", YamlNode::Quoted(Escape(a.target.text)));
    }
  }

  YamlNode Transitions() {
    YamlNode seq = YamlNode::Sequence();
    std::map<std::string, long> entries;  // merge -> entry ports used
    for (const model::SkillTransition& t : s_.transitions) {
      const SkillNode* from = s_.FindNode(t.from);
      const SkillNode* to = s_.FindNode(t.to);
      if (!from || !to) continue;  // tcc check reports these
      bool decision = from->kind == SkillNode::Kind::kDecision;
      if (!t.calls.empty() || !t.configure.empty()) {
        Unsupported(t.loc,
                    "the transition from " + Quote(t.from) +
                        " calls functions or configures the next state; plugin transitions cannot");
      }
      if (!t.on.empty() && !(decision && (t.on == "true" || t.on == "false"))) {
        Unsupported(t.loc, "the transition from " + Quote(t.from) + " fires on " + Quote(t.on) +
                               "; plugin states have one exit (decisions: true and false)");
        continue;
      }
      YamlNode& m = seq.Push(YamlNode::Mapping());
      m.Add("source_id", Int(ids_[t.from]));
      m.Add("target_id", Int(ids_[t.to]));
      if (decision && t.on == "false") m.Add("source_index", Int(1));  // port 0 is true
      if (to->kind == SkillNode::Kind::kMerge) {
        long port = entries[t.to]++;
        if (port > 1)
          Unsupported(t.loc,
                      "merge " + Quote(t.to) +
                          " has more than two entries; the plugin's merges have two (chain them)");
        if (port > 0) m.Add("target_index", Int(port));
      }
    }
    return seq;
  }

  YamlNode Params() {
    YamlNode seq = YamlNode::Sequence();
    for (const model::ParamDecl& p : s_.params) {
      int code = p.type.kind == ValueKind::kInt      ? 1
                 : p.type.kind == ValueKind::kScalar ? 2
                 : p.type.kind == ValueKind::kPose   ? 3
                                                     : 0;
      if (code == 0) {
        Unsupported(p.loc, "parameter " + Quote(p.name) + " is " + WithArticle(p.type.ToString()) +
                               "; plugin parameters are int, double or frame");
        continue;
      }
      YamlNode& m = seq.Push(YamlNode::Mapping());
      m.Add("param_type", Int(code));
      m.Add("name", YamlNode::Quoted(p.name));
      m.Add("disp_name", YamlNode::Quoted(p.display_name.empty() ? p.name : p.display_name));
      if (!p.unit.empty()) m.Add("units", YamlNode::Quoted(p.unit));
      if (!p.default_value) {
        Unsupported(p.loc, "parameter " + Quote(p.name) +
                               " has no default; the plugin stores a value for every parameter");
        continue;
      }
      std::string what = "the default of parameter " + Quote(p.name);
      if (auto v = Constant(*p.default_value, code == 3 ? 6 : 1, what)) {
        if (code == 3) {
          m.Add("values", Numbers(*v));
        } else if (code == 1) {
          if ((*v)[0] != std::floor((*v)[0]))
            Unsupported(p.default_value->loc, what + " is not an integer");
          m.Add("values", Int(static_cast<long>((*v)[0])));
        } else {
          m.Add("values", Double((*v)[0]));
        }
      }
      if (!p.model.empty()) ModelBinding(p, m);
      m.Add("hide", YamlNode::Bool(p.hidden));
      if (p.min || p.max) Dropped(p.loc, "the range of parameter " + Quote(p.name));
      if (p.set != model::ParamSet::kSecondary)
        Dropped(p.loc, "the set (" + std::string(model::ParamSetName(p.set)) + ") of parameter " +
                           Quote(p.name));
      if (p.teach) Dropped(p.loc, "'teach' of parameter " + Quote(p.name));
      if (p.derive) Dropped(p.loc, "the derivation table of parameter " + Quote(p.name));
      if (!p.description.empty()) Dropped(p.loc, "the description of parameter " + Quote(p.name));
    }
    return seq;
  }

  void ModelBinding(const model::ParamDecl& p, YamlNode& m) {
    m.Add("model_name", YamlNode::String(p.model));
    long id = -1;
    if (!p.model_frame.empty()) {
      const model::ModelInstance* inst = s_.FindModel(p.model);
      const model::ModelMaster* master = inst ? FindMaster(inst->master) : nullptr;
      auto it = master ? std::find_if(master->frames.begin(), master->frames.end(),
                                      [&](const auto& f) { return f.name == p.model_frame; })
                       : std::vector<model::MasterFrame>::const_iterator{};
      if (!master || it == master->frames.end()) {
        Unsupported(p.loc, "parameter " + Quote(p.name) + " is bound to frame " +
                               Quote(p.model_frame) + " of model " + Quote(p.model) +
                               ", which its master does not have");
        return;
      }
      id = static_cast<long>(it - master->frames.begin());
    }
    m.Add("model_param_id", Int(id));
  }

  static YamlNode Attachments(const std::vector<model::Attachment>& list) {
    YamlNode seq = YamlNode::Sequence();
    for (const auto& a : list) seq.Push(YamlNode::Mapping()).Add("name", YamlNode::Quoted(a.name));
    return seq;
  }

  YamlNode Masters() {
    YamlNode seq = YamlNode::Sequence();
    for (const std::string& name : master_order_) {
      const model::ModelMaster* master = FindMaster(name);
      if (!master) continue;
      YamlNode& m = seq.Push(YamlNode::Mapping());
      m.Add("name", YamlNode::Quoted(master->name));
      m.Add("file_name", YamlNode::Quoted(master->file));
      if (!master->image.empty()) m.Add("image_file_name", YamlNode::Quoted(master->image));
      if (master->frames.empty()) continue;
      YamlNode& feats = m.Add("features", YamlNode::Sequence());
      for (const auto& f : master->frames) {
        YamlNode& fm = feats.Push(YamlNode::Mapping());
        fm.Add("name", YamlNode::Quoted(f.name));
        fm.Add("value", YamlNode::Quoted(f.value.text));
      }
    }
    return seq;
  }

  const Skill& s_;
  const std::vector<model::ModelMaster>& masters_;
  const model::ControllerProfile& profile_;
  DiagnosticEngine& diags_;
  std::string what_;
  std::map<std::string, long> ids_;
  std::vector<std::string> master_order_;
  bool ok_ = true;
};

}  // namespace

std::optional<std::string> WriteTeachingTasks(const std::vector<const model::Skill*>& skills,
                                              const std::vector<model::ModelMaster>& masters,
                                              const model::ControllerProfile& profile,
                                              DiagnosticEngine& diags) {
  YamlNode root = YamlNode::Sequence();
  bool ok = true;
  for (const Skill* s : skills) {
    TaskWriter w(*s, masters, profile, diags);
    if (std::optional<YamlNode> task = w.Write()) {
      root.Push(std::move(*task));
    } else {
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  // The plugin's sample generator prints yaml.dump(...), which leaves an empty last line.
  return EmitYaml(root, YamlStyle{}) + "\n";
}

}  // namespace tcc::emit
