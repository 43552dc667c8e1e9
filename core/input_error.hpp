#pragma once
// The one exception type for bad input. Its message is complete and user-facing:
// "<source>[:<line>]: <what was found>, expected <what>". apps/ prints it as
// "error: <message>" and exits with status 1.
#include <stdexcept>
#include <string>

namespace mlslice {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace mlslice
