// `tcc compile`: `tcc check`'s stages (load, check, anchor, analyse, plan, resolve), then the
// outputs.
#include "tcc/pipeline/compile.h"

#include "tcc/emit/bundle_writer.h"
#include "tcc/emit/compile_outputs.h"
#include "tcc/emit/gltf_writer.h"
#include "tcc/emit/provenance.h"
#include "tcc/emit/report_writer.h"
#include "tcc/emit/schedule.h"
#include "tcc/emit/urscript_writer.h"
#include "tcc/geometry/feature_cylinders.h"
#include "tcc/resolve/resolve.h"
#include "tcc/support/output_folder.h"

namespace tcc::pipeline {

namespace {

bool Wants(const CompileOptions& o, const char* what) {
  return o.emit.empty() || o.emit.count(what);
}

// A transfer whose path lib/motion found (not one with an end known only at run time).
bool HasPath(const motion::Transfer& t) {
  return t.planned && t.path.status == motion::TransferPath::Status::kFound &&
         t.path.poses.size() >= 2;
}

std::vector<model::Vec3> Positions(const std::vector<model::Pose>& poses) {
  std::vector<model::Vec3> out;
  for (const model::Pose& p : poses) out.push_back(p.position);
  return out;
}

// The transfers as the scene draws them: one line for each found path.
std::vector<emit::PathLine> PathLines(const std::vector<motion::Transfer>& transfers) {
  std::vector<emit::PathLine> out;
  for (const motion::Transfer& t : transfers) {
    if (!HasPath(t)) continue;
    out.push_back({"transfer " + t.task + "/" + t.state, !t.part.empty(), Positions(t.path.poses)});
  }
  return out;
}

// The transfers as the report lists them. Planning times are left out: they differ per run.
std::vector<emit::ReportTransfer> ReportTransfers(const std::vector<motion::Transfer>& transfers) {
  std::vector<emit::ReportTransfer> out;
  for (const motion::Transfer& t : transfers) {
    emit::ReportTransfer r;
    r.step = t.step;
    r.task = t.task;
    r.state = t.state;
    r.part = t.part;
    if (HasPath(t)) {
      r.kind = t.path.straight ? emit::ReportTransfer::Kind::kStraight
                               : emit::ReportTransfer::Kind::kPlanned;
      r.via = t.path.poses.size() - 2;
      r.length = t.path.length;
      r.straight_length = t.path.straight_length;
      r.points = Positions(t.path.poses);
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace

CompileResult RunCompile(const std::string& path, const CompileOptions& options,
                         SourceManager& sources, DiagnosticEngine& diags) {
  CompileResult result;
  // Every check is `tcc check`'s (CheckProject): a project that checks clean compiles.
  CheckedProject checked = CheckProject(path, options.check, sources, diags);
  result.stopped = checked.stopped;
  if (checked.stopped || !checked.program || diags.has_errors()) return result;
  std::optional<model::Project>& project = checked.analyzed.analysis.project;
  const AnalyzedProject& analyzed = checked.analyzed;
  const std::optional<model::Schedule>& schedule = checked.schedule;
  const model::ResolvedProgram& program = *checked.program;
  resolve::ResolveOptions ro;
  ro.profile = options.check.profile;
  emit::BundleInput in;
  in.project = &*project;
  in.program = &program;
  in.profile = resolve::SelectedProfile(*project, ro);
  in.source_hash = emit::SourceHash(sources, project->entry_path);
  if (schedule) emit::AddSchedule(*schedule, program, in);
  for (const model::Part& part : project->parts) {
    const model::Mesh* mesh =
        part.mesh && part.mesh->mesh_index >= 0 ? &project->meshes[part.mesh->mesh_index] : nullptr;
    in.cylinders[part.name] =
        geometry::FeatureCylinders(part, mesh, geometry::NamedCylinderSides(*project, part.name));
  }
  emit::BundleOutput bundle = emit::WriteBundle(in);
  if (diags.has_errors()) return result;

  OutputFolder w(options.output_dir, diags);
  if (!w.Prepare()) return result;
  if (Wants(options, "bundle")) {
    for (const emit::BundleFile& f : bundle.files) {
      if (!w.Write(f.path, f.contents)) return result;
    }
    if (!w.Write("bundle.json", bundle.json)) return result;
  }
  // The instances in the order they run: the plan's, else the program's.
  std::vector<std::string> order = in.order;
  if (order.empty()) {
    for (const auto& i : program.instances) order.push_back(i.path);
  }
  if (Wants(options, "urscript")) {
    emit::UrScriptInput ur;
    ur.project = &*project;
    ur.program = &program;
    ur.source_hash = in.source_hash;
    ur.profile = in.profile;
    ur.order = order;
    if (!w.Write(project->name + ".script", emit::WriteUrScript(ur, diags))) return result;
  }
  if (Wants(options, "dot")) {
    for (const emit::BundleFile& f : emit::GraphFiles(*project, program, analyzed.analysis.liaison,
                                                      analyzed.analysis.precedence, order)) {
      if (!w.Write(f.path, f.contents)) return result;
    }
  }
  if (Wants(options, "gltf")) {
    std::string error;
    std::string glb = emit::WriteGlb(*project, PathLines(checked.transfers), &error);
    if (glb.empty()) {
      diags.Report(Severity::kNote, DiagCode::kStageNotAvailable, SourceLoc{},
                   "no glTF scene: " + error);
    } else if (!w.Write("scene.glb", glb)) {
      return result;
    }
  }
  if (Wants(options, "report")) {
    std::map<std::string, model::TaskSelection> selections = analyzed.contexts.Selections();
    emit::ReportInput rep;
    rep.project = &*project;
    rep.program = &program;
    rep.liaison = &analyzed.analysis.liaison;
    rep.precedence = &analyzed.analysis.precedence;
    rep.selections = &selections;
    rep.source_hash = in.source_hash;
    rep.profile = in.profile;
    if (schedule) {
      rep.schedule_svg = emit::GanttSvg(*schedule);
    } else {
      rep.schedule_note = "no schedule: the plan could not be made (see the diagnostics)";
    }
    rep.transfers = ReportTransfers(checked.transfers);
    rep.diagnostics = emit::DiagnosticsText(diags, sources, project->entry_path);
    if (!w.Write("report.html", emit::WriteReportHtml(rep))) return result;
  }
  result.written = w.take();
  return result;
}

}  // namespace tcc::pipeline
