// Reading a well-formed STN file straight from the JSON reader's events into model::Stn. The
// located tree of a 10,001-event STN is ~26 MB of nodes; building and walking it was most of
// `tcc stn solve`'s time. Anything this reader does not accept outright goes through the tree
// and ReadStn, which say what is wrong, so there is one place for the STN's diagnostics.
#include <algorithm>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "tcc/load/stn.h"
#include "tcc/support/number_format.h"

#include "json_reader.h"

namespace tcc::load {

namespace {

// Event names to their indices. The keys view the names held in the STN's own event list,
// which is reserved up front (StnBuilder) and so never moves while the file is read.
class EventIndex {
 public:
  explicit EventIndex(const std::vector<model::StnEvent>& events) : events_(events) {}

  /// The index of the event named \p name, or -1.
  int Find(std::string_view name) const {
    auto it = index_.find(name);
    return it == index_.end() ? -1 : it->second;
  }

  /// Adds \p event (already in the STN) under its name; false if the name has an index.
  bool Insert(int event) { return index_.emplace(events_[event].name, event).second; }

 private:
  const std::vector<model::StnEvent>& events_;
  std::unordered_map<std::string_view, int> index_;
};

// Each event either moves to the next state or returns false: "not an STN ReadStn would take
// without a word".
class StnBuilder : public JsonHandler {
 public:
  StnBuilder(FileId file, std::string_view text) : file_(file) {
    // Upper bounds from the text, so the lists never move while they fill: a constraint is an
    // object of at least 21 bytes ({"from":"a","to":"b"}), an event a string of at least 3
    // ("a"). Capacity beyond the actual counts is never touched, so it takes no memory.
    size_t objects = 0, quotes = 0;
    for (char c : text) {
      objects += c == '{';
      quotes += c == '"';
    }
    stn_.constraints.reserve(std::min(objects, text.size() / 21));
    stn_.events.reserve(std::min(quotes / 2, text.size() / 3));
  }

  /// The STN once the whole document was read; nullopt when it was not a complete one.
  std::optional<model::Stn> Take() {
    if (state_ != State::kDone || stn_.events.empty()) return std::nullopt;
    return std::move(stn_);
  }

  bool Scalar(JsonScalar kind, std::string_view text, const JsonSpot& at) override {
    if (state_ == State::kEvents) return AddEvent(kind, text, at);
    if (state_ != State::kField) return false;
    state_ = State::kConstraint;
    if (field_ == Field::kFrom || field_ == Field::kTo) {
      if (kind != JsonScalar::kString) return false;
      int event = index_.Find(text);
      if (event < 0) return false;
      (field_ == Field::kFrom ? from_ : to_) = event;
      return true;
    }
    double value = field_ == Field::kMin ? -model::kStnUnbounded : model::kStnUnbounded;
    if (kind == JsonScalar::kNumber) {
      if (!ParseDecimal(text, &value)) return false;
    } else if (kind != JsonScalar::kNull) {
      return false;
    }
    model::StnConstraint& c = stn_.constraints.back();
    (field_ == Field::kMin ? c.min : c.max) = value;
    (field_ == Field::kMin ? c.min_loc : c.max_loc) = JsonLoc(file_, at);
    return true;
  }

  bool BeginObject(const JsonSpot& at) override {
    if (state_ == State::kStart) {
      state_ = State::kRoot;
      return true;
    }
    if (state_ != State::kConstraints) return false;
    state_ = State::kConstraint;
    from_ = to_ = -1;
    stn_.constraints.emplace_back().loc = JsonLoc(file_, at);
    return true;
  }

  bool Key(std::string_view key, const JsonSpot&, bool repeated) override {
    if (repeated) return false;
    if (state_ == State::kRoot) {
      if (key == "events") {
        state_ = State::kEventsValue;
        return true;
      }
      // Constraints name events; before the events are known they are left to ReadStn.
      if (key == "constraints" && !stn_.events.empty()) {
        state_ = State::kConstraintsValue;
        return true;
      }
      return false;
    }
    if (state_ != State::kConstraint) return false;
    if (key == "from") {
      field_ = Field::kFrom;
    } else if (key == "to") {
      field_ = Field::kTo;
    } else if (key == "min") {
      field_ = Field::kMin;
    } else if (key == "max") {
      field_ = Field::kMax;
    } else {
      return false;
    }
    state_ = State::kField;
    return true;
  }

  bool EndObject() override {
    if (state_ == State::kRoot) {
      state_ = State::kDone;
      return true;
    }
    if (state_ != State::kConstraint || from_ < 0 || to_ < 0) return false;
    stn_.constraints.back().from = from_;
    stn_.constraints.back().to = to_;
    state_ = State::kConstraints;
    return true;
  }

  bool BeginArray(const JsonSpot&) override {
    if (state_ == State::kEventsValue) {
      state_ = State::kEvents;
      return true;
    }
    if (state_ == State::kConstraintsValue) {
      state_ = State::kConstraints;
      return true;
    }
    return false;
  }

  bool EndArray() override {
    if (state_ == State::kEvents) {
      state_ = State::kRoot;
      return !stn_.events.empty();
    }
    if (state_ == State::kConstraints) {
      state_ = State::kRoot;
      return true;
    }
    return false;
  }

 private:
  enum class State {
    kStart,
    kRoot,              // in the document's object
    kEventsValue,       // after "events":
    kEvents,            // in its list
    kConstraintsValue,  // after "constraints":
    kConstraints,       // in its list
    kConstraint,        // in one constraint object
    kField,             // after one of its keys
    kDone,
  };
  enum class Field { kFrom, kTo, kMin, kMax };

  bool AddEvent(JsonScalar kind, std::string_view name, const JsonSpot& at) {
    if (kind != JsonScalar::kString || name.empty()) return false;
    int event = stn_.AddEvent(std::string(name), JsonLoc(file_, at));
    return index_.Insert(event);  // a name listed twice is left to ReadStn
  }

  FileId file_;
  State state_ = State::kStart;
  Field field_ = Field::kFrom;
  int from_ = -1, to_ = -1;
  model::Stn stn_;
  EventIndex index_{stn_.events};
};

}  // namespace

std::optional<model::Stn> ReadWellFormedStn(const SourceManager& sources, FileId file) {
  DiagnosticEngine quiet;  // whatever the reader would say, ParseJson says it again
  StnBuilder builder(file, sources.contents(file));
  if (!CheckUtf8(sources, file, quiet) || !ReadJson(sources, file, quiet, {}, builder) ||
      quiet.size() > 0) {
    return std::nullopt;
  }
  return builder.Take();
}

}  // namespace tcc::load
