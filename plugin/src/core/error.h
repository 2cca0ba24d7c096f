// error.h: the one exception type of the core. The ABI layer turns it into a result code and
// a message; nothing else crosses the C boundary.
#pragma once

#include <stdexcept>
#include <string>

namespace dlls {

enum class ErrorCode : int {
    InvalidArgument = 1,
    NullPointer = 2,
    InvalidHandle = 3,
    StructSize = 4,
    InvalidState = 7,
    OutOfMemory = 8,
    Io = 9,
    Parse = 10,
    Limit = 11,
    Cancelled = 12,
    Unsupported = 13,
    Internal = 14,
};

class Error : public std::runtime_error {
  public:
    Error(ErrorCode code, const std::string &message) : std::runtime_error(message), code_(code) {}
    ErrorCode code() const { return code_; }

  private:
    ErrorCode code_;
};

[[noreturn]] inline void throwInvalid(const std::string &message) {
    throw Error(ErrorCode::InvalidArgument, message);
}

// Formats a double for messages: shortest round-trip form, "nan", "inf".
std::string formatNumber(double value);

}  // namespace dlls
