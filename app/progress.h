// Progress of long work on stderr, with the time a step has left (from its rate so far). On a
// terminal: one line redrawn in place, at most ten times a second, cleared when done. Otherwise
// (a log, a pipe): a line when a step starts and one each time it passes a tenth of its total.
// Progress::SetQuiet (the commands' --quiet) silences every instance.
#pragma once

#include <chrono>
#include <string>

namespace grove::app {

class Progress {
 public:
  // `task` opens every line, e.g. "grove run: quickstart".
  explicit Progress(std::string task);
  ~Progress() { Done(); }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // A step without a count ("writing the truth").
  void Step(const std::string& what);
  // `done` of `total` units of step `what`; a new `what` starts a new step (and its clock).
  void Update(const std::string& what, int done, int total);
  // Clears the terminal's line (nothing otherwise).
  void Done();

  static void SetQuiet(bool quiet);

 private:
  using Clock = std::chrono::steady_clock;
  void Show(const std::string& line);

  std::string task_;
  bool terminal_;
  bool shown_ = false;  // a redrawn line stands on the terminal
  std::string step_;
  Clock::time_point step_start_{}, last_draw_{};
  int last_tenth_ = -1;
};

}  // namespace grove::app
