#pragma once
// Whether a connection still holds its database the way SQLite needs it to. A
// connection in WAL mode keeps a POSIX read lock on the database file for its whole
// life; that lock is how the last connection to close knows it may delete the WAL.
// When it is lost (any descriptor of the file closed in this process:
// open_database_files.hpp), or the files are no longer the ones the connection has
// open, every further write would go into a file nobody reads again. ReferenceDatabase
// checks its hold inside every write transaction and refuses the write
// (Error(HoldLost)); the studio checks it again when its window regains focus.
// docs/reliability.md, "A database's files".
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "srs/file_system.hpp"

namespace srs {

/// The words of every Error(HoldLost) message ("F: another program broke this process's
/// hold on the database (...)"), by which a caller that has only the message (a worker's
/// failure, carried as text) tells it from other errors.
inline constexpr std::string_view kHoldLostWords = "broke this process's hold on the database";

class DatabaseHold {
  public:
    /// Records what `file` is now (its device and inode). With `walMode` (the connection's
    /// journal mode is WAL, so that it holds its lock while open) and where this system
    /// shows a process's locks (Linux's /proc/locks), problem() also checks the lock. Call
    /// it once the connection has read the file.
    explicit DatabaseHold(const std::filesystem::path& file, bool walMode = true);

    /// nullopt while the hold is whole; else what broke it, in words: the file moved,
    /// deleted or replaced; its write-ahead log deleted or replaced; this process's lock
    /// on it gone. Reads only file metadata, /proc/self/fd and /proc/locks.
    [[nodiscard]] std::optional<std::string> problem() const;

    /// Whether problem() checks the lock itself (false where /proc/locks does not show a
    /// process's locks, or the connection is not in WAL mode: the file and WAL checks stay).
    [[nodiscard]] bool seesLock() const { return seesLock_; }

  private:
    std::filesystem::path file_;  ///< absolute, symlinks resolved
    FileIdentity identity_;       ///< what file_ named at opening
    bool seesLock_ = false;
};

}  // namespace srs
