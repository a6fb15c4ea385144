// A progress bar on standard error for long jobs: `label [#####.....]  42%  220/524`, redrawn
// in place at most every 1/20 s and at the end, then cleared. Off unless enabled, so verbs
// decide when to show it (a TTY, or their --progress flag).
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace hanim::cli {

// True when standard error is a terminal.
bool stderrIsTerminal();

class ProgressBar {
 public:
  ProgressBar(std::string label, bool enabled) : label_(std::move(label)), enabled_(enabled) {}
  ~ProgressBar() { finish(); }
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(std::size_t done, std::size_t total);
  // Erases the bar (idempotent).
  void finish();
  bool enabled() const { return enabled_; }

 private:
  std::string label_;
  bool enabled_ = false;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace hanim::cli
