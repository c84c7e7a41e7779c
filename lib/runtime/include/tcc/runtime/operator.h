// The person at the cell: answers user dialogs (continue / repeat / abort), teach-in
// questions and trial confirmations, and pause / single-step prompts. Answered on the
// terminal (the tool's TerminalOperator), from an answers file, or automatically (--auto).
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tcc/model/node.h"
#include "tcc/model/value.h"
#include "tcc/support/diagnostic_engine.h"

namespace tcc::runtime {

struct Question {
  enum class Kind {
    kDialog,  // a dialog state or wait_user: continue, repeat, abort
    kTeach,   // a value for a parameter marked teach
    kTrial,   // did the trial with the taught value work: yes, no, abort
    kPause,   // paused: resume, step, abort
    kStep     // single-step before a state: step, continue, abort
  };
  Kind kind = Kind::kDialog;
  double time = 0;
  std::string path;  // the state that asks
  std::string text;  // the question as shown
  std::vector<std::string> choices;
  /// kDialog: the safe answer the skill declares (spec/bundle.md `default`), which --auto
  /// gives: one of the choices.
  std::string default_choice;
  // kTeach:
  std::string param;
  std::string task;
  model::Type type;
  std::string unit;
  std::optional<model::Value> current;
};
std::string_view QuestionKindName(Question::Kind kind);

struct Answer {
  std::string choice;  // one of the question's choices; for kTeach: "value"
  std::string value;   // kTeach: an expression ("pose([0.4, 0, 0.1], [180 deg, 0, 0])", "tcp")
  std::string by;      // "terminal", "answers", "auto"
  std::string error;   // non-empty when nobody could answer: the run aborts
};

class Operator {
 public:
  virtual ~Operator() = default;
  virtual Answer Ask(const Question& question) = 0;
  /// Polled while running (every 10 ms of run time): true when a pause was requested.
  virtual bool PauseRequested(double /*time*/, std::string_view /*path*/) { return false; }
};

/// --auto: dialogs take their declared safe default (abort unless the skill says otherwise),
/// trials work, pauses resume, steps step; a teach question keeps the parameter's current
/// value (an error when it has none).
class AutoOperator : public Operator {
 public:
  Answer Ask(const Question& question) override;
};

/// The answers file (spec/runtime.md "Answers file"): answers per question kind, consumed in
/// order, and pause requests at run times or state entries. Falls back to \p fallback (or
/// reports that no answer is left) when a list runs out.
struct AnswerEntry {
  std::string answer;  // a choice, or for teach a value expression
  std::string state;   // optional: the state (path suffix) the answer is for
  std::string param;   // teach: optional parameter name
  SourceLoc loc;
};
struct PauseRequest {
  std::optional<double> at;  // run time (s)
  std::string state;         // or on entering this state (path suffix)
  SourceLoc loc;
};
struct AnswersFile {
  std::deque<AnswerEntry> dialogs, teach, trials, steps;
  std::vector<PauseRequest> pauses;
};

/// Reads an answers file's document tree. Reports problems (runner-input-invalid) at their
/// lines; nullopt after an error.
std::optional<AnswersFile> ReadAnswers(const model::Node& root, DiagnosticEngine& diags);

class ScriptedOperator : public Operator {
 public:
  ScriptedOperator(AnswersFile answers, Operator* fallback)
      : answers_(std::move(answers)), fallback_(fallback) {}
  Answer Ask(const Question& question) override;
  bool PauseRequested(double time, std::string_view path) override;

 private:
  AnswersFile answers_;
  Operator* fallback_;
  std::vector<bool> pause_done_;
  std::string last_path_;
};

/// True when \p path ends with the state path \p suffix at a '/' boundary (or equals it).
bool PathMatches(std::string_view path, std::string_view suffix);

}  // namespace tcc::runtime
