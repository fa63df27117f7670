#pragma once
// A test program's own folder under the temporary directory, made on first use and
// removed when the program exits (a forked child that leaves by _exit removes nothing).
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace srs::testing {

class ScratchFolder {
  public:
    explicit ScratchFolder(const std::string& prefix)
        : dir_(std::filesystem::temp_directory_path() / (prefix + std::to_string(::getpid()))) {
        std::filesystem::create_directories(dir_);
    }
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;
    ~ScratchFolder() {
        std::error_code ec;
        std::filesystem::remove_all(dir_, ec);
    }
    [[nodiscard]] const std::filesystem::path& path() const { return dir_; }

  private:
    std::filesystem::path dir_;
};

}  // namespace srs::testing
