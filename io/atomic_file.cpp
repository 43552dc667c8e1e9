#include "io/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/input_error.hpp"

namespace mlslice {

namespace {
std::atomic<unsigned> counter{0};

// The temporaries alive now, for remove_temporaries() from a signal handler: fixed slots
// of heap copies, claimed and released with atomic exchanges (no lock, no allocation in
// the handler).
constexpr std::size_t kSlots = 1024;
std::atomic<char*> live[kSlots];

int claim(const std::string& path) {
  char* copy = new char[path.size() + 1];
  std::memcpy(copy, path.c_str(), path.size() + 1);
  for (std::size_t i = 0; i < kSlots; ++i) {
    char* expected = nullptr;
    if (live[i].compare_exchange_strong(expected, copy)) return static_cast<int>(i);
  }
  delete[] copy;  // more than kSlots files open at once: not cleaned on a signal
  return -1;
}

void release(int slot) {
  if (slot < 0) return;
  delete[] live[static_cast<std::size_t>(slot)].exchange(nullptr);
}
}  // namespace

void remove_temporaries() {
  for (std::size_t i = 0; i < kSlots; ++i)
    if (char* p = live[i].load()) ::unlink(p);
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  namespace fs = std::filesystem;
  const fs::path target(path_);
  std::error_code ec;
  if (fs::is_directory(target, ec)) throw InputError(path_ + ": is a directory, expected an output file name");
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(folder, ec)) throw InputError(path_ + ": folder '" + folder.string() + "' does not exist");
  temp_ = (folder /
           ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++)))
              .string();
  slot_ = claim(temp_);
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw InputError(path_ + ": cannot write in '" + folder.string() + "': " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(temp_.c_str());
  }
  release(slot_);
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || out_.fail()) {
    std::remove(temp_.c_str());
    committed_ = true;
    throw InputError(path_ + ": write failed (disk full?), no file written");
  }
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    std::remove(temp_.c_str());
    committed_ = true;
    throw InputError(path_ + ": cannot be written: " + std::strerror(err));
  }
  committed_ = true;
}

}  // namespace mlslice
