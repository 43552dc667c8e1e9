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
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw InputError(path_ + ": cannot write in '" + folder.string() + "': " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(temp_.c_str());
  }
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
