#pragma once
// Checked file-system access shared by every reader and writer of srs: a
// reader refuses what is not a regular file before it opens it (a FIFO or a
// device would block or never end), a writer of several files makes its
// output folder or names why it cannot.
#include <filesystem>
#include <optional>
#include <string_view>

namespace srs {

/// What a path names on disk, told by stat() (links followed): equal identities are one file.
struct FileIdentity {
    unsigned long long device = 0, inode = 0;
    bool operator==(const FileIdentity&) const = default;
};

/// The identity of the file `path` names; nullopt when it names nothing. Opens nothing.
[[nodiscard]] std::optional<FileIdentity> fileIdentity(const std::filesystem::path& path);

/// Throws Error(Io) naming `path` unless it is an existing regular file:
/// "no such file", "is a directory, not <what>" or "not a regular file (a FIFO,
/// a device or a socket), not read". `what` names the expected content ("an image").
/// Throws Error(BadInput) for a file of a reference database this process has open
/// (open_database_files.hpp): it is never opened outside SQLite.
void requireRegularFile(const std::filesystem::path& path, std::string_view what);

/// Throws Error(BadInput) naming `source` and the byte's offset when `text`, read from a
/// text file (JSON), holds a NUL byte: the JSON reader would stop at it and take the rest
/// for absent, so a damaged or padded file would be read as a shorter one.
void requireNoNulBytes(std::string_view text, std::string_view source);

/// Makes `dir` (and its parents) for output files; Error(BadInput) naming it when it
/// exists as something other than a folder, Error(Io) when it cannot be made.
void makeOutputFolder(const std::filesystem::path& dir);

}  // namespace srs
