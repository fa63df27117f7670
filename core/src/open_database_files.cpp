#include "srs/open_database_files.hpp"

#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>

#include "srs/error.hpp"
#include "srs/file_system.hpp"

namespace srs {

namespace {

struct Registered {
    FileIdentity identity;
    std::filesystem::path file;
};

struct Registry {
    std::mutex mutex;
    std::uint64_t next = 1;
    std::map<std::uint64_t, Registered> files;
};

Registry& registry() {
    static Registry r;  // never destroyed before the connections of static objects
    return r;
}

constexpr std::string_view kSiblingSuffixes[] = {"-wal", "-shm", "-journal"};

std::optional<std::filesystem::path> registeredAs(const std::filesystem::path& path) {
    const auto id = fileIdentity(path);
    if (!id)
        return std::nullopt;
    Registry& r = registry();
    const std::lock_guard lock(r.mutex);
    for (const auto& [token, f] : r.files)
        if (f.identity == *id)
            return f.file;
    return std::nullopt;
}

}  // namespace

OpenDatabaseFile::OpenDatabaseFile(const std::filesystem::path& file) {
    const auto id = fileIdentity(file);
    if (!id)
        throw Error(ErrorKind::Io, file.string() + ": no such database file");
    Registry& r = registry();
    const std::lock_guard lock(r.mutex);
    token_ = r.next++;
    r.files.emplace(token_, Registered{*id, file});
}

OpenDatabaseFile::~OpenDatabaseFile() {
    if (token_ == 0)
        return;
    Registry& r = registry();
    const std::lock_guard lock(r.mutex);
    r.files.erase(token_);
}

OpenDatabaseFile::OpenDatabaseFile(OpenDatabaseFile&& other) noexcept
    : token_(std::exchange(other.token_, 0)) {}

OpenDatabaseFile& OpenDatabaseFile::operator=(OpenDatabaseFile&& other) noexcept {
    if (this != &other) {
        OpenDatabaseFile gone(std::move(*this));
        token_ = std::exchange(other.token_, 0);
    }
    return *this;
}

std::optional<std::filesystem::path> openDatabaseOf(const std::filesystem::path& path) {
    if (auto db = registeredAs(path))
        return db;
    const std::string name = path.string();
    for (const std::string_view suffix : kSiblingSuffixes)
        if (name.ends_with(suffix))
            if (auto db = registeredAs(name.substr(0, name.size() - suffix.size())))
                return db;
    return std::nullopt;
}

bool hasDatabaseFileName(const std::filesystem::path& path) {
    const std::string name = path.filename().string();
    if (name.ends_with(".srsdb"))
        return true;
    for (const std::string_view suffix : kSiblingSuffixes)
        if (name.ends_with(".srsdb" + std::string(suffix)))
            return true;
    return false;
}

void requireNotDatabaseTarget(const std::filesystem::path& path) {
    if (const auto db = openDatabaseOf(path))
        throwBadInput(path.string() + ": is a file of the reference database " + db->string() +
                      ", which is open; choose another file (srs writes a database only "
                      "through SQLite)");
    if (hasDatabaseFileName(path))
        throwBadInput(path.string() +
                      ": is named like a reference database's file (.srsdb, -wal, -shm, "
                      "-journal); choose another name (srs writes a database only through "
                      "SQLite)");
}

}  // namespace srs
