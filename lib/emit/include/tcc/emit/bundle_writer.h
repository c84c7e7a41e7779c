// bundle.json: the one writer of the bundle model (tcc/model/bundle.h). The runner's reader
// (lib/runtime) reads exactly this back; tests write, read and write again every example.
#pragma once

#include <string>
#include <vector>

#include "tcc/emit/bundle_build.h"
#include "tcc/model/bundle.h"

namespace tcc::emit {

/// The bundle as JSON text: keys sorted, one-space indentation, numbers tidied (emit::Clean).
std::string WriteBundleJson(const bundle::Bundle& bundle);

struct BundleOutput {
  std::string json;               // bundle.json
  std::vector<BundleFile> files;  // meshes next to it
};

/// BuildBundle, then WriteBundleJson.
BundleOutput WriteBundle(const BundleInput& input);

}  // namespace tcc::emit
