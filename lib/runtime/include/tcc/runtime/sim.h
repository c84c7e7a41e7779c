// The simulation backend (--sim): rigid parts from the bundle's meshes, a Cartesian tool at a
// fixed 1 kHz control rate, grasping by attachment, contact forces from mesh penetration and
// from an analytic peg/hole model, seed 001's damping force controller, screwing, recognition
// with seeded noise. Deterministic: the same bundle, options and seed give the same run.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "tcc/model/node.h"
#include "tcc/model/part.h"
#include "tcc/runtime/backend.h"
#include "tcc/runtime/bundle.h"
#include "tcc/support/diagnostic_engine.h"

namespace tcc::runtime {

/// `--world FILE` (spec/runtime.md "World file"): where parts really are, overriding the
/// bundle's start poses; `missing: true` makes recognize report not_found.
struct WorldPart {
  std::optional<model::Pose> pose;
  bool missing = false;
  SourceLoc loc;
};
struct WorldFile {
  std::map<std::string, WorldPart> parts;
};

/// Reads a world file's tree: `parts: {<name>: {pose: <pose with units>, missing: bool}}`.
/// Unknown parts are errors (runner-input-invalid); nullopt after an error.
std::optional<WorldFile> ReadWorld(const model::Node& root, const Bundle& bundle,
                                   DiagnosticEngine& diags);

struct SimOptions {
  uint64_t seed = 1;
  double rate_hz = 1000;
  /// Meshes by part name (metres, part frame); parts without one collide only through their
  /// cylinders.
  std::map<std::string, const model::Mesh*> meshes;
  WorldFile world;
};

/// What the simulator did, for the benchmark and --verbose.
struct SimStats {
  size_t cycles = 0;
  size_t narrow_phase_calls = 0;  // mesh pairs tested
  size_t penetration_tests = 0;   // of those, the ones not proven apart by a known gap
};

class SimBackend;
std::unique_ptr<Backend> MakeSimBackend(const Bundle& bundle, const SimOptions& options);
/// Statistics of a backend made by MakeSimBackend (zeros for any other backend).
SimStats GetSimStats(const Backend& backend);

}  // namespace tcc::runtime
