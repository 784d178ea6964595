// Progress on stderr, shown only when stderr is a terminal (CI logs and pipes stay clean).
#pragma once

#include <unistd.h>

#include <cstdio>
#include <string>

namespace grove::app {

class Progress {
 public:
  Progress() : enabled_(::isatty(STDERR_FILENO) == 1) {}
  ~Progress() { Done(); }
  void Update(const std::string& what, int done, int total) {
    if (!enabled_) return;
    std::fprintf(stderr, "\r%s %d/%d", what.c_str(), done, total);
    std::fflush(stderr);
    shown_ = true;
  }
  void Done() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
    shown_ = false;
  }

 private:
  bool enabled_;
  bool shown_ = false;
};

}  // namespace grove::app
