#pragma once
// An output file that appears complete or not at all: data goes to a temporary file in
// the same folder, which commit() flushes, checks and renames over the target. A file
// never committed (an error, an exception) is removed by the destructor.
#include <fstream>
#include <string>

namespace mlslice {

class AtomicFile {
 public:
  // Throws InputError naming `path` if the temporary cannot be created (missing or
  // unwritable folder).
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  // Throws InputError naming `path` if any write failed (disk full) or the rename fails.
  void commit();

  const std::string& path() const { return path_; }
  const std::string& temporary_path() const { return temp_; }

 private:
  std::string path_;
  std::string temp_;
  std::ofstream out_;
  bool committed_ = false;
  int slot_ = -1;
};

// Unlinks every temporary of an AtomicFile alive now. Async-signal-safe: apps/ calls it
// from its SIGINT/SIGTERM handler.
void remove_temporaries();

}  // namespace mlslice
