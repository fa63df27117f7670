#include "srs/file_system.hpp"

#include <sys/stat.h>

#include <string>

#include "srs/error.hpp"
#include "srs/open_database_files.hpp"

namespace srs {

std::optional<FileIdentity> fileIdentity(const std::filesystem::path& path) {
    struct stat s {};
    if (::stat(path.c_str(), &s) != 0)
        return std::nullopt;
    return FileIdentity{static_cast<unsigned long long>(s.st_dev),
                        static_cast<unsigned long long>(s.st_ino)};
}

void requireRegularFile(const std::filesystem::path& path, std::string_view what) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw Error(ErrorKind::Io, path.string() + ": no such file");
    if (std::filesystem::is_directory(path, ec))
        throw Error(ErrorKind::Io, path.string() + ": is a directory, not " + std::string(what));
    if (!std::filesystem::is_regular_file(path, ec))
        throw Error(ErrorKind::Io, path.string() +
                                       ": not a regular file (a FIFO, a device or a socket), "
                                       "not read");
    // Opening and closing it would drop this process's POSIX locks on it (SQLite's):
    // open_database_files.hpp.
    if (const auto db = openDatabaseOf(path))
        throwBadInput(path.string() + ": is a file of the reference database " + db->string() +
                      ", which is open here; it is not " + std::string(what) +
                      " and is read only through SQLite, not as a file");
}

void requireNoNulBytes(std::string_view text, std::string_view source) {
    if (const auto at = text.find('\0'); at != std::string_view::npos)
        throwBadInput(std::string(source) + ": a NUL byte at offset " + std::to_string(at) +
                      " of " + std::to_string(text.size()) +
                      ": not a text file (damaged, or padded with zeros)");
}

void makeOutputFolder(const std::filesystem::path& dir) {
    std::error_code ec;
    const auto status = std::filesystem::status(dir, ec);
    if (std::filesystem::exists(status) && !std::filesystem::is_directory(status))
        throwBadInput(dir.string() + ": exists and is not a folder (an output folder is needed)");
    std::filesystem::create_directories(dir, ec);
    if (ec)
        throw Error(ErrorKind::Io,
                    dir.string() + ": cannot create the folder (" + ec.message() + ")");
}

}  // namespace srs
