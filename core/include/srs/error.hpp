#pragma once
// The one exception type of srs: every failure says what went wrong and where
// (a file, a line and column, a parameter key).
#include <stdexcept>
#include <string>

namespace srs {

enum class ErrorKind {
    BadInput,  ///< the caller's input is wrong (a value, a manifest, a table, a parameter)
    Io,        ///< a file could not be read or written
    Corrupt,   ///< a file was read but its content is damaged or foreign
    Internal,  ///< a broken invariant inside srs
    /// a database's files are no longer the ones its connection holds (another program
    /// broke the hold: database_hold.hpp); nothing was written, the database must be reopened
    HoldLost,
};

class Error : public std::runtime_error {
  public:
    Error(ErrorKind kind, const std::string& message);
    [[nodiscard]] ErrorKind kind() const noexcept { return kind_; }

  private:
    ErrorKind kind_;
};

/// Throws Error(BadInput, message).
[[noreturn]] void throwBadInput(const std::string& message);

}  // namespace srs
