// tcc-run's command: options in, exit code out.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tcc::tool {

enum ExitCode { kExitOk = 0, kExitFailed = 1, kExitUsage = 2 };

struct RunOptions {
  std::string bundle;
  bool sim = false, check = false;
  std::string robot, replay;
  bool auto_answer = false, step = false, teach = false;
  bool realtime = false;  // keep the simulation to the wall clock
  double speed = 1;       // --realtime: simulated seconds per wall-clock second
  std::string answers, taught, world, trace, plot, plot_task;
  uint64_t seed = 1;
  std::vector<std::string> inject;
  double max_time = 3600, connect_timeout = 5, io_timeout = 10;
  bool quiet = false, verbose = false;
  std::string color = "auto";
  bool no_caret = false;
};

int RunCommand(const RunOptions& options);

}  // namespace tcc::tool
