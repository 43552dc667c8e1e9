#include "apps/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <sstream>

#include "core/input_error.hpp"
#include "io/json_writer.hpp"

namespace mlslice {

ProgressMode parse_progress_mode(const std::string& text, bool quiet) {
  if (text == "none" || (quiet && text == "auto")) return ProgressMode::None;
  if (text == "json") return ProgressMode::Json;
  if (text == "bar") return ProgressMode::Bar;
  if (text == "auto") return ::isatty(STDERR_FILENO) ? ProgressMode::Bar : ProgressMode::None;
  throw InputError("--progress: '" + text + "', expected auto, bar, json or none");
}

void Progress::update(const std::string& job, const std::string& stage, std::size_t done, std::size_t total) {
  if (mode_ == ProgressMode::None) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string key = job + "/" + stage;
  if (key != last_stage_) {
    last_stage_ = key;
    stage_clock_ = Timer();
  }
  const double stage_s = stage_clock_.seconds();
  const double eta =
      done > 0 && total > done ? stage_s * static_cast<double>(total - done) / static_cast<double>(done) : 0.0;
  if (mode_ == ProgressMode::Json) {
    // One object a line: {"job": ..., "stage": ..., "done": k, "total": n, "elapsed_s": t, "eta_s": e}
    std::ostringstream line;
    JsonWriter j(line, false);
    j.begin_object().field("job", job).field("stage", stage);
    if (total > 0) j.field("done", done).field("total", total);
    j.field("elapsed_s", clock_.seconds());
    if (total > 0) j.field("eta_s", eta);
    j.end_object();
    std::cerr << line.str() << "\n";
    return;
  }
  char buf[256];
  if (total > 0) {
    const int width = 30, filled = static_cast<int>(width * done / total);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(static_cast<std::size_t>(width), '.');
    std::snprintf(buf, sizeof buf, "\r%-24.24s %-10s %5zu/%-5zu [%s] ETA %4.0fs ", job.c_str(), stage.c_str(), done,
                  total, bar.c_str(), eta);
  } else {
    std::snprintf(buf, sizeof buf, "\r%-24.24s %-10s %-60s", job.c_str(), stage.c_str(), "");
  }
  std::cerr << buf << std::flush;
  drawn_ = true;
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (mode_ == ProgressMode::Bar && drawn_) std::cerr << "\r" << std::string(100, ' ') << "\r" << std::flush;
  drawn_ = false;
}

}  // namespace mlslice
