// Typed results for data errors (tier 2 of the error model): readers, input
// checks and pipeline stages return Result<T>, holding either a value or an
// Error that says where (file, line or element) and what went wrong.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <variant>

#include "kernel/check.h"

namespace hexgap {

struct Error {
  std::string message;  // one line: "FILE:LINE: what is wrong" or "FILE: element N: ..."
  // Whose fault: the data's (the default), or hexgap's own (a checked
  // postcondition that failed); the CLI maps them to exit codes 2 and 1.
  enum class Kind : unsigned char { BadInput, Internal } kind = Kind::BadInput;
};

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : data_(std::move(value)) {}      // NOLINT: implicit on purpose
  Result(Error error) : data_(std::move(error)) {}  // NOLINT
  bool ok() const { return std::holds_alternative<T>(data_); }
  explicit operator bool() const { return ok(); }
  T& value() & {
    HEXGAP_CHECK_MSG(ok(), "value() of a failed Result: " + error_message());
    return std::get<T>(data_);
  }
  T&& value() && {
    HEXGAP_CHECK_MSG(ok(), "value() of a failed Result: " + error_message());
    return std::get<T>(std::move(data_));
  }
  const T& value() const& {
    HEXGAP_CHECK_MSG(ok(), "value() of a failed Result: " + error_message());
    return std::get<T>(data_);
  }
  const Error& error() const {
    HEXGAP_CHECK(!ok());
    return std::get<Error>(data_);
  }
  std::string error_message() const { return ok() ? std::string() : std::get<Error>(data_).message; }

 private:
  std::variant<T, Error> data_;
};

// Result for operations without a value.
struct Unit {};
using Status = Result<Unit>;
inline Status ok_status() { return Unit{}; }

}  // namespace hexgap
