#include "srs/open_database_files.hpp"

#include <sys/stat.h>

#include <map>
#include <mutex>
#include <string>
#include <utility>

#include "srs/error.hpp"

namespace srs {

namespace {

struct Registered {
    dev_t device;
    ino_t inode;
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

std::optional<std::pair<dev_t, ino_t>> identityOf(const std::filesystem::path& path) {
    struct stat s {};
    if (::stat(path.c_str(), &s) != 0)
        return std::nullopt;
    return std::make_pair(s.st_dev, s.st_ino);
}

constexpr const char* kSiblingSuffixes[] = {"-wal", "-shm", "-journal"};

std::optional<std::filesystem::path> registeredAs(const std::filesystem::path& path) {
    const auto id = identityOf(path);
    if (!id)
        return std::nullopt;
    Registry& r = registry();
    const std::lock_guard lock(r.mutex);
    for (const auto& [token, f] : r.files)
        if (f.device == id->first && f.inode == id->second)
            return f.file;
    return std::nullopt;
}

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

OpenDatabaseFile::OpenDatabaseFile(const std::filesystem::path& file) {
    const auto id = identityOf(file);
    if (!id)
        throw Error(ErrorKind::Io, file.string() + ": no such database file");
    Registry& r = registry();
    const std::lock_guard lock(r.mutex);
    token_ = r.next++;
    r.files.emplace(token_, Registered{id->first, id->second, file});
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
    for (const char* suffix : kSiblingSuffixes)
        if (endsWith(name, suffix))
            if (auto db = registeredAs(name.substr(0, name.size() - std::string(suffix).size())))
                return db;
    return std::nullopt;
}

bool hasDatabaseFileName(const std::filesystem::path& path) {
    const std::string name = path.filename().string();
    if (endsWith(name, ".srsdb"))
        return true;
    for (const char* suffix : kSiblingSuffixes)
        if (endsWith(name, std::string(".srsdb") + suffix))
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
