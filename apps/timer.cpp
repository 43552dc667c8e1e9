#include "apps/timer.hpp"

namespace mlslice {

double Timer::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double Timer::lap() {
  const auto now = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(now - start_).count();
  start_ = now;
  return s;
}

}  // namespace mlslice
