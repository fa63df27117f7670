#pragma once
// A damaged reference database: what is damaged (srs db check) and a new database
// with every scene that can still be read (srs db recover). Both read the damaged file
// read-only through SQLite and never write to it. docs/reliability.md, "A damaged
// database".
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace srs {

/// A scene row that cannot be read whole, and why.
struct UnreadableScene {
    std::int64_t id = 0;
    std::string name;  ///< empty when even the name is unreadable
    std::string why;
};

struct DatabaseCheck {
    std::filesystem::path file;
    /// integrity_check says "ok" and every scene reads back whole (its row, its tags, its
    /// Scene cell): nothing is damaged.
    bool whole = false;
    /// When it is not an srs database SQLite can read at all (no other field is then set).
    std::string unreadable;
    std::vector<std::string> integrity;  ///< integrity_check's rows, when not "ok"
    std::size_t scenes = 0;              ///< scene rows found
    std::vector<UnreadableScene> damagedScenes;
};

/// Checks `file` (read-only); Error(Io) when it does not exist.
[[nodiscard]] DatabaseCheck checkDatabase(const std::filesystem::path& file);

struct DatabaseRecovery {
    std::filesystem::path from, to;
    std::vector<std::string> recovered;  ///< the scenes written to `to`, in id order
    std::vector<UnreadableScene> lost;   ///< the scenes that could not be read
    /// `progress` said stop: `to` was removed again, and both lists are empty.
    bool cancelled = false;
};

/// Writes a new database `to` (which must not exist) with every scene of `from` that
/// reads back whole, each with its id, name, place, creation time, frames, tags, notes,
/// thumbnail, parameters and Scene cell; decision calibrations and the shortlist index
/// are made again by the commands that need them. `progress(done, total)` after each
/// scene; false stops the recovery and removes `to`. Throws Error(Corrupt) when `from`
/// cannot be read at all, Error(Io) when `to` exists.
DatabaseRecovery recoverDatabase(
    const std::filesystem::path& from, const std::filesystem::path& to,
    const std::function<bool(std::size_t, std::size_t)>& progress = {});

}  // namespace srs
