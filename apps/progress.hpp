#pragma once
// Progress on stderr: a bar on a terminal (job, stage, layer k of n, ETA), one JSON object
// a line for dashboards (--progress json), or nothing (--progress none, --quiet, or a
// stderr that is not a terminal under the default `auto`). Thread-safe.
#include <mutex>
#include <string>

#include "apps/timer.hpp"

namespace mlslice {

enum class ProgressMode { None, Bar, Json };

// "auto" | "bar" | "json" | "none"; throws InputError for anything else.
ProgressMode parse_progress_mode(const std::string& text, bool quiet);

class Progress {
 public:
  explicit Progress(ProgressMode mode) : mode_(mode) {}
  // A stage of a job starts (or advances: done of total, total 0 for none).
  void update(const std::string& job, const std::string& stage, std::size_t done = 0, std::size_t total = 0);
  void finish();  // ends the bar's line

 private:
  ProgressMode mode_;
  std::mutex mutex_;
  Timer clock_;
  Timer stage_clock_;
  std::string last_stage_;
  bool drawn_ = false;
};

}  // namespace mlslice
