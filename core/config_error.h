// The one error type for bad configuration input: its message names the file (and line).
#pragma once
#include <stdexcept>
#include <string>

namespace vsss {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vsss
