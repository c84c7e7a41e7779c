// Execution events for `tcc plan --dispatch`: one JSON object per line.
#include <cmath>

#include "tcc/load/dispatch.h"
#include "tcc/load/document.h"
#include "tcc/load/input_file.h"
#include "tcc/support/strings.h"

namespace tcc::load {

namespace {

// The keys and the event kind; the task, agent and time are checked against the plan.
std::optional<model::DispatchEvent> ReadEvent(const model::Node& n, DiagnosticEngine& diags) {
  auto bad = [&](const SourceLoc& at, const std::string& msg) {
    diags.Report(DiagCode::kDispatchBadEvent, at, msg);
    return std::nullopt;
  };
  if (!n.is_mapping()) return bad(n.loc, "an event must be an object");
  model::DispatchEvent e;
  e.loc = n.loc;
  const model::Node *kind = nullptr, *task = nullptr, *agent = nullptr, *time = nullptr;
  for (size_t i = 0; i < n.keys.size(); ++i) {
    const std::string& k = n.keys[i].scalar;
    const model::Node* v = &n.items[i];
    if (k == "event")
      kind = v;
    else if (k == "task")
      task = v;
    else if (k == "agent")
      agent = v;
    else if (k == "time")
      time = v;
    else
      return bad(n.keys[i].loc,
                 "unknown key " + Quote(k) + " in an event (event, task, agent, time)");
  }
  if (!kind || !task || !agent || !time)
    return bad(n.loc, "an event needs the keys event, task, agent and time");
  e.kind = kind->scalar;
  if (e.kind != "done" && e.kind != "takeover")
    return bad(kind->loc, "event must be 'done' or 'takeover', not " + Quote(e.kind));
  e.task = task->scalar;
  e.task_loc = task->loc;
  e.agent = agent->scalar;
  e.agent_loc = agent->loc;
  e.time_loc = time->loc;
  if (!model::ScalarToDouble(*time, &e.time)) e.time = std::nan("");
  return e;
}

// Every line of the file that is not blank, parsed on its own, with its own line numbers.
std::vector<model::Node> ReadLines(const std::string& path, SourceManager& sources,
                                   DiagnosticEngine& diags) {
  std::vector<model::Node> out;
  std::optional<std::string> contents = ReadInputText(path, diags);
  if (!contents) return out;
  size_t line = 0, begin = 0;
  const std::string& text = *contents;
  while (begin <= text.size()) {
    size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string content = text.substr(begin, end - begin);
    if (content.find_first_not_of(" \t\r") != std::string::npos) {
      // Padding with the lines before keeps line numbers right in diagnostics.
      FileId file = sources.AddBuffer(path, std::string(line, '\n') + content + "\n");
      if (std::optional<model::Node> n = load::ParseJson(sources, file, diags))
        out.push_back(std::move(*n));
    }
    ++line;
    begin = end + 1;
  }
  return out;
}

}  // namespace

std::vector<model::DispatchEvent> LoadDispatchEvents(const std::string& path,
                                                     SourceManager& sources,
                                                     DiagnosticEngine& diags) {
  std::vector<model::DispatchEvent> out;
  for (const model::Node& n : ReadLines(path, sources, diags)) {
    if (std::optional<model::DispatchEvent> e = ReadEvent(n, diags)) out.push_back(std::move(*e));
  }
  return out;
}

}  // namespace tcc::load
