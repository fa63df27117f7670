#include "srs/file_system.hpp"

#include <string>

#include "srs/error.hpp"

namespace srs {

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
