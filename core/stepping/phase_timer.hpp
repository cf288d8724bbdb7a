// Wall-clock time per phase of the step (neighbours, explicit terms, pressure
// assembly, pressure solve, ...), accumulated over a run for summary.json.
#pragma once
#include <chrono>
#include <map>
#include <string>

namespace mps {

class PhaseTimer {
 public:
  class Scope {
   public:
    Scope(PhaseTimer& timer, const char* phase)
        : timer_(timer), phase_(phase), start_(std::chrono::steady_clock::now()) {}
    ~Scope() {
      timer_.add(phase_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    PhaseTimer& timer_;
    const char* phase_;
    std::chrono::steady_clock::time_point start_;
  };

  void add(const std::string& phase, double seconds) { seconds_[phase] += seconds; }
  const std::map<std::string, double>& seconds() const { return seconds_; }
  // A resumed run goes on counting from its checkpoint's totals.
  void restore(std::map<std::string, double> seconds) { seconds_ = std::move(seconds); }

 private:
  std::map<std::string, double> seconds_;
};

}  // namespace mps
