#include "tcc/emit/report_writer.h"

#include <cmath>

#include "tcc/emit/resolved_writer.h"
#include "tcc/emit/svg_graph.h"
#include "tcc/support/number_format.h"
#include "tcc/support/strings.h"
#include "tcc/support/text_escape.h"

#include "transfer_svg.h"

namespace tcc::emit {

namespace {

constexpr const char* kStyle =
    "body{font-family:sans-serif;margin:2em;max-width:70em;color:#222}"
    "h1{font-size:1.5em}h2{font-size:1.2em;border-bottom:1px solid #ccc;margin-top:2em}"
    "table{border-collapse:collapse;margin:.5em 0 1.5em}td,th{border:1px solid #ddd;padding:2px "
    "6px;"
    "text-align:left;font-size:.9em;vertical-align:top}th{background:#f4f4f4}"
    "pre{background:#f8f8f8;padding:1em;overflow-x:auto}.src{color:#666}.muted{color:#888}";

std::string Sequence(const ReportInput& in) {
  std::string s = "<h2 id=\"sequence\">Sequence</h2>\n<ol>\n";
  for (const model::TaskInstance& i : in.program->instances) {
    s += "<li><b>" + XmlEscape(i.path) + "</b>: " + XmlEscape(i.skill);
    if (!i.selection_reason.empty())
      s += " <span class=\"src\">(" + XmlEscape(i.selection_reason) + ")</span>";
    s += "</li>\n";
  }
  return s + "</ol>\n";
}

std::string Schedule(const ReportInput& in) {
  std::string s = "<h2 id=\"schedule\">Schedule</h2>\n";
  if (!in.schedule_svg.empty()) return s + in.schedule_svg;
  return s + "<p class=\"muted\">" +
         XmlEscape(in.schedule_note.empty() ? "no schedule" : in.schedule_note) + "</p>\n";
}

std::string Parameters(const ReportInput& in) {
  std::string s = "<h2 id=\"parameters\">Parameters</h2>\n";
  for (const model::TaskInstance& i : in.program->instances) {
    s += "<h3>" + XmlEscape(i.path) + " <span class=\"muted\">(" + XmlEscape(i.skill) +
         ")</span></h3>\n";
    s += "<table><tr><th>parameter</th><th>value</th><th>unit</th><th>set</th><th>source</th></"
         "tr>\n";
    for (const model::ResolvedParam& p : i.params) {
      if (p.hidden) continue;
      std::string unit = p.unit.empty() && p.type.kind == model::ValueKind::kScalar
                             ? model::SiUnitSymbol(p.type.dim)
                             : p.unit;
      s += "<tr><td>" + XmlEscape(p.name) + "</td><td>" + XmlEscape(ResolvedParamDisplay(p)) +
           "</td><td>" + XmlEscape(unit) + "</td><td>" +
           XmlEscape(std::string(model::ParamSetName(p.set))) + "</td><td class=\"src\">" +
           XmlEscape(p.source) + "</td></tr>\n";
    }
    s += "</table>\n";
    if (in.selections) {
      auto it = in.selections->find(i.task);
      if (it != in.selections->end() && it->second.inference) {
        const model::InferenceTrace& t = *it->second.inference;
        std::vector<std::string> inputs;
        for (const auto& x : t.inputs)
          inputs.push_back(x.variable + " = " + FormatSignificant(x.value, 6) + " " + x.unit);
        s += "<p class=\"src\">" + XmlEscape(t.rulebase) + ": " + XmlEscape(Join(inputs, ", ")) +
             "; " + std::to_string(t.fired.size()) + " rules fired</p>\n";
      }
    }
  }
  return s;
}

std::string Graphs(const ReportInput& in) {
  const model::Project& p = *in.project;
  std::string s = "<h2 id=\"graphs\">Graphs</h2>\n";
  if (in.precedence) {
    SvgGraph g;
    for (int t : in.precedence->tasks) g.nodes.push_back(p.tasks[t].name);
    for (const model::PrecedenceEdge& e : in.precedence->edges) {
      if (e.implied) continue;
      g.edges.emplace_back(e.before, e.after);
      std::string why;
      for (const model::PrecedenceReason& r : e.reasons) {
        if (!why.empty()) why += ", ";
        why += r.kind == model::PrecedenceReason::Kind::kUser ? "after:" : p.parts[r.part].name;
      }
      g.edge_labels.push_back(why);
    }
    s += "<h3>Precedence (a task points to the tasks that must come after it)</h3>\n" + GraphSvg(g);
  }
  if (in.liaison) {
    SvgGraph g;
    g.directed = false;
    for (int part : in.liaison->parts) g.nodes.push_back(p.parts[part].name);
    for (const model::LiaisonEdge& e : in.liaison->edges) {
      g.edges.emplace_back(e.a, e.b);
      g.edge_labels.push_back(e.tasks.empty() ? "contact" : p.tasks[e.tasks.front()].name);
    }
    s += "<h3>Liaison (parts joined by tasks or touching)</h3>\n" + GraphSvg(g);
  }
  const model::FlatWorkflow& wf = in.program->workflow;
  if (!wf.nodes.empty()) {
    SvgGraph g;
    std::map<std::string, int> index;
    for (const model::FlatNode& n : wf.nodes) {
      index[n.name] = static_cast<int>(g.nodes.size());
      g.nodes.push_back(n.name);
    }
    for (const model::FlatNode& n : wf.nodes) {
      for (const std::string* to : {&n.next, &n.then_node, &n.else_node}) {
        auto it = index.find(*to);
        if (to->empty() || it == index.end()) continue;
        g.edges.emplace_back(index[n.name], it->second);
        g.edge_labels.push_back(to == &n.then_node ? "then" : to == &n.else_node ? "else" : "");
      }
    }
    s += "<h3>Workflow</h3>\n" + GraphSvg(g);
  }
  return s;
}

std::string Mm(double metres) { return FormatFixed(std::round(metres * 1e4) / 10 + 0.0, 1); }

std::string Transfers(const ReportInput& in) {
  std::string s = "<h2 id=\"transfers\">Transfers</h2>\n";
  if (in.transfers.empty()) return s + "<p class=\"muted\">no transfers</p>\n";
  s += "<table><tr><th>step</th><th>task</th><th>state</th><th>carrying</th><th>path</th><th>via "
       "poses</th><th>length (mm)</th><th>straight line (mm)</th></tr>\n";
  for (const ReportTransfer& t : in.transfers) {
    bool known = t.kind != ReportTransfer::Kind::kNotPlanned;
    const char* path = t.kind == ReportTransfer::Kind::kStraight  ? "straight"
                       : t.kind == ReportTransfer::Kind::kPlanned ? "planned"
                                                                  : "not planned";
    s += "<tr><td>" + std::to_string(t.step) + "</td><td>" + XmlEscape(t.task) + "</td><td>" +
         XmlEscape(t.state) + "</td><td>" + (t.part.empty() ? "—" : XmlEscape(t.part)) +
         "</td><td>" + path +
         (known ? "" : " <span class=\"muted\">(an end is known only at run time)</span>") +
         "</td><td>" + (known ? std::to_string(t.via) : "—") + "</td><td>" +
         (known ? Mm(t.length) : "—") + "</td><td>" + (known ? Mm(t.straight_length) : "—") +
         "</td></tr>\n";
  }
  s += "</table>\n";
  std::string svg = TransfersSvg(*in.project, in.transfers);
  if (!svg.empty())
    s += "<p class=\"src\">The tool's paths (cell frame); the parts' bounding boxes assembled, and "
         "at their start lighter. Hover a path for its step.</p>\n" +
         svg;
  return s;
}

}  // namespace

std::string WriteReportHtml(const ReportInput& in) {
  const model::Project& p = *in.project;
  std::string s =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>tcc report: " +
      XmlEscape(p.name) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  s += "<h1>" + XmlEscape(p.name) + "</h1>\n";
  if (!p.description.empty()) s += "<p>" + XmlEscape(p.description) + "</p>\n";
  s += "<p class=\"src\">" + Counted(p.parts.size(), "part") + ", " +
       Counted(p.tasks.size(), "task") + ", " +
       Counted(in.program->instances.size(), "task instance") + "; controller profile " +
       XmlEscape(in.profile) + "; sources " + XmlEscape(in.source_hash) + "</p>\n";
  s += "<p><a href=\"#sequence\">sequence</a> · <a href=\"#schedule\">schedule</a> · <a "
       "href=\"#parameters\">parameters</a> · "
       "<a href=\"#graphs\">graphs</a> · <a href=\"#transfers\">transfers</a> · <a "
       "href=\"#diagnostics\">diagnostics</a></p>\n";
  s += Sequence(in) + Schedule(in) + Parameters(in) + Graphs(in) + Transfers(in);
  s += "<h2 id=\"diagnostics\">Diagnostics</h2>\n";
  s += in.diagnostics.empty() ? "<p class=\"muted\">none</p>\n"
                              : "<pre>" + XmlEscape(in.diagnostics) + "</pre>\n";
  return s + "</body>\n</html>\n";
}

}  // namespace tcc::emit
