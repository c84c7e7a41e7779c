// The liaison and precedence graphs as JSON (NetworkX node-link), DOT and text.
#include "tcc/emit/assembly_graphs.h"

#include "tcc/support/json_out.h"
#include "tcc/support/strings.h"
#include "tcc/support/text_escape.h"

#include "number_text.h"

namespace tcc::emit {

namespace {

const std::string& PartName(const model::Project& p, int i) { return p.parts[i].name; }
const std::string& TaskName(const model::Project& p, int i) { return p.tasks[i].name; }

std::vector<double> Vector(const model::Vec3& v) { return {Tidy(v.x()), Tidy(v.y()), Tidy(v.z())}; }

std::string VectorText(const model::Vec3& v) {
  return "[" + FormatDouble(Tidy(v.x())) + ", " + FormatDouble(Tidy(v.y())) + ", " +
         FormatDouble(Tidy(v.z())) + "]";
}

std::string Mm(double m) { return FormatSignificant(m * 1000, 3) + " mm"; }

std::string ReasonKind(const model::PrecedenceEdge& e) {
  bool blocking = false, user = false;
  for (const auto& r : e.reasons)
    (r.kind == model::PrecedenceReason::Kind::kUser ? user : blocking) = true;
  return blocking && user ? "blocking+user" : user ? "user" : "blocking";
}

}  // namespace

std::string LiaisonJson(const model::Project& project, const model::LiaisonGraph& g) {
  JsonWriter w;
  w.BeginObject();
  w.Key("directed");
  w.Bool(false);
  w.Key("multigraph");
  w.Bool(false);
  w.Key("graph");
  w.BeginObject();
  w.Key("kind");
  w.String("liaison");
  w.Key("project");
  w.String(project.name);
  w.EndObject();
  w.Key("nodes");
  w.BeginArray();
  for (int p : g.parts) {
    w.BeginObject();
    w.Key("id");
    w.String(PartName(project, p));
    w.Key("fixed");
    w.Bool(project.parts[p].fixed);
    w.EndObject();
  }
  w.EndArray();
  w.Key("links");
  w.BeginArray();
  for (const model::LiaisonEdge& e : g.edges) {
    w.BeginObject();
    w.Key("source");
    w.String(PartName(project, e.a));
    w.Key("target");
    w.String(PartName(project, e.b));
    w.Key("kind");
    w.String(e.tasks.empty() ? "contact" : "task");
    w.Key("tasks");
    w.BeginArray();
    for (int t : e.tasks) w.String(TaskName(project, t));
    w.EndArray();
    w.Key("contact");
    w.Bool(e.contact);
    if (e.contact) {
      w.Key("distance");
      w.Number(Tidy(e.distance));
    }
    w.EndObject();
  }
  w.EndArray();
  w.EndObject();
  return w.str();
}

std::string LiaisonDot(const model::Project& project, const model::LiaisonGraph& g) {
  std::string s = "// liaison graph of " + project.name +
                  ": solid edges are tasks, dashed ones contacts only\n";
  s += "graph liaison {\n  node [shape=ellipse];\n";
  for (int p : g.parts) {
    s += "  " + DotQuote(PartName(project, p)) +
         (project.parts[p].fixed ? " [shape=box, style=bold]" : "") + ";\n";
  }
  for (const model::LiaisonEdge& e : g.edges) {
    std::vector<std::string> names;
    for (int t : e.tasks) names.push_back(TaskName(project, t));
    s += "  " + DotQuote(PartName(project, e.a)) + " -- " + DotQuote(PartName(project, e.b));
    s += e.tasks.empty() ? " [style=dashed]" : " [label=" + DotQuote(Join(names, "\n")) + "]";
    s += ";\n";
  }
  return s + "}\n";
}

std::string LiaisonText(const model::Project& project, const model::LiaisonGraph& g) {
  size_t contacts = 0;
  for (const auto& e : g.edges) contacts += e.contact;
  std::string s = "liaison graph of " + project.name + ": " + std::to_string(g.parts.size()) +
                  " parts, " + std::to_string(g.edges.size()) + " liaisons (" +
                  std::to_string(contacts) + " in contact)\n";
  for (const model::LiaisonEdge& e : g.edges) {
    std::vector<std::string> what;
    for (int t : e.tasks) what.push_back("task " + TaskName(project, t));
    if (e.contact) what.push_back("contact at " + Mm(e.distance));
    s += "  " + PartName(project, e.a) + " -- " + PartName(project, e.b) + ": " + Join(what, ", ") +
         "\n";
  }
  return s;
}

std::string PrecedenceJson(const model::Project& project, const model::PrecedenceGraph& g,
                           const std::vector<model::TaskGeometry>& geometry) {
  JsonWriter w;
  w.BeginObject();
  w.Key("directed");
  w.Bool(true);
  w.Key("multigraph");
  w.Bool(false);
  w.Key("graph");
  w.BeginObject();
  w.Key("acyclic");
  w.Bool(g.acyclic());
  w.Key("kind");
  w.String("precedence");
  w.Key("project");
  w.String(project.name);
  w.EndObject();
  w.Key("nodes");
  w.BeginArray();
  for (int t : g.tasks) {
    const model::Task& task = project.tasks[t];
    w.BeginObject();
    w.Key("id");
    w.String(task.name);
    w.Key("type");
    w.String(model::TaskTypeName(task.type));
    if (task.moving.valid()) {
      w.Key("part");
      w.String(PartName(project, task.moving.part_index));
    }
    if (t < static_cast<int>(geometry.size()) && geometry[t].has_direction) {
      w.Key("direction");
      w.InlineArray(Vector(geometry[t].assembly_direction));
      w.Key("direction_source");
      w.String(geometry[t].direction_source);
    }
    w.EndObject();
  }
  w.EndArray();
  w.Key("links");
  w.BeginArray();
  for (const model::PrecedenceEdge& e : g.edges) {
    w.BeginObject();
    w.Key("source");
    w.String(TaskName(project, e.before));
    w.Key("target");
    w.String(TaskName(project, e.after));
    w.Key("reason");
    w.String(ReasonKind(e));
    w.Key("blocking");
    w.BeginArray();
    for (const auto& r : e.reasons) {
      if (r.kind != model::PrecedenceReason::Kind::kBlocking) continue;
      w.BeginObject();
      w.Key("part");
      w.String(PartName(project, r.part));
      w.Key("travel");
      w.Number(Tidy(r.travel));
      w.EndObject();
    }
    w.EndArray();
    w.Key("user");
    bool user = false;
    for (const auto& r : e.reasons) user |= r.kind == model::PrecedenceReason::Kind::kUser;
    w.Bool(user);
    w.Key("implied");
    w.Bool(e.implied);
    w.EndObject();
  }
  w.EndArray();
  w.EndObject();
  return w.str();
}

std::string PrecedenceDot(const model::Project& project, const model::PrecedenceGraph& g) {
  size_t implied = 0;
  for (const auto& e : g.edges) implied += e.implied;
  std::string s = "// precedence graph of " + project.name +
                  ": a -> b means a before b; labels name the blocking part\n";
  if (implied) s += "// " + std::to_string(implied) + " implied edge(s) (transitive) not drawn\n";
  s += "digraph precedence {\n  rankdir=LR;\n  node [shape=box];\n";
  for (int t : g.tasks) {
    const model::Task& task = project.tasks[t];
    std::string label = task.name + "\n" + std::string(model::TaskTypeName(task.type));
    if (task.moving.valid()) label += " " + PartName(project, task.moving.part_index);
    s += "  " + DotQuote(task.name) + " [label=" + DotQuote(label) + "];\n";
  }
  for (const model::PrecedenceEdge& e : g.edges) {
    if (e.implied) continue;
    std::vector<std::string> why;
    bool user = false;
    for (const auto& r : e.reasons) {
      if (r.kind == model::PrecedenceReason::Kind::kUser)
        user = true;
      else
        why.push_back(PartName(project, r.part));
    }
    if (user) why.push_back("after:");
    s += "  " + DotQuote(TaskName(project, e.before)) + " -> " +
         DotQuote(TaskName(project, e.after)) + " [label=" + DotQuote(Join(why, "\n")) +
         (user && why.size() == 1 ? ", style=dashed" : "") + "];\n";
  }
  return s + "}\n";
}

std::string PrecedenceText(const model::Project& project, const model::PrecedenceGraph& g,
                           const std::vector<model::TaskGeometry>& geometry) {
  size_t implied = 0;
  for (const auto& e : g.edges) implied += e.implied;
  std::string s = "precedence graph of " + project.name + ": " + Counted(g.tasks.size(), "task") +
                  ", " + Counted(g.edges.size(), "edge") + " (" + std::to_string(implied) +
                  " implied)" + (g.acyclic() ? "" : ", with cycles") + "\n";
  s += "tasks:\n";
  for (int t : g.tasks) {
    const model::Task& task = project.tasks[t];
    s += "  " + task.name + ": " + std::string(model::TaskTypeName(task.type));
    if (task.moving.valid()) s += " " + PartName(project, task.moving.part_index);
    if (t < static_cast<int>(geometry.size()) && geometry[t].has_direction) {
      s += ", along " + VectorText(geometry[t].assembly_direction) + " (" +
           geometry[t].direction_source + ")";
    }
    s += "\n";
  }
  s += "edges (a -> b: a before b):\n";
  for (const model::PrecedenceEdge& e : g.edges) {
    std::vector<std::string> why;
    for (const auto& r : e.reasons) {
      why.push_back(r.kind == model::PrecedenceReason::Kind::kUser
                        ? std::string("after: in the workflow")
                        : PartName(project, r.part) + " blocks at " + Mm(r.travel));
    }
    s += "  " + TaskName(project, e.before) + " -> " + TaskName(project, e.after) + ": " +
         Join(why, "; ") + (e.implied ? " (implied)" : "") + "\n";
  }
  return s;
}

std::string SequenceCountJson(size_t tasks, const std::string& count, const std::string& why_not) {
  JsonWriter w;
  w.BeginObject();
  if (!why_not.empty()) {
    w.Key("not_counted");
    w.String(why_not);
  }
  w.Key("sequences");
  if (count.empty())
    w.Null();
  else
    w.Raw(count);
  w.Key("tasks");
  w.Raw(std::to_string(tasks));
  w.EndObject();
  return w.str();
}

std::string SequenceCountText(size_t tasks, const std::string& count, const std::string& why_not) {
  if (count.empty())
    return std::to_string(tasks) + " tasks: feasible sequences not counted (" + why_not + ")\n";
  return count + " feasible sequences of " + std::to_string(tasks) + " tasks\n";
}

}  // namespace tcc::emit
