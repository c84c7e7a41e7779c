// `tcc stn solve`: schedules, negative cycles and dispatchable networks as JSON or text.
#include "tcc/emit/stn_writer.h"

#include <algorithm>
#include <cmath>

#include "tcc/support/json_out.h"
#include "tcc/support/strings.h"

namespace tcc::emit {

namespace {

// lib/plan's ticks in seconds: finite for every finite tick count, +-infinity for its infinities.
using Seconds = double;
constexpr Seconds kInfinity = model::kStnUnbounded;

// Seconds, or null for an infinite value.
std::string JsonTime(Seconds t) { return std::isfinite(t) ? FormatDouble(t) : "null"; }

std::string TextTime(Seconds t) {
  if (t == kInfinity) return "inf";
  if (t == -kInfinity) return "-inf";
  return FormatDouble(t);
}

// Event indices ordered by name: JSON objects are written with sorted keys.
std::vector<int> ByName(const model::Stn& stn) {
  std::vector<int> order(stn.events.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return stn.events[a].name < stn.events[b].name; });
  return order;
}

std::string TimesObject(const model::Stn& stn, const std::vector<int>& order,
                        const std::vector<Seconds>& times) {
  std::string s = "{";
  for (size_t k = 0; k < order.size(); ++k) {
    s += k ? ",\n    " : "\n    ";
    s += JsonQuote(stn.events[order[k]].name) + ": " + JsonTime(times[order[k]]);
  }
  return s + (order.empty() ? "}" : "\n  }");
}

std::string ScheduleJson(const model::Stn& stn, const model::StnSolution& schedule) {
  std::vector<int> order = ByName(stn);
  return "{\n  \"consistent\": true,\n  \"earliest\": " +
         TimesObject(stn, order, schedule.earliest) +
         ",\n  \"latest\": " + TimesObject(stn, order, schedule.latest) + "\n}\n";
}

std::string CycleJson(const model::Stn& stn, const model::StnCycle& cycle) {
  std::string events, constraints;
  for (size_t i = 0; i < cycle.edges.size(); ++i) {
    const model::StnDistanceEdge& e = cycle.edges[i];
    if (i) {
      events += ", ";
      constraints += ", ";
    }
    events += JsonQuote(stn.events[e.from].name);
    constraints += std::to_string(e.constraint);
  }
  return "{\n  \"consistent\": false,\n  \"negative_cycle\": [" + events +
         "],\n  \"cycle_constraints\": [" + constraints +
         "],\n  \"cycle_weight\": " + FormatDouble(cycle.weight) + "\n}\n";
}

std::string ScheduleText(const model::Stn& stn, const model::StnSolution& schedule) {
  size_t width = 5;
  for (const model::StnEvent& e : stn.events) width = std::max(width, e.name.size());
  auto pad = [](std::string s, size_t w) {
    return s + std::string(w > s.size() ? w - s.size() : 0, ' ');
  };
  std::string s = "consistent: " + std::to_string(stn.events.size()) + " events, " +
                  std::to_string(stn.constraints.size()) + " constraints (times in s)\n";
  s += pad("event", width) + "  " + pad("earliest", 10) + "  latest\n";
  for (size_t i = 0; i < stn.events.size(); ++i) {
    s += pad(stn.events[i].name, width) + "  " + pad(TextTime(schedule.earliest[i]), 10) + "  " +
         TextTime(schedule.latest[i]) + "\n";
  }
  return s;
}

std::string CycleText(const model::Stn& stn, const model::StnCycle& cycle) {
  std::string s = "inconsistent: negative cycle of weight " + FormatDouble(cycle.weight) + " s\n";
  for (const model::StnDistanceEdge& e : cycle.edges) {
    s += "  " + stn.events[e.from].name + " -> " + stn.events[e.to].name + "  " +
         FormatDouble(e.weight) + "  (constraint " + std::to_string(e.constraint) + ": " + e.bound +
         ")\n";
  }
  return s;
}

// The dispatchable network's edges merged per unordered pair into STN constraints.
struct PairBounds {
  int from, to;
  Seconds min = -kInfinity, max = kInfinity;
};

std::vector<PairBounds> MergePairs(const model::DispatchableStn& network) {
  std::vector<PairBounds> pairs;
  for (const model::StnDistanceEdge& e : network.edges) {
    int a = std::min(e.from, e.to), b = std::max(e.from, e.to);
    pairs.push_back({a, b});
    if (e.from == a) {
      pairs.back().max = e.weight;  // t(b) - t(a) <= w
    } else {
      pairs.back().min = -e.weight;  // t(a) - t(b) <= w
    }
  }
  std::stable_sort(pairs.begin(), pairs.end(), [](const PairBounds& x, const PairBounds& y) {
    return x.from != y.from ? x.from < y.from : x.to < y.to;
  });
  std::vector<PairBounds> merged;
  for (const PairBounds& p : pairs) {
    if (!merged.empty() && merged.back().from == p.from && merged.back().to == p.to) {
      merged.back().min = std::max(merged.back().min, p.min);
      merged.back().max = std::min(merged.back().max, p.max);
    } else {
      merged.push_back(p);
    }
  }
  return merged;
}

}  // namespace

std::string DispatchableJson(const model::Stn& stn, const model::DispatchableStn& network) {
  std::string s = "{\n  \"events\": [";
  for (size_t i = 0; i < stn.events.size(); ++i) {
    if (i) s += ", ";
    s += JsonQuote(stn.events[i].name);
  }
  s += "],\n  \"constraints\": [";
  std::vector<PairBounds> pairs = MergePairs(network);
  for (size_t i = 0; i < pairs.size(); ++i) {
    const PairBounds& p = pairs[i];
    s += (i ? ",\n    " : "\n    ");
    s += "{\"from\": " + JsonQuote(stn.events[p.from].name) +
         ", \"to\": " + JsonQuote(stn.events[p.to].name) + ", \"min\": " + JsonTime(p.min) +
         ", \"max\": " + JsonTime(p.max) + "}";
  }
  return s + (pairs.empty() ? "]\n}\n" : "\n  ]\n}\n");
}

std::string DispatchableText(const model::Stn& stn, const model::DispatchableStn& network) {
  std::vector<PairBounds> pairs = MergePairs(network);
  std::string s = "dispatchable: " + std::to_string(stn.events.size()) + " events, " +
                  std::to_string(network.edges.size()) + " edges (" + std::to_string(pairs.size()) +
                  " constraints), times in s\n";
  for (const PairBounds& p : pairs) {
    s += "  " + TextTime(p.min) + " <= t(" + stn.events[p.to].name + ") - t(" +
         stn.events[p.from].name + ") <= " + TextTime(p.max) + "\n";
  }
  return s;
}

std::string StnSolutionJson(const model::Stn& stn, const model::StnSolution& solution) {
  return solution.consistent ? ScheduleJson(stn, solution) : CycleJson(stn, solution.cycle);
}

std::string StnSolutionText(const model::Stn& stn, const model::StnSolution& solution) {
  return solution.consistent ? ScheduleText(stn, solution) : CycleText(stn, solution.cycle);
}

}  // namespace tcc::emit
