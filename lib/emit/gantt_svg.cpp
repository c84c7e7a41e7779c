// A schedule as a self-contained SVG Gantt chart (one row per task, coloured by agent).
#include <algorithm>
#include <cmath>

#include "tcc/emit/schedule.h"
#include "tcc/support/json_out.h"
#include "tcc/support/strings.h"
#include "tcc/support/text_escape.h"

#include "number_text.h"

namespace tcc::emit {

namespace {

constexpr double kLabelWidth = 240, kChartWidth = 640, kRowHeight = 24, kTop = 40, kRight = 20;
constexpr const char* kPalette[] = {"#4e79a7", "#f28e2b", "#59a14f", "#e15759",
                                    "#76b7b2", "#edc948", "#b07aa1", "#9c755f"};

std::string Px(double v) { return FormatFixed(std::round(v * 100) / 100 + 0.0, 2); }

std::string Sec(double s) { return std::isfinite(s) ? FormatDouble(Tidy(s)) + " s" : "unbounded"; }

// A tick step of 1, 2 or 5 times a power of ten giving at most 10 intervals.
double TickStep(double span) {
  double step = std::pow(10.0, std::floor(std::log10(span)));
  for (double f : {1.0, 2.0, 5.0, 10.0})
    if (span / (step * f) <= 10) return step * f;
  return step * 10;
}

}  // namespace

std::string GanttSvg(const model::Schedule& s) {
  double span = std::max(1.0, s.makespan_max);
  if (std::isfinite(s.horizon)) span = std::max(span, s.horizon);
  for (const model::ScheduledTask& t : s.tasks)
    if (std::isfinite(t.latest_end)) span = std::max(span, t.latest_end);
  auto x = [&](double t) { return kLabelWidth + std::clamp(t, 0.0, span) / span * kChartWidth; };
  double legend_y = kTop + kRowHeight * static_cast<double>(s.tasks.size()) + 24;
  double height = legend_y + 24;
  double width = kLabelWidth + kChartWidth + kRight;
  std::string o;
  o += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + Px(width) + "\" height=\"" +
       Px(height) + "\" viewBox=\"0 0 " + Px(width) + " " + Px(height) +
       "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o += "<title>Schedule: makespan " + Sec(s.makespan_min) + " to " + Sec(s.makespan_max) +
       "</title>\n";
  o += "<rect x=\"0\" y=\"0\" width=\"" + Px(width) + "\" height=\"" + Px(height) +
       "\" fill=\"#ffffff\"/>\n";
  double step = TickStep(span);
  double bottom = kTop + kRowHeight * static_cast<double>(s.tasks.size());
  for (double t = 0; t <= span + 1e-9; t += step) {
    o += "<line x1=\"" + Px(x(t)) + "\" y1=\"" + Px(kTop - 6) + "\" x2=\"" + Px(x(t)) + "\" y2=\"" +
         Px(bottom) + "\" stroke=\"#dddddd\"/>\n";
    o += "<text x=\"" + Px(x(t)) + "\" y=\"" + Px(kTop - 10) + "\" text-anchor=\"middle\">" +
         FormatDouble(Tidy(t)) + "</text>\n";
  }
  o += "<text x=\"" + Px(kLabelWidth + kChartWidth) +
       "\" y=\"14\" text-anchor=\"end\">time (s)</text>\n";
  auto agent_index = [&](const std::string& name) {
    for (size_t a = 0; a < s.agents.size(); ++a)
      if (s.agents[a].name == name) return a;
    return size_t{0};
  };
  for (size_t r = 0; r < s.tasks.size(); ++r) {
    const model::ScheduledTask& t = s.tasks[r];
    const char* color = kPalette[agent_index(t.agent) % std::size(kPalette)];
    double y = kTop + kRowHeight * static_cast<double>(r);
    double late = std::isfinite(t.latest_end) ? t.latest_end : span;
    o += "<g>\n<title>" + XmlEscape(t.name) + " (" + XmlEscape(t.agent) + "): start " +
         Sec(t.earliest_start) + " to " + Sec(t.latest_start) + ", end " + Sec(t.earliest_end) +
         " to " + Sec(t.latest_end) + "</title>\n";
    o += "<text x=\"" + Px(kLabelWidth - 8) + "\" y=\"" + Px(y + kRowHeight * 0.65) +
         "\" text-anchor=\"end\">" + XmlEscape(t.name) + " (" + XmlEscape(t.agent) + ")</text>\n";
    o += "<rect x=\"" + Px(x(t.earliest_start)) + "\" y=\"" + Px(y + 4) + "\" width=\"" +
         Px(std::max(0.0, x(late) - x(t.earliest_start))) + "\" height=\"" + Px(kRowHeight - 8) +
         "\" fill=\"" + color + "\" fill-opacity=\"0.25\"/>\n";
    o += "<rect x=\"" + Px(x(t.earliest_start)) + "\" y=\"" + Px(y + 4) + "\" width=\"" +
         Px(std::max(0.0, x(t.earliest_end) - x(t.earliest_start))) + "\" height=\"" +
         Px(kRowHeight - 8) + "\" fill=\"" + color + "\"/>\n</g>\n";
  }
  double lx = kLabelWidth;
  for (size_t a = 0; a < s.agents.size(); ++a) {
    const char* color = kPalette[a % std::size(kPalette)];
    o += "<rect x=\"" + Px(lx) + "\" y=\"" + Px(legend_y - 10) +
         "\" width=\"12\" height=\"12\" fill=\"" + color + "\"/>\n";
    std::string label = s.agents[a].name + " (" + s.agents[a].kind + ")";
    o += "<text x=\"" + Px(lx + 16) + "\" y=\"" + Px(legend_y) + "\">" + XmlEscape(label) +
         "</text>\n";
    lx += 40 + 7.0 * static_cast<double>(label.size());
  }
  o += "</svg>\n";
  return o;
}

}  // namespace tcc::emit
