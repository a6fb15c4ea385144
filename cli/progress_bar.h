// A progress bar on standard error for long verbs (workspace, edit): drawn only when stderr is a
// terminal, redrawn at most once per percent, erased when done.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <string>

namespace hanim::cli {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label, bool enabled = ::isatty(STDERR_FILENO) != 0)
      : label_(std::move(label)), enabled_(enabled) {}
  ~ProgressBar() { finish(); }
  void update(long long done, long long total) {
    if (!enabled_ || total <= 0) return;
    const int percent = static_cast<int>(100 * done / total);
    if (percent == last_) return;
    last_ = percent;
    const int width = 30, filled = width * percent / 100;
    std::fprintf(stderr, "\r%s [%s%s] %3d%%", label_.c_str(), std::string(filled, '#').c_str(),
                 std::string(width - filled, ' ').c_str(), percent);
    std::fflush(stderr);
    drawn_ = true;
  }
  void finish() {
    if (!drawn_) return;
    std::fprintf(stderr, "\r%*s\r", static_cast<int>(label_.size()) + 40, "");
    std::fflush(stderr);
    drawn_ = false;
  }

 private:
  std::string label_;
  bool enabled_;
  int last_ = -1;
  bool drawn_ = false;
};

}  // namespace hanim::cli
