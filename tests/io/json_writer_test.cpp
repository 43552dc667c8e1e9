#include "io/json_writer.hpp"

#include <catch2/catch.hpp>
#include <limits>
#include <sstream>

using namespace mlslice;

TEST_CASE("JSON output is valid and escaped", "[json]") {
  std::ostringstream s;
  JsonWriter j(s, false);
  j.begin_object()
      .field("name", "a \"b\"\n")
      .field("n", 3)
      .field("x", 0.1)
      .field("nan", std::numeric_limits<double>::quiet_NaN());
  j.key("list").begin_array().value(1.5).value(true).end_array();
  j.key("empty").begin_object().end_object();
  j.field("v", Eigen::Vector3d(1, -2, 3.25));
  j.end_object();
  CHECK(s.str() == R"({"name":"a \"b\"\n","n":3,"x":0.1,"nan":null,"list":[1.5,true],"empty":{},"v":[1,-2,3.25]})");
}
