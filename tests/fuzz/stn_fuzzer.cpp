// libFuzzer target: the STN JSON reader, the solver and (for small networks) the dispatchable
// network on arbitrary bytes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tcc/load/document.h"
#include "tcc/load/stn.h"
#include "tcc/plan/dispatchable.h"
#include "tcc/plan/stn_solver.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  tcc::SourceManager sources;
  tcc::DiagnosticEngine diags;
  tcc::FileId f =
      sources.AddBuffer("s.json", std::string(reinterpret_cast<const char*>(data), size));
  std::optional<tcc::model::Node> root = tcc::load::ParseJson(sources, f, diags);
  if (!root) return 0;
  std::optional<tcc::model::Stn> stn = tcc::load::ReadStn(*root, diags);
  if (!stn) return 0;
  std::optional<tcc::plan::StnSolveResult> solved = tcc::plan::SolveStn(*stn, {}, diags);
  if (solved && solved->schedule.consistent && stn->events.size() <= 64) {
    (void)tcc::plan::MinimalDispatchableNetwork(solved->graph);
  }
  return 0;
}
