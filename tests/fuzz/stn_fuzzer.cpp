// libFuzzer target: the STN JSON reader, the solver and (for small networks) the dispatchable
// network on arbitrary bytes. It also checks that an STN read without a tree
// (ReadWellFormedStn) is one ReadStn reads, without a word, from the tree.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "tcc/load/document.h"
#include "tcc/load/stn.h"
#include "tcc/plan/dispatchable.h"
#include "tcc/plan/stn_solver.h"

namespace {

bool SameLoc(const tcc::SourceLoc& a, const tcc::SourceLoc& b) {
  return a.file == b.file && a.line == b.line && a.column == b.column && a.length == b.length &&
         a.path == b.path;
}

bool Same(const tcc::model::Stn& a, const tcc::model::Stn& b) {
  if (a.events.size() != b.events.size() || a.constraints.size() != b.constraints.size())
    return false;
  for (size_t i = 0; i < a.events.size(); ++i) {
    if (a.events[i].name != b.events[i].name || !SameLoc(a.events[i].loc, b.events[i].loc))
      return false;
  }
  for (size_t i = 0; i < a.constraints.size(); ++i) {
    const tcc::model::StnConstraint& x = a.constraints[i];
    const tcc::model::StnConstraint& y = b.constraints[i];
    // Bounds compare as bits: NaN cannot be written in JSON, and -0 must stay -0.
    if (x.from != y.from || x.to != y.to || std::memcmp(&x.min, &y.min, sizeof x.min) != 0 ||
        std::memcmp(&x.max, &y.max, sizeof x.max) != 0 || x.origin != y.origin ||
        !SameLoc(x.loc, y.loc) || !SameLoc(x.min_loc, y.min_loc) || !SameLoc(x.max_loc, y.max_loc))
      return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  tcc::SourceManager sources;
  tcc::DiagnosticEngine diags;
  tcc::FileId f =
      sources.AddBuffer("s.json", std::string(reinterpret_cast<const char*>(data), size));
  std::optional<tcc::model::Stn> direct = tcc::load::ReadWellFormedStn(sources, f);
  std::optional<tcc::model::Node> root = tcc::load::ParseJson(sources, f, diags);
  std::optional<tcc::model::Stn> stn;
  if (root) stn = tcc::load::ReadStn(*root, diags);
  if (direct && (!stn || diags.size() > 0 || !Same(*direct, *stn))) std::abort();
  if (!stn) return 0;
  std::optional<tcc::plan::StnSolveResult> solved = tcc::plan::SolveStn(*stn, {}, diags);
  if (solved && solved->schedule.consistent && stn->events.size() <= 64) {
    (void)tcc::plan::MinimalDispatchableNetwork(solved->graph);
  }
  return 0;
}
