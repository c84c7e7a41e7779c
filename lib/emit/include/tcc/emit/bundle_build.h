// The skill bundle v1 (spec/bundle.md) as data: what the resolved program, the plan and the
// geometry facts say a runner needs, before it is written (bundle_writer.h writes it).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "tcc/model/bundle.h"
#include "tcc/model/geometry.h"
#include "tcc/model/project.h"
#include "tcc/model/resolved.h"

namespace tcc::emit {

/// A planned step, for the bundle's `schedule`.
struct ScheduleStep {
  std::string task;  // instance path
  std::string agent;
  double start_lo = 0, start_hi = 0, end_lo = 0, end_hi = 0;  // seconds
};

struct BundleInput {
  const model::Project* project = nullptr;
  const model::ResolvedProgram* program = nullptr;
  std::string profile;
  /// Instance paths in the order they run (used when the project gives no workflow).
  std::vector<std::string> order;
  std::string source_hash;  // "sha256:<hex>"
  bool has_schedule = false;
  double makespan = 0;
  std::vector<ScheduleStep> schedule;
  /// Per task (by name): agent chosen by the plan, overriding the task's own `agent:`.
  std::map<std::string, std::string> agents;
  /// Per part (by name): its cylinder features with their sides (geometry::FeatureCylinders).
  std::map<std::string, std::vector<model::FeatureCylinder>> cylinders;
};

struct BundleFile {
  std::string path;  // relative to the bundle's folder, '/'-separated
  std::string contents;
};

struct BuiltBundle {
  bundle::Bundle bundle;
  std::vector<BundleFile> files;  // meshes next to bundle.json
};

/// Builds the bundle from what lib/resolve checked and folded (each instance's `fsm`), the
/// plan and the geometry facts. It reports nothing: the problems were reported upstream.
BuiltBundle BuildBundle(const BundleInput& input);

/// A binary STL of \p mesh (metres, part frame), with a fixed header so that it is
/// byte-identical from run to run.
std::string WriteBinaryStl(const model::Mesh& mesh, const std::string& name);

}  // namespace tcc::emit
