// Reading the STN JSON format (spec/stn.md) into model::Stn, with located diagnostics.
#include <unordered_map>

#include "tcc/load/document.h"
#include "tcc/load/input_file.h"
#include "tcc/load/stn.h"
#include "tcc/support/json_out.h"
#include "tcc/support/strings.h"

namespace tcc::load {

namespace {

using model::Node;

// Did-you-mean costs O(events) per unknown name; hostile inputs get it only a few times.
constexpr int kMaxSuggestions = 20;

class StnReader {
 public:
  explicit StnReader(DiagnosticEngine& diags) : diags_(diags) {}

  std::optional<model::Stn> Read(const Node& root) {
    if (!root.is_mapping()) {
      WrongType(root, "the STN", "an object with \"events\" and \"constraints\"");
      return std::nullopt;
    }
    const Node* events = nullptr;
    const Node* constraints = nullptr;
    for (size_t i = 0; i < root.keys.size(); ++i) {
      const std::string& key = root.keys[i].scalar;
      if (key == "events") {
        events = &root.items[i];
      } else if (key == "constraints") {
        constraints = &root.items[i];
      } else {
        UnknownKey(root.keys[i], {"events", "constraints"});
      }
    }
    if (!events) {
      diags_.Report(DiagCode::kMissingField, root.loc, "the STN has no \"events\" list");
      return std::nullopt;
    }
    ReadEvents(*events);
    if (constraints) {
      if (constraints->is_sequence()) {
        stn_.constraints.reserve(constraints->items.size());
        for (const Node& c : constraints->items) ReadConstraint(c);
      } else {
        WrongType(*constraints, "\"constraints\"", "a list of constraints");
      }
    }
    if (!ok_) return std::nullopt;
    return std::move(stn_);
  }

 private:
  void ReadEvents(const Node& events) {
    if (!events.is_sequence()) {
      WrongType(events, "\"events\"", "a list of event names");
      return;
    }
    if (events.items.empty()) {
      ok_ = false;
      diags_.Report(DiagCode::kStnNoEvents, events.loc,
                    "the STN has no events; the first event is the origin (time 0)");
      return;
    }
    index_.reserve(events.items.size());
    stn_.events.reserve(events.items.size());
    names_.reserve(events.items.size());
    for (const Node& e : events.items) {
      if (!e.is_scalar() || !e.quoted) {
        WrongType(e, "an event", "a string");
        continue;
      }
      if (e.scalar.empty()) {
        ok_ = false;
        diags_.Report(DiagCode::kInvalidName, e.loc, "an event name must not be empty");
        continue;
      }
      auto [it, inserted] = index_.emplace(e.scalar, static_cast<int>(stn_.events.size()));
      if (!inserted) {
        ok_ = false;
        Diagnostic& d = diags_.Report(DiagCode::kStnDuplicateEvent, e.loc,
                                      "event " + Quote(e.scalar) + " is listed twice");
        d.notes.push_back({stn_.events[it->second].loc, "first listed here"});
        continue;
      }
      stn_.AddEvent(e.scalar, e.loc);
      names_.push_back(e.scalar);
    }
  }

  void ReadConstraint(const Node& c) {
    if (!c.is_mapping()) {
      WrongType(c, "a constraint", "an object with \"from\", \"to\", \"min\" and \"max\"");
      return;
    }
    const Node *from = nullptr, *to = nullptr, *min = nullptr, *max = nullptr;
    for (size_t i = 0; i < c.keys.size(); ++i) {
      const std::string& key = c.keys[i].scalar;
      const Node* value = &c.items[i];
      if (key == "from") {
        from = value;
      } else if (key == "to") {
        to = value;
      } else if (key == "min") {
        min = value;
      } else if (key == "max") {
        max = value;
      } else {
        UnknownKey(c.keys[i], {"from", "to", "min", "max"});
      }
    }
    int a = EventRef(c, from, "from");
    int b = EventRef(c, to, "to");
    double lo = -model::kStnUnbounded, hi = model::kStnUnbounded;
    bool bounds_ok = Bound(min, "min", &lo) & Bound(max, "max", &hi);
    if (a < 0 || b < 0 || !bounds_ok) return;
    model::StnConstraint& added = stn_.AddConstraint(a, b, lo, hi);
    added.loc = c.loc;
    if (min) added.min_loc = min->loc;
    if (max) added.max_loc = max->loc;
  }

  int EventRef(const Node& c, const Node* n, const char* key) {
    if (!n) {
      ok_ = false;
      diags_.Report(DiagCode::kMissingField, c.loc,
                    std::string("the constraint has no \"") + key + "\" event");
      return -1;
    }
    if (!n->is_scalar() || !n->quoted) {
      WrongType(*n, std::string("\"") + key + "\"", "an event name (a string)");
      return -1;
    }
    auto it = index_.find(n->scalar);
    if (it != index_.end()) return it->second;
    ok_ = false;
    std::string message = "unknown event " + Quote(n->scalar) + " in \"" + key + "\"";
    std::string close;
    if (suggestions_ < kMaxSuggestions) {
      ++suggestions_;
      close = ClosestMatch(n->scalar, names_);
      if (!close.empty()) message += "; did you mean " + Quote(close) + "?";
    }
    Diagnostic& d = diags_.Report(DiagCode::kStnUnknownEvent, n->loc, message);
    if (!close.empty()) d.fix = FixHint{n->loc, JsonQuote(close)};
    return -1;
  }

  // A number in seconds, or null (or absent) for an unbounded side.
  bool Bound(const Node* n, const char* key, double* out) {
    if (!n || n->is_null()) return true;
    if (!model::ScalarToDouble(*n, out)) {
      WrongType(*n, std::string("\"") + key + "\"", "a number of seconds or null");
      return false;
    }
    return true;
  }

  void WrongType(const Node& n, const std::string& what, const std::string& expected) {
    ok_ = false;
    diags_.Report(DiagCode::kWrongType, n.loc,
                  what + " must be " + expected + ", not a " + n.KindName());
  }

  void UnknownKey(const Node& key, const std::vector<std::string>& known) {
    std::string message = "unknown key " + Quote(key.scalar);
    std::string close = ClosestMatch(key.scalar, known);
    if (!close.empty()) message += "; did you mean " + Quote(close) + "?";
    Diagnostic& d = diags_.Report(DiagCode::kUnknownKey, key.loc, message);
    if (!close.empty()) d.fix = FixHint{key.loc, JsonQuote(close)};
  }

  DiagnosticEngine& diags_;
  model::Stn stn_;
  std::unordered_map<std::string, int> index_;
  std::vector<std::string> names_;
  int suggestions_ = 0;
  bool ok_ = true;
};

}  // namespace

std::optional<model::Stn> ReadStn(const model::Node& root, DiagnosticEngine& diags) {
  return StnReader(diags).Read(root);
}

std::optional<model::Stn> LoadStnFile(const std::string& path, SourceManager& sources,
                                      DiagnosticEngine& diags) {
  FileId file = ReadInputFile(path, sources, diags);
  if (file == kNoFile) return std::nullopt;
  if (std::optional<model::Stn> stn = ReadWellFormedStn(sources, file)) return stn;
  std::optional<model::Node> root = load::ParseJson(sources, file, diags);
  if (!root) return std::nullopt;
  return ReadStn(*root, diags);
}

}  // namespace tcc::load
