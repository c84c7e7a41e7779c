// The unit tests' DiagCapture fixture: what Expect consumes and what is left for the destructor.
#include "../diag_capture.h"

#include <catch2/catch.hpp>

using namespace tcc;  // NOLINT(google-build-using-namespace): test file

namespace {
SourceLoc Line(uint32_t line) {
  SourceLoc loc;
  loc.file = 1;
  loc.line = line;
  return loc;
}
}  // namespace

TEST_CASE("DiagCapture consumes by code and message part, in sorted order", "[support]") {
  testing::DiagCapture diags;
  diags.Report(DiagCode::kDuplicateKey, Line(3), "duplicate key 'b'");
  diags.Report(DiagCode::kDuplicateKey, Line(2), "duplicate key 'a'");
  diags.Report(DiagCode::kMeshOpen, Line(1), "mesh 'm.stl' is open");
  CHECK(diags.Expect(DiagCode::kDuplicateKey, "'b'").loc.line == 3);
  CHECK(diags.Expect(DiagCode::kDuplicateKey).loc.line == 2);  // the one left
  REQUIRE(diags.Unconsumed().size() == 1);
  CHECK(diags.Unconsumed()[0].code == DiagCode::kMeshOpen);
  CHECK(diags.TakeAll().size() == 1);
  CHECK(diags.Unconsumed().empty());
  // Reports after a TakeAll are new, and checked like the first ones.
  diags.Report(DiagCode::kMeshOpen, Line(4), "mesh 'n.stl' is open");
  diags.Expect(DiagCode::kMeshOpen, "'n.stl'");
  diags.ExpectNoMore();
}

TEST_CASE("a moved-from DiagCapture leaves the checking to the one it moved to", "[support]") {
  testing::DiagCapture first;
  first.Report(DiagCode::kMeshOpen, Line(1), "mesh 'm.stl' is open");
  testing::DiagCapture second(std::move(first));
  second.Expect(DiagCode::kMeshOpen);
}
