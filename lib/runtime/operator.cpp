// Answering questions automatically (--auto) or from an answers file (--answers).
#include "tcc/runtime/operator.h"

#include <algorithm>

#include "tcc/support/strings.h"

#include "node_read.h"

namespace tcc::runtime {

std::string_view QuestionKindName(Question::Kind kind) {
  switch (kind) {
    case Question::Kind::kDialog:
      return "dialog";
    case Question::Kind::kTeach:
      return "teach";
    case Question::Kind::kTrial:
      return "trial";
    case Question::Kind::kPause:
      return "pause";
    case Question::Kind::kStep:
      return "step";
  }
  return "?";
}

Answer AutoOperator::Ask(const Question& q) {
  Answer a;
  a.by = "auto";
  switch (q.kind) {
    case Question::Kind::kDialog:
      // The dialog's safe default, not "continue": a screw that never tightened is no success.
      a.choice = q.default_choice.empty() ? "abort" : q.default_choice;
      break;
    case Question::Kind::kTrial:
      a.choice = "yes";
      break;
    case Question::Kind::kPause:
      a.choice = "resume";
      break;
    case Question::Kind::kStep:
      a.choice = "step";
      break;
    case Question::Kind::kTeach:
      a.choice = "value";
      if (!q.current)
        a.error = "--auto cannot teach " + q.param + ": it has no value; give one in --answers";
      break;
  }
  return a;
}

Answer ScriptedOperator::Ask(const Question& q) {
  std::deque<AnswerEntry>* list = nullptr;
  switch (q.kind) {
    case Question::Kind::kDialog:
      list = &answers_.dialogs;
      break;
    case Question::Kind::kTeach:
      list = &answers_.teach;
      break;
    case Question::Kind::kTrial:
      list = &answers_.trials;
      break;
    case Question::Kind::kPause:
    case Question::Kind::kStep:
      list = &answers_.steps;
      break;
  }
  if (list->empty()) {
    if (fallback_) return fallback_->Ask(q);
    Answer a;
    a.by = "answers";
    a.error = "the answers file has no " + std::string(QuestionKindName(q.kind)) +
              " answer left for " + q.path + " (" + q.text + ")";
    return a;
  }
  AnswerEntry e = list->front();
  list->pop_front();
  Answer a;
  a.by = "answers";
  if (!e.state.empty() && !PathMatches(q.path, e.state)) {
    a.error = "the answers file's next " + std::string(QuestionKindName(q.kind)) +
              " answer is for " + e.state + ", but " + q.path + " asks";
    return a;
  }
  if (!e.param.empty() && e.param != q.param) {
    a.error = "the answers file's next teach answer is for " + e.param + ", but " + q.param +
              " is asked for";
    return a;
  }
  if (q.kind == Question::Kind::kTeach) {
    a.choice = "value";
    a.value = e.answer;
  } else {
    a.choice = e.answer;
    // One list answers both prompts: "continue" and "resume" mean the same there.
    if (q.kind == Question::Kind::kPause && a.choice == "continue") a.choice = "resume";
    if (q.kind == Question::Kind::kStep && a.choice == "resume") a.choice = "continue";
  }
  return a;
}

bool ScriptedOperator::PauseRequested(double time, std::string_view path) {
  pause_done_.resize(answers_.pauses.size(), false);
  bool entered = path != last_path_;
  last_path_ = std::string(path);
  for (size_t i = 0; i < answers_.pauses.size(); ++i) {
    if (pause_done_[i]) continue;
    const PauseRequest& p = answers_.pauses[i];
    if ((p.at && time + 1e-9 >= *p.at) || (!p.at && entered && PathMatches(path, p.state))) {
      pause_done_[i] = true;
      return true;
    }
  }
  return fallback_ ? fallback_->PauseRequested(time, path) : false;
}

std::optional<AnswersFile> ReadAnswers(const model::Node& root, DiagnosticEngine& diags) {
  size_t before = diags.error_count();
  Reader r(diags, kInputStyle);
  AnswersFile out;
  ObjReader o(r, root, {"dialogs", "teach", "trials", "steps", "pauses"});
  if (!o.ok()) return std::nullopt;
  struct {
    const char* key;
    std::deque<AnswerEntry>* list;
    std::vector<std::string> choices;
  } lists[] = {{"dialogs", &out.dialogs, {"continue", "repeat", "abort"}},
               {"teach", &out.teach, {}},
               {"trials", &out.trials, {"yes", "no", "abort"}},
               {"steps", &out.steps, {"step", "continue", "resume", "abort"}}};
  for (auto& l : lists) {
    const Node* n = o.Get(l.key);
    if (!n || !r.ExpectSequence(*n)) continue;
    for (const Node& item : n->items) {
      AnswerEntry e;
      e.loc = item.loc;
      const Node* answer = &item;
      if (item.is_mapping()) {
        ObjReader m(r, item, {"answer", "value", "state", "param"});
        answer = m.Get(l.choices.empty() ? "value" : "answer");
        if (!answer) answer = m.Get("answer");
        if (!answer) {
          r.Report(DiagCode::kRunnerInputInvalid, item,
                   std::string("missing field '") + (l.choices.empty() ? "value" : "answer") + "'");
          continue;
        }
        if (const Node* s = m.Get("state")) r.String(*s, &e.state);
        if (const Node* p = m.Get("param")) r.String(*p, &e.param);
      }
      bool yes;
      if (l.key == std::string("trials") && model::ScalarToBool(*answer, &yes)) {
        e.answer = yes ? "yes" : "no";  // YAML reads yes/no as booleans in old dialects
      } else if (!r.String(*answer, &e.answer)) {
        continue;
      }
      if (!l.choices.empty() &&
          std::find(l.choices.begin(), l.choices.end(), e.answer) == l.choices.end()) {
        r.Report(DiagCode::kRunnerInputInvalid, *answer,
                 std::string(l.key) + " answer " + Quote(e.answer) + " is not one of " +
                     Join(l.choices, ", "));
        continue;
      }
      l.list->push_back(e);
    }
  }
  if (const Node* n = o.Get("pauses"); n && r.ExpectSequence(*n)) {
    for (const Node& item : n->items) {
      ObjReader m(r, item, {"at", "state"});
      if (!m.ok()) continue;
      PauseRequest p;
      p.loc = item.loc;
      if (const Node* at = m.Get("at")) {
        double t;
        if (r.Number(*at, &t, model::dim::kTime)) p.at = t;
      } else if (const Node* s = m.Get("state")) {
        r.String(*s, &p.state);
      } else {
        r.Report(DiagCode::kRunnerInputInvalid, item, "a pause needs 'at' (a run time) or 'state'");
        continue;
      }
      out.pauses.push_back(p);
    }
  }
  if (diags.error_count() != before) return std::nullopt;
  return out;
}

}  // namespace tcc::runtime
