// The JSON-lines trace: writing (sorted keys, FormatDouble, flushed per line), reading back
// (tolerating a truncated last line), and the one-line text form of events.
#include "tcc/runtime/trace.h"

#include <nlohmann/json.hpp>

#include "tcc/support/strings.h"

#include "json_text.h"

namespace tcc::runtime {

std::string Event::Get(const std::string& key) const {
  auto it = text.find(key);
  return it == text.end() ? std::string() : it->second;
}

std::string EventToJson(const Event& e) {
  std::map<std::string, std::string> m;
  m["ev"] = JsonQuote(e.kind);
  m["t"] = JsonNumber(e.t);
  for (const auto& [k, v] : e.text) m[k] = JsonQuote(v);
  for (const auto& [k, v] : e.number) m[k] = JsonNumber(v);
  for (const auto& [k, v] : e.flag) m[k] = v ? "true" : "false";
  for (const auto& [k, v] : e.vector) m[k] = v.empty() ? "null" : JsonNumbers(v);
  for (const auto& [k, v] : e.json) m[k] = v;
  return JsonObject(m);
}

void TraceWriter::Emit(const Event& event) {
  out_ << EventToJson(event) << '\n';
  out_.flush();
}

TraceReadResult ReadTrace(std::string_view text) {
  TraceReadResult out;
  size_t line_no = 0, pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (line.empty()) continue;
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("ev") || !j["ev"].is_string() ||
        !j.contains("t") || !j["t"].is_number()) {
      out.bad_lines.emplace_back(line_no,
                                 j.is_discarded() ? "not JSON (truncated?)" : "not a trace event");
      continue;
    }
    Event e(j["t"].get<double>(), j["ev"].get<std::string>());
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string& k = it.key();
      const nlohmann::json& v = it.value();
      if (k == "ev" || k == "t") continue;
      if (v.is_string()) {
        e.text[k] = v.get<std::string>();
      } else if (v.is_boolean()) {
        e.flag[k] = v.get<bool>();
      } else if (v.is_number()) {
        e.number[k] = v.get<double>();
      } else if (v.is_null()) {
        e.vector[k] = {};
      } else if (v.is_array() && std::all_of(v.begin(), v.end(), [](const nlohmann::json& x) {
                   return x.is_number();
                 })) {
        std::vector<double> xs;
        for (const auto& x : v) xs.push_back(x.get<double>());
        e.vector[k] = xs;
      } else {
        e.json[k] = v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
      }
    }
    out.events.push_back(std::move(e));
  }
  return out;
}

namespace {

std::string Indent(const std::string& path) {
  size_t depth = static_cast<size_t>(std::count(path.begin(), path.end(), '/'));
  return std::string(2 * depth, ' ');
}

}  // namespace

std::string FormatEvent(const Event& e, bool samples) {
  std::string time = FormatFixed(e.t, 3);
  if (time.size() < 9) time.insert(0, 9 - time.size(), ' ');  // as printf's "%9.3f"
  time += "  ";
  const std::string path = e.Get("path");
  const std::string& k = e.kind;
  std::string body;
  if (k == "run") {
    body = "run " + e.Get("bundle") + " on " + e.Get("backend") + " at " +
           FormatDouble(e.number.count("rate") ? e.number.at("rate") : 0) + " Hz";
  } else if (k == "task") {
    body = "task " + e.Get("task") + (e.Get("skill").empty() ? "" : " (" + e.Get("skill") + ")");
  } else if (k == "task_end") {
    body = "task " + e.Get("task") + " ended: " + e.Get("outcome") +
           (e.Get("reason").empty() ? "" : " (" + e.Get("reason") + ")");
  } else if (k == "enter") {
    body = Indent(path) + "> " + path + (e.Get("skill").empty() ? "" : " (" + e.Get("skill") + ")");
  } else if (k == "exit") {
    body = Indent(path) + "< " + path + ": " + e.Get("outcome") +
           (e.Get("reason").empty() ? "" : " (" + e.Get("reason") + ")");
  } else if (k == "observer") {
    if (e.Get("kind") == "activity") return "";  // the exit line says it
    body = Indent(path) + "  observer " + e.Get("kind") + " fired: " + e.Get("event") +
           (e.flag.count("injected") ? " (injected)" : "") +
           (e.Get("reason").empty() ? "" : " - " + e.Get("reason"));
  } else if (k == "preempt") {
    body = Indent(path) + "  preempt " + path + " (observer of " + e.Get("by") + ")";
  } else if (k == "exit_handler") {
    return "";
  } else if (k == "transition") {
    body =
        Indent(e.Get("from")) + "  " + e.Get("from") + " --" + e.Get("on") + "--> " + e.Get("to");
  } else if (k == "call") {
    body = Indent(path) + "  call " + e.Get("call") + " " +
           (e.json.count("args") ? e.json.at("args") : "") + ": " + e.Get("result");
  } else if (k == "dialog") {
    body = Indent(path) + "  dialog \"" + e.Get("question") + "\": " + e.Get("answer") + " (" +
           e.Get("by") + ")";
  } else if (k == "teach") {
    body = Indent(path) + "  taught " + e.Get("param") + " = " +
           (e.json.count("value") ? e.json.at("value") : "?") + " (" + e.Get("by") + ")";
  } else if (k == "trial") {
    body = Indent(path) + "  trial worked? " + e.Get("answer") + " (" + e.Get("by") + ")";
  } else if (k == "result") {
    body = Indent(path) + "  " + e.Get("param") + " = " +
           (e.json.count("value") ? e.json.at("value") : "?") +
           (e.Get("flow").empty() ? "" : " (flow " + e.Get("flow") + ")");
  } else if (k == "inject") {
    body = "inject " + e.Get("kind") + " at " + path +
           (e.flag.count("expired") ? " (expired: the state ended first)" : "");
  } else if (k == "pause" || k == "resume" || k == "step") {
    body = k + " " + path +
           (e.Get("answer").empty() ? "" : ": " + e.Get("answer") + " (" + e.Get("by") + ")");
  } else if (k == "condition") {
    body = Indent(path) + "  " + e.Get("reason") + ": " + e.Get("outcome");
  } else if (k == "decision") {
    body = "decision " + e.Get("node") + ": " +
           (e.flag.count("value") && e.flag.at("value") ? "then" : "else");
  } else if (k == "error") {
    body = "error: " + (path.empty() ? e.Get("node") : path) + ": " + e.Get("message");
  } else if (k == "program") {
    body = e.Get("message");
  } else if (k == "end") {
    body = "end: " + e.Get("outcome") +
           (e.Get("path").empty() ? "" : " (last state " + e.Get("path") + ")") +
           (e.Get("reason").empty() ? "" : ": " + e.Get("reason"));
  } else if (k == "sample" && samples) {
    auto w = e.vector.find("wrench");
    body = "sample wrench " + (w == e.vector.end() || w->second.empty() ? std::string("none")
                                                                        : JsonNumbers(w->second));
  } else {
    return "";
  }
  return time + body;
}

}  // namespace tcc::runtime
