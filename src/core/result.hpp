#pragma once
// Result<T>: the value-or-error every ropewrap stage returns (DESIGN §4).
//
// A stage never throws across its boundary and never hands on a half-valid value: it returns
// either the value or an Error that says what was checked, the value seen and what was
// expected ("rod radius 3.1 mm below minimum 5 mm"). Callers test `ok()` and read `value()` or
// `error()`. `Status` is Result<void> for steps that return nothing.

#include <ostream>
#include <string>
#include <utility>
#include <variant>

#include "core/check.hpp"

namespace ropewrap {

//! Stable error codes; the table with their meaning is in docs/errors.md.
enum class ErrorCode {
  kInvalidArgument,  //!< a value outside its allowed range or of the wrong form
  kParseError,       //!< a file could not be parsed (YAML, JSON, PNG)
  kUnknownKey,       //!< a configuration key that is not part of the schema
  kMissingKey,       //!< a required configuration key is absent
  kFileNotFound,     //!< a named input file or folder does not exist
  kIoError,          //!< reading or writing a file failed
  kUnreachable,      //!< the geometry is outside what the robot can reach
  kNotVisible,       //!< the camera cannot see what it must see
  kSimulationError,  //!< the physics went unstable or MuJoCo reported a warning
  kRenderError,      //!< the offscreen renderer could not be created or used
  kRopeLost,         //!< the rope left the gripper or the wrap fell apart
  kAmbiguous,        //!< the input does not single out one answer (rope and rod of one colour)
};

//! Name of a code as it appears in messages and JSON ("invalid_argument").
const char* to_string(ErrorCode code);

//! What failed and why; `message` names the input, the value seen and the expected range.
struct Error {
  ErrorCode code{ErrorCode::kInvalidArgument};
  std::string message;

  //! "<code>: <message>", the line the CLI prints.
  std::string brief() const { return std::string(to_string(code)) + ": " + message; }
};

inline std::ostream& operator<<(std::ostream& os, const Error& e) { return os << e.brief(); }

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : v_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  //! The value; a ROPEWRAP_CHECK failure (abort) when this holds an error.
  T& value() & {
    ROPEWRAP_CHECK(ok(), "Result::value() on an error: " + std::get<1>(v_).brief());
    return std::get<0>(v_);
  }
  const T& value() const& {
    ROPEWRAP_CHECK(ok(), "Result::value() on an error: " + std::get<1>(v_).brief());
    return std::get<0>(v_);
  }
  T&& value() && {
    ROPEWRAP_CHECK(ok(), "Result::value() on an error: " + std::get<1>(v_).brief());
    return std::get<0>(std::move(v_));
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  //! The error; a ROPEWRAP_CHECK failure when this holds a value.
  const Error& error() const {
    ROPEWRAP_CHECK(!ok(), "Result::error() on a value");
    return std::get<1>(v_);
  }

 private:
  std::variant<T, Error> v_;
};

template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)), ok_(false) {}  // NOLINT: implicit by design

  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const Error& error() const {
    ROPEWRAP_CHECK(!ok_, "Result::error() on success");
    return error_;
  }

 private:
  Error error_;
  bool ok_{true};
};

using Status = Result<void>;

//! Shorthand for building an Error in a return statement.
inline Error make_error(ErrorCode code, std::string message) {
  return Error{code, std::move(message)};
}

}  // namespace ropewrap
