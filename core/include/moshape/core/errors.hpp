#pragma once
/// \file
/// Exception types. Library code throws; only a program's main decides exit codes.

#include <cstddef>
#include <stdexcept>
#include <string>

namespace moshape {

/// Base of every error moshape throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A value handed to the library breaks a documented rule (the message names it).
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

/// Text input that cannot be read: the message starts with "source:line: ".
class ParseError : public Error {
 public:
  /// The message is "source:line: problem".
  ParseError(std::string source, std::size_t line, const std::string& problem);
  const std::string& source() const { return source_; }  ///< the file (or "<stdin>", ...)
  std::size_t line() const { return line_; }             ///< 1-based line number

 private:
  std::string source_;
  std::size_t line_;
};

}  // namespace moshape
