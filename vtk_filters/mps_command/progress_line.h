// A progress line for long runs: rewritten in place on a terminal, a line
// every tenth of the run otherwise (logs stay short).
#pragma once
#include <chrono>
#include <string>

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled);
  void update(double time, double end, long step, double courant, int iterations);
  void finish();

 private:
  bool enabled_;
  bool terminal_;
  int last_tenth_ = -1;
  std::chrono::steady_clock::time_point start_, last_;
};
