#include "progress_line.h"

#include <unistd.h>

#include <cstdio>

ProgressLine::ProgressLine(bool enabled)
    : enabled_(enabled), terminal_(isatty(fileno(stderr)) != 0), start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void ProgressLine::update(double time, double end, long step, double courant, int iterations) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double fraction = end > 0.0 ? time / end : 1.0;
  const int tenth = static_cast<int>(fraction * 10.0);
  if (terminal_ ? std::chrono::duration<double>(now - last_).count() < 0.5 : tenth == last_tenth_) return;
  last_ = now;
  last_tenth_ = tenth;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  std::fprintf(stderr, "%st = %.4f / %.4f s  %5.1f%%  step %ld  Courant %.3f  solver its %d  ETA %.0f s%s",
               terminal_ ? "\r" : "", time, end, 100.0 * fraction, step, courant, iterations, eta,
               terminal_ ? "   " : "\n");
  std::fflush(stderr);
}

void ProgressLine::finish() {
  if (enabled_ && terminal_) std::fprintf(stderr, "\n");
}
