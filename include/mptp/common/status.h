/**
 * @file status.h
 * @brief Typed failure reporting for the ROS-free core (DESIGN.md §3):
 *        every fallible call returns a Status or a Result<T>, never a bare bool.
 */
#ifndef MPTP_COMMON_STATUS_H
#define MPTP_COMMON_STATUS_H

#include <optional>
#include <string>
#include <utility>

namespace mptp {

/// @brief Error categories. The numeric values of the planning outcomes match
///        the exit codes of the command-line tools (mptp_plan, mptp_validate).
enum class StatusCode {
  kOk = 0,
  kInvalidPlan = 1,      ///< validator: the plan fails a check
  kUnsolvable = 2,       ///< no plan exists / no feasible plan on this roadmap
  kInputError = 3,       ///< malformed or inconsistent input (file, YAML, PDDL)
  kTimeLimit = 4,        ///< time limit reached before a result
  kMemoryLimit = 5,      ///< memory limit reached before a result
  kNotFound = 6,         ///< a named entity (file, region, attachment) is unknown
  kInfeasible = 7,       ///< a motion query has no feasible answer
  kInternal = 8,         ///< a bug: an invariant was violated
  kTransportFailure = 9, ///< a remote module (e.g. the motion service) did not answer and did not come back
};

/// @brief Human-readable name of a status code ("input error", ...).
const char* statusCodeName(StatusCode code);

/// @brief A status code with a message that says what, where and why.
class Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status ok() { return Status(); }
  static Status inputError(std::string m) { return Status(StatusCode::kInputError, std::move(m)); }
  static Status notFound(std::string m) { return Status(StatusCode::kNotFound, std::move(m)); }
  static Status internal(std::string m) { return Status(StatusCode::kInternal, std::move(m)); }

  bool isOk() const { return code_ == StatusCode::kOk; }
  explicit operator bool() const { return isOk(); }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  /// "input error: <message>"
  std::string toString() const;

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

/// @brief Either a value or a non-ok Status.
template <typename T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT(runtime/explicit)
  Result(Status status) : status_(std::move(status)) {}  // NOLINT(runtime/explicit)

  bool isOk() const { return status_.isOk() && value_.has_value(); }
  explicit operator bool() const { return isOk(); }
  const Status& status() const { return status_; }
  const T& value() const& { return *value_; }
  T& value() & { return *value_; }
  T&& value() && { return std::move(*value_); }
  const T* operator->() const { return &*value_; }
  T* operator->() { return &*value_; }
  const T& operator*() const { return *value_; }
  T& operator*() { return *value_; }

 private:
  std::optional<T> value_;
  Status status_;
};

}  // namespace mptp

#endif  // MPTP_COMMON_STATUS_H
