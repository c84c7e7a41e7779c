// `tcc anchor`: the anchoring as JSON or text (spec/anchor.md).
#include "tcc/emit/anchor_writer.h"

#include <algorithm>
#include <cmath>

#include "tcc/support/json_out.h"
#include "tcc/support/strings.h"

namespace tcc::emit {

namespace {

// Rounds away float noise below a nanometre so that outputs are stable across platforms.
std::string Num(double v) {
  double r = std::round(v * 1e9) / 1e9;
  return FormatDouble(r == 0 ? 0.0 : r);
}

std::string JsonVec(const model::Vec3& v) {
  return "[" + Num(v.x()) + ", " + Num(v.y()) + ", " + Num(v.z()) + "]";
}

std::string JsonPose(const model::Pose& p) {
  const Eigen::Quaterniond& q = p.rotation;
  return "{\"position\": " + JsonVec(p.position) + ", \"quaternion\": [" + Num(q.x()) + ", " +
         Num(q.y()) + ", " + Num(q.z()) + ", " + Num(q.w()) + "]}";
}

std::string JsonNames(const std::vector<std::string>& names) {
  std::string s = "[";
  for (size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + JsonQuote(names[i]);
  return s + "]";
}

std::string RegionName(const model::Location& loc) {
  if (!loc.layout_name.empty()) return loc.layout_name;
  return loc.kind == model::Location::Kind::kVolume ? "(volume)" : "(area)";
}

}  // namespace

std::string AnchoringJson(const model::Project& project, const model::WorldModel& world,
                          const model::Anchoring& anchoring) {
  const model::Anchoring& an = anchoring;
  std::string s = "{\n  \"complete\": " + std::string(an.complete ? "true" : "false");
  if (an.complete) s += ",\n  \"cost\": " + Num(an.cost);
  s += ",\n  \"world\": " + JsonQuote(world.path);
  if (!an.complete) {
    std::vector<std::string> unserved, usable;
    for (int i : an.unserved) unserved.push_back(project.templates[i].name);
    for (int j : an.usable) usable.push_back(world.parts[j].name);
    s += ",\n  \"unserved\": " + JsonNames(unserved) + ",\n  \"usable\": " + JsonNames(usable) +
         ",\n  \"shortfall\": " + std::to_string(an.shortfall) + "\n}\n";
    return s;
  }
  s += ",\n  \"assignment\": [";
  for (size_t i = 0; i < project.templates.size(); ++i) {
    const model::PartTemplate& t = project.templates[i];
    const model::TemplateAnchor& ta = an.templates[i];
    const model::PerceivedPart& p = world.parts[ta.perceived];
    s += std::string(i ? "," : "") + "\n    {\"template\": " + JsonQuote(t.name) +
         ", \"type\": " + JsonQuote(t.type) + ", \"part\": " + JsonQuote(t.part) +
         ", \"perceived\": " + JsonQuote(p.name) + ", \"perceived_type\": " + JsonQuote(p.type) +
         ", \"distance\": " + Num(ta.distance) + ",\n     \"start\": " + JsonPose(p.pose) +
         ",\n     \"goal\": " + (ta.goal ? JsonPose(*ta.goal) : "null") + "}";
  }
  s += "\n  ],\n  \"placements\": [";
  bool first = true;
  for (size_t i = 0; i < project.templates.size(); ++i) {
    const model::PartTemplate& t = project.templates[i];
    if (!t.goal || !t.goal->is_region() || !an.templates[i].goal) continue;
    const model::TemplateAnchor& ta = an.templates[i];
    s += std::string(first ? "" : ",") + "\n    {\"template\": " + JsonQuote(t.name) +
         ", \"region\": " + JsonQuote(RegionName(*t.goal)) +
         ", \"position\": " + JsonVec(ta.goal->position) + ", \"footprint\": [" +
         Num(ta.footprint.x) + ", " + Num(ta.footprint.y) + "]}";
    first = false;
  }
  s += first ? "]\n}\n" : "\n  ]\n}\n";
  return s;
}

namespace {

std::string Pad(std::string s, size_t width) {
  if (s.size() < width) s.append(width - s.size(), ' ');
  return s;
}

std::string TextVec(const model::Vec3& v) {
  return "(" + Num(v.x()) + ", " + Num(v.y()) + ", " + Num(v.z()) + ")";
}

}  // namespace

std::string AnchoringText(const model::Project& project, const model::WorldModel& world,
                          const model::Anchoring& anchoring) {
  const model::Anchoring& an = anchoring;
  std::string s = "world " + world.path + ": " + std::to_string(world.parts.size()) +
                  " perceived part" + (world.parts.size() == 1 ? "" : "s") + ", " +
                  std::to_string(project.templates.size()) + " template" +
                  (project.templates.size() == 1 ? "" : "s") + "\n";
  if (!an.complete) {
    s += "incomplete: " + std::to_string(an.shortfall) + " template" +
         (an.shortfall == 1 ? "" : "s") + " cannot be served\n";
    for (int i : an.unserved) s += "  unserved " + project.templates[i].name + "\n";
    for (int j : an.usable) s += "  usable   " + world.parts[j].name + "\n";
    return s;
  }
  s += "complete, total distance " + Num(an.cost) + " m\n";
  size_t wt = 8, wy = 4, wp = 9;
  for (size_t i = 0; i < project.templates.size(); ++i) {
    wt = std::max(wt, project.templates[i].name.size());
    wy = std::max(wy, project.templates[i].type.size());
    wp = std::max(wp, world.parts[an.templates[i].perceived].name.size());
  }
  s += "  " + Pad("template", wt + 2) + Pad("type", wy + 2) + Pad("perceived", wp + 2) +
       "distance (m)  start\n";
  for (size_t i = 0; i < project.templates.size(); ++i) {
    const model::PartTemplate& t = project.templates[i];
    const model::PerceivedPart& p = world.parts[an.templates[i].perceived];
    s += "  " + Pad(t.name, wt + 2) + Pad(t.type, wy + 2) + Pad(p.name, wp + 2) +
         Pad(Num(an.templates[i].distance), 14) + TextVec(p.pose.position) + "\n";
  }
  bool header = false;
  for (size_t i = 0; i < project.templates.size(); ++i) {
    const model::PartTemplate& t = project.templates[i];
    const model::TemplateAnchor& ta = an.templates[i];
    if (!t.goal || !t.goal->is_region() || !ta.goal) continue;
    if (!header) s += "placements:\n";
    header = true;
    s += "  " + Pad(t.name, wt + 2) + "in " + RegionName(*t.goal) + " at " +
         TextVec(ta.goal->position) + ", footprint " + Num(ta.footprint.x) + " x " +
         Num(ta.footprint.y) + " m\n";
  }
  return s;
}

}  // namespace tcc::emit
