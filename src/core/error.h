// error.h — the one exception type for user-facing failures (bad input, missing files).
// The CLI prints what() and exits with the code the error carries.
#pragma once

#include <stdexcept>
#include <string>

namespace pbr {

// Exit status for bad input of any kind: an unknown key, a malformed file, a value out of range.
constexpr int kExitBadInput = 2;

class Error : public std::runtime_error {
  public:
    explicit Error(const std::string& message, int exitCode = kExitBadInput)
        : std::runtime_error(message), exitCode_(exitCode) {}
    int exitCode() const { return exitCode_; }

  private:
    int exitCode_;
};

}  // namespace pbr
