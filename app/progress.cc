#include "app/progress.h"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>

namespace grove::app {
namespace {

std::atomic<bool> quiet{false};

// "42 s", "3 min 05 s", "1 h 02 min": a duration for a reader.
std::string Duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  if (s < 60) {
    std::snprintf(text, sizeof(text), "%ld s", s);
  } else if (s < 3600) {
    std::snprintf(text, sizeof(text), "%ld min %02ld s", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof(text), "%ld h %02ld min", s / 3600, (s / 60) % 60);
  }
  return text;
}

}  // namespace

void Progress::SetQuiet(bool q) {
  quiet = q;
}

Progress::Progress(std::string task) : task_(std::move(task)), terminal_(::isatty(STDERR_FILENO) == 1) {}

void Progress::Show(const std::string& line) {
  if (terminal_) {
    std::fprintf(stderr, "\r%s\033[K", line.c_str());
    shown_ = true;
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

void Progress::Step(const std::string& what) {
  if (quiet) return;
  step_ = what;
  step_start_ = last_draw_ = Clock::now();
  last_tenth_ = -1;
  Show(task_ + ": " + what);
}

void Progress::Update(const std::string& what, int done, int total) {
  if (quiet) return;
  const Clock::time_point now = Clock::now();
  const bool new_step = what != step_;
  if (new_step) {
    step_ = what;
    step_start_ = now;
    last_tenth_ = -1;
  }
  const int tenth = total > 0 ? static_cast<int>(10L * done / total) : 0;
  const bool draw = terminal_ ? new_step || done == total || now - last_draw_ >= std::chrono::milliseconds(100)
                              : new_step || tenth != last_tenth_;
  if (!draw) return;
  last_draw_ = now;
  last_tenth_ = tenth;
  char text[96];
  std::snprintf(text, sizeof(text), " %d/%d (%d %%)", done, total, total > 0 ? static_cast<int>(100L * done / total) : 0);
  std::string line = task_ + ": " + what + text;
  const double elapsed = std::chrono::duration<double>(now - step_start_).count();
  if (done > 0 && done < total && elapsed > 0.5) line += ", " + Duration(elapsed / done * (total - done)) + " left";
  Show(line);
}

void Progress::Done() {
  if (shown_) std::fprintf(stderr, "\r\033[K");
  shown_ = false;
}

}  // namespace grove::app
