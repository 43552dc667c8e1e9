#pragma once
#include <string>
#include <vector>

namespace mlslice::test {

// A fresh empty folder under the system temp dir, removed at destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  // Writes bytes to path()/name and returns the full path.
  std::string write(const std::string& name, const std::string& bytes) const;
  // Names of the entries of the folder.
  std::vector<std::string> entries() const;

 private:
  std::string path_;
};

}  // namespace mlslice::test
