#include "srs/database/database_hold.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <charconv>
#include <fstream>
#include <sstream>
#include <system_error>

#include "srs/file_system.hpp"

namespace srs {

namespace {

/// The first byte of SQLite's SHARED lock range (PENDING_BYTE + 2, os_unix.c): every
/// connection in WAL mode holds a read lock over it while it is open.
constexpr unsigned long long kSharedFirst = 0x40000000ULL + 2;

std::optional<unsigned long long> number64(const std::string& text) {
    unsigned long long v = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (error != std::errc() || end != text.data() + text.size())
        return std::nullopt;
    return v;
}

/// Whether /proc/locks shows a POSIX lock of this process on `inode` over SQLite's
/// SHARED byte; nullopt when /proc/locks cannot be read.
std::optional<bool> processLocks(unsigned long long inode) {
    std::ifstream locks("/proc/locks");
    if (!locks)
        return std::nullopt;
    const long pid = static_cast<long>(::getpid());
    std::string line;
    while (std::getline(locks, line)) {
        // "1: POSIX  ADVISORY  READ 1234 fd:01:5678 1073741826 1073742335"; a blocked
        // request carries "->" after the number
        std::istringstream in(line);
        std::string number, kind, advisory, access, device, start, end;
        long owner = 0;
        if (!(in >> number >> kind) || kind == "->")
            continue;
        if (!(in >> advisory >> access >> owner >> device >> start >> end))
            continue;
        if (kind != "POSIX" || owner != pid)
            continue;
        const auto colon = device.rfind(':');
        if (colon == std::string::npos || number64(device.substr(colon + 1)) != inode)
            continue;
        const auto first = number64(start);
        const auto last = end == "EOF" ? std::optional(~0ULL) : number64(end);
        if (first && last && *first <= kSharedFirst && *last >= kSharedFirst)
            return true;
    }
    return false;
}

/// Whether /proc/locks shows this process's POSIX locks: tried once, on a lock over
/// SQLite's SHARED byte of an unlinked temporary file of its own.
bool systemShowsLocks() {
    static const bool shows = [] {
        std::error_code ec;
        std::string name =
            (std::filesystem::temp_directory_path(ec) / "srs-lock-probe-XXXXXX").string();
        const int fd = ::mkstemp(name.data());
        if (fd < 0)
            return false;
        ::unlink(name.c_str());
        struct stat s {};
        struct flock lock {};
        lock.l_type = F_RDLCK;
        lock.l_whence = SEEK_SET;
        lock.l_start = static_cast<off_t>(kSharedFirst);
        lock.l_len = 1;
        const bool seen = ::fstat(fd, &s) == 0 && ::fcntl(fd, F_SETLK, &lock) == 0 &&
                          processLocks(static_cast<unsigned long long>(s.st_ino)).value_or(false);
        ::close(fd);
        return seen;
    }();
    return shows;
}

/// What the descriptors of this process that name `wal` say of it: "deleted" when one
/// names it as deleted, "replaced" when one names a file other than the one at `wal`.
std::optional<std::string> walProblem(const std::string& wal) {
    std::error_code ec;
    const auto onDisk = fileIdentity(wal);
    const std::string deleted = wal + " (deleted)";
    for (std::filesystem::directory_iterator it("/proc/self/fd", ec), end; !ec && it != end;
         it.increment(ec)) {
        std::error_code linkError;
        const std::string target = std::filesystem::read_symlink(it->path(), linkError).string();
        if (linkError)
            continue;
        if (target == deleted)
            return std::string("its write-ahead log ") + wal + " was deleted by another program";
        if (target != wal)
            continue;
        const auto held = fileIdentity(it->path());  // follows to the open file
        if (held && onDisk && *held != *onDisk)
            return std::string("its write-ahead log ") + wal + " was replaced by another program";
    }
    return std::nullopt;
}

}  // namespace

DatabaseHold::DatabaseHold(const std::filesystem::path& file, bool walMode) {
    std::error_code ec;
    file_ = std::filesystem::canonical(file, ec);
    if (ec)
        file_ = std::filesystem::absolute(file, ec);
    identity_ = fileIdentity(file_).value_or(FileIdentity{});
    seesLock_ = walMode && systemShowsLocks();
}

std::optional<std::string> DatabaseHold::problem() const {
    const std::string name = file_.string();
    const auto now = fileIdentity(file_);
    if (!now)
        return name + " was moved or deleted";
    if (*now != identity_)
        return name + " was replaced by another file (moved, or copied over)";
    if (auto wal = walProblem(name + "-wal"))
        return wal;
    if (seesLock_ && !processLocks(identity_.inode).value_or(true))
        return "this process lost its lock on " + name +
               " (something in it opened and closed the file outside SQLite)";
    return std::nullopt;
}

}  // namespace srs
