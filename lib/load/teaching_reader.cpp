// teachingPlugin task files (spec/teaching.md): a YAML sequence of tasks in the current (2019)
// or the 2017 format, read into tcc skills with every problem at its line and column.
#include <algorithm>
#include <cctype>
#include <map>

#include "tcc/load/expressions.h"
#include "tcc/support/strings.h"

#include "teaching_internal.h"

namespace tcc::load {

std::string_view TeachingFormatName(TeachingFormat f) {
  return f == TeachingFormat::kCurrent ? "2019" : "2017";
}

namespace teaching {

std::string ToIdentifier(std::string_view name) {
  std::string out;
  for (char c : name) {
    bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    if (ok) {
      out += c;
    } else if (!out.empty() && out.back() != '_') {
      out += '_';
    }
  }
  while (!out.empty() && (out.back() == '_' || out.back() == '-')) out.pop_back();
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0])) || out[0] == '-')
    out = "t_" + out;
  return out;
}

std::string Unescape(std::string_view text, bool expression) {
  std::string out(text);
  for (size_t i = 0; i < out.size(); ++i) {
    if (out[i] != '|') continue;
    if (expression && i + 1 < out.size() && out[i + 1] == '|') {
      ++i;  // the or-operator
      continue;
    }
    out[i] = '\n';
  }
  return out;
}

}  // namespace teaching

namespace {

using model::Skill;
using model::SkillNode;
using namespace teaching;  // NOLINT(google-build-using-namespace): this file's own helpers

bool AnyItemHas(const Node* list, std::initializer_list<const char*> keys) {
  if (!list || !list->is_sequence()) return false;
  for (const Node& item : list->items) {
    for (const char* k : keys) {
      if (item.is_mapping() && item.Find(k)) return true;
    }
  }
  return false;
}

// The 2017 format by its own keys; a task with neither kind (only a name) reads either way.
TeachingFormat Detect(const Node& task) {
  const Node* models = task.Find("models");
  const Node* params = task.Find("parameters");
  const Node* states = task.Find("states");
  bool args_seq = false;
  if (states && states->is_sequence()) {
    for (const Node& s : states->items)
      args_seq |= s.is_mapping() && AnyItemHas(s.Find("arguments"), {"seq"});
  }
  bool legacy = AnyItemHas(models, {"rname", "pos_x", "file_name"}) ||
                AnyItemHas(params, {"rname", "elem_num"}) || AnyItemHas(states, {"pos_x"}) ||
                args_seq;
  bool current = AnyItemHas(models, {"master_name", "pos"}) ||
                 AnyItemHas(params, {"param_type", "disp_name"}) || AnyItemHas(states, {"pos"}) ||
                 task.Find("model_master");
  return legacy && !current ? TeachingFormat::kLegacy2017 : TeachingFormat::kCurrent;
}

class TaskReader {
 public:
  TaskReader(const TeachingReadOptions& options, DiagnosticEngine& diags)
      : options_(options), diags_(diags) {}

  bool Read(const Node& node, TaskContext* out) {
    TaskContext& ctx = *out;
    MapReader map(node, "task",
                  {"taskName", "comment", "initialize", "models", "states", "transitions",
                   "transactions", "parameters", "files", "images", "model_master", "model-master"},
                  diags_);
    if (!map.ok()) return false;
    map.ReportUnknownKeys();
    const Node* name = map.Required("taskName");
    if (!name || !ReadString(*name, "taskName", &ctx.skill.display_name, diags_)) return false;
    if (ctx.skill.display_name.empty()) {
      diags_.Report(DiagCode::kMissingField, name->loc,
                    "taskName is empty; the plugin needs a name for every task");
      return false;
    }
    ctx.skill.loc = name->loc;
    ctx.skill.teaching_dialect = true;
    ctx.what = "task " + Quote(ctx.skill.display_name);
    ctx.format = Detect(node);
    std::string text;
    if (const Node* c = map.Get("comment"); c && ReadString(*c, "comment", &text, diags_))
      ctx.skill.description = Unescape(text, false);
    if (const Node* i = map.Get("initialize"); i && ReadString(*i, "initialize", &text, diags_))
      ctx.skill.initialize = Unescape(text, false);
    if (const Node* m = map.Get("models")) ReadModels(*m, ctx, diags_);
    if (const Node* p = map.Get("parameters")) ReadParams(*p, ctx, diags_);
    const Node* masters = map.Get("model_master");
    if (!masters) masters = map.Get("model-master");
    if (masters) ReadMasterList(*masters, ctx, diags_);
    LinkModels(ctx, diags_);
    const Node* trans = map.Get("transitions");
    if (!trans) trans = map.Get("transactions");  // the plugin's importer accepts the misspelling
    ReadStateMachine(map.Get("states"), trans, *options_.profile, ctx, diags_);
    if (const Node* f = map.Get("files")) ReadAttachments(*f, "files", &ctx.skill.files);
    if (const Node* i = map.Get("images")) ReadAttachments(*i, "images", &ctx.skill.images);
    return true;
  }

 private:
  void ReadAttachments(const Node& list, const char* what, std::vector<model::Attachment>* out) {
    if (list.is_null()) return;
    if (!list.is_sequence()) {
      diags_.Report(DiagCode::kWrongType, list.loc,
                    std::string(what) + " must be a list of {name: file}");
      return;
    }
    for (const Node& item : list.items) {
      MapReader map(item, std::string(what) + " entry", {"name"}, diags_);
      if (!map.ok()) continue;
      map.ReportUnknownKeys();
      model::Attachment a;
      const Node* n = map.Required("name");
      if (!n || !ReadString(*n, "file name", &a.name, diags_)) continue;
      if (a.name.empty()) {
        diags_.Report(DiagCode::kMissingField, n->loc,
                      std::string(what) + " entry has an empty name");
        continue;
      }
      a.loc = n->loc;
      out->push_back(std::move(a));
    }
  }

  const TeachingReadOptions& options_;
  DiagnosticEngine& diags_;
};

bool SameMaster(const model::ModelMaster& a, const model::ModelMaster& b) {
  if (a.file != b.file || a.image != b.image || a.frames.size() != b.frames.size()) return false;
  for (size_t i = 0; i < a.frames.size(); ++i) {
    if (a.frames[i].name != b.frames[i].name || a.frames[i].value.text != b.frames[i].value.text)
      return false;
  }
  return true;
}

// Masters are shared by the whole project: the same one written in two tasks is kept once.
// Masters tcc made from 2017 file names are renamed on a clash; the plugin's own names clash.
void MergeMasters(TaskContext& ctx, TeachingImport& out, DiagnosticEngine& diags) {
  for (size_t i = 0; i < ctx.masters.size(); ++i) {
    model::ModelMaster& m = ctx.masters[i];
    auto same_name = [&](const std::string& n) {
      return std::find_if(out.masters.begin(), out.masters.end(),
                          [&](const auto& x) { return x.name == n; });
    };
    auto it = same_name(m.name);
    if (it == out.masters.end()) {
      out.masters.push_back(m);
      continue;
    }
    if (SameMaster(*it, m)) continue;
    if (ctx.format == TeachingFormat::kLegacy2017) {
      std::string base = m.name;
      for (int k = 2; same_name(m.name) != out.masters.end(); ++k)
        m.name = base + "_" + std::to_string(k);
      for (auto& inst : ctx.skill.models) {
        if (inst.master == base) inst.master = m.name;
      }
      out.masters.push_back(m);
      continue;
    }
    Diagnostic& d = diags.Report(
        DiagCode::kTeachingMasterConflict, ctx.master_name_locs[i],
        "model master " + Quote(m.name) + " is defined differently by an earlier task");
    d.notes.push_back({it->loc, "the earlier definition"});
  }
}

}  // namespace

std::optional<TeachingImport> ReadTeachingTasks(const Node& root,
                                                const TeachingReadOptions& options,
                                                DiagnosticEngine& diags) {
  if (!root.is_sequence()) {
    std::string msg =
        root.is_null() ? "the file has no tasks; a teachingPlugin task file is a list of tasks (- "
                         "taskName: ...)"
                       : "a teachingPlugin task file is a list of tasks (- taskName: ...), not a " +
                             root.KindName();
    Diagnostic& d = diags.Report(DiagCode::kTeachingNotTasks, root.loc, msg);
    if (root.is_mapping() && root.Find("taskName"))
      d.notes.push_back({root.loc, "write '- ' before taskName to make it a list of one task"});
    if (root.is_mapping() && root.Find("flowName"))
      d.notes.push_back({root.loc, "this looks like a flow (workflow) file"});
    return std::nullopt;
  }
  TeachingImport out;
  for (const Node& item : root.items) {
    if (!item.is_mapping()) {
      diags.Report(
          DiagCode::kTeachingNotTasks, item.loc,
          "a task must be a mapping (taskName, models, states, ...), not a " + item.KindName());
      continue;
    }
    if (item.Find("flowName") && !item.Find("taskName")) {
      diags.Report(DiagCode::kTeachingNotTasks, item.loc,
                   "this is a flow (flowName), not a task; tcc import teaching reads task files");
      continue;
    }
    TaskContext ctx;
    TaskReader reader(options, diags);
    if (!reader.Read(item, &ctx)) continue;
    std::string base = ToIdentifier(ctx.skill.display_name);
    ctx.skill.name = base;
    for (int k = 2; std::any_of(out.skills.begin(), out.skills.end(),
                                [&](const Skill& s) { return s.name == ctx.skill.name; });
         ++k) {
      ctx.skill.name = base + "_" + std::to_string(k);
    }
    MergeMasters(ctx, out, diags);
    out.tasks.push_back(TeachingTask{ctx.skill.name, ctx.format, ctx.skill.loc});
    out.skills.push_back(std::move(ctx.skill));
  }
  for (model::Skill& s : out.skills) ParseExpressions(s);
  for (model::ModelMaster& m : out.masters) ParseExpressions(m);
  return out;
}

std::string TeachingIdentifier(std::string_view name) { return teaching::ToIdentifier(name); }

void AddTeachingImport(model::Project& project, const TeachingImport& imported) {
  // The file's own definitions shadow the library's, as they do when the output is loaded.
  auto shadowed = [&](const auto& list, const std::string& name) {
    return std::any_of(list.begin(), list.end(), [&](const auto& x) { return x.name == name; });
  };
  std::erase_if(project.skills,
                [&](const model::Skill& s) { return shadowed(imported.skills, s.name); });
  std::erase_if(project.masters,
                [&](const model::ModelMaster& m) { return shadowed(imported.masters, m.name); });
  project.skills.insert(project.skills.end(), imported.skills.begin(), imported.skills.end());
  project.masters.insert(project.masters.end(), imported.masters.begin(), imported.masters.end());
}

}  // namespace tcc::load
