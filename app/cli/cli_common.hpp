#pragma once
// Helpers shared by the subcommands of `srs`.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

#include "srs/parameters.hpp"

namespace srs::cli {

/// The thesis defaults, overridden by --params FILE when given.
[[nodiscard]] Parameters parametersFromOption(const std::string& paramsFile);

/// A validator for --seed: a non-negative integer (digits only), named in the message.
[[nodiscard]] CLI::Validator seedValidator();

/// 16 hex digits.
[[nodiscard]] std::string hexOf(std::uint64_t value);

/// --json handling shared by the subcommands: the JSON text on stdout when
/// `file` is empty or "-", else into `file` with a "json: FILE" line on `report`.
void emitJson(const std::string& json, const std::string& file, std::ostream& report);

/// The one --json convention of every command: `--json` or `--json -` puts the JSON on
/// stdout, and then stdout carries nothing else; `--json FILE` writes FILE and leaves the
/// command's report where it was. (A value right after --json is its file: give the
/// positional arguments first.)
struct JsonOption {
    std::string file;
    CLI::Option* option = nullptr;
    [[nodiscard]] bool given() const { return option != nullptr && option->count() > 0; }
    [[nodiscard]] bool toStdout() const { return given() && (file.empty() || file == "-"); }
};
void addJsonOption(CLI::App* sub, JsonOption& json, const std::string& what);

/// Writes text to a file; throws Error(Io) naming the file.
void writeTextFile(const std::filesystem::path& file, const std::string& text);

/// A progress line on stderr, rewritten in place: "label: k/n", and once the rate is known
/// the time so far and an estimate of the time left (srs::progressText); past a minute left
/// it adds that Ctrl-C stops the command. Rewritten at most five times a second.
class ProgressLine {
  public:
    explicit ProgressLine(std::string label, std::size_t total);
    void update(std::size_t done);
    ~ProgressLine();
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

  private:
    std::string label_;
    std::size_t total_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point lastShown_{};
    std::size_t width_ = 0;  ///< of the last line shown, to blank what a shorter one leaves
    bool shown_ = false;
};

}  // namespace srs::cli
