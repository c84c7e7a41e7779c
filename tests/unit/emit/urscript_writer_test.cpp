// The URScript writer on a small program read and resolved through the public load and resolve
// API: the facts of the output that URScript itself fixes (one def ... end program, p[...]
// poses in metres with an axis-angle rotation vector, SI forces, end-terminated blocks) and
// that the program's own dispatch loop needs (every state id it jumps to exists).
#include "tcc/emit/urscript_writer.h"

#include <cmath>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "tcc/load/project_loader.h"
#include "tcc/resolve/resolve.h"

#include "../diag_capture.h"
#include "../load_in_memory.h"

using namespace tcc;  // NOLINT(google-build-using-namespace): test file

namespace {

constexpr double kDeg = M_PI / 180;

// One task instance of a skill that moves, touches, inserts and can fail; its quantities are
// given in non-SI units on purpose (mm, mm/s, kN) so that the conversion to SI shows.
const char* kWorkflow = R"(tcc: 1
name: ur probe
skills:
  probe:
    params:
      goal: {type: pose, set: primary}
      frame: {type: pose, set: primary}
      push: {type: scalar, unit: N, set: primary}
    states:
      approach:
        call: move_cartesian
        args: {goal: goal, speed: 100 mm/s}
        exits: {reached: touch, collision: failed, timeout: failed}
      touch:
        call: guarded_cartesian
        args: {goal: goal, force_threshold: 5 N}
        exits: {contact: insert, reached: failed, timeout: failed}
      insert:
        call: cylinder_insert
        args: {task_frame: frame, insertion_force: push, insertion_length: 10 mm, timeout: 5 s}
        exits: {inserted: done, timeout: failed, force_exceeded: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}
parts: {a: {}}
tasks:
  t1:
    type: hold
    part: a
    skill: probe
    params:
      goal: {position: [100 mm, -20 mm, 300 mm], rpy: [30 deg, -45 deg, 120 deg]}
      frame: {position: [0, 0, 50 mm]}
      push: -0.02 kN
)";

struct Written {
  SourceManager sources;
  testing::DiagCapture diags;
  std::optional<model::Project> project;
  model::ResolvedProgram program;
  std::string script;
};

std::unique_ptr<Written> Write(const std::string& yaml) {
  auto w = std::make_unique<Written>();
  w->project = testing::LoadInMemory(yaml, w->sources, w->diags);
  REQUIRE(w->project);
  resolve::ResolveOptions ro;
  REQUIRE(resolve::CheckProgram(*w->project, ro, w->diags));
  w->program = resolve::ResolveProgram(*w->project, {}, ro, w->diags);
  REQUIRE_FALSE(w->diags.has_errors());
  emit::UrScriptInput in;
  in.project = &*w->project;
  in.program = &w->program;
  in.source_hash = "sha256:test";
  for (const auto& i : w->program.instances) in.order.push_back(i.path);
  w->script = emit::WriteUrScript(in, w->diags);
  return w;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string Trim(const std::string& s) {
  size_t b = s.find_first_not_of(' ');
  return b == std::string::npos ? "" : s.substr(b);
}

bool StartsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// The code lines: comments (whole lines starting with '#') and blank lines removed.
std::vector<std::string> Code(const std::string& script) {
  std::vector<std::string> code;
  for (const std::string& line : Lines(script)) {
    std::string t = Trim(line);
    if (!t.empty() && t[0] != '#') code.push_back(t);
  }
  return code;
}

std::vector<double> Numbers(const std::string& list) {
  std::vector<double> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) out.push_back(std::stod(item));
  return out;
}

// The arguments of the first call of `name(` in the script, split at top-level commas.
std::vector<std::string> CallArgs(const std::string& script, const std::string& name) {
  size_t at = script.find("= " + name + "(");
  REQUIRE(at != std::string::npos);
  size_t i = script.find('(', at) + 1;
  std::vector<std::string> args(1);
  for (int depth = 0; i < script.size(); ++i) {
    char c = script[i];
    if (depth == 0 && c == ')') break;
    if (c == '(' || c == '[') ++depth;
    if (c == ')' || c == ']') --depth;
    if (depth == 0 && c == ',') {
      args.emplace_back();
      continue;
    }
    args.back() += c;
  }
  for (std::string& a : args) a = Trim(a);
  return args;
}

// The state ids of the dispatch loops: the branches inside the loops (`if/elif tcc_s == N:`),
// the ids the loops stop at (`while tcc_s != N and ...:`) and every id assigned to tcc_s.
struct Dispatch {
  std::set<int> branches, finals, targets;
};

Dispatch DispatchOf(const std::string& script) {
  Dispatch d;
  std::smatch m;
  const std::regex branch(R"((?:if|elif) tcc_s == (\d+):)");
  const std::regex loop(R"(while (.*):)");
  const std::regex assign(R"(tcc_s = (\d+))");
  const std::regex unequal(R"(tcc_s != (\d+))");
  // Branches count inside a dispatch loop only (after it, `if tcc_s == <failure>` reports).
  int depth = 0, loop_depth = -1;
  for (const std::string& l : Code(script)) {
    if (l == "end" && --depth == loop_depth) loop_depth = -1;
    if (l.back() == ':' && !StartsWith(l, "elif ") && l != "else:") ++depth;
    if (loop_depth >= 0 && std::regex_match(l, m, branch)) {
      CHECK(d.branches.insert(std::stoi(m[1])).second);  // one branch per state
    } else if (std::regex_match(l, m, loop) && l.find("tcc_s") != std::string::npos) {
      loop_depth = depth - 1;
      std::string cond = m[1];
      for (std::sregex_iterator it(cond.begin(), cond.end(), unequal), e; it != e; ++it) {
        d.finals.insert(std::stoi((*it)[1]));
      }
    } else if (std::regex_match(l, m, assign)) {
      d.targets.insert(std::stoi(m[1]));
    }
  }
  return d;
}

}  // namespace

TEST_CASE("urscript: the program is one def ... end block, then its call", "[emit][urscript]") {
  auto w = Write(kWorkflow);
  std::vector<std::string> code = Code(w->script);
  REQUIRE(code.size() > 2);
  CHECK(code.front() == "def tcc_ur_probe():");  // the name made an identifier
  // URScript closes every block (def, thread, if, while) with `end`; elif and else continue
  // the open if. The program's block closes on the second-to-last code line.
  int depth = 0;
  size_t closed_at = 0;
  for (size_t i = 0; i < code.size(); ++i) {
    const std::string& l = code[i];
    INFO("line " << i << ": " << l);
    bool opens = (StartsWith(l, "def ") || StartsWith(l, "thread ") || StartsWith(l, "if ") ||
                  StartsWith(l, "while ")) &&
                 l.back() == ':';
    if (i > 0) CHECK(depth > 0);  // nothing outside the program but its call
    if (opens) ++depth;
    if (StartsWith(l, "elif ") || l == "else:") CHECK(depth > 1);
    if (l == "end" && --depth == 0) closed_at = i;
    CHECK(depth >= 0);
    if (depth == 0) break;
  }
  CHECK(depth == 0);
  CHECK(closed_at == code.size() - 2);
  CHECK(code.back() == "tcc_ur_probe()");
}

TEST_CASE("urscript: poses are p[x, y, z, rx, ry, rz] in metres with a rotation vector",
          "[emit][urscript]") {
  auto w = Write(kWorkflow);
  std::vector<std::string> args = CallArgs(w->script, "tcc_move");
  REQUIRE(args.size() == 4);  // goal, speed, acceleration, timeout
  std::smatch m;
  REQUIRE(std::regex_match(args[0], m, std::regex(R"(p\[(.*)\])")));
  std::vector<double> p = Numbers(m[1]);
  REQUIRE(p.size() == 6);
  CHECK(p[0] == Approx(0.1));  // 100 mm
  CHECK(p[1] == Approx(-0.02));
  CHECK(p[2] == Approx(0.3));
  // The rotation vector is the axis times the angle of R = Rz(yaw) Ry(pitch) Rx(roll).
  Eigen::Matrix3d r = (Eigen::AngleAxisd(120 * kDeg, Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(-45 * kDeg, Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(30 * kDeg, Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
  Eigen::AngleAxisd expected(r);
  Eigen::Vector3d rv(p[3], p[4], p[5]);
  Eigen::Vector3d want = expected.angle() * expected.axis();
  CHECK(rv.x() == Approx(want.x()).margin(1e-9));
  CHECK(rv.y() == Approx(want.y()).margin(1e-9));
  CHECK(rv.z() == Approx(want.z()).margin(1e-9));
  CHECK(rv.norm() <= M_PI + 1e-12);  // the angle is at most half a turn
  Eigen::Matrix3d back = Eigen::AngleAxisd(rv.norm(), rv.normalized()).toRotationMatrix();
  CHECK((back - r).norm() == Approx(0).margin(1e-9));
  CHECK(std::stod(args[1]) == Approx(0.1));  // 100 mm/s in m/s
}

TEST_CASE("urscript: forces are in newtons, lengths in metres, times in seconds",
          "[emit][urscript]") {
  auto w = Write(kWorkflow);
  std::vector<std::string> guarded = CallArgs(w->script, "tcc_guarded");
  REQUIRE(guarded.size() == 5);  // goal, v, a, threshold, timeout
  CHECK(std::stod(guarded[3]) == Approx(5));
  std::vector<std::string> insert = CallArgs(w->script, "tcc_insert");
  REQUIRE(insert.size() == 6);  // frame, f, dither, freq, depth, timeout
  CHECK(insert[0] == "p[0, 0, 0.05, 0, 0, 0]");
  CHECK(std::stod(insert[1]) == Approx(-20));   // -0.02 kN
  CHECK(std::stod(insert[4]) == Approx(0.01));  // 10 mm
  CHECK(std::stod(insert[5]) == Approx(5));
}

TEST_CASE("urscript: every state the dispatch loop goes to is a branch or a final state",
          "[emit][urscript]") {
  auto w = Write(kWorkflow);
  Dispatch d = DispatchOf(w->script);
  CHECK(d.branches == std::set<int>{1, 2, 3});  // approach, touch, insert
  CHECK(d.finals == std::set<int>{4, 5});       // done, failed
  for (int t : d.targets) {
    INFO("tcc_s = " << t);
    CHECK((d.branches.count(t) || d.finals.count(t)));
  }
  // A failure final stops the program with a message instead of running on.
  CHECK(w->script.find("  if tcc_s == 5:\n    popup(\"tcc: t1 failed\"") != std::string::npos);
}

TEST_CASE("urscript: an outcome no transition takes ends the loop as a failure",
          "[emit][urscript]") {
  // No failure final state, and only `contact` handled: `reached` and `timeout` end the skill
  // (as in tcc-run), which once jumped to state 0, where the loop spun forever.
  auto w = Write(R"(tcc: 1
name: unhandled
skills:
  touch_only:
    params:
      goal: {type: pose, set: primary}
    states:
      touch:
        call: guarded_cartesian
        args: {goal: goal}
        exits: {contact: done}
      done: {kind: final}
parts: {a: {}}
tasks:
  t1: {type: hold, part: a, skill: touch_only, params: {goal: {position: [0, 0, 0.3]}}}
)");
  Dispatch d = DispatchOf(w->script);
  CHECK(d.branches == std::set<int>{1});
  CHECK(d.finals == std::set<int>{2, 3});  // done, and the end on an unhandled outcome
  for (int t : d.targets) {
    INFO("tcc_s = " << t);
    CHECK((d.branches.count(t) || d.finals.count(t)));
  }
  CHECK(w->script.find("  if tcc_s == 3:\n    popup(\"tcc: t1 failed\"") != std::string::npos);
}

TEST_CASE("urscript: no Python-only syntax", "[emit][urscript]") {
  auto w = Write(kWorkflow);
  // The code without its comments and string literals (messages are free text).
  std::string code;
  for (const std::string& l : Code(w->script)) {
    code += std::regex_replace(l, std::regex(R"("[^"]*")"), "\"\"") + "\n";
  }
  // URScript has def/thread/if/elif/else/while/end, and/or/not, True/False; these are Python's
  // (or C's) and not URScript's.
  for (const char* word : {"pass", "import", "None", "lambda", "for", "in", "try", "except", "with",
                           "print", "self", "class", "yield", "elseif", "true", "false"}) {
    INFO(word);
    CHECK_FALSE(std::regex_search(code, std::regex(std::string("\\b") + word + "\\b")));
  }
  for (const char* op : {"&&", "||", "+=", "-=", "**", ";"}) {
    INFO(op);
    CHECK(code.find(op) == std::string::npos);
  }
}

TEST_CASE("urscript: a called skill's states run in the loop; exit handlers and dialogs",
          "[emit][urscript]") {
  auto w = Write(R"yaml(tcc: 1
name: nested
skills:
  inner:
    params:
      goal: {type: pose, set: primary}
    states:
      move:
        call: move_cartesian
        args: {goal: goal}
        exit: [{call: gripper, args: {action: open}}]
        exits: {reached: done, collision: failed, timeout: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}
  outer:
    params:
      goal: {type: pose, set: primary}
    states:
      go:
        call: inner
        args: {goal: goal}
        exit: [{call: gripper, args: {action: close}}]
        exits: {success: ask, failure: failed}
      ask:
        call: wait_user
        args: {message: "again?"}
        exits: {continue: done, repeat: go}
      done: {kind: final}
      failed: {kind: final, outcome: failure}
parts: {a: {}}
tasks:
  t1: {type: hold, part: a, skill: outer, params: {goal: {position: [0.3, 0, 0.3], rpy: [180 deg, 0, 0]}}}
)yaml");
  w->diags.ExpectNoMore();
  // ids: ask 1, done 2, failed 3 (outer: go is the block), then inner's move 4, done 5,
  // failed 6.
  Dispatch d = DispatchOf(w->script);
  CHECK(d.finals == std::set<int>{2, 3});
  CHECK(d.branches == std::set<int>{1, 4, 5, 6});
  for (int t : d.targets) {
    INFO("tcc_s = " << t);
    CHECK((d.branches.count(t) || d.finals.count(t)));
  }
  CHECK(w->script.find("  tcc_s = 4\n  while") != std::string::npos);  // starts inside the block
  // The inner move's exit handler opens after the move, whatever it ended on; the inner done
  // ends the block: the block's exit handler closes, then its success goes to ask.
  CHECK(w->script.find("tcc_r = tcc_move(") < w->script.find("      tcc_gripper(False)\n"));
  size_t inner_done = w->script.find("# go/done");
  REQUIRE(inner_done != std::string::npos);
  CHECK(w->script.find("tcc_gripper(True)\n      tcc_s = 1\n", inner_done) != std::string::npos);
  // The dialog lists its choices by number; anything else is its default (abort, index 2).
  CHECK(w->script.find("tcc_ask(\"again? (0 = continue, 1 = repeat, 2 = abort)\")") !=
        std::string::npos);
  CHECK(w->script.find("if tcc_r != 0 and tcc_r != 1 and tcc_r != 2:\n        tcc_r = 2\n") !=
        std::string::npos);
}
