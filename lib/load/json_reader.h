// The one JSON reader: checks RFC 8259 syntax in a single pass and hands what it reads to a
// consumer as events, so the consumer builds only what it needs (the located tree of
// BuildJsonTree, or an STN without any tree). Private to load.
#pragma once

#include <cstdint>
#include <string_view>

#include "tcc/load/document.h"

namespace tcc::load {

/// Where a key or value is, without the allocation a SourceLoc's path costs: consumers make
/// the SourceLoc (JsonLoc) only for what they keep.
struct JsonSpot {
  uint32_t line = 0;
  uint32_t column = 0;
  uint32_t length = 0;
  /// The JSON pointer ("" for the root); it points into the reader, valid during the event.
  std::string_view pointer;
};

SourceLoc JsonLoc(FileId file, const JsonSpot& at);

enum class JsonScalar { kNull, kString, kNumber, kBoolean };

/// Receives a document's values in order. An event returns false to stop reading; the reader
/// then returns false and reports nothing more.
class JsonHandler {
 public:
  virtual ~JsonHandler() = default;
  /// \p text: the decoded string, or the number or literal as written ("null" for null).
  virtual bool Scalar(JsonScalar kind, std::string_view text, const JsonSpot& at) = 0;
  virtual bool BeginObject(const JsonSpot& at) = 0;
  /// A member's key; the events of its value follow. \p repeated: an earlier member of this
  /// object has the same key; the first one counts, and once the value is read the reader
  /// reports the duplicate.
  virtual bool Key(std::string_view key, const JsonSpot& at, bool repeated) = 0;
  virtual bool EndObject() = 0;
  virtual bool BeginArray(const JsonSpot& at) = 0;
  virtual bool EndArray() = 0;
};

/// Reads the JSON text of \p file, which must be valid UTF-8 (CheckUtf8), into \p handler.
/// Reports syntax errors, duplicate keys, documents too large or too deep; false after one of
/// them, or when the handler stopped.
bool ReadJson(const SourceManager& sources, FileId file, DiagnosticEngine& diags,
              const DocumentLimits& limits, JsonHandler& handler);

/// Reports the first byte that is not UTF-8 (document.cpp); false then.
bool CheckUtf8(const SourceManager& sources, FileId file, DiagnosticEngine& diags);

}  // namespace tcc::load
