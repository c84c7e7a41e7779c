// The force/time SVG: two panels (forces in N, torques in N*m) over a shared time axis, state
// entries as labelled dashed lines. Long runs are reduced to min/max per pixel column.
#include "tcc/runtime/plot.h"

#include <algorithm>
#include <cmath>

#include "tcc/support/strings.h"
#include "tcc/support/text_escape.h"

#include "json_text.h"

namespace tcc::runtime {

namespace {

constexpr double kWidth = 960, kLeft = 70, kRight = 100, kTop = 46, kPanel = 210, kGap = 40;
constexpr const char* kColors[6] = {"#d62728", "#2ca02c", "#1f77b4",
                                    "#ff7f0e", "#9467bd", "#17becf"};
constexpr const char* kNames[6] = {"Fx", "Fy", "Fz", "Tx", "Ty", "Tz"};

std::string F(double x) { return FormatFixed(x, 2); }

// A step of 1, 2 or 5 times a power of ten giving about `count` ticks over `span`.
double NiceStep(double span, int count) {
  if (span <= 0) return 1;
  double raw = span / count;
  double p = std::pow(10, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (raw <= m * p) return m * p;
  }
  return 10 * p;
}

struct Series {
  std::vector<double> t;
  std::vector<double> v[6];
};

}  // namespace

std::string RenderForcePlot(const std::vector<Event>& events, const PlotOptions& o) {
  double from = o.from, to = o.to;
  if (!o.task.empty()) {
    for (const Event& e : events) {
      if (e.kind == "task" && e.Get("task") == o.task) from = std::max(from, e.t);
      if (e.kind == "task_end" && e.Get("task") == o.task) to = std::min(to, e.t);
    }
  }
  Series s;
  std::vector<std::pair<double, std::string>> marks;
  for (const Event& e : events) {
    if (e.t < from || e.t > to) continue;
    if (e.kind == "sample") {
      auto w = e.vector.find("wrench");
      if (w == e.vector.end() || w->second.size() != 6) continue;
      s.t.push_back(e.t);
      for (int i = 0; i < 6; ++i) s.v[i].push_back(w->second[i]);
    } else if (e.kind == "enter" && e.Get("kind") != "final") {
      std::string path = e.Get("path");
      marks.emplace_back(e.t, path.substr(path.find('/') + 1));
    }
  }
  if (s.t.empty()) return "";
  const double t0 = s.t.front(), t1 = std::max(s.t.back(), t0 + 1e-3);
  const double plot_w = kWidth - kLeft - kRight;
  auto x = [&](double t) { return kLeft + (t - t0) / (t1 - t0) * plot_w; };
  std::string svg;
  const double height = kTop + 2 * kPanel + kGap + 50;
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + F(kWidth) + "\" height=\"" +
         F(height) + "\" viewBox=\"0 0 " + F(kWidth) + " " + F(height) +
         "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + F(kLeft) + "\" y=\"20\" font-size=\"14\">" +
         XmlEscape(o.title.empty() ? "Measured forces and torques" : o.title) + "</text>\n";
  for (int panel = 0; panel < 2; ++panel) {
    const double top = kTop + panel * (kPanel + kGap);
    double lo = 0, hi = 0;
    for (int i = 3 * panel; i < 3 * panel + 3; ++i) {
      for (double v : s.v[i]) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
    if (hi - lo < 1e-9) hi = lo + 1;
    const double step = NiceStep(hi - lo, 5);
    lo = std::floor(lo / step) * step;
    hi = std::ceil(hi / step) * step;
    auto y = [&](double v) { return top + kPanel - (v - lo) / (hi - lo) * kPanel; };
    svg += "<rect x=\"" + F(kLeft) + "\" y=\"" + F(top) + "\" width=\"" + F(plot_w) +
           "\" height=\"" + F(kPanel) + "\" fill=\"none\" stroke=\"#444\"/>\n";
    for (double v = lo; v <= hi + step / 2; v += step) {
      svg += "<line x1=\"" + F(kLeft) + "\" x2=\"" + F(kLeft + plot_w) + "\" y1=\"" + F(y(v)) +
             "\" y2=\"" + F(y(v)) + "\" stroke=\"#ddd\"/><text x=\"" + F(kLeft - 6) + "\" y=\"" +
             F(y(v) + 4) + "\" text-anchor=\"end\">" +
             FormatSignificant(std::abs(v) < step * 1e-6 ? 0 : v, 4) + "</text>\n";
    }
    svg += "<text transform=\"translate(16 " + F(top + kPanel / 2) +
           ") rotate(-90)\" text-anchor=\"middle\">" +
           std::string(panel == 0 ? "force (N)" : "torque (N*m)") + "</text>\n";
    for (const auto& [t, name] : marks) {
      svg += "<line x1=\"" + F(x(t)) + "\" x2=\"" + F(x(t)) + "\" y1=\"" + F(top) + "\" y2=\"" +
             F(top + kPanel) + "\" stroke=\"#999\" stroke-dasharray=\"4 3\"/>\n";
      if (panel == 0) {
        svg += "<text transform=\"translate(" + F(x(t) + 3) + " " + F(top + 4) +
               ") rotate(90)\" fill=\"#666\" font-size=\"9\">" + XmlEscape(name) + "</text>\n";
      }
    }
    // Min/max per pixel column keeps peaks (contact, dither) in long runs.
    const size_t columns = static_cast<size_t>(plot_w);
    for (int i = 3 * panel; i < 3 * panel + 3; ++i) {
      std::string points;
      size_t k = 0;
      for (size_t c = 0; c < columns && k < s.t.size(); ++c) {
        double edge = t0 + (t1 - t0) * static_cast<double>(c + 1) / static_cast<double>(columns);
        double mn = 1e300, mx = -1e300, tmin = 0, tmax = 0;
        size_t start = k;
        while (k < s.t.size() && (s.t[k] <= edge || c + 1 == columns)) {
          if (s.v[i][k] < mn) mn = s.v[i][k], tmin = s.t[k];
          if (s.v[i][k] > mx) mx = s.v[i][k], tmax = s.t[k];
          ++k;
        }
        if (k == start) continue;
        double first = tmin <= tmax ? mn : mx, second = tmin <= tmax ? mx : mn;
        points += F(x(std::min(tmin, tmax))) + "," + F(y(first)) + " ";
        if (mx != mn) points += F(x(std::max(tmin, tmax))) + "," + F(y(second)) + " ";
      }
      svg += "<polyline fill=\"none\" stroke=\"" + std::string(kColors[i]) +
             "\" stroke-width=\"1.2\" points=\"" + points + "\"/>\n";
      double ly = top + 14 + 16 * (i - 3 * panel);
      svg += "<line x1=\"" + F(kLeft + plot_w + 12) + "\" x2=\"" + F(kLeft + plot_w + 32) +
             "\" y1=\"" + F(ly - 4) + "\" y2=\"" + F(ly - 4) + "\" stroke=\"" + kColors[i] +
             "\" stroke-width=\"2\"/><text x=\"" + F(kLeft + plot_w + 38) + "\" y=\"" + F(ly) +
             "\">" + kNames[i] + "</text>\n";
    }
  }
  const double axis_y = kTop + 2 * kPanel + kGap;
  const double tstep = NiceStep(t1 - t0, 10);
  for (double t = std::ceil(t0 / tstep) * tstep; t <= t1 + 1e-9; t += tstep) {
    svg += "<text x=\"" + F(x(t)) + "\" y=\"" + F(axis_y + 16) + "\" text-anchor=\"middle\">" +
           FormatSignificant(t, 6) + "</text>\n";
  }
  svg += "<text x=\"" + F(kLeft + plot_w / 2) + "\" y=\"" + F(axis_y + 36) +
         "\" text-anchor=\"middle\">time (s)</text>\n";
  svg += "</svg>\n";
  return svg;
}

}  // namespace tcc::runtime
