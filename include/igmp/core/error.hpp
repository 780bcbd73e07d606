/// @file error.hpp
/// The exception hierarchy for bad input at the API boundary (DESIGN.md §Conventions 4).
/// Expected outcomes (no IK, no force closure, no path in time) are never exceptions: they are a
/// `Status` or an empty `std::optional`.
#pragma once

#include <stdexcept>
#include <string>

namespace igmp {

/// Base of every exception igmp throws.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An argument violates a documented precondition (NaN, wrong size, non-orthonormal rotation,
/// empty pointshell, ...). The message names the argument and the offending value.
class InvalidArgumentError : public Error {
 public:
  InvalidArgumentError(const std::string& argument, const std::string& problem)
      : Error("igmp: invalid argument '" + argument + "': " + problem), argument_(argument) {}
  /// Name of the offending argument, e.g. "start" or "settings.friction".
  [[nodiscard]] const std::string& argument() const noexcept { return argument_; }

 private:
  std::string argument_;
};

/// A file could not be opened, read or written.
class IoError : public Error {
 public:
  using Error::Error;
};

/// A file was read but its content is damaged, of another version or for another robot.
class FileFormatError : public Error {
 public:
  /// What exactly was wrong with the file.
  enum class Reason {
    kTruncated,
    kBadMagic,
    kBadVersion,
    kParameterMismatch,
    kRobotMismatch,
    kChecksumMismatch,
    kBadPayload
  };
  FileFormatError(Reason reason, const std::string& message)
      : Error("igmp: " + message), reason_(reason) {}
  [[nodiscard]] Reason reason() const noexcept { return reason_; }

 private:
  Reason reason_;
};

}  // namespace igmp
