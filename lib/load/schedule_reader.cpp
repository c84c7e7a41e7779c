// Reads `schedule:`: release/deadline per task, horizon, sync constraints, task tools.
#include "schedule_reader.h"

#include "tcc/model/units.h"
#include "tcc/support/strings.h"

#include "format_keys.h"
#include "readers.h"

namespace tcc::load {

namespace {

using model::Node;

bool ReadTimeBounds(const Node& node, const char* what, std::vector<model::TaskTimeBound>* out,
                    DiagnosticEngine& diags) {
  if (!node.is_mapping()) {
    diags.Report(DiagCode::kWrongType, node.loc,
                 std::string(what) + " must map task names to times");
    return false;
  }
  for (size_t i = 0; i < node.keys.size(); ++i) {
    model::TaskTimeBound b;
    b.task = node.keys[i].scalar;
    b.task_loc = node.keys[i].loc;
    b.loc = node.items[i].loc;
    if (!ReadQuantity(node.items[i], std::string(what) + " of " + Quote(b.task), model::dim::kTime,
                      &b.seconds, diags))
      continue;
    out->push_back(std::move(b));
  }
  return true;
}

// `task.start`, `task.end` or `origin`.
bool ReadEventRef(const Node& node, const char* what, model::ScheduleEventRef* ref,
                  DiagnosticEngine& diags) {
  std::string text;
  if (!ReadString(node, what, &text, diags)) return false;
  ref->loc = node.loc;
  if (text == "origin") return true;
  size_t dot = text.rfind('.');
  std::string end = dot == std::string::npos ? "" : text.substr(dot + 1);
  if (dot == 0 || (end != "start" && end != "end")) {
    diags.Report(
        DiagCode::kMalformedReference, node.loc,
        std::string(what) + " must be 'task.start', 'task.end' or 'origin', not " + Quote(text));
    return false;
  }
  ref->task = text.substr(0, dot);
  ref->end = end == "end";
  return true;
}

// An optional bound: a time, or null for none.
bool ReadOptionalTime(const Node& node, const char* what, double* out, SourceLoc* loc,
                      DiagnosticEngine& diags) {
  *loc = node.loc;
  if (node.is_null() || (node.is_scalar() && model::ScalarIsNull(node))) return true;
  return ReadQuantity(node, what, model::dim::kTime, out, diags);
}

void ReadSync(const Node& node, model::ScheduleSpec& spec, DiagnosticEngine& diags) {
  if (!node.is_sequence()) {
    diags.Report(DiagCode::kWrongType, node.loc,
                 "sync must be a list of {from, to, min, max} constraints");
    return;
  }
  for (const Node& item : node.items) {
    MapReader map(item, "sync constraint", kSyncKeys, diags);
    if (!map.ok()) continue;
    map.ReportUnknownKeys();
    model::SyncConstraint c;
    c.loc = item.loc;
    c.min_loc = c.max_loc = item.loc;
    const Node* from = map.Required("from", &item.loc);
    const Node* to = map.Required("to", &item.loc);
    if (!from || !to) continue;
    bool ok = ReadEventRef(*from, "from", &c.from, diags);
    ok &= ReadEventRef(*to, "to", &c.to, diags);
    if (const Node* m = map.Get("min"))
      ok &= ReadOptionalTime(*m, "min", &c.min, &c.min_loc, diags);
    if (const Node* m = map.Get("max"))
      ok &= ReadOptionalTime(*m, "max", &c.max, &c.max_loc, diags);
    if (!ok) continue;
    if (c.min > c.max) {
      diags.Report(DiagCode::kValueOutOfRange, c.min_loc, "sync bounds must satisfy min <= max");
      continue;
    }
    spec.sync.push_back(std::move(c));
  }
}

void ReadTools(const Node& node, model::ScheduleSpec& spec, DiagnosticEngine& diags) {
  if (!node.is_mapping()) {
    diags.Report(DiagCode::kWrongType, node.loc, "tools must map task names to tool names");
    return;
  }
  for (size_t i = 0; i < node.keys.size(); ++i) {
    model::TaskTool t;
    t.task = node.keys[i].scalar;
    t.task_loc = node.keys[i].loc;
    t.loc = node.items[i].loc;
    if (ReadString(node.items[i], "tool of " + Quote(t.task), &t.tool, diags))
      spec.tools.push_back(std::move(t));
  }
}

}  // namespace

void ReadScheduleSection(const Node& node, model::Project& project, DiagnosticEngine& diags) {
  MapReader map(node, "schedule", kScheduleKeys, diags);
  if (!map.ok()) return;
  map.ReportUnknownKeys();
  model::ScheduleSpec& spec = project.schedule;
  if (spec.loc.valid()) {
    diags.Report(DiagCode::kDuplicateDefinition, node.loc, "the schedule section is given twice");
    return;
  }
  spec.loc = node.loc;
  if (const Node* n = map.Get("release")) ReadTimeBounds(*n, "release", &spec.releases, diags);
  if (const Node* n = map.Get("deadline")) ReadTimeBounds(*n, "deadline", &spec.deadlines, diags);
  if (const Node* n = map.Get("horizon")) {
    double h;
    if (ReadQuantity(*n, "horizon", model::dim::kTime, &h, diags)) {
      if (h < 0)
        diags.Report(DiagCode::kValueOutOfRange, n->loc, "the horizon must not be negative");
      else
        spec.horizon = h, spec.horizon_loc = n->loc;
    }
  }
  if (const Node* n = map.Get("sync")) ReadSync(*n, spec, diags);
  if (const Node* n = map.Get("tools")) ReadTools(*n, spec, diags);
}

}  // namespace tcc::load
