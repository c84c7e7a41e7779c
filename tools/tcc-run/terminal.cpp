#include "terminal.h"

#include <iostream>

#include <poll.h>
#include <unistd.h>

#include "tcc/support/strings.h"

namespace tcc::tool {

TerminalOperator::TerminalOperator() : interactive_(isatty(STDIN_FILENO) != 0) {}

runtime::Answer TerminalOperator::Ask(const runtime::Question& q) {
  using runtime::Question;
  runtime::Answer a;
  a.by = "terminal";
  std::string prompt;
  if (q.kind == Question::Kind::kTeach) {
    prompt = q.text + "\n  value (an expression, e.g. `tcp` for the tool's pose now" +
             std::string(q.current ? ", empty keeps " + q.current->ToString() : "") + "): ";
  } else {
    prompt = q.text + " [" + Join(q.choices, "/") + "]" +
             (q.default_choice.empty() ? "" : " (--auto would answer " + q.default_choice + ")") +
             " (first letter is enough): ";
  }
  while (true) {
    std::cerr << "tcc-run: " << prompt << std::flush;
    std::string line;
    if (!std::getline(std::cin, line)) {
      std::cerr << "\n";
      a.error = "no answer for " + q.path + " (end of input; use --auto or --answers)";
      return a;
    }
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (q.kind == Question::Kind::kTeach) {
      a.choice = "value";
      a.value = line;
      return a;
    }
    if (line.empty() && (q.kind == Question::Kind::kStep || q.kind == Question::Kind::kPause)) {
      a.choice = q.choices.front();
      return a;
    }
    for (const std::string& c : q.choices) {
      if (line == c || (line.size() == 1 && c[0] == line[0])) {
        a.choice = c;
        return a;
      }
    }
    std::cerr << "tcc-run: please answer one of " << Join(q.choices, ", ") << "\n";
  }
}

bool TerminalOperator::PauseRequested(double, std::string_view) {
  if (!interactive_) return false;
  pollfd p{STDIN_FILENO, POLLIN, 0};
  if (poll(&p, 1, 0) <= 0 || !(p.revents & POLLIN)) return false;
  std::string line;
  std::getline(std::cin, line);
  return true;
}

void Printer::Emit(const runtime::Event& e) {
  if (quiet_ && e.kind != "end") return;
  std::string line = runtime::FormatEvent(e, samples_);
  if (!line.empty()) std::cout << line << "\n";
  if (e.kind == "end" || e.kind == "pause" || e.kind == "dialog") std::cout.flush();
}

}  // namespace tcc::tool
