// tcc-run's flow: validate, choose the backend and the operator, run, write the trace, the
// taught values and the plot, and turn the outcome into an exit code.
#include "run_command.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "tcc/pipeline/run.h"
#include "tcc/runtime/executor.h"
#include "tcc/runtime/plot.h"
#include "tcc/runtime/sim.h"
#include "tcc/runtime/taught.h"
#include "tcc/runtime/ur_backend.h"
#include "tcc/support/diagnostic_render.h"
#include "tcc/support/file_system.h"
#include "tcc/support/strings.h"

#include "terminal.h"

namespace tcc::tool {

namespace {

// SIGINT and SIGTERM ask the run for an orderly abort (RunOptions::interrupt): the exit
// handlers run and the end event is written. A second signal ends tcc-run at once.
std::atomic<int> g_interrupt{0};

extern "C" void OnInterrupt(int signal) {
  int none = 0;
  if (g_interrupt.compare_exchange_strong(none, signal)) return;
  std::signal(signal, SIG_DFL);  // async-signal-safe, as raise() is
  std::raise(signal);
}

void HandleInterrupts(bool on) {
  struct sigaction sa = {};
  sa.sa_handler = on ? OnInterrupt : SIG_DFL;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a prompt's read returns, and the run aborts there
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

// --realtime: sleeps so that the simulated clock never runs ahead of the wall clock (times
// the speed). After a stall (a question, a pause, a slow stretch) it goes on from there at
// the paced speed instead of catching up at full speed.
class Pacer {
 public:
  explicit Pacer(double speed) : speed_(speed) {}
  void operator()(double sim_time) {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point now = Clock::now();
    const auto since_origin = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(sim_time / speed_));
    if (!started_ || now > origin_ + since_origin + kSlack) {
      origin_ = now - since_origin;
      started_ = true;
      return;
    }
    std::this_thread::sleep_until(origin_ + since_origin);
  }

 private:
  // How far behind the wall clock the simulation may fall before the pacer starts again.
  static constexpr std::chrono::milliseconds kSlack{200};
  double speed_;
  bool started_ = false;
  std::chrono::steady_clock::time_point origin_;
};

void PrintDiagnostics(const RunOptions& o, const DiagnosticEngine& diags,
                      const SourceManager& sources) {
  TextRenderOptions to;
  const char* no_color = std::getenv("NO_COLOR");
  to.color = o.color == "always" ||
             (o.color == "auto" && isatty(STDERR_FILENO) && !(no_color && *no_color));
  to.show_caret = !o.no_caret;
  to.notes = !o.quiet;
  std::cerr << RenderText(diags.Sorted(), sources, to, diags.dropped());
  std::string summary = FormatSummary(diags.error_count(), diags.warning_count());
  if (!summary.empty() && diags.has_errors()) std::cerr << summary << "\n";
}

int Usage(const std::string& message) {
  std::cerr << "tcc-run: error: " << message << "\n";
  return kExitUsage;
}

bool WriteOutput(const std::string& path, const std::string& text, const char* what) {
  std::string error = WriteFileAtomically(path, text);
  if (error.empty()) return true;
  std::cerr << "tcc-run: error: cannot write the " << what << " " << Quote(path) << ": " << error
            << "\n";
  return false;
}

int Replay(const RunOptions& o) {
  RealFileSystem fs;
  ReadResult r = fs.ReadFile(o.replay);
  if (r.status != ReadResult::kOk) return Usage("cannot read " + Quote(o.replay) + ": " + r.error);
  runtime::TraceReadResult trace = runtime::ReadTrace(r.contents);
  for (const auto& [line, why] : trace.bad_lines) {
    std::cerr << o.replay << ":" << line << ": warning: line skipped: " << why << "\n";
  }
  if (trace.events.empty()) return Usage(Quote(o.replay) + " holds no trace events");
  Printer printer(o.quiet, o.verbose);
  std::string outcome;
  for (const runtime::Event& e : trace.events) {
    printer.Emit(e);
    if (e.kind == "end") outcome = e.Get("outcome");
  }
  if (outcome.empty())
    std::cout << "(the trace ends without the run's end: the run was cut short)\n";
  if (!o.plot.empty()) {
    runtime::PlotOptions po;
    po.task = o.plot_task;
    po.title = "Forces and torques (" + o.replay + ")";
    std::string svg = runtime::RenderForcePlot(trace.events, po);
    if (svg.empty()) return Usage("the trace has no wrench samples to plot");
    if (!WriteOutput(o.plot, svg, "plot")) return kExitUsage;
  }
  return outcome == "success" ? kExitOk : kExitFailed;
}

bool ParseInjections(const RunOptions& o, const runtime::Bundle& bundle,
                     std::vector<runtime::Injection>* out) {
  std::vector<std::string> paths = runtime::StatePaths(bundle);
  for (const std::string& text : o.inject) {
    runtime::Injection inj;
    std::string error = runtime::ParseInjection(text, &inj);
    if (!error.empty()) {
      Usage("--inject " + text + ": " + error);
      return false;
    }
    bool found = false;
    for (const std::string& p : paths) found |= runtime::PathMatches(p, inj.state);
    if (!found) {
      std::vector<std::string> names;
      for (const std::string& p : paths) names.push_back(p.substr(p.rfind('/') + 1));
      std::string guess = ClosestMatch(inj.state, names);
      Usage("--inject " + text + ": the bundle has no state " + Quote(inj.state) +
            (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
      return false;
    }
    out->push_back(inj);
  }
  return true;
}

// `tcc compile -o DIR` writes DIR/bundle.json; the folder names the bundle as well.
std::string BundlePath(const std::string& given) {
  std::error_code ec;
  std::filesystem::path inside = std::filesystem::path(given) / "bundle.json";
  if (std::filesystem::is_directory(given, ec) && std::filesystem::is_regular_file(inside, ec))
    return inside.string();
  return given;
}

}  // namespace

int RunCommand(const RunOptions& o) {
  if (!o.replay.empty()) return Replay(o);
  if (o.bundle.empty()) return Usage("no bundle given (run 'tcc-run --help')");
  if (!o.robot.empty() && (o.teach || o.step || !o.inject.empty() || !o.world.empty())) {
    return Usage(
        "--teach, --step, --inject and --world need --sim: the robot runs the compiled program by "
        "itself");
  }
  if (!o.robot.empty() && o.realtime) {
    return Usage("--realtime needs --sim: the robot keeps its own time");
  }
  if (!(o.max_time > 0)) return Usage("--max-time must be positive");
  if (!(o.speed > 0)) return Usage("--speed must be positive");
  runtime::UrTarget target;
  if (!o.robot.empty()) {
    std::string error = runtime::ParseUrUrl(o.robot, &target);
    if (!error.empty()) return Usage("--robot: " + error);
  }
  const std::string bundle_path = BundlePath(o.bundle);
  SourceManager sources;
  DiagnosticEngine diags;
  pipeline::LoadBundleOptions lo;
  lo.teach = o.teach;
  lo.load_meshes = o.sim;
  std::optional<pipeline::LoadedBundle> loaded =
      pipeline::LoadBundle(bundle_path, lo, sources, diags);
  std::optional<runtime::AnswersFile> answers;
  std::optional<runtime::WorldFile> world;
  if (loaded && !o.answers.empty()) answers = pipeline::LoadAnswers(o.answers, sources, diags);
  if (loaded && !o.world.empty())
    world = pipeline::LoadWorld(o.world, loaded->bundle, sources, diags);
  std::optional<std::string> program;
  std::string program_name;
  if (loaded && !o.robot.empty()) {
    program_name = loaded->bundle.name + ".script";
    program = pipeline::ReadBundleFile(*loaded, program_name);
    if (!program) {
      diags.Report(DiagCode::kRobotProgramMissing,
                   SourceLoc{sources.Find(bundle_path), 0, 0, 0, ""},
                   "no URScript program " + Quote(program_name) +
                       " next to the bundle; `tcc compile` writes it");
    }
  }
  PrintDiagnostics(o, diags, sources);
  if (diags.has_errors() || !loaded) return kExitUsage;
  const runtime::Bundle& bundle = loaded->bundle;
  std::vector<runtime::Injection> injections;
  if (!ParseInjections(o, bundle, &injections)) return kExitUsage;
  if (o.check) {
    size_t states = runtime::StatePaths(bundle).size();
    std::cout << bundle_path << ": valid bundle '" << bundle.name << "': " << bundle.tasks.size()
              << " task(s), " << states << " state(s)\n";
    return kExitOk;
  }
  std::unique_ptr<runtime::Backend> backend;
  if (o.sim) {
    runtime::SimOptions so;
    so.seed = o.seed;
    for (const auto& [name, mesh] : loaded->meshes) so.meshes[name] = &mesh;
    if (world) so.world = *world;
    backend = runtime::MakeSimBackend(bundle, so);
  } else {
    runtime::UrOptions uo;
    uo.connect_timeout = o.connect_timeout;
    uo.io_timeout = o.io_timeout;
    backend = runtime::MakeUrBackend(target, *program, program_name, uo);
  }
  TerminalOperator terminal;
  runtime::AutoOperator automatic;
  runtime::Operator* base = o.auto_answer ? static_cast<runtime::Operator*>(&automatic) : &terminal;
  std::optional<runtime::ScriptedOperator> scripted;
  if (answers) scripted.emplace(*answers, base);
  runtime::Operator& op = scripted ? static_cast<runtime::Operator&>(*scripted) : *base;

  runtime::FanOut sinks;
  Printer printer(o.quiet, o.verbose);
  sinks.Add(&printer);
  std::ofstream trace_file;
  std::optional<runtime::TraceWriter> trace;
  if (!o.trace.empty()) {
    trace_file.open(o.trace, std::ios::out | std::ios::trunc | std::ios::binary);
    if (!trace_file) return Usage("cannot write the trace " + Quote(o.trace));
    trace.emplace(trace_file);
    sinks.Add(&*trace);
  }
  runtime::EventLog log;
  if (!o.plot.empty()) sinks.Add(&log);

  runtime::RunOptions ro;
  ro.teach = o.teach;
  ro.step = o.step;
  ro.max_time = o.max_time;
  ro.injections = injections;
  ro.interrupt = &g_interrupt;
  if (o.realtime) ro.pace = Pacer(o.speed);
  HandleInterrupts(true);
  runtime::RunResult result = runtime::Execute(bundle, ro, *backend, op, sinks);
  HandleInterrupts(false);
  for (const std::string& w : result.warnings) std::cerr << "tcc-run: warning: " << w << "\n";
  if (o.verbose && o.sim) {
    runtime::SimStats stats = runtime::GetSimStats(*backend);
    std::cout << "simulator: " << stats.cycles << " control cycles, " << stats.narrow_phase_calls
              << " mesh narrow-phase calls (" << stats.penetration_tests
              << " exact penetration tests)\n";
  }
  int code = result.success ? kExitOk : kExitFailed;
  // Interrupted: 128 + the signal, as a shell reports a process the signal ended.
  if (int signal = g_interrupt.load(); signal != 0 && !result.success) code = 128 + signal;
  if (trace && trace->failed()) {
    std::cerr << "tcc-run: error: writing the trace " << Quote(o.trace) << " failed\n";
    code = kExitFailed;
  }
  if (!o.taught.empty() &&
      !WriteOutput(o.taught, runtime::RenderTaught(bundle, result.taught), "taught values")) {
    code = kExitFailed;
  }
  if (!o.plot.empty()) {
    runtime::PlotOptions po;
    po.task = o.plot_task;
    po.title = "Forces and torques: " + bundle.name;
    std::string svg = runtime::RenderForcePlot(log.events, po);
    if (svg.empty()) {
      std::cerr << "tcc-run: warning: no wrench samples to plot\n";
    } else if (!WriteOutput(o.plot, svg, "plot")) {
      code = kExitFailed;
    }
  }
  return code;
}

}  // namespace tcc::tool
