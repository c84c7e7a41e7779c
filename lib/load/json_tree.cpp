// The located tree of a JSON document, built from the events of the one JSON reader.
#include "json_tree.h"

#include <vector>

#include "json_reader.h"

namespace tcc::load {

namespace {

using model::Node;

class TreeBuilder : public JsonHandler {
 public:
  explicit TreeBuilder(FileId file) : file_(file) {}

  std::optional<Node> Take() { return std::move(root_); }

  bool Scalar(JsonScalar kind, std::string_view text, const JsonSpot& at) override {
    Node n;
    n.loc = JsonLoc(file_, at);
    if (kind != JsonScalar::kNull) {
      n.kind = Node::Kind::kScalar;
      n.scalar = text;
      n.quoted = kind == JsonScalar::kString;
    }
    Add(std::move(n));
    return true;
  }

  bool BeginObject(const JsonSpot& at) override {
    Open(Node::Kind::kMapping, at);
    return true;
  }

  bool Key(std::string_view key, const JsonSpot& at, bool repeated) override {
    Container& open = open_.back();
    open.drop_value = repeated;  // the first one counts; the reader reports this one
    if (!repeated) {
      Node& k = scratch_[open_.size() - 1].keys.emplace_back();
      k.kind = Node::Kind::kScalar;
      k.scalar = key;
      k.quoted = true;
      k.loc = JsonLoc(file_, at);
    }
    return true;
  }

  bool EndObject() override {
    Close();
    return true;
  }

  bool BeginArray(const JsonSpot& at) override {
    Open(Node::Kind::kSequence, at);
    return true;
  }

  bool EndArray() override {
    Close();
    return true;
  }

 private:
  struct Container {
    Node node;
    bool drop_value = false;
  };

  void Open(Node::Kind kind, const JsonSpot& at) {
    Container& open = open_.emplace_back();
    open.node.kind = kind;
    open.node.loc = JsonLoc(file_, at);
    if (scratch_.size() < open_.size()) scratch_.emplace_back();
  }

  // Members collect in their depth's scratch lists (whose capacity is kept from sibling to
  // sibling), then move into vectors of the exact size: fewer allocations, less memory.
  void Close() {
    Node n = std::move(open_.back().node);
    Scratch& members = scratch_[open_.size() - 1];
    TakeInto(&members.keys, &n.keys);
    TakeInto(&members.values, &n.items);
    open_.pop_back();
    Add(std::move(n));
  }

  void Add(Node n) {
    if (open_.empty()) {
      root_ = std::move(n);
      return;
    }
    Container& open = open_.back();
    if (open.drop_value) {
      open.drop_value = false;
      return;
    }
    scratch_[open_.size() - 1].values.push_back(std::move(n));
  }

  static void TakeInto(std::vector<Node>* from, std::vector<Node>* to) {
    to->reserve(from->size());
    for (Node& n : *from) to->push_back(std::move(n));
    from->clear();
  }

  FileId file_;
  std::optional<Node> root_;
  std::vector<Container> open_;  // the containers being read, outermost first
  struct Scratch {
    std::vector<Node> keys, values;
  };
  std::vector<Scratch> scratch_;  // one per depth
};

}  // namespace

std::optional<Node> BuildJsonTree(const SourceManager& sources, FileId file,
                                  DiagnosticEngine& diags, const DocumentLimits& limits) {
  TreeBuilder builder(file);
  if (!ReadJson(sources, file, diags, limits, builder)) return std::nullopt;
  return builder.Take();
}

}  // namespace tcc::load
