// Reading a well-formed STN file straight from the JSON reader's events into model::Stn. The
// located tree of a 10,001-event STN is ~26 MB of nodes; building and walking it was most of
// `tcc stn solve`'s time. Anything this reader does not accept outright goes through the tree
// and ReadStn, which say what is wrong, so there is one place for the STN's diagnostics.
#include <unordered_map>

#include "tcc/load/stn.h"
#include "tcc/support/number_format.h"

#include "json_reader.h"

namespace tcc::load {

namespace {

// Each event either moves to the next state or returns false: "not an STN ReadStn would take
// without a word".
class StnBuilder : public JsonHandler {
 public:
  explicit StnBuilder(FileId file) : file_(file) {}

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
      auto it = index_.find(std::string(text));
      if (it == index_.end()) return false;
      (field_ == Field::kFrom ? from_ : to_) = it->second;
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
    auto [it, inserted] = index_.emplace(name, static_cast<int>(stn_.events.size()));
    if (!inserted) return false;
    stn_.AddEvent(it->first, JsonLoc(file_, at));
    return true;
  }

  FileId file_;
  State state_ = State::kStart;
  Field field_ = Field::kFrom;
  int from_ = -1, to_ = -1;
  model::Stn stn_;
  std::unordered_map<std::string, int> index_;
};

}  // namespace

std::optional<model::Stn> ReadWellFormedStn(const SourceManager& sources, FileId file) {
  DiagnosticEngine quiet;  // whatever the reader would say, ParseJson says it again
  StnBuilder builder(file);
  if (!CheckUtf8(sources, file, quiet) || !ReadJson(sources, file, quiet, {}, builder) ||
      quiet.size() > 0) {
    return std::nullopt;
  }
  return builder.Take();
}

}  // namespace tcc::load
