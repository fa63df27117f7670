#pragma once
// The files of the reference databases this process has open through SQLite.
//
// Closing any descriptor of a file drops every POSIX lock the process holds on that
// file, SQLite's included (sqlite.org/howtocorrupt.html, section 2.2). Another process
// then takes this one's connection for gone, checkpoints and deletes the WAL that this
// connection goes on writing into: its edits are lost, and the file can be damaged.
// So nothing in srs opens such a file outside SQLite. requireRegularFile refuses it as
// input (an image, a manifest, a table dropped by mistake), requireNotDatabaseTarget as
// output, and both tell it by device and inode, without opening it.
// docs/reliability.md, "A database's files".
#include <cstdint>
#include <filesystem>
#include <optional>

namespace srs {

/// Registers a database file, and so its -wal, -shm and -journal files, for as long as
/// it lives (one per connection; ReferenceDatabase keeps one).
class OpenDatabaseFile {
  public:
    /// Registers `file`, which must exist (Error(Io) otherwise).
    explicit OpenDatabaseFile(const std::filesystem::path& file);
    ~OpenDatabaseFile();
    OpenDatabaseFile(OpenDatabaseFile&& other) noexcept;
    OpenDatabaseFile& operator=(OpenDatabaseFile&& other) noexcept;
    OpenDatabaseFile(const OpenDatabaseFile&) = delete;
    OpenDatabaseFile& operator=(const OpenDatabaseFile&) = delete;

  private:
    std::uint64_t token_ = 0;  ///< 0: moved from
};

/// The open database (as it was registered) whose file `path` names, or whose -wal,
/// -shm or -journal file it names, found by device and inode through stat(); nullopt
/// when it names none (or nothing).
[[nodiscard]] std::optional<std::filesystem::path> openDatabaseOf(
    const std::filesystem::path& path);

/// True for the names a database's files have: *.srsdb and its -wal, -shm and -journal.
[[nodiscard]] bool hasDatabaseFileName(const std::filesystem::path& path);

/// Throws Error(BadInput) naming `path` when writing it would replace or damage a
/// database: a file of one this process has open, or any file named like a database's
/// (hasDatabaseFileName). Writers of reports, pictures and tables call it first.
void requireNotDatabaseTarget(const std::filesystem::path& path);

}  // namespace srs
