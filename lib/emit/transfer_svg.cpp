#include "transfer_svg.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "tcc/support/number_format.h"
#include "tcc/support/text_escape.h"

namespace tcc::emit {

namespace {

constexpr double kMargin = 20, kGap = 40, kTitle = 24, kViewWidth = 440, kViewHeight = 340;
constexpr const char* kCarrying = "#d62728";
constexpr const char* kEmpty = "#1f5fd6";

std::string Px(double v) { return FormatFixed(std::round(v * 100) / 100 + 0.0, 2); }

// A part's mesh, bounded in the cell frame at one of its poses.
struct Footprint {
  std::string name;
  bool start = false;  // at its start pose (drawn lighter)
  model::Vec3 lo, hi;
};

Footprint Bound(const std::string& name, bool start, const model::Mesh& mesh,
                const model::Pose& pose) {
  Footprint f{name, start, model::Vec3::Constant(1e300), model::Vec3::Constant(-1e300)};
  for (const model::Vec3& v : mesh.vertices) {
    model::Vec3 w = pose.Apply(v);
    f.lo = f.lo.cwiseMin(w);
    f.hi = f.hi.cwiseMax(w);
  }
  return f;
}

bool SamePose(const model::Pose& a, const model::Pose& b) {
  return (a.position - b.position).norm() < 1e-9 && a.rotation.angularDistance(b.rotation) < 1e-9;
}

// A scale bar of 1, 2 or 5 times a power of ten, about a fifth of \p span (m).
double BarLength(double span) {
  double target = span / 5;
  double step = std::pow(10.0, std::floor(std::log10(target)));
  for (double f : {5.0, 2.0, 1.0})
    if (step * f <= target) return step * f;
  return step;
}

std::string Label(const ReportTransfer& t) {
  std::string s = "step " + std::to_string(t.step) + ": " + t.task + "/" + t.state;
  s += t.part.empty() ? " (empty gripper)" : " (carrying " + t.part + ")";
  if (t.kind == ReportTransfer::Kind::kPlanned)
    s += ", planned, " + std::to_string(t.via) + " via pose" + (t.via == 1 ? "" : "s");
  else
    s += ", straight";
  return s;
}

}  // namespace

std::string TransfersSvg(const model::Project& project,
                         const std::vector<ReportTransfer>& transfers) {
  std::vector<const ReportTransfer*> drawn;
  for (const ReportTransfer& t : transfers)
    if (t.points.size() >= 2) drawn.push_back(&t);
  if (drawn.empty()) return "";
  std::vector<const model::Part*> parts;
  for (const model::Part& p : project.parts)
    if (p.mesh && p.mesh->mesh_index >= 0) parts.push_back(&p);
  std::sort(parts.begin(), parts.end(),
            [](const model::Part* a, const model::Part* b) { return a->name < b->name; });
  std::vector<Footprint> prints;
  for (const model::Part* p : parts) {
    const model::Mesh& mesh = project.meshes[p->mesh->mesh_index];
    if (mesh.vertices.empty()) continue;
    if (p->start && !SamePose(*p->start, p->pose))
      prints.push_back(Bound(p->name, true, mesh, *p->start));
    prints.push_back(Bound(p->name, false, mesh, p->pose));
  }
  model::Vec3 lo = model::Vec3::Constant(1e300), hi = model::Vec3::Constant(-1e300);
  for (const Footprint& f : prints) {
    lo = lo.cwiseMin(f.lo);
    hi = hi.cwiseMax(f.hi);
  }
  for (const ReportTransfer* t : drawn) {
    for (const model::Vec3& p : t->points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  model::Vec3 pad = ((hi - lo) * 0.05).cwiseMax(model::Vec3::Constant(0.01));
  lo -= pad;
  hi += pad;
  model::Vec3 size = hi - lo;
  // One scale for both views, so that they line up along x.
  double scale = std::min({kViewWidth / size.x(), kViewHeight / size.y(), kViewHeight / size.z()});
  double view_w = size.x() * scale;
  double top = kMargin + kTitle;
  double views_h = std::max(size.y(), size.z()) * scale;
  double legend_y = top + views_h + 28;
  double width = std::max(2 * kMargin + 2 * view_w + kGap, 2 * kMargin + 760);
  double height = legend_y + 24;
  std::string o;
  o += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + Px(width) + "\" height=\"" +
       Px(height) + "\" viewBox=\"0 0 " + Px(width) + " " + Px(height) +
       "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  o += "<title>Transfers: " + std::to_string(drawn.size()) + " paths of the tool</title>\n";
  o += "<rect x=\"0\" y=\"0\" width=\"" + Px(width) + "\" height=\"" + Px(height) +
       "\" fill=\"#ffffff\"/>\n";
  // View 0 looks down (x right, y up), view 1 from the front (x right, z up).
  const char* titles[] = {"top view (x right, y up)", "side view (x right, z up)"};
  for (int view = 0; view < 2; ++view) {
    int axis = view == 0 ? 1 : 2;
    double left = kMargin + view * (view_w + kGap);
    double view_h = size[axis] * scale;
    auto px = [&](const model::Vec3& p) { return left + (p.x() - lo.x()) * scale; };
    auto py = [&](const model::Vec3& p) { return top + (hi[axis] - p[axis]) * scale; };
    o += "<g>\n<text x=\"" + Px(left) + "\" y=\"" + Px(kMargin + 12) + "\">" + titles[view] +
         "</text>\n";
    o += "<rect x=\"" + Px(left) + "\" y=\"" + Px(top) + "\" width=\"" + Px(view_w) +
         "\" height=\"" + Px(view_h) + "\" fill=\"none\" stroke=\"#cccccc\"/>\n";
    if (view == 1 && lo.z() < 0 && hi.z() > 0) {
      model::Vec3 table(0, 0, 0);
      o += "<line x1=\"" + Px(left) + "\" y1=\"" + Px(py(table)) + "\" x2=\"" + Px(left + view_w) +
           "\" y2=\"" + Px(py(table)) + "\" stroke=\"#999999\" stroke-dasharray=\"4 3\"/>\n";
    }
    // The start footprints first, then the assembled ones; larger before smaller, so that a
    // part standing on another shows.
    std::vector<const Footprint*> order;
    order.reserve(prints.size());
    for (const Footprint& f : prints) order.push_back(&f);
    auto area = [&](const Footprint* f) {
      return (f->hi.x() - f->lo.x()) * (f->hi[axis] - f->lo[axis]);
    };
    std::stable_sort(order.begin(), order.end(), [&](const Footprint* a, const Footprint* b) {
      if (a->start != b->start) return a->start;
      return area(a) > area(b);
    });
    for (const Footprint* fp : order) {
      const Footprint& f = *fp;
      double x0 = px(f.lo), x1 = px(f.hi), y0 = py(f.hi), y1 = py(f.lo);
      o += "<rect x=\"" + Px(x0) + "\" y=\"" + Px(y0) + "\" width=\"" + Px(x1 - x0) +
           "\" height=\"" + Px(y1 - y0) + "\"" +
           (f.start ? " fill=\"#f2f2f2\" stroke=\"#bbbbbb\" stroke-dasharray=\"3 2\""
                    : " fill=\"#dde3ea\" stroke=\"#7a8ca0\"") +
           " fill-opacity=\"0.7\"><title>" + XmlEscape(f.name) +
           (f.start ? " at its start" : " assembled") + "</title></rect>\n";
    }
    for (const ReportTransfer* t : drawn) {
      const char* colour = t->part.empty() ? kEmpty : kCarrying;
      std::string points;
      for (const model::Vec3& p : t->points) {
        if (!points.empty()) points += " ";
        points += Px(px(p)) + "," + Px(py(p));
      }
      o += "<polyline points=\"" + points + "\" fill=\"none\" stroke=\"" + colour +
           "\" stroke-width=\"1.5\" stroke-linejoin=\"round\"><title>" + XmlEscape(Label(*t)) +
           "</title></polyline>\n";
      const model::Vec3& a = t->points.front();
      const model::Vec3& b = t->points.back();
      o += "<circle cx=\"" + Px(px(a)) + "\" cy=\"" + Px(py(a)) +
           "\" r=\"2.5\" fill=\"#ffffff\" "
           "stroke=\"" +
           colour + "\"/>\n";
      o += "<circle cx=\"" + Px(px(b)) + "\" cy=\"" + Px(py(b)) + "\" r=\"2.5\" fill=\"" + colour +
           "\"/>\n";
      o += "<text x=\"" + Px(px(b) + 4) + "\" y=\"" + Px(py(b) - 4) + "\" fill=\"" + colour +
           "\">" + std::to_string(t->step) + "</text>\n";
    }
    o += "</g>\n";
  }
  // The legend and a scale bar.
  double x = kMargin;
  auto key_line = [&](const char* colour, const char* text) {
    o += "<line x1=\"" + Px(x) + "\" y1=\"" + Px(legend_y - 4) + "\" x2=\"" + Px(x + 20) +
         "\" y2=\"" + Px(legend_y - 4) + "\" stroke=\"" + colour + "\" stroke-width=\"1.5\"/>\n";
    o += "<text x=\"" + Px(x + 24) + "\" y=\"" + Px(legend_y) + "\">" + text + "</text>\n";
    x += 150;
  };
  key_line(kCarrying, "carrying a part");
  key_line(kEmpty, "empty gripper");
  auto key_box = [&](const char* style, const char* text) {
    o += "<rect x=\"" + Px(x) + "\" y=\"" + Px(legend_y - 9) + "\" width=\"20\" height=\"10\"" +
         style + "/>\n";
    o += "<text x=\"" + Px(x + 24) + "\" y=\"" + Px(legend_y) + "\">" + text + "</text>\n";
    x += 150;
  };
  key_box(" fill=\"#dde3ea\" stroke=\"#7a8ca0\"", "part assembled");
  key_box(" fill=\"#f2f2f2\" stroke=\"#bbbbbb\" stroke-dasharray=\"3 2\"", "part at its start");
  double bar = BarLength(size.x());
  o += "<line x1=\"" + Px(x) + "\" y1=\"" + Px(legend_y - 4) + "\" x2=\"" + Px(x + bar * scale) +
       "\" y2=\"" + Px(legend_y - 4) + "\" stroke=\"#222222\" stroke-width=\"2\"/>\n";
  o += "<text x=\"" + Px(x + bar * scale + 4) + "\" y=\"" + Px(legend_y) + "\">" +
       FormatDouble(std::round(bar * 1e6) / 1e3) + " mm</text>\n";
  return o + "</svg>\n";
}

}  // namespace tcc::emit
