// Helpers for the runtime tests: load a bundle file of tests/runtime/bundles, run it in the
// simulator with given options and answers, and look at the events.
#pragma once

#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include "tcc/pipeline/run.h"
#include "tcc/runtime/executor.h"
#include "tcc/runtime/sim.h"

#include "../diag_capture.h"

namespace tcc::runtime::test {

/// A file with \p text, unique per process and call (CTest runs cases in parallel).
inline std::string TempFile(const std::string& text, const char* ext) {
  static int counter = 0;
  std::string path =
      "/tmp/tcc_runtime_test_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + ext;
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  return path;
}

/// \p rel in tests/runtime/bundles, or \p rel itself when it is absolute (a compiled one).
inline std::string BundlePath(const std::string& rel) {
  if (!rel.empty() && rel.front() == '/') return rel;
  return std::string(TCC_SOURCE_DIR) + "/tests/runtime/bundles/" + rel;
}

struct Run {
  std::optional<pipeline::LoadedBundle> loaded;
  RunResult result;
  std::vector<Event> events;
  tcc::testing::DiagCapture diags;
  SourceManager sources;

  /// Events of a kind (and a path, when given), in order.
  std::vector<const Event*> Of(const std::string& kind, const std::string& path = "") const {
    std::vector<const Event*> out;
    for (const Event& e : events) {
      if (e.kind == kind && (path.empty() || e.Get("path") == path)) out.push_back(&e);
    }
    return out;
  }
  /// "kind path outcome" lines of the structural events, for order checks.
  std::vector<std::string> Lines(const std::vector<std::string>& kinds) const {
    std::vector<std::string> out;
    for (const Event& e : events) {
      for (const std::string& k : kinds) {
        if (e.kind != k) continue;
        std::string line = e.kind + " " + e.Get("path");
        if (!e.Get("outcome").empty()) line += " " + e.Get("outcome");
        if (!e.Get("event").empty()) line += " " + e.Get("event");
        out.push_back(line);
      }
    }
    return out;
  }
  /// The outcome of the last exit of \p path.
  std::string OutcomeOf(const std::string& path) const {
    std::string o;
    for (const Event& e : events) {
      if (e.kind == "exit" && e.Get("path") == path) o = e.Get("outcome");
    }
    return o;
  }
};

/// Runs \p rel; \p answers_yaml (may be empty) is an answers file's text; --auto otherwise.
inline std::unique_ptr<Run> RunBundle(const std::string& rel, RunOptions options = {},
                                      const std::string& answers_yaml = "", bool teach = false,
                                      const std::string& world_yaml = "",
                                      const std::function<void(Bundle&)>& edit = nullptr) {
  auto run = std::make_unique<Run>();
  pipeline::LoadBundleOptions lo;
  lo.teach = teach;
  lo.load_meshes = true;
  run->loaded = pipeline::LoadBundle(BundlePath(rel), lo, run->sources, run->diags);
  if (!run->loaded) return run;
  if (edit) edit(run->loaded->bundle);
  SimOptions so;
  for (const auto& [name, mesh] : run->loaded->meshes) so.meshes[name] = &mesh;
  if (!world_yaml.empty()) {
    std::string path = TempFile(world_yaml, ".yaml");
    std::optional<WorldFile> w =
        pipeline::LoadWorld(path, run->loaded->bundle, run->sources, run->diags);
    if (!w) return run;
    so.world = *w;
  }
  std::unique_ptr<Backend> backend = MakeSimBackend(run->loaded->bundle, so);
  AutoOperator automatic;
  std::optional<ScriptedOperator> scripted;
  if (!answers_yaml.empty()) {
    std::string path = TempFile(answers_yaml, ".yaml");
    std::optional<AnswersFile> a = pipeline::LoadAnswers(path, run->sources, run->diags);
    if (!a) return run;
    scripted.emplace(*a, nullptr);
  }
  Operator& op = scripted ? static_cast<Operator&>(*scripted) : automatic;
  EventLog log;
  options.teach = options.teach || teach;
  run->result = Execute(run->loaded->bundle, options, *backend, op, log);
  run->events = std::move(log.events);
  return run;
}

}  // namespace tcc::runtime::test
