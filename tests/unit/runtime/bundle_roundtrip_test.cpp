// One writer, one reader: every example is compiled, its bundle.json read back by the runner's
// reader into the bundle model and written again: the bytes must be the same. Hand-written
// bundles (tests/runtime/bundles) are read, written, read and written: the two writes agree.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>
#include <unistd.h>

#include "tcc/emit/bundle_writer.h"
#include "tcc/load/document.h"
#include "tcc/pipeline/compile.h"
#include "tcc/runtime/bundle_reader.h"

#include "../diag_capture.h"

using namespace tcc;  // NOLINT(google-build-using-namespace): test file

namespace {

namespace fs = std::filesystem;

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The runner's reading of \p json, written again; "" (with the diagnostics in INFO) when the
// reader refused it.
std::string ReadAndWrite(const std::string& json, const std::string& name) {
  SourceManager sources;
  testing::DiagCapture diags;
  FileId f = sources.AddBuffer(name, json);
  std::optional<model::Node> root = load::ParseJson(sources, f, diags);
  std::optional<runtime::Bundle> bundle;
  if (root) bundle = runtime::ReadBundle(*root, runtime::BundleReadOptions{}, diags);
  for (const Diagnostic& d : diags.Sorted()) {
    if (d.severity >= Severity::kError) UNSCOPED_INFO(name << ": " << d.message);
  }
  return bundle ? emit::WriteBundleJson(*bundle) : "";
}

}  // namespace

TEST_CASE("every example's bundle reads back into the model and writes out byte for byte",
          "[runtime][bundle]") {
  fs::path examples = fs::path(TCC_SOURCE_DIR) / "examples";
  fs::path out = fs::temp_directory_path() / ("tcc_roundtrip_" + std::to_string(getpid()));
  int compiled = 0;
  for (const auto& entry : fs::directory_iterator(examples)) {
    fs::path workflow = entry.path() / "workflow.yaml";
    if (!fs::exists(workflow)) continue;
    std::string name = entry.path().filename().string();
    INFO(name);
    pipeline::CompileOptions options;
    options.output_dir = (out / name).string();
    options.emit = {"bundle"};
    SourceManager sources;
    testing::DiagCapture diags;
    pipeline::RunCompile(workflow.string(), options, sources, diags);
    REQUIRE_FALSE(diags.has_errors());
    // The airplane's wing is found at run time, so its transfers cannot be planned (notes).
    if (name == "airplane") {
      diags.Expect(DiagCode::kTransferNotPlanned, "'pregrasp'");
      diags.Expect(DiagCode::kTransferNotPlanned, "'preplace'");
    }
    std::string written = ReadText(out / name / "bundle.json");
    REQUIRE_FALSE(written.empty());
    CHECK(ReadAndWrite(written, name + "/bundle.json") == written);
    ++compiled;
  }
  fs::remove_all(out);
  CHECK(compiled >= 5);
}

TEST_CASE("hand-written bundles keep what they say through the model", "[runtime][bundle]") {
  fs::path bundles = fs::path(TCC_SOURCE_DIR) / "tests/runtime/bundles";
  int checked = 0;
  for (const auto& entry : fs::recursive_directory_iterator(bundles)) {
    if (entry.path().extension() != ".json") continue;
    std::string name = fs::relative(entry.path(), bundles).string();
    INFO(name);
    std::string once = ReadAndWrite(ReadText(entry.path()), name);
    REQUIRE_FALSE(once.empty());
    CHECK(ReadAndWrite(once, name) == once);
    ++checked;
  }
  CHECK(checked >= 10);
}
