#pragma once
// A small streaming JSON writer for reports: objects, arrays, strings (escaped), finite
// numbers (shortest round-trip form; NaN and Inf are written as null).
#include <Eigen/Core>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace mlslice {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out, bool pretty = true);

  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(const std::string& k);
  JsonWriter& value(const std::string& s);
  JsonWriter& value(const char* s);
  JsonWriter& value(double v);
  JsonWriter& value(long long v);
  JsonWriter& value(int v) { return value(static_cast<long long>(v)); }
  JsonWriter& value(std::size_t v) { return value(static_cast<long long>(v)); }
  JsonWriter& value(bool b);
  JsonWriter& value(const Eigen::Vector3d& v);                                  // [x, y, z]
  JsonWriter& value(const std::vector<std::string>& strings);                   // an array
  JsonWriter& value(const std::vector<std::pair<std::string, double>>& named);  // an object

  template <class T>
  JsonWriter& field(const std::string& k, const T& v) {
    key(k);
    return value(v);
  }

 private:
  void before_value();
  void write_string(const std::string& s);
  void newline();

  std::ostream& out_;
  bool pretty_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

std::string json_number(double v);

}  // namespace mlslice
