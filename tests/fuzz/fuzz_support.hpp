#pragma once
// Shared by the libFuzzer targets (issue 19, docs/reliability.md): a private
// scratch folder per process, and the one rule every reader must keep: bad
// bytes end in srs::Error, never in another exception, a crash or a hang.
#include <unistd.h>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace srs::fuzz {

/// A folder of this process's own under the temporary directory, made once and
/// removed when the fuzzer exits normally (a crash leaves it, with the input).
inline const std::filesystem::path& scratch() {
    struct Folder {
        std::filesystem::path dir =
            std::filesystem::temp_directory_path() / ("srs-fuzz-" + std::to_string(::getpid()));
        Folder() { std::filesystem::create_directories(dir); }
        Folder(const Folder&) = delete;
        Folder& operator=(const Folder&) = delete;
        ~Folder() {
            std::error_code ec;
            std::filesystem::remove_all(dir, ec);
        }
    };
    static const Folder folder;
    return folder.dir;
}

inline std::filesystem::path writeScratch(const std::string& name, std::string_view bytes) {
    const auto file = scratch() / name;
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return file;
}

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

}  // namespace srs::fuzz
