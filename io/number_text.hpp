#pragma once
// Numbers as text in the shortest form that reads back to the same double.
#include <ostream>
#include <string>

namespace mlslice {

void write_shortest(std::ostream& out, double v);
std::string shortest(double v);

}  // namespace mlslice
