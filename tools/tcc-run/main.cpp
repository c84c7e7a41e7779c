// tcc-run: executes a skill bundle in the contact simulation (--sim) or sends its URScript to
// a UR controller (--robot). argv -> options -> run -> print -> exit code.
#include <iostream>

#include <CLI/CLI.hpp>

#include "run_command.h"

namespace {

constexpr const char* kDescription =
    "tcc-run executes a skill bundle written by `tcc compile` (spec/bundle.md; spec/runtime.md\n"
    "describes the runner): the workflow, and each task's FSM of action blocks (seed 004). A\n"
    "state's activity, its condition observers (monitors) and its exit handler run in parallel on\n"
    "one simulated clock; the first observer to fire preempts the activity; the exit handler\n"
    "always runs (on aborts, errors and injected faults too); nested blocks preempt inside-out;\n"
    "`aborted` and `preempted` are outcomes like any other.";

constexpr const char* kFooter =
    "\nBackends:\n"
    "  --sim          the contact simulation at 1 kHz: rigid parts from the bundle's meshes, a\n"
    "                 Cartesian tool with velocity and acceleration limits, grasping by "
    "attachment,\n"
    "                 spring-damper contact from mesh penetration (FCL) and an analytic peg/hole\n"
    "                 model, seed 001's damping force controller with dither, screwing.\n"
    "  --robot URL    send the bundle's URScript (<name>.script next to bundle.json) to a UR\n"
    "                 controller's secondary interface: ur://HOST[:PORT], port 30002 by default.\n"
    "                 The controller runs it; tcc-run does not monitor a robot run. No robot can "
    "be\n"
    "                 reached from the development machines; the tests use a loopback endpoint.\n"
    "  --check        only validate the bundle.\n"
    "\nQuestions (user dialogs continue/repeat/abort, teach-in values, 'did the trial work?',\n"
    "pause and single-step prompts) are answered on the terminal, from --answers FILE, or by\n"
    "--auto (a dialog's declared default, abort unless the skill declares another; yes to a\n"
    "trial, resume and step; a teach question keeps the current value). On a terminal, press\n"
    "Enter while the run goes on to pause it (then resume, step or abort).\n"
    "\nFaults (--inject KIND@STATE[+SECONDS], repeatable; STATE is a state name or a path suffix\n"
    "such as insert_bigrotor/insert; the fault happens SECONDS, default 0.01, after the state's\n"
    "first entry):\n"
    "  timeout         the state's timeout observer fires (outcome: its event, else timeout)\n"
    "  collision       an obstacle is hit: the collision observer stops the motion (collision)\n"
    "  force_spike     a 5 ms force spike of 1.5 x max_force: the first force observer fires\n"
    "                  (e.g. contact), else the force limit (force_exceeded)\n"
    "  sensor_dropout  the force/torque sensor stops: the watchdog aborts the state (aborted)\n"
    "  gripper_fail    the next gripper action fails (a gripper state ends on failed; a gripper\n"
    "                  call in a transition ends the state on aborted)\n"
    "  user_abort      the user aborts the run: every level ends on aborted, inside-out\n"
    "Exit handlers run after every fault and every abort, innermost first: the motion stops,\n"
    "force mode ends, and the state's exit calls run to their end. A failing exit call ends its\n"
    "state on aborted, whatever its activity did.\n"
    "\nInterrupts: SIGINT (Ctrl-C) and SIGTERM abort the run in order: the exit handlers run, the\n"
    "end event says \"interrupted by SIGINT\", and tcc-run exits 130 (SIGTERM: 143). A second\n"
    "signal ends tcc-run at once, without the rest of the exit handlers and without the end.\n"
    "\nTime: --sim runs as fast as it can; --realtime sleeps so that the simulated clock never "
    "runs\n"
    "ahead of the wall clock (--speed 2: twice as fast), so that pausing and single-stepping can\n"
    "be followed; after a pause it goes on at that pace. --max-time bounds the simulated time.\n"
    "\nFiles: --answers and --world are YAML (spec/runtime.md); --trace writes JSON lines, one "
    "event\n"
    "per line, flushed per line; --taught writes the taught values as YAML to merge into the\n"
    "workflow's tasks.<task>.params; --plot writes a force/time SVG like seed 001 Fig. 7.\n"
    "\nExit codes: 0 the workflow succeeded, 1 a task failed or the run was aborted (or the robot\n"
    "could not be reached), 2 a bad bundle, a bad input file or a usage error, 130 / 143 the run\n"
    "was interrupted by SIGINT / SIGTERM (128 + the signal).\n"
    "With --replay, the exit code is the recorded run's (1 also for a trace without its end).\n";

}  // namespace

int main(int argc, char** argv) {
  using tcc::tool::RunOptions;
  CLI::App app{kDescription, "tcc-run"};
  app.set_version_flag("--version", "tcc-run 0.1.0");
  app.footer(kFooter);
  RunOptions o;
  app.add_option("bundle", o.bundle,
                 "the bundle (bundle.json written by tcc compile, or the folder that holds it)");
  auto* backend = app.add_option_group("backend");
  backend->add_flag("--sim", o.sim, "run in the contact simulation");
  backend->add_option("--robot", o.robot, "send the URScript program to ur://HOST[:PORT]");
  backend->add_flag("--check", o.check, "validate the bundle only");
  backend->add_option("--replay", o.replay, "print a recorded trace (and plot it with --plot)");
  backend->require_option(1);
  app.add_flag("--auto", o.auto_answer, "answer every question automatically");
  app.add_option("--answers", o.answers, "answers to questions and pause requests (YAML)");
  app.add_flag("--step", o.step, "single-step: pause before every state");
  CLI::Option* realtime = app.add_flag(
      "--realtime", o.realtime, "--sim: keep the simulation to the wall clock (to pause, step)");
  app.add_option(
         "--speed", o.speed,
         "--realtime: simulated seconds per wall-clock second (default 1; 0.5 is half speed)")
      ->needs(realtime);
  app.add_flag("--teach", o.teach,
               "teach-in: ask for parameters marked teach where they are needed");
  app.add_option("--taught", o.taught,
                 "write the taught values to FILE (YAML, merges into the workflow)");
  app.add_option("--world", o.world, "where the parts really are (YAML: parts: {<name>: {pose}})");
  app.add_option("--seed", o.seed, "seed of the simulation's noise (default 1)");
  // One value per occurrence, so that the bundle after it is not taken for a second fault.
  app.add_option("--inject", o.inject, "inject a fault: KIND@STATE[+SECONDS] (repeatable)")
      ->allow_extra_args(false);
  app.add_option("--trace", o.trace, "write every event as JSON lines to FILE");
  app.add_option("--plot", o.plot, "write a force/time SVG plot to FILE");
  app.add_option("--plot-task", o.plot_task, "plot only this task's time span");
  app.add_option("--max-time", o.max_time,
                 "abort the run beyond this run time in s (default 3600)");
  app.add_option("--connect-timeout", o.connect_timeout,
                 "--robot: connect timeout in s (default 5)");
  app.add_option("--io-timeout", o.io_timeout, "--robot: read and write timeout in s (default 10)");
  app.add_flag("-q,--quiet", o.quiet, "print only the final line, warnings and errors (no notes)");
  app.add_flag("-v,--verbose", o.verbose,
               "also print the pose/wrench samples and simulator statistics");
  app.add_option("--color", o.color, "colour diagnostics: auto, always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  app.add_flag("--no-caret", o.no_caret, "do not quote source lines under diagnostics");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "tcc-run: error: " << e.what() << "\n(run 'tcc-run --help')\n";
    return tcc::tool::kExitUsage;
  }
  return tcc::tool::RunCommand(o);
}
