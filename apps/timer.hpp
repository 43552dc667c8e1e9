#pragma once
// Wall-clock stopwatch for the per-stage timings that commands report.
#include <chrono>

namespace mlslice {

class Timer {
 public:
  Timer() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const;
  // Seconds since construction or the last lap, and restart.
  double lap();

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace mlslice
