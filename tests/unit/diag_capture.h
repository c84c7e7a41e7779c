// DiagCapture: a DiagnosticEngine for unit tests that fails the test when a diagnostic was
// reported but no check looked at it (Drake's DiagnosticPolicy tests; style.md "Tests").
//
// Usage: pass it wherever a stage wants a DiagnosticEngine&, then consume what you expect:
//
//   DiagCapture diags;
//   auto node = load::ParseYaml(sm, file, diags);
//   Diagnostic d = diags.Expect(DiagCode::kDuplicateKey, "'a'");  // code, message substring
//   CHECK(d.loc.line == 3);
//
// Unconsumed diagnostics fail the test in the destructor, not in an explicit ExpectNoMore()
// call: a check that has to be remembered is forgotten, and then the test passes silently
// whatever else the stage reported. ExpectNoMore() exists for the middle of a test (before the
// next step adds diagnostics of its own). The destructor does not check while an exception
// unwinds (a failed REQUIRE): the test has failed already and the leftovers would be noise.
// Diagnostics dropped beyond DiagnosticEngine::kMaxKept are not kept, so not checked.
#pragma once

#include <exception>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "tcc/support/diagnostic_engine.h"

namespace tcc::testing {

class DiagCapture : public DiagnosticEngine {
 public:
  DiagCapture() = default;
  DiagCapture(const DiagCapture&) = delete;
  DiagCapture& operator=(const DiagCapture&) = delete;
  // A moved-from capture checks nothing: its diagnostics went with the move.
  DiagCapture(DiagCapture&& other) noexcept
      : DiagnosticEngine(std::move(other)), consumed_(std::move(other.consumed_)) {
    other.moved_from_ = true;
  }
  DiagCapture& operator=(DiagCapture&&) = delete;
  ~DiagCapture() {
    if (!moved_from_ && std::uncaught_exceptions() == 0) ExpectNoMore();
  }

  /// Consumes the first unconsumed diagnostic (in Sorted() order) with \p code whose message
  /// contains \p message_part, and returns it for further checks. Fails the test, listing what
  /// is left, and returns a default Diagnostic when there is none.
  Diagnostic Expect(DiagCode code, std::string_view message_part = {}) {
    for (Diagnostic& d : Sorted()) {
      if (consumed_.count(d.sequence) || d.code != code) continue;
      if (d.message.find(message_part) == std::string::npos) continue;
      consumed_.insert(d.sequence);
      return std::move(d);
    }
    FAIL_CHECK("expected a diagnostic " << FormatDiagCode(code)
                                        << (message_part.empty() ? "" : " containing '")
                                        << message_part << (message_part.empty() ? "" : "'")
                                        << "; unconsumed: " << Describe(Unconsumed()));
    return Diagnostic{};
  }

  /// Consumes every remaining diagnostic and returns them in Sorted() order, for checks over
  /// all of them (every one has a line, none is an error...).
  std::vector<Diagnostic> TakeAll() {
    std::vector<Diagnostic> left = Unconsumed();
    for (const Diagnostic& d : left) consumed_.insert(d.sequence);
    return left;
  }

  /// Fails the test if any diagnostic is unconsumed, naming each, and consumes them (so that
  /// the destructor does not report them a second time).
  void ExpectNoMore() {
    std::vector<Diagnostic> left = TakeAll();
    if (!left.empty()) FAIL_CHECK("unexpected diagnostics: " << Describe(left));
  }

  std::vector<Diagnostic> Unconsumed() const {
    std::vector<Diagnostic> left;
    for (Diagnostic& d : Sorted()) {
      if (!consumed_.count(d.sequence)) left.push_back(std::move(d));
    }
    return left;
  }

 private:
  static std::string Describe(const std::vector<Diagnostic>& diags) {
    if (diags.empty()) return "none";
    std::ostringstream out;
    for (const Diagnostic& d : diags) {
      out << "\n  " << FormatDiagCode(d.code) << " " << SeverityName(d.severity) << " at line "
          << d.loc.line << ": " << d.message;
    }
    return out.str();
  }

  std::set<uint64_t> consumed_;  // Diagnostic::sequence of each diagnostic a check looked at
  bool moved_from_ = false;
};

}  // namespace tcc::testing
