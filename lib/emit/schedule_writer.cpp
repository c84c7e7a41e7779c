// Sequences, schedules and STNs as JSON and text.
#include <cmath>

#include "tcc/emit/schedule.h"
#include "tcc/support/json_out.h"
#include "tcc/support/strings.h"

#include "number_text.h"

namespace tcc::emit {

namespace {

void Seconds(JsonWriter& w, double s) {
  if (std::isfinite(s))
    w.Number(Tidy(s));
  else
    w.Null();
}

std::string TextSeconds(double s) {
  if (!std::isfinite(s)) return s > 0 ? "inf" : "-inf";
  return FormatDouble(Tidy(s)) + " s";
}

void WriteSequence(JsonWriter& w, const model::Sequence& s, const std::vector<std::string>& names) {
  w.BeginObject();
  w.Key("cost");
  w.String(s.cost);
  w.Key("exact");
  w.Bool(s.exact);
  w.Key("method");
  w.String(s.method);
  w.Key("order");
  w.BeginArray();
  for (int t : s.order) w.String(names[t]);
  w.EndArray();
  w.Key("value");
  w.Number(Tidy(s.value));
  w.EndObject();
}

std::string CostUnit(const std::string& cost) {
  if (cost == "travel") return " m";
  if (cost == "makespan") return " s";
  return "";
}

void Window(JsonWriter& w, double earliest, double latest) {
  w.BeginObject();
  w.Key("earliest");
  Seconds(w, earliest);
  w.Key("latest");
  Seconds(w, latest);
  w.EndObject();
}

}  // namespace

std::string SequenceJson(const model::Sequence& s, const std::vector<std::string>& names) {
  JsonWriter w;
  WriteSequence(w, s, names);
  return w.str();
}

std::string SequenceText(const model::Sequence& s, const std::vector<std::string>& names) {
  std::string out = "sequence of " + std::to_string(s.order.size()) + " tasks (" + s.method;
  if (s.cost != "none")
    out += ", " + s.cost + " " + FormatDouble(Tidy(s.value)) + CostUnit(s.cost) +
           (s.exact ? ", optimal" : ", not proven optimal");
  out += "):\n";
  for (size_t k = 0; k < s.order.size(); ++k)
    out += "  " + std::to_string(k + 1) + ". " + names[s.order[k]] + "\n";
  return out;
}

std::string ScheduleJson(const model::Schedule& s) {
  std::vector<std::string> names;
  int n = 0;
  for (const model::ScheduledTask& t : s.tasks) n = std::max(n, t.task + 1);
  names.resize(n);
  for (const model::ScheduledTask& t : s.tasks) names[t.task] = t.name;
  JsonWriter w;
  w.BeginObject();
  w.Key("agents");
  w.BeginArray();
  for (const model::ScheduleAgent& a : s.agents) {
    w.BeginObject();
    w.Key("kind");
    w.String(a.kind);
    w.Key("name");
    w.String(a.name);
    w.EndObject();
  }
  w.EndArray();
  w.Key("allocation");
  w.BeginObject();
  w.Key("exact");
  w.Bool(s.allocation_exact);
  w.Key("method");
  w.String(s.allocation);
  w.EndObject();
  w.Key("horizon");
  Seconds(w, s.horizon);
  w.Key("makespan");
  w.BeginObject();
  w.Key("max");
  Seconds(w, s.makespan_max);
  w.Key("min");
  Seconds(w, s.makespan_min);
  w.EndObject();
  w.Key("sequence");
  WriteSequence(w, s.sequence, names);
  w.Key("tasks");
  w.BeginArray();
  for (const model::ScheduledTask& t : s.tasks) {
    w.BeginObject();
    w.Key("agent");
    w.String(t.agent);
    w.Key("duration");
    w.InlineArray({Tidy(t.duration_min), Tidy(t.duration_max)});
    w.Key("end");
    Window(w, t.earliest_end, t.latest_end);
    w.Key("name");
    w.String(t.name);
    w.Key("start");
    Window(w, t.earliest_start, t.latest_start);
    w.Key("type");
    w.String(t.type);
    w.EndObject();
  }
  w.EndArray();
  w.EndObject();
  return w.str();
}

std::string ScheduleText(const model::Schedule& s) {
  std::string out = "schedule of " + std::to_string(s.tasks.size()) + " tasks: makespan " +
                    TextSeconds(s.makespan_min) + " to " + TextSeconds(s.makespan_max) +
                    ", horizon " + TextSeconds(s.horizon) + "; agents by " + s.allocation +
                    (s.allocation_exact ? " (optimal)" : " (not proven optimal)") + "\n";
  for (const model::ScheduledTask& t : s.tasks) {
    out += "  " + t.name + " [" + t.agent + ", " + TextSeconds(t.duration_min) + " to " +
           TextSeconds(t.duration_max) + "]: start " + TextSeconds(t.earliest_start) + " to " +
           TextSeconds(t.latest_start) + ", end " + TextSeconds(t.earliest_end) + " to " +
           TextSeconds(t.latest_end) + "\n";
  }
  return out;
}

std::string DispatchJson(const std::vector<model::DispatchStep>& steps) {
  JsonWriter w;
  w.BeginObject();
  w.Key("steps");
  w.BeginArray();
  for (const model::DispatchStep& st : steps) {
    w.BeginObject();
    w.Key("accepted");
    w.Bool(st.accepted);
    w.Key("event");
    w.BeginObject();
    w.Key("agent");
    w.String(st.agent);
    w.Key("event");
    w.String(st.event);
    w.Key("task");
    w.String(st.task);
    w.Key("time");
    Seconds(w, st.time);
    w.EndObject();
    w.Key("tasks");
    w.BeginArray();
    for (const model::ScheduledTask& t : st.tasks) {
      w.BeginObject();
      w.Key("agent");
      w.String(t.agent);
      w.Key("end");
      Window(w, t.earliest_end, t.latest_end);
      w.Key("name");
      w.String(t.name);
      w.Key("start");
      Window(w, t.earliest_start, t.latest_start);
      w.EndObject();
    }
    w.EndArray();
    w.EndObject();
  }
  w.EndArray();
  w.EndObject();
  return w.str();
}

std::string DispatchText(const std::vector<model::DispatchStep>& steps) {
  std::string out;
  for (const model::DispatchStep& st : steps) {
    out += st.event + " " + st.task + " by " + st.agent + " at " + TextSeconds(st.time) + ": " +
           (st.accepted ? "accepted" : "refused") + "\n";
    for (const model::ScheduledTask& t : st.tasks)
      out += "  " + t.name + " [" + t.agent + "]: start " + TextSeconds(t.earliest_start) + " to " +
             TextSeconds(t.latest_start) + ", end " + TextSeconds(t.earliest_end) + " to " +
             TextSeconds(t.latest_end) + "\n";
  }
  return out;
}

std::string StnJson(const model::Stn& stn) {
  std::string out = "{\n  \"events\": [";
  for (size_t i = 0; i < stn.events.size(); ++i)
    out += (i ? ", " : "") + JsonQuote(stn.events[i].name);
  out += "],\n  \"constraints\": [";
  auto bound = [](double v) { return std::isfinite(v) ? FormatDouble(Tidy(v)) : "null"; };
  for (size_t i = 0; i < stn.constraints.size(); ++i) {
    const model::StnConstraint& c = stn.constraints[i];
    out += std::string(i ? "," : "") + "\n    {\"from\": " + JsonQuote(stn.events[c.from].name) +
           ", \"to\": " + JsonQuote(stn.events[c.to].name) + ", \"min\": " + bound(c.min) +
           ", \"max\": " + bound(c.max) + "}";
  }
  out += stn.constraints.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

}  // namespace tcc::emit
